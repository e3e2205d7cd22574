#include "core/symbols.h"

namespace hdcg {

int RuleSpace::add(const Rule& r) {
  auto [it, fresh] = index_.try_emplace(r.str(), static_cast<int>(rules_.size()));
  if (fresh) rules_.push_back(r);
  return it->second;
}

int RuleSpace::find(const Rule& r) const {
  auto it = index_.find(r.str());
  return it == index_.end() ? -1 : it->second;
}

SymbolSpace SymbolSpace::build(const Schema& s, const World& w) {
  SymbolSpace sp;
  sp.per_kind_.assign(s.kinds.size(), 0);
  for (size_t k = 0; k < s.kinds.size(); ++k) {
    const Kind& kind = s.kinds[k];
    // Candidate values of each argument.
    std::vector<std::vector<std::string>> cand(kind.args.size());
    std::vector<bool> is_entity(kind.args.size());
    for (size_t a = 0; a < kind.args.size(); ++a) {
      const ArgSpec& spec = kind.args[a];
      is_entity[a] = spec.type == ArgSpec::Type::Entity;
      if (is_entity[a]) {
        for (const auto& e : w.entities)
          if (e.cls == spec.entity_class) cand[a].push_back(e.id);
      } else if (const Domain* d = s.find_domain(spec.domain)) {
        cand[a] = s.domain_values(*d, w);
      }
    }
    bool empty = false;
    for (const auto& c : cand) empty |= c.empty();
    if (empty) continue;
    std::vector<size_t> odo(kind.args.size(), 0);
    for (;;) {
      Constituent c{kind.name, {}};
      c.args.reserve(odo.size());
      for (size_t a = 0; a < odo.size(); ++a) c.args.push_back(cand[a][odo[a]]);
      bool keep = true;
      if (kind.distinct_entities)
        for (size_t a = 0; a < odo.size() && keep; ++a)
          for (size_t b = a + 1; b < odo.size() && keep; ++b)
            if (is_entity[a] && is_entity[b] && c.args[a] == c.args[b]) keep = false;
      if (keep) {
        int id = static_cast<int>(sp.symbols_.size());
        std::vector<int> req;
        for (const auto& r : required_rules(s, w, c)) req.push_back(sp.rules_.add(r));
        sp.index_.emplace(c.str(), id);
        sp.symbols_.push_back(std::move(c));
        sp.kind_.push_back(static_cast<int>(k));
        sp.requires_.push_back(std::move(req));
        ++sp.per_kind_[k];
      }
      // Advance the odometer, last argument fastest.
      int a = static_cast<int>(odo.size()) - 1;
      while (a >= 0 && ++odo[a] == cand[a].size()) odo[a--] = 0;
      if (a < 0) break;
    }
  }
  return sp;
}

int SymbolSpace::find(const Constituent& c) const {
  auto it = index_.find(c.str());
  return it == index_.end() ? -1 : it->second;
}

std::vector<int> SymbolSpace::admitted(const std::vector<int>& rule_ids) const {
  std::vector<char> in(rules_.size(), 0);
  for (int r : rule_ids)
    if (r >= 0 && r < rules_.size()) in[r] = 1;
  std::vector<int> out;
  for (int id = 0; id < size(); ++id) {
    bool ok = true;
    for (int r : requires_[id]) ok &= in[r] != 0;
    if (ok) out.push_back(id);
  }
  return out;
}

std::vector<int> SymbolSpace::admitted(const std::vector<Rule>& rules) const {
  std::vector<int> ids;
  for (const auto& r : rules) ids.push_back(rules_.find(r));
  return admitted(ids);
}

}  // namespace hdcg
