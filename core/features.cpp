// features.cpp — the compiled space and the factor's one flat loop, driving the feature families
// (core/features/families.h) in table order. What each feature means is in its family's header.
#include "core/features.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace hdcg {

namespace {

// fn.template operator()<Family>() for each family, in the table's order.
template <class Fn>
inline void each_family(Fn&& fn) {
  family::All::each([&](auto* tag) { fn(tag); });
}
#define HDCG_FAMILY(tag) std::remove_pointer_t<decltype(tag)>

std::vector<FeatureTemplate> collect_templates(bool lang) {
  std::vector<FeatureTemplate> l, g;
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::templates(l, g); });
  return lang ? l : g;
}

}  // namespace

const std::vector<FeatureTemplate>& language_templates() {
  static const std::vector<FeatureTemplate> t = collect_templates(true);
  return t;
}

const std::vector<FeatureTemplate>& grounding_templates() {
  static const std::vector<FeatureTemplate> t = collect_templates(false);
  return t;
}

FeatureIdFn growing(Vocab& v) {
  return [&v](const std::string& s) { return v.intern(s); };
}
FeatureIdFn lookup(const Vocab& v) {
  return [&v](const std::string& s) { return v.find(s); };
}

int Vocab::intern(const std::string& s) {
  auto it = index_.find(s);
  if (it != index_.end()) return it->second;
  int id = static_cast<int>(strings_.size());
  strings_.push_back(s);
  index_.emplace(s, id);
  return id;
}

int Vocab::find(const std::string& s) const {
  auto it = index_.find(s);
  return it == index_.end() ? -1 : it->second;
}

// [SECTION] The compiled space's own data: values and entities

int CompiledSpace::intern_value(const std::string& v) {
  auto [it, fresh] = value_index_.try_emplace(v, static_cast<int>(values_.size()));
  if (fresh) {
    values_.push_back(v);
    value_domains_.push_back(0);
    int n = 0;
    bool digits = !v.empty() && v.size() < 9;
    for (char ch : v) digits &= ch >= '0' && ch <= '9';
    if (digits) n = std::stoi(v);
    value_int_.push_back(n);
  }
  return it->second;
}

int CompiledSpace::value_id(const std::string& v) const {
  auto it = value_index_.find(v);
  return it == value_index_.end() ? -1 : it->second;
}

void CompiledSpace::world_entities(const World& w, bool world_frame) {
  entity_type_.clear();
  for (const auto& e : w.entities) {
    entity_type_.push_back(intern_value(e.type));
    intern_value(e.color);
  }
  real_entities_ = static_cast<int>(w.entities.size());
  family::Geometry::build(geometry_, w, world_frame);
  if (const Entity* rb = w.robot()) geometry_.robot_type = intern_value(rb->type);
  family::Sets::build(sets_, w);
}

void CompiledSpace::add_entity(Vec2 centre, double radius, int type) {
  geometry_.centres.push_back(centre);
  geometry_.radius.push_back(radius);
  entity_type_.push_back(type);
}

bool CompiledSpace::is_robot(int e) const {
  const int robot = geometry_.robot_type;
  if (robot < 0) return false;
  if (e < real_entities_) return entity_type_[static_cast<size_t>(e)] == robot;
  const auto& si = set_info(e);
  for (int m : si.members)
    if (entity_type_[static_cast<size_t>(m)] != robot) return false;
  return !si.members.empty();
}

void CompiledSpace::finish_values(const Schema& s, const World& w) {
  index_domains_ = 0;
  for (size_t d = 0; d < s.domains.size() && d < 32; ++d)
    if (s.domains[d].name == "index") index_domains_ |= 1u << d;
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::finish(*this, s, w); });
}

void CompiledSpace::finish_kinds(const std::vector<std::string>& names, const std::vector<int>& nargs, const std::vector<unsigned>& set_args,
                                 const std::vector<unsigned>& entity_args, const FeatureIdFn& g) {
  kind_feats_.assign(names.size(), {});
  for (size_t k = 0; k < names.size(); ++k) {
    const family::KindShape shape{names[k], std::min(nargs[k], kMaxKindArgs), set_args[k], entity_args[k], names};
    each_family([&](auto* tag) { HDCG_FAMILY(tag)::intern(shape, g, kind_feats_[k]); });
  }
}

// [SECTION] Compiling a space

