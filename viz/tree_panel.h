// tree_panel.h — the open example's instruction and parse tree, drawn
// (zoomable, scrollable) and as an outline, with each phrase's groundings.
//
// Contract
// - Clicking a phrase selects it in the session (the map then outlines the
//   entities its groundings name); Escape over the tree clears it.
// - A world opened alone has no tree: the panel says so and how to get one.
#pragma once

#include "viz/panel.h"
#include "viz/tree_view.h"

namespace hdcg::viz {

struct TreePanel : Panel {
  TreeView view;
  void draw(Session& s, PanelHost& host) override;
};

}  // namespace hdcg::viz
