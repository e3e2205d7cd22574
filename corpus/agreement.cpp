#include "corpus/agreement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "core/symbols.h"

namespace hdcg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A phrase's place in the sentence: label, first word, one past the last, the words.
using SpanKey = std::tuple<std::string, size_t, size_t, std::string>;

void spans(const Phrase& p, size_t& pos, std::vector<std::string>& words,
           std::vector<std::pair<SpanKey, const Phrase*>>& out) {
  size_t start = pos, wi = 0, ci = 0;
  for (bool w : p.effective_layout()) {
    if (w)
      words.push_back(p.words[wi++].text), ++pos;
    else
      spans(p.children[ci++], pos, words, out);
  }
  std::string text;
  for (size_t i = start; i < pos; ++i) text += (i > start ? " " : "") + words[i];
  out.push_back({{p.label, start, pos, std::move(text)}, &p});
}

std::vector<std::pair<SpanKey, const Phrase*>> spans_of(const Phrase& root) {
  std::vector<std::pair<SpanKey, const Phrase*>> out;
  std::vector<std::string> words;
  size_t pos = 0;
  spans(root, pos, words, out);
  return out;
}

Phrase structure(const Phrase& root) {
  Phrase p = root;
  p.visit_postorder_mut([](Phrase& q) {
    q.groundings.clear(), q.rules.clear();
    q.rules_override = false, q.reviewed = true;
  });
  return p;
}

template <class T>
std::set<T> as_set(const std::vector<T>& v) {
  return std::set<T>(v.begin(), v.end());
}

std::string entity_str(const Entity& e) {
  return std::string(to_string(e.cls)) + " '" + e.id + "'";
}

}  // namespace

double AgreementTable::observed() const {
  long long n = total();
  return n ? static_cast<double>(n11 + n00) / static_cast<double>(n) : kNaN;
}

double AgreementTable::expected() const {
  long long n = total();
  if (!n) return kNaN;
  double N = static_cast<double>(n);
  double a1 = static_cast<double>(n11 + n10) / N, b1 = static_cast<double>(n11 + n01) / N;
  return a1 * b1 + (1 - a1) * (1 - b1);
}

double AgreementTable::kappa() const {
  long long n = total();
  if (!n) return kNaN;
  if (n11 == n || n00 == n) return 1;  // p_e = 1 exactly (and p_o = 1)
  double po = observed(), pe = expected();
  return (po - pe) / (1 - pe);
}

std::string world_difference(const World& a, const World& b) {
  if (a == b) return "";
  if (a.name != b.name) return "the world is named '" + a.name + "' in A, '" + b.name + "' in B";
  if (a.time != b.time) return "the world's time differs";
  for (const auto& e : a.entities) {
    const Entity* f = b.find(e.id);
    if (!f) return entity_str(e) + " is only in A's world";
    if (!(*f == e)) return entity_str(e) + " differs";
  }
  for (const auto& e : b.entities)
    if (!a.find(e.id)) return entity_str(e) + " is only in B's world";
  return "the entities are listed in another order";
}

