#include "core/schema.h"

#include <cctype>

#include <algorithm>
#include <set>

namespace hdcg {

std::vector<std::string> split_members(const std::string& v) {
  std::vector<std::string> out;
  size_t start = 0;
  if (v.empty()) return out;
  for (;;) {
    size_t at = v.find(kMemberSeparator, start);
    out.push_back(v.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  return out;
}

std::string join_members(const std::vector<std::string>& ids) {
  std::string out;
  for (size_t i = 0; i < ids.size(); ++i) out += (i ? std::string(1, kMemberSeparator) : "") + ids[i];
  return out;
}

std::vector<std::string> entities_of_arg(const ArgSpec& spec, const std::string& value) {
  if (spec.type == ArgSpec::Type::Entity) return {value};
  if (spec.type == ArgSpec::Type::EntitySet) return split_members(value);
  return {};
}

std::vector<std::string> ids_named(const Constituent& c) {
  std::vector<std::string> out;
  for (const auto& a : c.args)
    for (auto& id : split_members(a))
      if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(std::move(id));
  return out;
}

bool Kind::has_entity_set() const {
  return std::any_of(args.begin(), args.end(), [](const ArgSpec& a) { return a.type == ArgSpec::Type::EntitySet; });
}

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
    if (k.args.size() > static_cast<size_t>(kMaxKindArgs))
      out.push_back("kind '" + k.name + "' has more than " + std::to_string(kMaxKindArgs) + " arguments");
    for (const auto& a : k.args) {
      if (a.type == ArgSpec::Type::Enum && !find_domain(a.domain))
        out.push_back("kind '" + k.name + "' argument '" + a.name + "' uses unknown domain '" + a.domain + "'");
      if (a.type == ArgSpec::Type::EntitySet && (a.min_members < 1 || a.min_members > 64))
        out.push_back("kind '" + k.name + "' argument '" + a.name + "': \"min\" must be 1 to 64");
      if (a.type == ArgSpec::Type::EntitySet && !a.same.empty() && a.same != "type")
        out.push_back("kind '" + k.name + "' argument '" + a.name + "': \"same\" must be \"type\" or absent");
    }
    for (const auto& t : k.required) {
      if (t.arg < 0 || t.arg >= static_cast<int>(k.args.size())) {
        out.push_back("kind '" + k.name + "' rule '" + t.category + "' names a missing argument");
        continue;
      }
      bool ent = k.args[t.arg].entity_like();
      if (ent && t.attribute != "type" && t.attribute != "color" && t.attribute != "id")
        out.push_back("kind '" + k.name + "' rule '" + t.category + "': an entity argument needs attribute type, color or id");
      if (!ent && !t.attribute.empty())
        out.push_back("kind '" + k.name + "' rule '" + t.category + "': an enum argument takes no attribute");
    }
  }
  return out;
}

std::string world_fit_problem(const Schema& s, const World& w) {
  const Entity* robot = w.robot();
  std::map<std::string, std::vector<std::string>> unfit;  // what is wrong -> types
  auto note = [&](const std::string& why, const std::string& type) {
    auto& v = unfit[why];
    if (std::find(v.begin(), v.end(), type) == v.end()) v.push_back(type);
  };
  for (const auto& e : w.entities) {
    if (&e == robot) continue;
    bool taken = false;
    for (const auto& k : s.kinds) {
      for (size_t i = 0; i < k.args.size(); ++i) {
        if (!k.args[i].entity_like() || k.args[i].entity_class != e.cls) continue;
        taken = true;
        for (const auto& t : k.required) {
          if (t.arg != static_cast<int>(i) || t.attribute != "type") continue;
          const Domain* d = s.find_domain(t.category);
          if (!d || !d->world_attribute.empty() || d->open != Domain::Open::Closed) continue;
          if (std::find(d->values.begin(), d->values.end(), e.type) == d->values.end())
            note(std::string(to_string(e.cls)) + " types that " + d->name + " does not list", e.type);
        }
      }
    }
    if (!taken) note(std::string("no kind takes ") + to_string(e.cls) + "s; their types", e.type);
  }
  if (unfit.empty()) return "";
  std::string out = "the world does not fit schema '" + s.name + "': ";
  bool first = true;
  for (const auto& [why, types] : unfit) {
    out += first ? "" : "; ";
    first = false;
    out += why + ": ";
    for (size_t i = 0; i < types.size() && i < 8; ++i) out += (i ? ", " : "") + types[i];
    if (types.size() > 8) out += ", ... (" + std::to_string(types.size()) + " in all)";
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
    if (a.type == ArgSpec::Type::EntitySet) {
      const std::vector<std::string> ids = split_members(c.args[i]);
      if (static_cast<int>(ids.size()) < a.min_members)
        return "constituent " + c.str() + ": argument '" + a.name + "' names " + std::to_string(ids.size()) +
               " entities, a set of at least " + std::to_string(a.min_members);
      int last = -1;
      const Entity* first = nullptr;
      for (const auto& id : ids) {
        int at = w.index_of(id);
        if (at < 0) return "constituent " + c.str() + ": " + std::string(to_string(a.entity_class)) + " '" + id + "' is not in the world";
        const Entity& e = w.entities[static_cast<size_t>(at)];
        if (e.cls != a.entity_class)
          return "constituent " + c.str() + ": '" + id + "' is a " + to_string(e.cls) + ", argument '" + a.name + "' needs " +
                 to_string(a.entity_class) + "s";
        if (at <= last)
          return "constituent " + c.str() + ": the members of '" + a.name + "' must be distinct and in world order ('" + id +
                 "' comes " + (at == last ? "twice" : "too late") + ")";
        if (first && a.same == "type" && e.type != first->type)
          return "constituent " + c.str() + ": '" + id + "' is a " + e.type + ", the set's first member a " + first->type +
                 " (argument '" + a.name + "' takes entities of one type)";
        if (!first) first = &e;
        last = at;
      }
    } else if (a.type == ArgSpec::Type::Entity) {
      const Entity* e = w.find(c.args[i]);
      if (!e) return "constituent " + c.str() + ": " + std::string(to_string(a.entity_class)) + " '" + c.args[i] + "' is not in the world";
      if (e->cls != a.entity_class)
        return "constituent " + c.str() + ": '" + c.args[i] + "' is a " + to_string(e->cls) + ", argument '" + a.name +
               "' needs a " + to_string(a.entity_class);
    } else {
      const Domain* d = s.find_domain(a.domain);
      auto vals = s.domain_values(*d, w);
      if (std::find(vals.begin(), vals.end(), c.args[i]) == vals.end()) {
        if (d->open == Domain::Open::Closed)
          return "constituent " + c.str() + ": '" + c.args[i] + "' is not a value of " + a.domain;
        if (std::string why = open_value_problem(*d, c.args[i]); !why.empty()) return "constituent " + c.str() + ": " + why;
      }
    }
  }
  return std::nullopt;
}

const char* to_string(Domain::Open o) {
  switch (o) {
    case Domain::Open::Integer: return "integer";
    case Domain::Open::Token: return "token";
    default: return "closed";
  }
}

std::string open_value_problem(const Domain& d, const std::string& v) {
  if (d.open == Domain::Open::Closed) return "'" + v + "' is not a value of " + d.name;
  if (v.empty()) return "an empty value for open domain " + d.name;
  if (d.open == Domain::Open::Integer) {
    bool digits = v.size() <= 4 && v[0] != '0';
    for (char ch : v) digits &= ch >= '0' && ch <= '9';
    if (!digits || std::stoi(v) > kMaxOpenInteger)
      return "'" + v + "' is not a value of " + d.name + " (an open domain of whole numbers 1.." + std::to_string(kMaxOpenInteger) + ")";
    return "";
  }
  for (char ch : v)
    if (std::isspace(static_cast<unsigned char>(ch)) || ch == kMemberSeparator || static_cast<unsigned char>(ch) < 0x20)
      return "'" + v + "' is not a value of " + d.name + " (an open domain's values hold no spaces, '+' or control characters)";
  return "";
}

namespace {

bool int_less(const std::string& a, const std::string& b) {
  return a.size() != b.size() ? a.size() < b.size() : a < b;  // whole numbers without leading zeros
}

// fn(domain, value) for every argument of the tree's groundings that is a value of an open domain.
template <class F>
void for_each_open_value(const Schema& s, const Phrase& tree, F&& fn) {
  tree.visit_postorder([&](const Phrase& p) {
    for (const auto& g : p.groundings) {
      const Kind* k = s.find_kind(g.kind);
      if (!k || k->args.size() != g.args.size()) continue;
      for (size_t i = 0; i < g.args.size(); ++i) {
        if (k->args[i].type != ArgSpec::Type::Enum) continue;
        const Domain* d = s.find_domain(k->args[i].domain);
        if (d && d->open != Domain::Open::Closed) fn(*d, g.args[i]);
      }
    }
  });
}

}  // namespace

void collect_open_values(const Schema& s, const Phrase& tree, OpenValues& out) {
  for_each_open_value(s, tree, [&](const Domain& d, const std::string& v) {
    if (std::find(d.values.begin(), d.values.end(), v) != d.values.end() || !open_value_problem(d, v).empty()) return;
    auto& vs = out[d.name];
    if (std::find(vs.begin(), vs.end(), v) == vs.end()) vs.push_back(v);
  });
  for (auto& [name, vs] : out) {
    const Domain* d = s.find_domain(name);
    if (d && d->open == Domain::Open::Integer) std::sort(vs.begin(), vs.end(), int_less);
    else std::sort(vs.begin(), vs.end());
  }
}

Schema extend_open_domains(const Schema& s, const OpenValues& extra) {
  Schema out = s;
  for (auto& d : out.domains) {
    auto it = extra.find(d.name);
    if (it == extra.end() || d.open == Domain::Open::Closed) continue;
    for (const auto& v : it->second)
      if (std::find(d.values.begin(), d.values.end(), v) == d.values.end() && open_value_problem(d, v).empty()) d.values.push_back(v);
  }
  return out;
}

Schema with_open_values_of(const Schema& s, const Phrase& tree) {
  OpenValues ov;
  collect_open_values(s, tree, ov);
  return ov.empty() ? s : extend_open_domains(s, ov);
}

std::vector<std::string> unseen_open_values(const Schema& s, const World& w, const Phrase& tree) {
  std::vector<std::string> out;
  for_each_open_value(s, tree, [&](const Domain& d, const std::string& v) {
    auto vals = s.domain_values(d, w);
    if (std::find(vals.begin(), vals.end(), v) != vals.end()) return;
    std::string name = d.name + " " + v;
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  });
  return out;
}

std::vector<Rule> required_rules(const Schema& s, const World& w, const Constituent& c, const EntityIndex* index) {
  std::vector<Rule> out;
  const Kind* k = s.find_kind(c.kind);
  if (!k) return out;
  for (const auto& t : k->required) {
    if (t.arg >= static_cast<int>(c.args.size())) continue;
    const ArgSpec& spec = k->args[static_cast<size_t>(t.arg)];
    const std::vector<std::string> values =
        spec.type == ArgSpec::Type::EntitySet ? split_members(c.args[t.arg]) : std::vector<std::string>{c.args[t.arg]};
    for (std::string v : values) {
      if (!t.attribute.empty() && t.attribute != "id") {
        const Entity* e = index ? index->find(v) : w.find(v);
        if (!e) continue;
        v = t.attribute == "color" ? e->color : e->type;
      }
      Rule r{t.category, v};
      if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
    }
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
