// training_panel.h — train the session's model in the background: options
// (from core/train_options.h's table, with their help), which examples, a
// progress bar per model, the objective and gradient norm per L-BFGS
// iteration plotted live, elapsed time, Cancel; save and open model files.
//
// Contract
// - Train starts a session task (annotator/training.h); the UI never waits
//   on it. When it ends the new model is the session's (a new generation);
//   cancelled or failed, the old one stays and the status bar says why.
// - Options outside their range are shown in red and Train is disabled.
#pragma once

#include <imgui.h>

#include <chrono>
#include <memory>

#include "annotator/training.h"
#include "viz/file_dialog.h"
#include "viz/line_plot.h"
#include "viz/panel.h"

namespace hdcg::viz {

struct TrainingPanel : Panel {
  char filter[128] = "";  // mirrors the session's training_selection.filter (the options live in the Session)
  std::shared_ptr<TrainingCurve> curve;             // the run shown (the running one, or the last)
  std::shared_ptr<const TrainingOutcome> last;      // the last run that finished
  LinePlot objective_plot, gradient_plot;
  FileDialog dialog;
  ImVec2 train_min{0, 0}, train_max{0, 0}, cancel_min{0, 0}, cancel_max{0, 0};  // where the buttons were (tests)

  void draw(Session& s, PanelHost& host) override;
  void start(Session& s);  // what the Train button does
  std::string model_dir() const;  // where Save/Open model start

 private:
  enum class DialogFor { None, SaveModel, OpenModel } dialog_for_ = DialogFor::None;
  std::chrono::steady_clock::time_point started_{};
  double elapsed_ = 0;
  std::string last_model_dir_;
  std::shared_ptr<std::shared_ptr<const TrainingOutcome>> result_slot_;  // filled when the running task ends
  void options_column(Session& s, bool running);
  void run_column(Session& s, bool running);
};

}  // namespace hdcg::viz
