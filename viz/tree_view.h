// tree_view.h — a parse tree, as an indented outline and as a drawn tree.
//
// [SECTION] Outline
// [SECTION] Layout
// [SECTION] TreeView
//
// Contract
// - A phrase is named by its PhrasePath: child indices from the root ({} is
//   the root). A word is named by its phrase's path and its index in that
//   phrase's `words`.
// - layout_tree is pure: boxes in unscaled pixels, from text sizes given by
//   `measure`, x to the right and y down from (0, 0). Boxes never overlap:
//   every word has a column as wide as its text or POS tag (whichever is
//   wider) plus padding and `gap`; a phrase is centred over its children
//   (the centres of its first and last item) and widens its subtree's span
//   when its own box (label, and the grounding summary under it) is wider.
//   Each item sits one row under its phrase; all rows have one height, so
//   two-line boxes (a grounded phrase; a word over its POS tag) fit.
// - TreeView draws that layout at `zoom` in a scrollable child: size on
//   screen is layout × zoom, text drawn at font size × zoom. It keeps only
//   view state (zoom, the shown tree, a pan in progress) and the last
//   frame's geometry (tests and callers map layout points to the screen).
// - Mouse: left click on a phrase returns its path; hover shows its label,
//   text, groundings and rules; wheel scrolls, Shift+wheel scrolls sideways,
//   middle-drag pans, Ctrl+wheel zooms about the cursor. Keys (view hovered
//   or focused, no text field active): + or = zoom in, - zoom out, f fits,
//   1 shows 100%.
#pragma once

#include <imgui.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/language.h"

namespace hdcg::viz {

// PhrasePath and phrase_at() come from core/language.h.
// "region(r5) +2": the first grounding and how many more; "" if none. A set argument over 24 characters
// stands as its size: "container(group,12 members)".
std::string grounding_summary(const Phrase& p);

// [SECTION] Outline
// ImGui tree nodes: label, text, groundings, rules. `selected` (may be null)
// is highlighted; a click on a node writes its path to `clicked` (may be null).
// `pending` (may be null): phrases with a model's suggestion not yet accepted or rejected, marked "suggestion".
// `scroll_to_selected`: scroll the selected node into view when it is out of it (pass it when the selection
// changed, so that the keys' phrase stays in sight and a wheel scroll is left alone otherwise).
void tree_outline(const Phrase& root, const PhrasePath* selected = nullptr, PhrasePath* clicked = nullptr,
                  const std::vector<PhrasePath>* pending = nullptr, bool scroll_to_selected = false);

// [SECTION] Layout
struct TreeNodeBox {
  PhrasePath path;     // the phrase, or the word's phrase
  bool is_word;
  int word_index;      // index in the phrase's `words`; -1 for a phrase
  float x0, y0, x1, y1;
  int parent;          // index of the parent phrase's box; -1 for the root
  std::string text;    // the phrase's label, or the word
};
// Boxes in preorder (root first; a phrase's words and children in layout order).
std::vector<TreeNodeBox> layout_tree(const Phrase& root, const std::function<ImVec2(const std::string&)>& measure,
                                     float gap = 12);
ImVec2 layout_extent(const std::vector<TreeNodeBox>& boxes, float gap = 12);  // width and height the boxes need

// [SECTION] TreeView
struct TreeView {
  float zoom = 1.0f;          // Ctrl+wheel zooms about the cursor (0.25..4), "-"/"+"/"Fit" buttons or keys
  float fit_max_zoom = 1.0f;  // Fit never zooms above this
  bool fit_pending = false;   // fits the tree at the next draw (the Fit button sets it)
  float gap = 12;             // layout_tree's gap

  // Last frame's geometry, in screen pixels.
  ImVec2 origin{0, 0};        // where layout (0, 0) was drawn (includes margin and scroll)
  ImVec2 view_min{0, 0}, view_max{0, 0};  // the visible part of the child, under its toolbar
  ImVec2 content{0, 0};       // the tree's size on screen, margins included
  ImVec2 fit_button_min{0, 0}, fit_button_max{0, 0};  // where the Fit button was drawn (tests click it)

  // Draws the tree in a scrollable child of `size` (toolbar row at its top;
  // scrollbars when the tree is larger than the rest). `selected` (may be
  // null) is outlined; returns the path of a phrase the user clicked this
  // frame, or nullopt. A new tree starts scrolled to its top left and fits
  // its width when it would otherwise scroll sideways (zoom within 0.5..1).
  // `pending` (may be null): phrases with a pending suggestion, marked
  // with a dot in the suggestion colour.
  std::optional<PhrasePath> draw(const Phrase& root, ImVec2 size, const PhrasePath* selected = nullptr,
                                 const std::vector<PhrasePath>* pending = nullptr);
  ImVec2 to_screen(ImVec2 layout) const;  // a layout point, where last drawn
  ImVec2 to_layout(ImVec2 screen) const;  // inverse of to_screen

 private:
  Phrase shown_;              // the tree drawn last (a different one is new)
  bool has_shown_ = false;
  bool panning_ = false;      // a middle-drag that began over the view
};

}  // namespace hdcg::viz
