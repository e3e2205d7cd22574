#include "annotator/suggestions.h"

#include <algorithm>
#include <cmath>

#include "annotator/annotation.h"

namespace hdcg {

Suggestions suggest(const Model& m, const Schema& s, const World& w, const Phrase& tree, Engine e, const EngineOptions& opt) {
  if (e == Engine::HDCG && !m.has_rule_model())
    throw EngineError("this model has no rule model (trained without rules): HDCG cannot run; choose DCG");
  Phrase bare = tree;  // the engines read the structure only; no human annotation reaches them
  bare.visit_postorder_mut([](Phrase& p) { p.groundings.clear(), p.rules.clear(); });
  Grounder g(m, s, w);
  Workspace ws;
  InferenceResult r = g.infer(bare, e, opt, ws);
  std::vector<PhrasePath> post = phrase_paths_postorder(tree);
  if (post.size() != r.phrases.size()) throw EngineError("the engine returned a different number of phrases than the tree has");
  Suggestions out;
  out.engine = e;
  out.log_prob = r.log_prob;
  out.factor_evaluations = r.factor_evaluations;
  out.cpu_seconds = r.cpu_seconds;
  out.space_size = r.space_size;
  for (size_t i = 0; i < post.size(); ++i) {
    const PhraseResult& pr = r.phrases[i];
    const Phrase* ph = phrase_at(tree, post[i]);
    PhraseSuggestion ps;
    ps.path = post[i];
    ps.label = ph->label;
    ps.text = ph->text();
    double best = -INFINITY;
    for (const auto& b : pr.beam) best = std::max(best, b.log_prob);
    double total = 0;
    for (const auto& b : pr.beam) total += std::exp(b.log_prob - best);
    for (int id : pr.chosen) {
      double on = 0;
      for (const auto& b : pr.beam)
        if (std::binary_search(b.on.begin(), b.on.end(), id)) on += std::exp(b.log_prob - best);
      double p = total > 0 && std::isfinite(total) ? on / total : 0;
      ps.on.push_back({g.space()[id], p});
    }
    out.phrases.push_back(std::move(ps));
  }
  std::sort(out.phrases.begin(), out.phrases.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

const PhraseSuggestion* suggestion_for(const Suggestions& sg, const Phrase& root, const PhrasePath& p) {
  const Phrase* ph = phrase_at(root, p);
  if (!ph) return nullptr;
  for (const auto& ps : sg.phrases)
    if (ps.path == p) return ps.label == ph->label && ps.text == ph->text() ? &ps : nullptr;
  return nullptr;
}

Phrase accept_phrase(const Schema& s, const World& w, const Phrase& root, const PhraseSuggestion& ps) {
  const Phrase* ph = phrase_at(root, ps.path);
  if (!ph) throw TreeEditError("the suggestion's phrase is gone (the tree changed)");
  std::vector<Constituent> on = ph->groundings;
  for (const auto& sc : ps.on)
    if (std::find(on.begin(), on.end(), sc.constituent) == on.end()) on.push_back(sc.constituent);
  return set_groundings(s, w, root, ps.path, std::move(on));
}

Phrase accept_all(const Schema& s, const World& w, const Phrase& root, const Suggestions& sg, int* filled, int* kept) {
  Phrase out = root;
  int f = 0, k = 0;
  for (const auto& ps : sg.phrases) {
    const Phrase* ph = phrase_at(out, ps.path);
    if (!ph || !suggestion_for(sg, out, ps.path)) continue;
    if (!ph->groundings.empty()) {
      ++k;
      continue;
    }
    out = accept_phrase(s, w, out, ps);
    ++f;
  }
  if (filled) *filled = f;
  if (kept) *kept = k;
  return out;
}

Phrase annotate_with(const Schema& s, const World& w, const Phrase& tree, const Suggestions& sg) {
  Phrase out = tree;
  out.visit_postorder_mut([](Phrase& p) { p.groundings.clear(), p.rules.clear(), p.rules_override = false; });
  for (const auto& ps : sg.phrases) {
    Phrase* ph = phrase_at_mut(out, ps.path);
    if (!ph) continue;
    for (const auto& sc : ps.on) ph->groundings.push_back(sc.constituent);
  }
  derive_rules(s, w, out);
  out.visit_postorder_mut([](Phrase& p) { p.reviewed = false; });
  return out;
}

}  // namespace hdcg
