#include "core/schema.h"

#include <algorithm>
#include <set>

namespace hdcg {

const Kind* Schema::find_kind(const std::string& n) const {
  int i = kind_index(n);
  return i < 0 ? nullptr : &kinds[i];
}

int Schema::kind_index(const std::string& n) const {
  for (size_t i = 0; i < kinds.size(); ++i)
    if (kinds[i].name == n) return static_cast<int>(i);
  return -1;
}

const Domain* Schema::find_domain(const std::string& n) const {
  for (const auto& d : domains)
    if (d.name == n) return &d;
  return nullptr;
}

std::vector<std::string> Schema::domain_values(const Domain& d, const World& w) const {
  std::vector<std::string> out = d.values;
  if (!d.world_attribute.empty()) {
    for (const auto& e : w.entities) {
      if (e.cls != d.world_class) continue;
      const std::string& v = d.world_attribute == "color" ? e.color : e.type;
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
  }
  return out;
}

std::vector<std::string> Schema::rule_categories() const {
  std::vector<std::string> out;
  for (const auto& k : kinds)
    for (const auto& t : k.required)
      if (std::find(out.begin(), out.end(), t.category) == out.end()) out.push_back(t.category);
  return out;
}

bool Schema::uses_wordnet() const {
  return std::any_of(domains.begin(), domains.end(), [](const Domain& d) { return d.wordnet; });
}

std::vector<std::string> Schema::problems() const {
  std::vector<std::string> out;
  std::set<std::string> names;
  for (const auto& d : domains) {
    if (!names.insert("domain " + d.name).second) out.push_back("domain '" + d.name + "' declared twice");
    if (d.world_attribute.empty())
      for (const auto& [value, list] : d.words)
        if (std::find(d.values.begin(), d.values.end(), value) == d.values.end())
          out.push_back("domain '" + d.name + "' gives words for '" + value + "', which is not one of its values");
  }
  for (const auto& k : kinds) {
    if (!names.insert("kind " + k.name).second) out.push_back("kind '" + k.name + "' declared twice");
    if (k.args.size() > 4) out.push_back("kind '" + k.name + "' has more than 4 arguments");
    for (const auto& a : k.args)
      if (a.type == ArgSpec::Type::Enum && !find_domain(a.domain))
        out.push_back("kind '" + k.name + "' argument '" + a.name + "' uses unknown domain '" + a.domain + "'");
    for (const auto& t : k.required) {
      if (t.arg < 0 || t.arg >= static_cast<int>(k.args.size())) {
        out.push_back("kind '" + k.name + "' rule '" + t.category + "' names a missing argument");
        continue;
      }
      bool ent = k.args[t.arg].type == ArgSpec::Type::Entity;
      if (ent && t.attribute != "type" && t.attribute != "color" && t.attribute != "id")
        out.push_back("kind '" + k.name + "' rule '" + t.category + "': an entity argument needs attribute type, color or id");
      if (!ent && !t.attribute.empty())
        out.push_back("kind '" + k.name + "' rule '" + t.category + "': an enum argument takes no attribute");
    }
  }
  return out;
}

std::optional<std::string> check_constituent(const Schema& s, const World& w, const Constituent& c) {
  const Kind* k = s.find_kind(c.kind);
  if (!k) return "unknown constituent kind '" + c.kind + "' (schema '" + s.name + "')";
  if (c.args.size() != k->args.size())
    return "constituent " + c.str() + " has " + std::to_string(c.args.size()) + " arguments, kind '" + c.kind +
           "' takes " + std::to_string(k->args.size());
  for (size_t i = 0; i < k->args.size(); ++i) {
    const ArgSpec& a = k->args[i];
    if (a.type == ArgSpec::Type::Entity) {
      const Entity* e = w.find(c.args[i]);
      if (!e) return "constituent " + c.str() + ": " + std::string(to_string(a.entity_class)) + " '" + c.args[i] + "' is not in the world";
      if (e->cls != a.entity_class)
        return "constituent " + c.str() + ": '" + c.args[i] + "' is a " + to_string(e->cls) + ", argument '" + a.name +
               "' needs a " + to_string(a.entity_class);
    } else {
      const Domain* d = s.find_domain(a.domain);
      auto vals = s.domain_values(*d, w);
      if (std::find(vals.begin(), vals.end(), c.args[i]) == vals.end())
        return "constituent " + c.str() + ": '" + c.args[i] + "' is not a value of " + a.domain;
    }
  }
  return std::nullopt;
}

std::vector<Rule> required_rules(const Schema& s, const World& w, const Constituent& c, const EntityIndex* index) {
  std::vector<Rule> out;
  const Kind* k = s.find_kind(c.kind);
  if (!k) return out;
  for (const auto& t : k->required) {
    if (t.arg >= static_cast<int>(c.args.size())) continue;
    std::string v = c.args[t.arg];
    if (!t.attribute.empty() && t.attribute != "id") {
      const Entity* e = index ? index->find(v) : w.find(v);
      if (!e) continue;
      v = t.attribute == "color" ? e->color : e->type;
    }
    Rule r{t.category, v};
    if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
  }
  return out;
}

std::vector<Rule> derived_rules(const Schema& s, const World& w, const Phrase& p) {
  std::vector<Rule> out;
  for (const auto& g : p.groundings)
    for (auto& r : required_rules(s, w, g))
      if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
  return out;
}

void derive_rules(const Schema& s, const World& w, Phrase& root, DeriveOptions opt) {
  root.visit_postorder_mut([&](Phrase& p) {
    if (!p.rules_override) p.rules = derived_rules(s, w, p);
  });
  if (opt.root_union && !root.rules_override) {
    std::vector<Rule> all;
    root.visit_postorder([&](const Phrase& p) {
      for (const auto& r : p.rules)
        if (std::find(all.begin(), all.end(), r) == all.end()) all.push_back(r);
    });
    // Keep the root's own rules first, then the rest in visiting order.
    std::vector<Rule> merged = root.rules;
    for (const auto& r : all)
      if (std::find(merged.begin(), merged.end(), r) == merged.end()) merged.push_back(r);
    root.rules = std::move(merged);
  }
}

}  // namespace hdcg