CompiledSpace CompiledSpace::symbols(const Schema& s, const World& w, const SymbolSpace& sp, const FeatureIdFn& g,
                                     const Schema* lexicon) {
  CompiledSpace cs;
  cs.world_entities(w, s.world_frame);
  for (size_t d = 0; d < s.domains.size(); ++d)
    for (const auto& v : s.domain_values(s.domains[d], w)) {
      int id = cs.intern_value(v);
      if (d < 32) cs.value_domains_[static_cast<size_t>(id)] |= 1u << d;
    }
  family::Ranks::build(cs, w);
  std::vector<std::string> kind_names;
  std::vector<int> nargs;
  std::vector<unsigned> set_args, entity_args;
  for (const auto& k : s.kinds) {
    kind_names.push_back(k.name);
    nargs.push_back(static_cast<int>(k.args.size()));
    unsigned sets = 0, ents = 0;
    for (size_t a = 0; a < k.args.size() && a < static_cast<size_t>(kMaxKindArgs); ++a) {
      if (k.args[a].type == ArgSpec::Type::EntitySet) sets |= 1u << a;
      if (k.args[a].type == ArgSpec::Type::Entity) ents |= 1u << a;
    }
    set_args.push_back(sets), entity_args.push_back(ents);
  }
  std::unordered_map<std::string, int> entity_index;
  for (size_t e = 0; e < w.entities.size(); ++e) entity_index.emplace(w.entities[e].id, static_cast<int>(e));
  cs.items_.reserve(sp.size());
  cs.static_off_.reserve(sp.size() + 1);
  cs.static_off_.push_back(0);
  // Static features repeat across constituents: cache the id of each string.
  std::unordered_map<std::string, int> cache;
  auto id = [&](const std::string& str) {
    auto it = cache.find(str);
    if (it != cache.end()) return it->second;
    int v = g(str);
    cache.emplace(str, v);
    return v;
  };
  const family::Words::Push push = [&](const std::string& str) {
    if (int f = id(str); f >= 0) cs.static_feats_.push_back(f);
  };
  std::vector<std::string> set_strings;
  std::vector<int> rank_ids;  // per item, after its other features: a superlative phrase judges by its superlative instead
  for (int i = 0; i < sp.size(); ++i) {
    const Constituent& c = sp[i];
    int k = sp.kind_of(i);
    const Kind& kind = s.kinds[k];
    Item it;
    it.kind = static_cast<int16_t>(k);
    it.nargs = static_cast<int8_t>(std::min<size_t>(c.args.size(), kMaxKindArgs));
    push(kind.name);
    rank_ids.clear();
    for (int a = 0; a < it.nargs; ++a) {
      const ArgSpec& spec = kind.args[a];
      const std::string an = kind.name + "." + spec.name;
      if (spec.type == ArgSpec::Type::EntitySet) {
        const int e = family::Sets::compile(cs, w, c.args[a], entity_index, set_strings);
        it.entity_mask |= static_cast<uint8_t>(1u << a);
        it.arg[a] = e;
        push(an + ".type=" + cs.values_[static_cast<size_t>(cs.entity_type_[static_cast<size_t>(e)])]);
        for (const auto& str : set_strings) {
          push(an + ":" + str);
          // The shape with each enumerated argument before it: "a row" is a line, "a group" need not be.
          if (str.rfind("shape=", 0) == 0 || str.rfind("line=", 0) == 0)
            for (int b = 0; b < a; ++b)
              if (kind.args[b].type == ArgSpec::Type::Enum) push(an + ":" + str + "&" + kind.args[b].name + "=" + c.args[b]);
        }
      } else if (spec.type == ArgSpec::Type::Entity) {
        const int e = entity_index.at(c.args[a]);
        it.entity_mask |= static_cast<uint8_t>(1u << a);
        it.arg[a] = e;
        const Entity& ent = w.entities[static_cast<size_t>(e)];
        family::Words::static_entity(an, ent.type, ent.color, push);
        if (e == cs.ranks_.nearest[static_cast<int>(ent.cls)]) push(an + ":nearest_robot");
        for (const auto& r : cs.ranks_.rank_strings[static_cast<size_t>(e)])
          if (int f = id(an + ":rank_" + r); f >= 0) rank_ids.push_back(f);
      } else {
        it.arg[a] = cs.intern_value(c.args[a]);
        if (spec.domain == "spatial_relation") it.relation_arg = static_cast<int16_t>(a);
        family::Words::static_value(an, c.args[a], push);
      }
    }
    cs.static_feats_.insert(cs.static_feats_.end(), rank_ids.begin(), rank_ids.end());
    it.rank_feats = static_cast<int16_t>(rank_ids.size());
    cs.items_.push_back(it);
    cs.static_off_.push_back(static_cast<int>(cs.static_feats_.size()));
  }
  cs.finish_kinds(kind_names, nargs, set_args, entity_args, g);
  for (size_t k = 0; k < s.kinds.size(); ++k)
    for (size_t a = 0; a < s.kinds[k].args.size() && a < static_cast<size_t>(kMaxKindArgs); ++a) {
      const ArgSpec& spec = s.kinds[k].args[a];
      if (spec.type == ArgSpec::Type::Entity) continue;
      for (size_t d = 0; d < s.domains.size() && d < 32; ++d)
        if (s.domains[d].name == spec.domain) cs.kind_feats_[k].arg_domains[a] |= 1u << d;
    }
  family::Classes::build(cs, s, w, lexicon ? *lexicon : s);
  cs.finish_values(s, w);
  return cs;
}

