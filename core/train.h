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
  size_t entries() const { return entries_; }  // distinct (feature vector, label) entries the pairs collapse to
  // NLL + lambda/2 |w|²; writes the gradient. The pairs are summed in kShards fixed shards (on as many
  // threads), so the value is the same on every machine.
  double evaluate(const double* w, double* grad, double lambda) const;
  static constexpr int kShards = 2;

 private:
  // An item's features are its static ones (kind, argument values: the same in every phrase of an
  // example) followed by the phrase's context features. Items are stored once per distinct feature
  // vector and label, with a count, so the sums are the same as over every pair but cost less: an
  // example keeps its distinct static vectors ("classes", with and without the rank features, which a
  // superlative phrase drops), a phrase its distinct (class, context features, label) entries.
  struct ExampleData {
    std::vector<int> class_off;  // CSR into class_feats, per static class
    std::vector<int> class_feats;
    std::vector<int> all_static;  // the distinct static features
    std::vector<int> class_kind;  // per static class: the items' kind
  };
  struct PhraseData {
    int example = 0;
    std::vector<int> lang;
    std::vector<int> cls;      // per entry: its static class
    std::vector<int> offsets;  // per entry: CSR into feats (the context features)
    std::vector<int> feats;
    std::vector<char> label;
    std::vector<double> count;  // pairs the entry stands for
    // The context features every item of a kind shares in this phrase (the kinds its children expressed):
    // summed once per kind, not per entry.
    std::vector<int> kind_off;  // CSR into kind_feats, per schema kind
    std::vector<int> kind_feats;
  };
  std::vector<ExampleData> examples_;
  std::vector<PhraseData> data_;
  size_t entries_ = 0;
  double shard(size_t begin, size_t end, const double* w, double* grad) const;
  size_t dim_ = 0, pairs_ = 0;
  int n_ground_ = 0;
};

// [SECTION] Training
struct TrainProgress {
  const char* model;    // "symbols" or "rules"
  int iteration;
  double objective;
  double gradient_norm;
  // How far along, 0..1, for a progress bar: the gradient's norm on a log scale from the first iteration's
  // to the tolerance (TrainOptions::tolerance × |w|), or the share of the iteration bound when larger;
  // never decreasing. Training may stop before 1 (the objective stopped decreasing).
  double fraction = 0;
};
using ProgressFn = std::function<bool(const TrainProgress&)>;  // false: cancel

struct TrainReport {
  int iterations = 0;
  int evaluations = 0;
  double objective = 0;
  double seconds = 0;
  size_t pairs = 0, weights = 0;
  size_t entries = 0;  // the distinct entries the pairs collapse to (Objective::entries)
  bool cancelled = false;
  bool at_cap = false;  // stopped at TrainOptions::max_iterations, not converged: the weights depend on the path taken
  std::string failure;  // the optimiser's message when it failed
};

// Trains both models. Throws std::invalid_argument when an annotation names
// a constituent outside its example's space.
Model train(const std::vector<const Example*>& corpus, const Schema& s, const TrainOptions& opt,
            const ProgressFn& progress = {}, TrainReport* symbols_report = nullptr, TrainReport* rules_report = nullptr);

}  // namespace hdcg
