#include "core/symbols.h"

#include <algorithm>
#include <cstdio>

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

namespace {

// The entities an entity-set argument draws from, as groups whose subsets are its values: world order
// within a group, groups in first-seen order (one group per type when the members share a type).
std::vector<std::vector<int>> set_groups(const ArgSpec& spec, const World& w) {
  std::vector<std::vector<int>> groups;
  std::vector<std::string> keys;
  for (size_t e = 0; e < w.entities.size(); ++e) {
    if (w.entities[e].cls != spec.entity_class) continue;
    const std::string key = spec.same == "type" ? w.entities[e].type : std::string();
    auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) keys.push_back(key), groups.emplace_back();
    groups[static_cast<size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin())].push_back(static_cast<int>(e));
  }
  return groups;
}

// How many sets of at least spec.min_members a group of n gives, without enumerating: Σ_{k ≥ min} C(n, k).
double set_count(const ArgSpec& spec, const World& w) {
  double total = 0;
  for (const auto& g : set_groups(spec, w)) {
    const int n = static_cast<int>(g.size());
    double c = 1, sum = 0;  // C(n, k) as k rises
    for (int k = 0; k <= n; ++k) {
      if (k >= spec.min_members) sum += c;
      c = c * (n - k) / (k + 1);
    }
    total += sum;
  }
  return total;
}

// Every set value, by group, then by size, then lexicographically by world position.
std::vector<std::string> set_values(const ArgSpec& spec, const World& w) {
  std::vector<std::string> out;
  for (const auto& g : set_groups(spec, w)) {
    const int n = static_cast<int>(g.size());
    for (int k = std::max(spec.min_members, 1); k <= n; ++k) {
      std::vector<int> pick(static_cast<size_t>(k));
      for (int i = 0; i < k; ++i) pick[static_cast<size_t>(i)] = i;
      for (;;) {
        std::vector<std::string> ids;
        for (int i : pick) ids.push_back(w.entities[static_cast<size_t>(g[static_cast<size_t>(i)])].id);
        out.push_back(join_members(ids));
        int i = k - 1;
        while (i >= 0 && pick[static_cast<size_t>(i)] == n - k + i) --i;
        if (i < 0) break;
        ++pick[static_cast<size_t>(i)];
        for (int j = i + 1; j < k; ++j) pick[static_cast<size_t>(j)] = pick[static_cast<size_t>(j - 1)] + 1;
      }
    }
  }
  return out;
}

// Candidate values of each argument of a kind: entity ids in world order, enum values in domain order,
// sets as set_values() (listed only when `list_sets`; their count is set_count()).
std::vector<std::vector<std::string>> candidates(const Schema& s, const World& w, const Kind& kind, bool list_sets) {
  std::vector<std::vector<std::string>> cand(kind.args.size());
  for (size_t a = 0; a < kind.args.size(); ++a) {
    const ArgSpec& spec = kind.args[a];
    if (spec.type == ArgSpec::Type::Entity) {
      for (const auto& e : w.entities)
        if (e.cls == spec.entity_class) cand[a].push_back(e.id);
    } else if (spec.type == ArgSpec::Type::EntitySet) {
      if (list_sets) cand[a] = set_values(spec, w);
    } else if (const Domain* d = s.find_domain(spec.domain)) {
      cand[a] = s.domain_values(*d, w);
    }
  }
  return cand;
}

// Constituents per kind: the product of its arguments' candidate counts.
std::vector<double> sizes_of(const Schema& s, const World& w, const std::vector<std::vector<std::vector<std::string>>>& per_kind) {
  std::vector<double> out;
  for (size_t k = 0; k < per_kind.size(); ++k) {
    double n = 1;
    for (size_t a = 0; a < per_kind[k].size() && n > 0; ++a) {  // a factor of 0 makes 0 (never 0 x inf)
      const ArgSpec& spec = s.kinds[k].args[a];
      n *= spec.type == ArgSpec::Type::EntitySet ? set_count(spec, w) : static_cast<double>(per_kind[k][a].size());
    }
    out.push_back(n);
  }
  return out;
}

std::vector<std::vector<std::vector<std::string>>> all_candidates(const Schema& s, const World& w, bool list_sets) {
  std::vector<std::vector<std::vector<std::string>>> out;
  for (const Kind& kind : s.kinds) out.push_back(candidates(s, w, kind, list_sets));
  return out;
}

// "" when the sizes are within the limit, else the refusal naming the world, the largest kinds and the limit.
std::string problem_of(const Schema& s, const World& w, const std::vector<double>& sizes, long long max_size) {
  double total = 0;
  for (double n : sizes) total += n;
  if (total <= static_cast<double>(max_size)) return "";
  std::vector<size_t> order(sizes.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return sizes[a] > sizes[b]; });
  auto num = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, x < 1e9 ? "%.0f" : "%.3g", x);
    return std::string(buf);
  };
  std::string kinds;
  for (size_t q = 0; q < order.size() && q < 3 && sizes[order[q]] > 0; ++q)
    kinds += (q ? ", " : "") + s.kinds[order[q]].name + " " + num(sizes[order[q]]);
  return "the symbol space of " + (w.name.empty() ? std::string("the world") : "world '" + w.name + "'") + " (schema '" + s.name +
         "', " + std::to_string(w.entities.size()) + " entities) would have " + num(total) + " constituents (" + kinds +
         "), over the limit of " + num(static_cast<double>(max_size)) + " (SymbolSpace::kMaxSize)";
}

}  // namespace

std::vector<double> SymbolSpace::size_per_kind(const Schema& s, const World& w) { return sizes_of(s, w, all_candidates(s, w, false)); }

std::string SymbolSpace::size_problem(const Schema& s, const World& w, long long max_size) {
  return problem_of(s, w, size_per_kind(s, w), max_size);
}

SymbolSpace SymbolSpace::build(const Schema& s, const World& w, long long max_size) {
  // Candidates once: sized, checked, then enumerated.
  // Sets are counted first and listed only when the space is within the limit.
  const std::vector<double> sizes = sizes_of(s, w, all_candidates(s, w, false));
  if (std::string why = problem_of(s, w, sizes, max_size); !why.empty()) throw SpaceError(why);
  auto per_kind = all_candidates(s, w, false);
  for (size_t k = 0; k < s.kinds.size(); ++k)  // sets listed only for kinds that have instances
    if (sizes[k] > 0)
      for (size_t a = 0; a < s.kinds[k].args.size(); ++a)
        if (s.kinds[k].args[a].type == ArgSpec::Type::EntitySet) per_kind[k][a] = set_values(s.kinds[k].args[a], w);
  double total = 0;
  for (double n : sizes) total += n;
  SymbolSpace sp;
  sp.per_kind_.assign(s.kinds.size(), 0);
  EntityIndex index(w);
  sp.index_.reserve(static_cast<size_t>(total));
  for (size_t k = 0; k < s.kinds.size(); ++k) {
    const Kind& kind = s.kinds[k];
    const std::vector<std::vector<std::string>>& cand = per_kind[k];
    std::vector<bool> is_entity(kind.args.size());
    for (size_t a = 0; a < kind.args.size(); ++a) is_entity[a] = kind.args[a].type == ArgSpec::Type::Entity;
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
        for (const auto& r : required_rules(s, w, c, &index)) req.push_back(sp.rules_.add(r));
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