CompiledSpace CompiledSpace::rules(const Schema& s, const World& w, const RuleSpace& rs, const FeatureIdFn& g,
                                   const Schema* lexicon) {
  CompiledSpace cs;
  cs.world_entities(w, s.world_frame);  // no ranks: a rule has no entity argument
  std::vector<std::string> cats = s.rule_categories();
  for (int r = 0; r < rs.size(); ++r)
    if (std::find(cats.begin(), cats.end(), rs[r].category) == cats.end()) cats.push_back(rs[r].category);
  std::vector<std::string> names;
  std::vector<int> nargs;
  for (const auto& c : cats) names.push_back("rule." + c), nargs.push_back(1);
  // Every schema value, as in symbols(): the word classes and yield_other must not depend on which
  // values this world's rules happen to mention.
  for (size_t d = 0; d < s.domains.size(); ++d)
    for (const auto& v : s.domain_values(s.domains[d], w)) {
      int id = cs.intern_value(v);
      if (d < 32) cs.value_domains_[static_cast<size_t>(id)] |= 1u << d;
    }
  cs.static_off_.push_back(0);
  for (int r = 0; r < rs.size(); ++r) {
    const Rule& rule = rs[r];
    Item it;
    it.kind = static_cast<int16_t>(std::find(cats.begin(), cats.end(), rule.category) - cats.begin());
    it.nargs = 1;
    it.arg[0] = cs.intern_value(rule.value);
    if (rule.category == "spatial_relation") it.relation_arg = 0;
    int f1 = g("rule." + rule.category);
    int f2 = g("rule." + rule.category + "=" + rule.value);
    if (f1 >= 0) cs.static_feats_.push_back(f1);
    if (f2 >= 0) cs.static_feats_.push_back(f2);
    cs.items_.push_back(it);
    cs.static_off_.push_back(static_cast<int>(cs.static_feats_.size()));
  }
  cs.finish_kinds(names, nargs, std::vector<unsigned>(names.size(), 0), std::vector<unsigned>(names.size(), 0), g);
  for (size_t k = 0; k < cats.size(); ++k)  // a rule category named as a domain takes its values
    for (size_t d = 0; d < s.domains.size() && d < 32; ++d)
      if (s.domains[d].name == cats[k]) cs.kind_feats_[k].arg_domains[0] |= 1u << d;
  family::Classes::build(cs, s, w, lexicon ? *lexicon : s);
  cs.finish_values(s, w);
  return cs;
}

// [SECTION] Phrases

std::vector<std::string> language_feature_strings(const Phrase& p) { return language_feature_strings(p, nullptr); }

std::vector<std::string> language_feature_strings(const Phrase& p, const CompiledSpace* cs) {
  std::vector<std::string> out;
  family::Words::phrase_strings(p, out);
  for (const auto& w : p.words) {
    out.push_back("pos=" + w.pos);
    // A word of a class (Domain::words: "leave" and "exit" name constraint_type "outside") stands as
    // its class, names=outside, not as itself: what is learnt of one is known of the others.
    if (cs && family::Classes::word_strings(*cs, w, out)) continue;
    family::Words::word_strings(w, out);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

PhraseFeatures phrase_features(const Phrase& p, const FeatureIdFn& lang, const CompiledSpace& cs) {
  PhraseFeatures pf;
  for (const auto& s : language_feature_strings(p, &cs)) {
    int id = lang(s);
    if (id >= 0) pf.lang.push_back(id);
  }
  // The words said with the head, outside the PPs. A PP led by a superlative ("the two blocks (nearest
  // the robot)", as H2SL's parses read it) says the superlative of the head: its leading word counts.
  family::PhraseReading r{p, {}, {}};
  auto outside_pps = [&](const Phrase& q, auto&& self) -> void {
    for (size_t i = 0; i < q.words.size(); ++i) r.head.push_back(&q.words[i]), r.head_modifier.push_back(family::Words::is_modifier(cs, q, i));
    for (const auto& c : q.children)
      if (c.label != "PP") self(c, self);
      else if (!c.words.empty()) {
        const std::string lw = family::lower(c.words.front().text);
        if (lw != "last" && superlative_axis(lw)) r.head.push_back(&c.words.front()), r.head_modifier.push_back(0);
      }
  };
  outside_pps(p, outside_pps);
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::read_phrase(r, cs, pf); });
  return pf;
}

