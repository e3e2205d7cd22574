// experiment.h — the paper's Section IV experiments, as computations over
// loaded examples (no files: the CLI writes the CSVs and plots).
//
// [SECTION] Spaces built from a corpus subset
// [SECTION] Scaling (Figs. 9, 10)
// [SECTION] Learning curve (Fig. 11)
// [SECTION] Annotation queue simulation (issue 29)
// [SECTION] Fits
//
// Contract
// - Deterministic for a seed (own integer RNG for sampling).
// - Progress callbacks get (done, total, what) and return false to cancel;
//   a cancelled run returns the rows it has.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "core/engine.h"
#include "core/example.h"
#include "core/model.h"

namespace hdcg {

using ExperimentProgress = std::function<bool(long done, long total, const std::string& what)>;

// [SECTION] Spaces built from a corpus subset
// "The symbols present in the subset": the enumerated values and the entity
// types its annotated constituents use (the paper: region and relation types).
struct SymbolTypes {
  std::set<std::string> values;        // enum argument values
  std::set<std::string> entity_types;  // types of entity arguments
};
SymbolTypes symbol_types(const std::vector<const Example*>& subset, const Schema& s);
Schema restrict_schema(const Schema& s, const SymbolTypes& t);  // domains cut to the values present
World restrict_world(const World& w, const SymbolTypes& t);     // entities of other types dropped; the robot kept
std::set<std::string> individual_groundings(const std::vector<const Example*>& subset);  // G3's, as strings

// [SECTION] Scaling (Figs. 9, 10)
struct ScalingOptions {
  std::vector<int> subset_sizes = {1, 2, 4, 8, 16, 32};
  int repeats = 5;
  uint64_t seed = 1;
  int beam = 4;
  int g3_max_groundings = 14;  // G3 runs where 2^n sets stay within reach
  // HDCG's rule-set threshold, an addition to the paper's method (EngineOptions::rule_threshold): 0 runs
  // the paper's HDCG, which searches every rule set the rule beam keeps.
  double rule_threshold = 1e-2;
  // The second addition (EngineOptions::allow_empty_root): true answers as the paper's engines do, an empty
  // root when it is the most probable.
  bool allow_empty_root = false;
};
struct ScalingRow {
  std::string source;   // "corpus" or "generated"
  std::string engine;   // "dcg" | "hdcg" | "g3"
  int subset_size = 0;  // examples sampled (corpus) or regions (generated)
  int repeat = 0;
  std::string example;
  int groundings = 0;   // individual groundings the space is built from
  int phrases = 0;
  long long factor_evaluations = 0;
  double cpu_seconds = 0;
  int root_correct = -1;  // 1 or 0 when the root's answer was scored against the annotation; -1 when not
};
std::vector<ScalingRow> run_scaling(const std::vector<Example>& corpus, const Schema& s, const Model& m,
                                    const ScalingOptions& opt, const ExperimentProgress& progress = {});
// DCG and HDCG on generated worlds of each size (regions), `examples` per world, with opt's beam and rule
// threshold; every row's root is scored against the generated annotation (the cost comes with its accuracy).
std::vector<ScalingRow> run_scaling_generated(const std::vector<std::pair<int, std::vector<Example>>>& worlds,
                                              const Schema& s, const Model& m, const ScalingOptions& opt,
                                              const ExperimentProgress& progress = {});

// [SECTION] Learning curve (Fig. 11)
struct LearningOptions {
  std::vector<int> percents = {0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100};
  int repeats = 3;
  uint64_t seed = 1;
  int beam = 4;
  TrainOptions train;
};
struct LearningRow {
  int percent = 0;
  int repeat = 0;
  std::string engine;
  int train_examples = 0;
  int correct = 0;
  int tested = 0;
};
std::vector<LearningRow> run_learning_curve(const std::vector<Example>& corpus, const Schema& s,
                                            const LearningOptions& opt, const ExperimentProgress& progress = {});

// [SECTION] Annotation queue simulation (issue 29)
// Does ranking the queue by uncertainty (core/uncertainty.h) help? Per seed the corpus is split once:
// `test_share` of it held out (never annotated), the rest the pool. `start` examples of the pool (the same
// for every strategy) are annotated at the start; then, until the pool is empty: train on the annotated
// ones, measure root accuracy on the held-out ones (gold trees, DCG and HDCG), and "annotate" the next
// `batch` of the pool by revealing their gold annotation, picked by the strategy:
//   uncertainty — the highest uncertainty score, each pool sentence grounded from its raw instruction with
//                 the current model and a grammar estimated from the annotated trees (as the workbench);
//                 ties in the seeded random order (as the queue's order by score);
//   random      — a seeded random order of the pool;
//   order       — the corpus's order (file order), as a person working down the list would.
// λ is the one of `train` for every round and strategy (no selection on the held-out part).
struct QueueSimulationOptions {
  std::vector<uint64_t> seeds = {1};
  int batch = 10;
  int start = 5;
  double test_share = 0.2;
  std::vector<std::string> strategies = {"uncertainty", "random", "order"};
  TrainOptions train;
  EngineOptions engine;
};
struct QueueSimulationRow {
  std::string strategy;
  uint64_t seed = 0;
  int annotated = 0;  // examples trained on
  int tested = 0;
  int dcg_correct = 0, hdcg_correct = 0;
  double train_seconds = 0, rank_seconds = 0;  // this round's training; the ranking that picked the next batch
};
// Throws std::invalid_argument when the corpus is too small to split (fewer than start + 2 examples).
std::vector<QueueSimulationRow> run_queue_simulation(const std::vector<Example>& corpus, const Schema& s,
                                                     const QueueSimulationOptions& opt,
                                                     const ExperimentProgress& progress = {});

// [SECTION] Fits
struct LineFit {
  double slope = 0, intercept = 0, r2 = 0;
  double slope_se = INFINITY, intercept_se = INFINITY;  // standard errors (infinite below 3 points)
  int points = 0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);  // least squares
double mean(const std::vector<double>& v);
double standard_error(const std::vector<double>& v);  // s / sqrt(n); 0 for n < 2

}  // namespace hdcg
