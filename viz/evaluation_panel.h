// evaluation_panel.h — evaluate the session's model on the corpus (or its
// held-out part) with DCG, HDCG or both, or cross-validate, in the
// background: a table per example (root and complete accuracy, expected vs
// inferred root groundings, factor evaluations, time), sortable and
// filterable, with totals; clicking a row opens the example.
#pragma once

#include <imgui.h>

#include <memory>
#include <vector>

#include "annotator/training.h"
#include "viz/panel.h"

namespace hdcg::viz {

struct EvaluationPanel : Panel {
  bool dcg = true, hdcg = true;
  bool held_out = false;   // only the part Training holds out (the session's training_selection)
  int folds = 0;           // >= 2: cross-validation instead of the session's model
  int beam = 4;
  char filter[128] = "";
  bool wrong_only = false;
  std::shared_ptr<const EvaluationOutcome> result;
  std::vector<int> shown;  // rows of `result` displayed, in order (tests)
  ImVec2 run_min{0, 0}, run_max{0, 0}, table_min{0, 0};

  void draw(Session& s, PanelHost& host) override;
  void start(Session& s);  // what Run does

 private:
  int sort_column_ = 0;
  bool ascending_ = true;
  std::shared_ptr<std::shared_ptr<const EvaluationOutcome>> slot_;
};

}  // namespace hdcg::viz
