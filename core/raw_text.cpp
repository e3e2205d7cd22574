#include "core/raw_text.h"

namespace hdcg {

RawGrounding ground_raw_text(const Grounder& g, const Pcfg& grammar, const std::vector<std::string>& words, Engine e,
                             const EngineOptions& opt, Workspace& ws, int n_trees) {
  RawGrounding out;
  if (!Pcfg::length_problem(words.size()).empty() || words.empty()) return out;
  auto parses = grammar.parse_robust(words, std::max(1, n_trees));
  double best = 0;
  bool best_grounds = false;
  for (size_t i = 0; i < parses.size(); ++i) {
    InferenceResult res = g.infer(parses[i].tree, e, opt, ws);
    const bool grounds = !res.groundings.empty();
    const double score = parses[i].log_prob + res.log_prob;
    ++out.trees;
    if (!out.found || (grounds && !best_grounds) || (grounds == best_grounds && score > best)) {
      out.found = true;
      out.parse = parses[i];
      out.result = std::move(res);
      out.chosen = static_cast<int>(i);
      best = score, best_grounds = grounds;
    }
  }
  return out;
}

}  // namespace hdcg
