#include "core/raw_text.h"

#include <cmath>
#include <exception>
#include <string>
#include <utility>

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
  std::vector<std::pair<double, std::vector<std::string>>> answers;  // per grounded tree: joint score, root
  for (size_t i = 0; i < parses.size(); ++i) {
    InferenceResult res;
    try {
      res = g.infer(parses[i].tree, e, opt, ws);
    } catch (const EngineError&) {  // a search this tree's shape refuses: the other trees may still do
      if (!first_error) first_error = std::current_exception();
      continue;
    } catch (const BudgetExceeded&) {
      if (!first_error) first_error = std::current_exception();
      continue;
    }
    const bool grounds = !res.groundings.empty();
    const double score = parses[i].log_prob + res.log_prob;
    ++out.trees;
    std::vector<std::string> root;
    for (const auto& c : res.groundings) root.push_back(c.str());
    std::sort(root.begin(), root.end());
    answers.emplace_back(score, std::move(root));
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
  if (!answers.empty()) {
    std::vector<std::string> mine;
    for (const auto& c : out.result.groundings) mine.push_back(c.str());
    std::sort(mine.begin(), mine.end());
    double top = answers[0].first, total = 0, same = 0;
    for (const auto& a : answers) top = std::max(top, a.first);
    for (const auto& a : answers) {
      if (!mine.empty() && a.second.empty()) continue;  // as in the choice: a tree that grounds to nothing is below
      const double p = std::exp(a.first - top);
      total += p;
      if (a.second == mine) same += p;
    }
    out.agreement = total > 0 ? same / total : 1;
  }
  out.result.factor_evaluations = evaluations;  // the cost of the answer: every tree grounded
  out.result.cpu_seconds = cpu;
  return out;
}

}  // namespace hdcg
