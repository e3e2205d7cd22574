#include "core/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/raw_text.h"

namespace hdcg {

double uncertainty_score(double parse_doubt, double margin_doubt, double disagreement, double empty_root) {
  const double certainty = (1 - parse_doubt) * (1 - margin_doubt) * (1 - disagreement / 2) * (1 - empty_root);
  return std::clamp(1 - certainty, 0.0, 1.0);
}

double margin_doubt(const InferenceResult& r) {
  if (r.empty_root_passed_over) return 1;  // the answer is not the most probable solution: a rival beats it
  if (r.solutions.size() < 2) return 0;
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& s : r.solutions) best = std::max(best, s.log_prob);
  if (!std::isfinite(best)) return 0;
  std::vector<double> p;
  double total = 0;
  for (const auto& s : r.solutions) p.push_back(std::exp(s.log_prob - best)), total += p.back();
  std::partial_sort(p.begin(), p.begin() + 2, p.end(), std::greater<double>());
  return std::clamp(1 - (p[0] - p[1]) / total, 0.0, 1.0);
}

namespace {

std::vector<std::string> root_answer(const InferenceResult& r) {
  std::vector<std::string> v;
  for (const auto& c : r.groundings) v.push_back(c.str());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

Uncertainty assess_uncertainty(const Grounder& g, const Pcfg& grammar, const std::vector<std::string>& words, Engine e,
                               const EngineOptions& opt, Workspace& ws) {
  Uncertainty u;
  if (words.empty()) {
    u.problem = "no words";
    return u;
  }
  if (std::string why = Pcfg::length_problem(words.size()); !why.empty()) {
    u.problem = why;
    return u;
  }
  RawGrounding rg = ground_raw_text(g, grammar, words, e, opt, ws);
  if (!rg.found) {
    u.problem = "the grammar gives no tree";
    return u;
  }
  u.found = true;
  u.factor_evaluations = rg.result.factor_evaluations;
  const std::vector<std::string> answer = root_answer(rg.result);
  for (const auto& a : answer) u.answer += (u.answer.empty() ? "" : " ") + a;
  u.parse_doubt = std::clamp(1 - rg.agreement, 0.0, 1.0);
  u.margin_doubt = margin_doubt(rg.result);
  if (e == Engine::HDCG) {
    InferenceResult dcg = g.infer(rg.parse.tree, Engine::DCG, opt, ws);
    u.factor_evaluations += dcg.factor_evaluations;
    u.disagreement = root_answer(dcg) == answer ? 0 : 1;
  }
  if (answer.empty()) {
    u.empty_root = 0.5;
    for (size_t i = 0; i + 1 < rg.result.phrases.size(); ++i)
      if (!rg.result.phrases[i].chosen.empty()) {
        u.empty_root = 1;
        break;
      }
  }
  u.score = uncertainty_score(u.parse_doubt, u.margin_doubt, u.disagreement, u.empty_root);
  return u;
}

}  // namespace hdcg
