// inspection.h — DCG and HDCG run side by side on one tree with traces, for
// the inference inspector; and the traces cut into steps to walk through.
//
// Contract
// - inspect() runs both engines (with EngineOptions::trace) on the tree's
//   structure with one Grounder that holds its model: the result stays valid
//   however the session's model changes afterwards. An engine that cannot run
//   (HDCG without a rule model) leaves its error, not a result.
// - Phrases are numbered as the engines number them (post-order, the root
//   last); `paths` maps them to tree paths, `children` to their children.
// - Stepping by factor walks `factors` (every factor evaluation, up to
//   kInspectorFactorEvents per engine unless the options set their own
//   trace_factor_limit, 0 standing for the default); the phrases' state is then that of the phrase steps
//   recorded before it. Past the limit the factors are not recorded but every
//   phrase step is, to the root; the trace's message() says so.
//   (A manipulation world of 128,000 constituents evaluates 13 million
//   factors: recording them all took seconds and 140 MiB per engine, and the
//   trace's overall limit cut the root's steps off.)
// - A step is one phrase finishing one pass (its beam recorded). After step
//   k (1..steps.size()) a phrase's state is the last beam it recorded at or
//   before that step in that pass; step 0 is before anything ran.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/engine.h"

namespace hdcg {

constexpr size_t kInspectorFactorEvents = 250000;  // factor events recorded per engine run (about 16 MiB)

struct EngineRun {
  Engine engine = Engine::DCG;
  std::optional<InferenceResult> result;  // empty when it could not run
  std::string error;                      // why it could not
  double untraced_cpu_seconds = 0;        // the same inference without the trace (what the engine costs)
  struct Step {
    int pass = 0, phrase = 0;
    size_t event = 0;  // index of its TraceBeam in result->trace.events
  };
  std::vector<Step> steps;
  std::vector<size_t> factors;  // indices of the TraceFactor events, for stepping factor by factor
  size_t steps_before(size_t event) const;  // phrase steps recorded before trace event `event`
  // The beam phrase `phrase` holds in `pass` after step k (null before it ran there).
  const TraceBeam* beam_after(size_t k, int phrase, int pass) const;
  int pass_of_step(size_t k) const;  // the pass step k belongs to (0 for k = 0)
};

struct Inspection {
  std::shared_ptr<const Grounder> grounder;  // holds the model: names, spaces, explain()
  Phrase tree;
  std::vector<PhrasePath> paths;             // post-order index -> path
  std::vector<std::vector<int>> children;    // post-order index -> its children's indices
  EngineRun dcg, hdcg;
  int index_of(const PhrasePath& p) const;   // post-order index of a path; -1 when absent
  // Phrases whose chosen sets differ between DCG and HDCG (both ran); post-order indices.
  std::vector<int> differences() const;
};

// Throws EngineError when the model does not fit the schema.
Inspection inspect(std::shared_ptr<const Model> m, const Schema& s, const World& w, const Phrase& tree, const EngineOptions& opt);

}  // namespace hdcg
