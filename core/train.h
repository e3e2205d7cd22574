// train.h — learning the symbol and rule models from an annotated corpus.
//
// [SECTION] Objective
// [SECTION] Training
//
// Contract
// - The objective is the L2-regularised negative conditional log-likelihood
//   of every (phrase, constituent) pair of the corpus: φ = true for the
//   phrase's annotated constituents, false for every other constituent of the
//   example's space; the children's annotated groundings are the context. The
//   rule model is the same over (phrase, rule) pairs; its target for a phrase
//   is the union of the annotated rules over the phrase's subtree (so the
//   root's is the union over the tree, the rule set P that HDCG needs).
// - Objective (value and gradient at w) is separate from the optimiser:
//   train() drives LBFGS++ with a strong-Wolfe line search over it.
// - The progress callback is called once per L-BFGS iteration; returning
//   false cancels training (the model keeps the weights reached). Optimiser
//   failures are reported in TrainReport::failure, never ignored.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/example.h"
#include "core/model.h"

namespace hdcg {

// [SECTION] Objective
class Objective {
 public:
  // Prepares every pair of `corpus` for the symbol model (rules = false) or
  // the rule model (rules = true), growing m's vocabularies; sizes m.w.
  Objective(const std::vector<const Example*>& corpus, const Schema& s, FactorModel& m, bool rules);
  size_t dimension() const { return dim_; }
  size_t pairs() const { return pairs_; }
  // NLL + lambda/2 |w|²; writes the gradient.
  double evaluate(const double* w, double* grad, double lambda) const;

 private:
  struct PhraseData {
    std::vector<int> lang;
    std::vector<int> offsets;  // per item: CSR into feats
    std::vector<int> feats;
    std::vector<char> label;
  };
  std::vector<PhraseData> data_;
  size_t dim_ = 0, pairs_ = 0;
  int n_ground_ = 0;
};

// [SECTION] Training
struct TrainProgress {
  const char* model;    // "symbols" or "rules"
  int iteration;
  double objective;
  double gradient_norm;
};
using ProgressFn = std::function<bool(const TrainProgress&)>;  // false: cancel

struct TrainReport {
  int iterations = 0;
  int evaluations = 0;
  double objective = 0;
  double seconds = 0;
  size_t pairs = 0, weights = 0;
  bool cancelled = false;
  std::string failure;  // the optimiser's message when it failed
};

// Trains both models. Throws std::invalid_argument when an annotation names
// a constituent outside its example's space.
Model train(const std::vector<const Example*>& corpus, const Schema& s, const TrainOptions& opt,
            const ProgressFn& progress = {}, TrainReport* symbols_report = nullptr, TrainReport* rules_report = nullptr);

}  // namespace hdcg
