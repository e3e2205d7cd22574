// tree_panel.h — the annotator's tree: type the instruction, pick a parse,
// correct the tree (retag, relabel, group, dissolve, move a boundary) and
// edit its PTB bracket text; every edit is one undoable command.
//
// Contract
// - The instruction field always shows the document's instruction; Enter
//   parses what it holds in the background (the corpus grammar's n best,
//   the first applied; annotation of unchanged phrases kept). The parses
//   are listed with log P; clicking one makes it the tree. A sentence the
//   grammar cannot parse gets a flat tree to correct, never a dead end.
// - Clicking a phrase selects it in the session (the map outlines what its
//   groundings name); the edit column works on the selected phrase.
// - The PTB text follows the tree; editing it shows parse errors in place
//   (with the column) and applies on Enter or when the field loses focus.
// - Keys (panel focused, no text field active): Up parent, Down first
//   child, Left/Right siblings, Home the root, G group the chosen items,
//   Delete dissolve, Alt+Left/Right grow the phrase's left/right edge,
//   Alt+Shift+Left/Right shrink it, Escape clears the selection.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "viz/panel.h"
#include "viz/tree_view.h"

namespace hdcg::viz {

// Up/Down/Left/Right/Home move the session's phrase selection through the tree (shared with the
// Annotation panel). Returns true when a key moved it.
bool phrase_navigation_keys(Session& s);

struct TreePanel : Panel {
  TreeView view;
  char instruction[512] = "";  // the instruction field
  long shown_opened = -1;      // the document (opened()) and instruction the field shows
  std::string shown_instruction;
  char ptb[8192] = "";         // the bracket text field
  long ptb_revision = -1;      // the document revision it shows
  std::string ptb_error;       // the text's parse error while it is edited
  bool ptb_too_long = false;  // the tree's text does not fit the field: shown read-only
  bool ptb_active = false;     // the field is being edited (it does not follow the tree meanwhile)
  int group_first = -1, group_last = -1;  // items of the selected phrase chosen for Group
  PhrasePath group_for;        // the phrase those items belong to
  char group_label[16] = "NP";
  char label_edit[16] = "";
  ImVec2 field_min{0, 0}, field_max{0, 0};  // the instruction field, where last drawn (tests)
  ImVec2 ptb_min{0, 0}, ptb_max{0, 0};      // the PTB field
  void draw(Session& s, PanelHost& host) override;

 private:
  std::function<void(Session&)> act_;  // an edit chosen while drawing, run at the end of draw()
  std::optional<PhrasePath> outline_selected_;  // the selection the outline last showed (it scrolls to a new one)
  void edit_column(Session& s);
  void keys(Session& s);
  void group(Session& s);
};

}  // namespace hdcg::viz
