#include "core/raw_text.h"

#include <exception>

namespace hdcg {

RawGrounding ground_raw_text(const Grounder& g, const Pcfg& grammar, const std::vector<std::string>& words, Engine e,
                             const EngineOptions& opt, Workspace& ws, int n_trees) {
  if (!Pcfg::length_problem(words.size()).empty() || words.empty()) return {};
  return choose_tree(g, grammar.parse_robust(words, std::max(1, n_trees)), e, opt, ws);
}

RawGrounding choose_tree(const Grounder& g, const std::vector<Pcfg::Parse>& parses, Engine e, const EngineOptions& opt,
                         Workspace& ws) {
  RawGrounding out;
  double best = 0;
  bool best_grounds = false;
  long long evaluations = 0;
  double cpu = 0;
  std::exception_ptr first_error;
  for (size_t i = 0; i < parses.size(); ++i) {
    InferenceResult res;
    try {
      res = g.infer(parses[i].tree, e, opt, ws);
    } catch (const EngineError&) {  // a search this tree's shape refuses: the other trees may still do
      if (!first_error) first_error = std::current_exception();
      continue;
    }
    const bool grounds = !res.groundings.empty();
    const double score = parses[i].log_prob + res.log_prob;
    ++out.trees;
    evaluations += res.factor_evaluations;
    cpu += res.cpu_seconds;
    if (!out.found || (grounds && !best_grounds) || (grounds == best_grounds && score > best)) {
      out.found = true;
      out.parse = parses[i];
      out.result = std::move(res);
      out.chosen = static_cast<int>(i);
      best = score, best_grounds = grounds;
    }
  }
  if (!out.found && first_error) std::rethrow_exception(first_error);
  out.result.factor_evaluations = evaluations;  // the cost of the answer: every tree grounded
  out.result.cpu_seconds = cpu;
  return out;
}

}  // namespace hdcg
