// tree_panel.h — the open example's instruction and parse tree, drawn
// (zoomable, scrollable) and as an outline, with each phrase's groundings.
//
// Contract
// - Clicking a phrase selects it in the session (the map then outlines the
//   entities its groundings name); Escape over the tree clears it.
// - An example without a tree (File > New example, or a world opened alone)
//   offers an instruction field: Enter parses it with the corpus's grammar
//   in the background and the parse becomes the tree (undoable).
#pragma once

#include "viz/panel.h"
#include "viz/tree_view.h"

namespace hdcg::viz {

struct TreePanel : Panel {
  TreeView view;
  char instruction[512] = "";  // typed into an example that has no tree yet
  ImVec2 field_min{0, 0}, field_max{0, 0};
  void draw(Session& s, PanelHost& host) override;
};

}  // namespace hdcg::viz
