// inference_panel.h — the inference inspector: DCG and HDCG side by side on
// the open tree (the paper's Figs. 3-5, 7, 8), stepped through phrase by
// phrase from the engines' traces.
//
// Contract
// - Each side is the factor graph laid along the parse tree: a row per
//   phrase (indented by depth, joined to its parent), its correspondence
//   variables to the right — φ = true ones highlighted (Fig. 7); "only
//   active" hides the others, else every item of the pass's space is a small
//   square (level of detail). The HDCG side shows one pass: the rule pass
//   (Fig. 8) or the symbol pass over one kept rule set's Γ(P); the rule-set
//   table lists every set considered with p(P), kept or skipped (greyed, with
//   the threshold) and |Γ(P)| (the paper's 70 → 9).
// - Selection is the session's: clicking a phrase selects it in both sides,
//   the tree panel and the map. Hovering a variable shows p(φ = true) and the
//   features that fired with their weights (Grounder::explain).
// - Stepping: step k of an engine shows each phrase as it was after the k-th
//   phrase finished (EngineRun::beam_after); a phrase not yet run is grey.
//   Lockstep moves both engines' steps together. The beam table shows the
//   selected phrase's K kept assignments at the current step.
// - Runs as the session's "inspecting" task when a model is loaded and the
//   tree, the model or the document changed (or on "Run").
// - The beam table also lists where DCG and HDCG disagree (click: select),
//   and HDCG's solutions ranked by their score marginalised over P (Eq. 4).
// - Large graphs: rows and variables off screen are not drawn (culling);
//   Ctrl+wheel zooms; "Export DOT" writes both graphs beside the example.
// - Keys (panel focused): ',' and '.' step back and forward, Home/End the
//   start and the end, P play/pause.
#pragma once

#include <imgui.h>

#include <cstddef>
#include <string>
#include <vector>

#include "core/features.h"
#include "viz/file_dialog.h"
#include "viz/panel.h"

namespace hdcg::viz {

struct InferencePanel : Panel {
  bool auto_run = true;
  bool only_active = true;
  bool lockstep = true;
  bool playing = false;
  bool by_factor = false;    // step factor by factor (else phrase by phrase)
  float speed = 4;           // steps a second while playing
  size_t step[2] = {0, 0};   // per side (0 DCG, 1 HDCG): steps shown; kEnd = all
  static constexpr size_t kEnd = static_cast<size_t>(-1);
  int hdcg_pass = -1;        // the HDCG pass shown: 1 the rule pass, 2+k a Γ(P) pass, -1 the current step's (at the end: the winning one)
  float zoom = 1;            // Ctrl+wheel over a graph

  // What was drawn last frame (tests and hover): phrase rows and variables, in screen coordinates.
  struct Row {
    int phrase;
    ImVec2 a, b;
  };
  struct Chip {
    int phrase, item;
    bool active;
    ImVec2 a, b;
  };
  std::vector<Row> rows[2];
  std::vector<Chip> chips[2];
  struct SolutionRow {       // HDCG's solutions marginalised over P, one per Γ*, best first (the first 8 drawn)
    std::vector<int> root;
    double p = 0;              // summed over the solutions with this Γ*
    int solutions = 0;         // how many (differing below the root)
    bool answer = false;       // the returned solution's Γ*
    bool passed_over = false;  // an empty root passed over (core/engine.h: no training root grounds to nothing)
  };
  std::vector<SolutionRow> solution_rows;
  // Export DOT...: a menu of the two graphs, each asked where in a Save dialog (beside the example by
  // default, named <example>.dcg.dot / .hdcg.dot; the dialog asks before replacing a file).
  ImVec2 export_button[2] = {};   // the button's corners last frame
  ImVec2 export_item[2][2] = {};  // the menu's "DCG graph..." / "HDCG graph..." items (while the menu is open)
  FileDialog dot_dialog;
  int dot_side = -1;              // the graph the dialog exports (0 DCG, 1 HDCG)

  void draw(Session& s, PanelHost& host) override;
  bool animating() const override { return playing; }
  size_t shown_step(const Session& s, int side) const;          // kEnd resolved to the engine's step count
  size_t phrase_steps(const Session& s, int side) const;        // phrase steps done at the shown step (by factor: before it)
  long long evaluations_done(const Session& s, int side) const; // factor evaluations at the shown step (all of them at the end)
  int shown_pass(const Session& s, int side) const;             // the pass a side shows
  void step_by(const Session& s, int side, long delta);         // one side, or both in lockstep
  void set_by_factor(const Session& s, bool on);                // the "by factor" box: keeps the position
  // The beam table of the selected phrase at the current step: (log p, items on) per entry, best first.
  std::vector<std::pair<double, std::vector<std::string>>> beam_rows(const Session& s, int side) const;

 private:
  void toolbar(Session& s);
  void graph(Session& s, int side, ImVec2 size);
  void rule_sets(Session& s);
  void beam_table(Session& s);
  void tooltip(const Session& s, int side, int phrase, int item);
  void open_dot_dialog(const Session& s, int side);
  void export_dot(Session& s, int side, const std::string& to);
  int chosen_entry(const Session& s, int side, int phrase, int pass) const;  // the kept entry the row shows
  std::string ran_for_;
  World ran_world_;        // the world the last run saw (a world edit reruns)
  long checked_revision_ = -1;
  double last_tick_ = 0;
  Workspace ws_;  // scratch for explain()
};

}  // namespace hdcg::viz
