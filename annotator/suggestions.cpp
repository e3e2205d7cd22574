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
  out.warnings = r.warnings;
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

bool is_pending(const PhraseSuggestion& ps, const Phrase& phrase) {
  if (ps.rejected) return false;
  for (const auto& sc : ps.on)
    if (std::find(phrase.groundings.begin(), phrase.groundings.end(), sc.constituent) == phrase.groundings.end()) return true;
  return false;
}

std::vector<PhrasePath> pending_suggestions(const Suggestions& sg, const Phrase& root) {
  std::vector<PhrasePath> out;
  for (const auto& ps : sg.phrases)
    if (suggestion_for(sg, root, ps.path) && is_pending(ps, *phrase_at(root, ps.path))) out.push_back(ps.path);
  return out;
}

std::optional<PhrasePath> next_pending(const Suggestions& sg, const Phrase& root, const PhrasePath& from) {
  std::vector<PhrasePath> order = phrase_paths(root), pending = pending_suggestions(sg, root);
  if (pending.empty()) return std::nullopt;
  auto at = std::find(order.begin(), order.end(), from);
  size_t start = at == order.end() ? 0 : static_cast<size_t>(at - order.begin()) + 1;
  for (size_t k = 0; k < order.size(); ++k) {
    const PhrasePath& p = order[(start + k) % order.size()];
    if (std::find(pending.begin(), pending.end(), p) != pending.end()) return p;
  }
  return std::nullopt;
}

Phrase accept_phrase(const Schema& s, const World& w, const Phrase& root, const PhraseSuggestion& ps) {
  const Phrase* ph = phrase_at(root, ps.path);
  if (!ph) throw TreeEditError("the suggestion's phrase is gone (the tree changed)");
  std::vector<Constituent> on = ph->groundings;
  for (const auto& sc : ps.on)
    if (std::find(on.begin(), on.end(), sc.constituent) == on.end()) on.push_back(sc.constituent);
  return set_groundings(s, w, root, ps.path, std::move(on));
}

Phrase accept_all(const Schema& s, const World& w, const Phrase& root, const Suggestions& sg, int* filled, int* kept,
                  int* rejected) {
  Phrase out = root;
  int f = 0, k = 0, r = 0;
  for (const auto& ps : sg.phrases) {
    const Phrase* ph = phrase_at(out, ps.path);
    if (!ph || !suggestion_for(sg, out, ps.path) || ps.on.empty()) continue;
    if (ps.rejected) {
      ++r;
      continue;
    }
    if (!ph->groundings.empty() && ph->reviewed) {  // a person's: left as it is
      ++k;
      continue;
    }
    if (!ph->groundings.empty()) phrase_at_mut(out, ps.path)->groundings.clear();  // a model's unreviewed proposal: replaced
    out = accept_phrase(s, w, out, ps);
    ++f;
  }
  if (filled) *filled = f;
  if (kept) *kept = k;
  if (rejected) *rejected = r;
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
