// training.h — training and evaluation as background tasks of a Session:
// which corpus examples train, the live objective curve, the model swap,
// evaluation and cross-validation, model files.
//
// Contract
// - start_training() trains on the session's corpus snapshot (as a task named
//   "training"); the curve gets one point per L-BFGS iteration, read by the UI
//   while the worker appends (one mutex). When it ends the new model becomes
//   the session's (set_model: a new generation; running jobs keep the model
//   they hold); cancelled or failed, the old model stays and the reason is in
//   the status log.
// - Training refuses, with the reason and before starting: no examples, mixed
//   schemas, options outside their ranges (train_options.h).
// - start_evaluation() evaluates the session's model on the corpus (or its
//   held-out part), or cross-validates (folds >= 2, trains per fold); rows map
//   back to corpus entries so a click can open the example.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "annotator/session.h"
#include "core/evaluation.h"
#include "core/train.h"

namespace hdcg {

// (TrainingSelection: session.h.)
std::vector<int> training_entries(const CorpusSnapshot& c, const TrainingSelection& sel);
std::vector<int> held_out_entries(const CorpusSnapshot& c, const TrainingSelection& sel);

struct CurvePoint {
  int model = 0;  // 0 symbols, 1 rules
  int iteration = 0;
  double objective = 0, gradient_norm = 0, seconds = 0;
  double fraction = 0;  // TrainProgress::fraction
};

class TrainingCurve {
 public:
  void add(const CurvePoint& p);
  std::vector<CurvePoint> points() const;  // a copy, oldest first
  size_t size() const;

 private:
  mutable std::mutex m_;
  std::vector<CurvePoint> points_;
};

struct TrainingOutcome {
  Model model;
  TrainReport symbols, rules;
  int examples = 0;
};

// Returns "" when the task started, else why not (also logged as an error).
std::string start_training(Session& s, const TrainOptions& opt, const TrainingSelection& sel, std::shared_ptr<TrainingCurve> curve,
                           std::function<void(Session&, std::shared_ptr<const TrainingOutcome>)> on_done = {});

struct EvaluationRequest {
  std::vector<Engine> engines = {Engine::DCG, Engine::HDCG};
  bool held_out_only = false;  // evaluate only the held-out part of `selection`
  TrainingSelection selection;
  int folds = 0;               // >= 2: cross-validation (trains per fold with `train`)
  TrainOptions train;
  EngineOptions engine;
};

struct EvaluationOutcome {
  std::vector<ExampleResult> rows;
  int trained_on_overlap = -1; // evaluated examples the model was trained on (-1: unknown, a model from a file)
  std::vector<int> entry;      // rows[i].index -> corpus entry
  std::vector<Engine> engines;
  int folds = 0;
  long model_generation = 0;   // the model evaluated (0 for cross-validation)
  std::string corpus_dir;
};

std::string start_evaluation(Session& s, const EvaluationRequest& req,
                             std::function<void(Session&, std::shared_ptr<const EvaluationOutcome>)> on_done);

// Model files (versioned JSON, as the CLI writes). Return "" or the error (also logged).
std::string save_model(Session& s, const std::string& path);
std::string open_model(Session& s, const std::string& path);

}  // namespace hdcg