PairAgreement compare_annotations(const Example& a, const Example& b, const SchemaLibrary& lib) {
  PairAgreement out;
  out.file_a = a.source_path, out.file_b = b.source_path, out.instruction = a.instruction;
  if (a.schema != b.schema) {
    out.refused = "the schemas differ: '" + a.schema + "' in A, '" + b.schema + "' in B";
    return out;
  }
  if (std::string why = world_difference(a.world, b.world); !why.empty()) {
    out.refused = "the worlds differ: " + why;
    return out;
  }
  const Schema* s = lib.find(a.schema);
  if (!s) {
    out.refused = "unknown schema '" + a.schema + "'";
    return out;
  }
  OpenValues open;  // the values of open domains either annotator used
  collect_open_values(*s, a.tree, open);
  collect_open_values(*s, b.tree, open);
  SymbolSpace sp = SymbolSpace::build(extend_open_domains(*s, open), a.world);
  const RuleSpace& rs = sp.rules();

  out.same_tree = structure(a.tree) == structure(b.tree);
  out.brackets = score_brackets(b.tree, a.tree);
  auto sa = spans_of(a.tree), sb = spans_of(b.tree);
  out.phrases_a = static_cast<int>(sa.size()), out.phrases_b = static_cast<int>(sb.size());
  std::map<SpanKey, std::vector<const Phrase*>> in_b;
  for (const auto& [k, p] : sb) in_b[k].push_back(p);
  std::vector<std::pair<const Phrase*, const Phrase*>> compared;
  for (const auto& [k, p] : sa) {
    auto it = in_b.find(k);
    if (it == in_b.end() || it->second.empty()) continue;
    compared.push_back({p, it->second.front()});
    it->second.erase(it->second.begin());
  }

  // Rule variables: Γ_ρ, and the rules used outside it.
  std::vector<Rule> rule_vars = rs.all();
  auto note_rules = [&](const Phrase& root) {
    root.visit_postorder([&](const Phrase& p) {
      for (const auto& r : p.rules)
        if (rs.find(r) < 0 && std::find(rule_vars.begin(), rule_vars.end(), r) == rule_vars.end())
          rule_vars.push_back(r);
    });
  };
  note_rules(a.tree), note_rules(b.tree);

  for (const auto& [pa, pb] : compared) {
    ++out.phrases;
    std::vector<bool> on_a(static_cast<size_t>(sp.size())), on_b(static_cast<size_t>(sp.size()));
    for (const auto& c : pa->groundings)
      if (int id = sp.find(c); id >= 0) on_a[static_cast<size_t>(id)] = true;
    for (const auto& c : pb->groundings)
      if (int id = sp.find(c); id >= 0) on_b[static_cast<size_t>(id)] = true;
    for (size_t i = 0; i < on_a.size(); ++i) out.groundings.add(on_a[i], on_b[i]);
    std::set<Rule> ra = as_set(pa->rules), rb = as_set(pb->rules);
    for (const auto& r : rule_vars) out.rules.add(ra.count(r) > 0, rb.count(r) > 0);
    out.grounding_exact += as_set(pa->groundings) == as_set(pb->groundings);
    out.rule_exact += ra == rb;
  }
  return out;
}

Agreement agreement(const std::vector<Example>& a, const std::vector<Example>& b,
                    const SchemaLibrary& lib) {
  Agreement out;
  std::vector<int> partner(a.size(), -1);
  std::vector<bool> taken(b.size(), false);
  std::map<std::string, std::vector<size_t>> by_instruction;  // B's examples, in order
  for (size_t j = 0; j < b.size(); ++j) by_instruction[b[j].instruction].push_back(j);
  // Same instruction and equal world, then same instruction and world name (refused: the worlds
  // differ).
  for (int pass = 0; pass < 2; ++pass)
    for (size_t i = 0; i < a.size(); ++i) {
      auto it = by_instruction.find(a[i].instruction);
      if (partner[i] >= 0 || it == by_instruction.end()) continue;
      for (size_t j : it->second) {
        if (taken[j]) continue;
        if (pass == 0 ? !(a[i].world == b[j].world) : a[i].world.name != b[j].world.name) continue;
        partner[i] = static_cast<int>(j), taken[j] = true;
        break;
      }
    }
  double f1 = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (partner[i] < 0) {
      out.unmatched_a.push_back({a[i].source_path, a[i].instruction});
      continue;
    }
    PairAgreement p = compare_annotations(a[i], b[static_cast<size_t>(partner[i])], lib);
    if (!p.refused.empty()) {
      ++out.refused;
    } else {
      ++out.compared;
      out.phrases += p.phrases, out.grounding_exact += p.grounding_exact,
          out.rule_exact += p.rule_exact;
      out.groundings.add(p.groundings), out.rules.add(p.rules);
      f1 += p.brackets.f1();
    }
    out.pairs.push_back(std::move(p));
  }
  for (size_t j = 0; j < b.size(); ++j)
    if (!taken[j]) out.unmatched_b.push_back({b[j].source_path, b[j].instruction});
  out.mean_bracket_f1 = out.compared ? f1 / out.compared : 0;
  return out;
}

}  // namespace hdcg
