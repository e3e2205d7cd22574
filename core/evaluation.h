// evaluation.h — a model's accuracy on annotated examples, per example, and
// K-fold cross-validation: one implementation for the CLI's eval and the
// workbench's evaluation panel.
//
// Contract
// - evaluate() infers every example with every engine asked for and scores
//   it with score() (root and complete accuracy, by constituent ids). An
//   example the model cannot be used on (another schema, HDCG without a rule
//   model, a refused search) gets an ExampleResult with `error` set, never a
//   silent wrong answer.
// - cross_validate(): example i is tested in fold i mod K and trained on the
//   others, with `train` options; deterministic.
// - With a LambdaSelection (nested cross-validation), each outer fold's λ is
//   chosen among the grid by inner_folds-fold cross-validation on that fold's
//   training examples only: the most root-correct inferences summed over the
//   engines, ties to the larger λ (the simpler model). The held-out fold never
//   takes part in the choice; ExampleResult::lambda records it.
// - With CrossValidation::train_also, those examples join every fold's
//   training part (never a test fold): "train on the generated corpus and the
//   other folds of the hand-written one, test on its held-out fold". The inner
//   folds that choose λ treat them as the training examples they are (they are
//   split among the inner folds like the rest).
// - With CrossValidation::raw_text, a held-out example is parsed from its
//   instruction by the robust PCFG estimated from that fold's training trees,
//   then grounded: end-to-end. Its root is scored against the annotation's;
//   complete accuracy is not defined (the tree is the parser's), so
//   complete_correct stays false and ExampleResult::parse says how the tree was
//   found ("exact", the backoff step, or "no parse", which is a wrong answer).
// - Progress callbacks get (done, total, what) and return false to cancel;
//   a cancelled run returns the rows it has.
#pragma once

#include <string>
#include <vector>

#include "core/engine.h"
#include "core/example.h"
#include "core/experiment.h"
#include "core/model.h"

namespace hdcg {

struct ExampleResult {
  int index = 0;                      // position in the list evaluated
  int fold = -1;                      // cross-validation: the fold it was tested in
  Engine engine = Engine::DCG;
  std::string file, instruction;
  bool root_correct = false, complete_correct = false;
  std::vector<std::string> expected, inferred;  // the root's groundings, sorted
  int phrases = 0, space_size = 0;
  long long factor_evaluations = 0;
  double cpu_seconds = 0;
  std::string error;                  // why the example was refused ("" when it was evaluated)
  std::string note;                   // why it could not be right: its annotation uses open-domain values the model never saw
  double lambda = 0;                  // cross-validation: the λ the fold's model was trained with
  double confidence = 0;              // answer_confidence() of the inferred root
  std::string parse;                  // raw text: "exact", Pcfg::Parse::fallback, or "no parse"; "" for annotated trees
};

// Reliability of the confidence: examples binned by confidence ([0, 0.1), ..., [0.9, 1.0]), each bin's
// accuracy against its mean confidence; ECE = Σ_bins (n_bin / n) |accuracy − mean confidence|.
struct Calibration {
  struct Bin {
    double low = 0, high = 0;
    int examples = 0, correct = 0;
    double mean_confidence = 0;
  };
  std::vector<Bin> bins;  // the non-empty ones
  int examples = 0;
  double ece = 0;
};
Calibration calibration(const std::vector<ExampleResult>& rows, Engine e, int bins = 10);  // refused rows left out

struct LambdaSelection {
  std::vector<double> grid;  // candidate values of TrainOptions::lambda
  int inner_folds = 4;       // at most the training fold's size
};

struct CrossValidation {
  LambdaSelection select;                  // empty grid: TrainOptions::lambda as given
  std::vector<const Example*> train_also;  // in every fold's training part, never tested
  bool raw_text = false;                   // held-out examples parsed from their instruction (see the contract)
};

struct EvaluationTotals {
  int examples = 0, root_correct = 0, complete_correct = 0, refused = 0;
  long long factor_evaluations = 0, phrases = 0;
  double cpu_seconds = 0;
};
EvaluationTotals totals(const std::vector<ExampleResult>& rows, Engine e);

ExampleResult evaluate_example(const Model& m, const Schema& s, const Example& ex, Engine e, const EngineOptions& opt,
                               Workspace& ws);
std::vector<ExampleResult> evaluate(const Model& m, const Schema& s, const std::vector<const Example*>& examples,
                                    const std::vector<Engine>& engines, const EngineOptions& opt,
                                    const ExperimentProgress& progress = {});
// Throws std::invalid_argument for fewer examples than folds or an annotation outside its space.
std::vector<ExampleResult> cross_validate(const std::vector<const Example*>& examples, const Schema& s, const TrainOptions& train,
                                          int folds, const std::vector<Engine>& engines, const EngineOptions& opt,
                                          const ExperimentProgress& progress = {});
std::vector<ExampleResult> cross_validate(const std::vector<const Example*>& examples, const Schema& s, const TrainOptions& train,
                                          int folds, const std::vector<Engine>& engines, const EngineOptions& opt,
                                          const LambdaSelection& select, const ExperimentProgress& progress = {});
std::vector<ExampleResult> cross_validate(const std::vector<const Example*>& examples, const Schema& s, const TrainOptions& train,
                                          int folds, const std::vector<Engine>& engines, const EngineOptions& opt,
                                          const CrossValidation& cv, const ExperimentProgress& progress = {});
// The λ of `select.grid` that inner cross-validation on `examples` prefers (see the contract above).
double select_lambda(const std::vector<const Example*>& examples, const Schema& s, const TrainOptions& train,
                     const std::vector<Engine>& engines, const EngineOptions& opt, const LambdaSelection& select);

}  // namespace hdcg
