// annotation_panel.h — the annotator's per-phrase view: the world's symbol
// space as a searchable checklist (φ = true), the model's suggestions beside
// the human's choices, the phrase's rules (derived, or overridden by hand)
// and the example's live validation.
//
// Contract
// - Works on the session's selected phrase (the root when none). Every tick,
//   accept and override is one undoable command (Session::edit_tree).
// - The checklist lists Γ(Υ) of the open world, filtered by kind, entity and
//   text (reset when another phrase or example is selected, unless pinned; the ticks
//   they hide are counted aloud); a row under the pointer outlines its entities on the map
//   (Selection::hovered). Suggested rows are marked with the model's p and a
//   distinct colour; a human's tick is never changed by a suggestion.
// - Suggestions run by themselves (a background task) when a model is loaded
//   and the tree's structure, the model or the document changed; also on S.
// - Problems of validate_example are listed; clicking one selects its phrase.
// - Keys, wherever the phrase was selected (tree, outline, map, inspector,
//   inference rows) and whichever panel has the focus, unless a text field is
//   active: Up/Down/Left/Right/Home move through the tree (the Parse tree panel
//   answers them itself while it has the focus; Home is the Inference panel's
//   while it has it), J/K (or Ctrl+Down/Up) move the cursor in the checklist,
//   Space ticks/unticks the cursor's constituent (accepts it when suggested),
//   A accepts the phrase's suggestion, Shift+A the whole tree's, R rejects the
//   phrase's suggestion, S suggests again, / searches. The checklist's keys
//   (J/K/Space, /) need the panel shown.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <imgui.h>

#include "core/symbols.h"
#include "viz/panel.h"

namespace hdcg::viz {

struct AnnotationPanel : Panel {
  // Filters.
  char filter[128] = "";
  int kind = -1;       // index into the schema's kinds; -1 any
  std::string entity;  // "" any
  bool only_marked = false;  // only ticked and suggested rows
  bool pin_filters = false;  // keep filter, kind and entity when another phrase or example is selected (else they reset)
  int ticked_hidden = 0;     // the phrase's ticked constituents the filters hide (said beside the counts)
  bool auto_suggest = true;
  int cursor = 0;      // row of the checklist the keys act on
  bool focus_filter = false;
  char rules_text[1024] = "";  // the override being typed
  bool editing_rules = false;
  std::string rules_error;     // why the typed override was not applied (shown under it)
  bool checklist_open = true;  // J/K/Space act only on a list that is shown
  // A phrase's suggestion lists its first kShownSuggestions constituents and a "+N more" button that shows
  // the rest (a 400-region world's "the office" suggests every office); back to short on another phrase.
  static constexpr size_t kShownSuggestions = 12;
  bool all_suggestions = false;
  size_t suggestions_listed = 0;  // of the selected phrase's suggested constituents, those listed last frame (tests)
  ImVec2 more_button{-1, -1};     // the centre of the "+N more" button last frame, (-1, -1) none (tests)
  size_t model_warnings_shown = 0;  // the model's doubts about its answer shown last frame (on the root only; tests)
  float checklist_top = 0;          // screen y of the Constituents header last frame (tests)

  // The shown rows (constituent ids of `space`), rebuilt when the document, the phrase or a filter changes.
  std::vector<int> rows;
  const SymbolSpace* shown_space() const { return space_ok ? &space : nullptr; }
  int row_of(const Constituent& c) const;  // index in rows, -1 when filtered out
  ImVec2 list_min{0, 0}, list_max{0, 0};   // where the checklist was drawn (tests)
  ImVec2 guide_link{-1, -1};                 // the centre of the first problem's "guide" link, (-1, -1) none (tests)

  void draw(Session& s, PanelHost& host) override;
  void keys(Session& s, PanelHost& host) override;

 private:
  void rebuild(const Session& s);
  void checklist(Session& s, const Phrase& p, const PhrasePath& path);
  void suggestions(Session& s, const Phrase& p, const PhrasePath& path);
  void rules(Session& s, const Phrase& p, const PhrasePath& path);
  void problems(Session& s, PanelHost& host);
  void toggle(Session& s, const PhrasePath& path, int id);
  void maybe_suggest(Session& s);

  std::function<void(Session&)> act_;  // an edit chosen while drawing, run at the end of draw()
  PhrasePath filters_phrase_;    // the phrase and document the filters were set for
  long filters_opened_ = -1;
  SymbolSpace space;
  World space_world_;            // the world `space` was built from
  OpenValues space_open_;        // and the open-domain values beyond the schema's lists (the tree's and the model's)
  bool cursor_moved_ = false;    // scroll the list to the cursor
  float above_checklist_ = 0;    // the tallest the part above the checklist was for this phrase (it never shrinks)
  int folds_ = 3;                // the Rules and Problems headers' open states when it was measured
  bool problems_open_ = true;    // the Problems header was open last frame (open when there are none)
  int drawn_frame_ = -1;         // the ImGui frame the checklist was last drawn in (its keys need it shown)
  PhrasePath drawn_path_;        // and the phrase it showed
  bool space_ok = false;
  std::string space_error;
  long space_revision = -1;      // the document revision the space was built for
  std::string rows_key;          // filters + phrase the rows were built for
  long problems_revision = -1;
  std::vector<Problem> problem_list;
  std::string suggested_for;     // tree structure + model generation + document the last suggestion ran on
  World suggested_world_;        // and the world it saw
};

}  // namespace hdcg::viz