std::vector<double> phrase_weights(const FactorModel& m, const PhraseFeatures& pf) {
  const size_t G = static_cast<size_t>(m.ground.size());
  std::vector<double> u(G, 0.0);
  if (!m.w.empty())
    for (int l : pf.lang) {
      const double* row = m.w.data() + static_cast<size_t>(l) * G;
      for (size_t g = 0; g < G; ++g) u[g] += row[g];
    }
  return u;
}

void begin_phrase(const FactorModel& m, const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws) {
  const size_t G = static_cast<size_t>(m.ground.size());
  ws.u.assign(G, 0.0);
  if (!m.w.empty())
    for (int l : pf.lang) {
      const double* row = m.w.data() + static_cast<size_t>(l) * G;
      double* u = ws.u.data();
      for (size_t g = 0; g < G; ++g) u[g] += row[g];
    }
  ws.u_ptr = ws.u.data();
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::begin_phrase(cs, pf, ws); });
}

void begin_phrase(const std::vector<double>& u, const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws) {
  ws.u_ptr = u.data();
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::begin_phrase(cs, pf, ws); });
}

void begin_context(const CompiledSpace& cs, const std::vector<const std::vector<int>*>& child_sets, Workspace& ws) {
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::begin_context(cs, ws); });
  for (const auto* set : child_sets)
    for (int id : *set) each_family([&](auto* tag) { HDCG_FAMILY(tag)::child_item(cs, id, ws); });
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::end_context(cs, child_sets, ws); });
}

// [SECTION] The factor: one flat loop over the families

namespace {

template <class F>
inline void for_each_feature(const CompiledSpace& cs, int i, const Workspace& ws, F&& f) {
  const Item& it = cs.item(i);
  // The static features, less the ranks where they are dropped (family::Ranks::dropped).
  const int* static_stop = cs.static_end(i) - (ranks_dropped(ws) ? it.rank_feats : 0);
  for (const int* p = cs.static_begin(i); p != static_stop; ++p) f(*p);
  family::ItemScratch sc;
  const KindFeatures& kf = cs.kind_features(it.kind);  // looked up once for every family
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::item(cs, kf, i, it, ws, f); });
  for (int a = 0; a < it.nargs; ++a) {
    family::Arg x;
    x.a = a;
    x.ent = (it.entity_mask & (1u << a)) != 0;
    x.e = x.ent ? it.arg[a] : -1;
    x.v = x.ent ? cs.entity_type_value(it.arg[a]) : it.arg[a];
    each_family([&](auto* tag) { HDCG_FAMILY(tag)::arg(cs, kf, it, x, ws, sc, f); });
  }
  each_family([&](auto* tag) { HDCG_FAMILY(tag)::item_end(cs, kf, it, ws, sc, f); });
  family::Children::kinds_last(cs, kf, ws, f);  // last, whatever the families before: core/train.cpp cuts them off
}

}  // namespace

void item_features(const CompiledSpace& cs, int i, Workspace& ws) {
  ws.feats.clear();
  for_each_feature(cs, i, ws, [&](int g) {
    if (g >= 0) ws.feats.push_back(g);
  });
}

double item_score(const CompiledSpace& cs, int i, const Workspace& ws) {
  double s = 0;
  const double* u = ws.u_ptr;
  for_each_feature(cs, i, ws, [&](int g) {
    if (g >= 0) s += u[g];
  });
  return s;
}

std::vector<Contribution> explain(const FactorModel& m, const CompiledSpace& cs, const PhraseFeatures& pf, int i, Workspace& ws) {
  item_features(cs, i, ws);
  const size_t G = static_cast<size_t>(m.ground.size());
  std::vector<Contribution> out;
  if (m.w.empty()) return out;
  for (int g : ws.feats)
    for (int l : pf.lang) out.push_back({l, g, m.w[static_cast<size_t>(l) * G + static_cast<size_t>(g)]});
  std::stable_sort(out.begin(), out.end(), [](const Contribution& a, const Contribution& b) { return std::fabs(a.weight) > std::fabs(b.weight); });
  return out;
}

}  // namespace hdcg
