#include "core/features/ranks.h"

#include <cmath>
#include <map>

#include "core/features.h"

namespace hdcg {

int ordinal_of(const std::string& w) {
  static const char* const words[] = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth"};
  static const char* const short_forms[] = {"1st", "2nd", "3rd", "4th", "5th", "6th", "7th", "8th", "9th", "10th"};
  for (int i = 0; i < 10; ++i)
    if (w == words[i] || w == short_forms[i]) return i + 1;
  return 0;
}

unsigned superlative_axis(const std::string& w) {
  if (w == "nearest" || w == "closest") return 1u;
  if (w == "farthest" || w == "furthest" || w == "last") return 2u;
  if (w == "leftmost") return 4u;
  if (w == "rightmost") return 8u;
  return 0u;
}

namespace family {

void Ranks::templates(std::vector<FeatureTemplate>&, std::vector<FeatureTemplate>& ground) {
  ground.insert(ground.end(), {
      {"nearest_robot", "an entity argument is the entity of its class nearest the robot"},
      {"rank", "an entity argument's rank among entities of its type: nearest/farthest to the robot, leftmost/rightmost"},
      {"superlative", "the phrase's own words say a superlative (nearest, closest, farthest, furthest, leftmost, rightmost): "
                      "the entity is the extreme it names among its type (or the n-th with an ordinal: \"the second nearest\"), "
                      "or another of its type"},
      {"ordinal", "an index value against the phrase's own ordinal word: named (\"fourth\": 4) or another"},
      {"ref_superlative", "nearest/closest or farthest/furthest measured from a reference (a near/far relation a child expressed, or the "
                          "superlative's to/from complement): the entity is the n-th of its type from it, or another (\"the office closest "
                          "to the lab\")"},
  });
}

void Ranks::intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf) {
  Ids& f = kf.ranks;
  for (int a = 0; a < k.nargs; ++a) {
    const std::string an = k.arg_prefix(a);
    f.superlative_named[a] = g(an + ":superlative_named");
    f.superlative_other[a] = g(an + ":superlative_other");
    if (k.is_value(a)) {
      f.ordinal_named[a] = g(an + ":ordinal_named");
      f.ordinal_other[a] = g(an + ":ordinal_other");
    } else if (k.entity_args & (1u << a)) {
      f.ref_superlative_named[a] = g(an + ":ref_superlative_named");
      f.ref_superlative_other[a] = g(an + ":ref_superlative_other");
    }
  }
}

void Ranks::build(CompiledSpace& cs, const World& w) {
  Tables& t = cs.ranks_;
  const auto& centres = cs.geometry_.centres;
  const Vec2 robot = cs.geometry_.robot;
  const size_t n_world = w.entities.size();
  t.axis_rank.assign(n_world, {0, 0, 0, 0});
  t.peers.assign(n_world, 0);
  t.central.assign(n_world, 0);
  t.rank_strings.assign(n_world, {});
  // Nearest entity of each class to the robot.
  double best[2] = {1e300, 1e300};
  for (size_t e = 0; e < n_world; ++e) {
    if (w.entities[e].type == "robot") continue;
    int c = static_cast<int>(w.entities[e].cls);
    double d = std::hypot(centres[e].x - robot.x, centres[e].y - robot.y);
    if (d < best[c]) best[c] = d, t.nearest[c] = static_cast<int>(e);
  }
  // Ranks among entities of the same class and type (only where there are several):
  // by distance to the robot (near/far) and by lateral position as the robot faces (left/right).
  // Scale-free: "near=1" (the nearest) and "near=other" (any other) whatever the group's size; an
  // ordinal "near=2", "near=3" only where it is nearer the near end than the far one (in a pair the
  // second nearest is the farthest: it gets "far=1", not "near=2"), so that a model trained on pairs
  // judges "the farthest kitchen" among ten as it did between two.
  const double hx = std::cos(cs.geometry_.robot_yaw), hy = std::sin(cs.geometry_.robot_yaw);
  std::map<std::pair<int, std::string>, std::vector<int>> groups;
  for (size_t e = 0; e < n_world; ++e) groups[{static_cast<int>(w.entities[e].cls), w.entities[e].type}].push_back(static_cast<int>(e));
  for (const auto& group : groups) {
    const std::vector<int>& members = group.second;
    if (members.size() < 2) continue;
    auto rank_by = [&](const char* name, auto key_of) {
      std::vector<int> order = members;
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key_of(a) < key_of(b); });
      const size_t n = order.size();
      for (size_t r = 0; r < n; ++r) {
        auto& strings = t.rank_strings[static_cast<size_t>(order[r])];
        if (r > 0) strings.push_back(std::string(name) + "=other");
        if (r < 3 && (r == 0 || r + 1 < n - r)) strings.push_back(std::string(name) + "=" + std::to_string(r + 1));
      }
    };
    auto dist = [&](int e) { return std::hypot(centres[static_cast<size_t>(e)].x - robot.x, centres[static_cast<size_t>(e)].y - robot.y); };
    auto lat = [&](int e) { return -((centres[static_cast<size_t>(e)].y - robot.y) * hx - (centres[static_cast<size_t>(e)].x - robot.x) * hy); };
    rank_by("near", dist);
    rank_by("far", [&](int e) { return -dist(e); });
    rank_by("left", lat);
    rank_by("right", [&](int e) { return -lat(e); });
    for (int e : members) t.peers[static_cast<size_t>(e)] = 1;
    // Positions on each axis (bits 1 near, 2 far, 4 left, 8 right). The far order is the near order
    // reversed, so that with ties one entity never holds both ends.
    auto positions = [&](int low_axis, auto key_of) {
      std::vector<int> order = members;
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key_of(a) < key_of(b); });
      const size_t n = order.size();
      for (size_t r = 0; r < n; ++r) {
        auto cap = [](size_t v) { return static_cast<uint8_t>(std::min<size_t>(v, 255)); };
        t.axis_rank[static_cast<size_t>(order[r])][static_cast<size_t>(low_axis)] = cap(r + 1);
        t.axis_rank[static_cast<size_t>(order[r])][static_cast<size_t>(low_axis + 1)] = cap(n - r);
      }
    };
    positions(0, dist);
    positions(2, lat);
    if (members.size() >= 3) {
      // The middle along the group's principal axis (as a set's, Sets::SetInfo::member_rank slot 4).
      const auto [c, axis] = Geometry::principal_axis(centres, members);
      auto along = [&, c = c, axis = axis](int e) {
        return (centres[static_cast<size_t>(e)].x - c.x) * axis.x + (centres[static_cast<size_t>(e)].y - c.y) * axis.y;
      };
      std::vector<int> order = members;
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return along(a) < along(b); });
      const size_t k = order.size();
      t.central[static_cast<size_t>(order[(k - 1) / 2])] = 1;
      if (k % 2 == 0) t.central[static_cast<size_t>(order[k / 2])] = 1;
    }
  }
  // Ranks by distance to each other entity ("the office closest to the lab"), within (class, type) groups.
  t.ref_n = static_cast<int>(n_world);
  t.peer_group.assign(n_world, -1);
  t.peer_members.clear();
  std::map<std::pair<int, std::string>, int> group_of;
  for (size_t e = 0; e < n_world; ++e) {
    if (w.entities[e].type == "robot") continue;
    auto [it, fresh] = group_of.try_emplace({static_cast<int>(w.entities[e].cls), w.entities[e].type}, static_cast<int>(t.peer_members.size()));
    if (fresh) t.peer_members.emplace_back();
    t.peer_group[e] = it->second;
    t.peer_members[static_cast<size_t>(it->second)].push_back(static_cast<int>(e));
  }
  t.ref_rank.clear();
  if (n_world <= static_cast<size_t>(kMaxReferenceRanked)) {
    const size_t n = n_world;
    t.ref_rank.assign(n * n, {0, 0});
    std::vector<std::pair<double, int>> order;
    for (size_t b = 0; b < n; ++b)
      for (const auto& members : t.peer_members) {
        order.clear();
        for (int a : members)
          if (a != static_cast<int>(b))
            order.emplace_back(std::hypot(centres[static_cast<size_t>(a)].x - centres[b].x, centres[static_cast<size_t>(a)].y - centres[b].y), a);
        if (order.size() < 2) continue;
        std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        const size_t k = order.size();
        for (size_t r = 0; r < k; ++r)
          t.ref_rank[static_cast<size_t>(order[r].second) * n + b] = {static_cast<uint8_t>(std::min<size_t>(r + 1, 255)), static_cast<uint8_t>(std::min<size_t>(k - r, 255))};
      }
  }
}

std::array<uint8_t, 2> Ranks::counted_reference_rank(const Tables& t, const std::vector<Vec2>& centres, int a, int b) {
  // a's place among its peers (b left out), ties broken by index as the table's stable sort does.
  const auto& members = t.peer_members[static_cast<size_t>(t.peer_group[static_cast<size_t>(a)])];
  auto d = [&](int x) {
    return std::hypot(centres[static_cast<size_t>(x)].x - centres[static_cast<size_t>(b)].x, centres[static_cast<size_t>(x)].y - centres[static_cast<size_t>(b)].y);
  };
  const double da = d(a);
  size_t before = 0, k = 0;
  for (int x : members) {
    if (x == b) continue;
    ++k;
    if (x == a) continue;
    const double dx = d(x);
    before += dx < da || (dx == da && x < a);
  }
  if (k < 2) return {0, 0};
  return {static_cast<uint8_t>(std::min<size_t>(before + 1, 255)), static_cast<uint8_t>(std::min<size_t>(k - before, 255))};
}

void Ranks::finish(CompiledSpace& cs, const Schema&, const World&) {
  Tables& t = cs.ranks_;
  // Sets (compiled after the world's ranks) have no peers and no ranks of their own.
  const size_t n = static_cast<size_t>(cs.entity_count());
  t.axis_rank.resize(n, {0, 0, 0, 0});
  t.peers.resize(n, 0);
  t.central.resize(n, 0);
  t.relation_axis.clear();
  t.axis_values.clear();
  for (int v = 0; v < cs.value_count(); ++v) {
    const std::string& s = cs.value(v);
    uint8_t axis = 0;
    if (s == "front" || s == "near") axis = 1;
    else if (s == "back" || s == "far") axis = 2;
    else if (s == "left") axis = 4;
    else if (s == "right") axis = 8;
    else if (s == "center" || s == "middle") axis = 16;
    t.relation_axis.push_back(axis);
    if (axis) t.axis_values.emplace_back(v, axis);
  }
}

void Ranks::read_phrase(const PhraseReading& r, const CompiledSpace& cs, PhraseFeatures& pf) {
  Phrase& out = pf.ranks;
  const hdcg::Phrase& p = r.p;
  const auto& relation_axis = cs.ranks_tables().relation_axis;
  bool ordinal = false;
  bool names_relation = false;  // a noun of the phrase names a relation value ("end": back)
  for (const auto& w : p.words)
    if (w.pos.rfind("NN", 0) == 0)
      for (int v : cs.values_of_word(lower(w.text), w.pos)) names_relation |= relation_axis[static_cast<size_t>(v)] != 0;
  const bool np = p.label == "NP";
  for (const Word& w : p.words) {
    const std::string lw = lower(w.text);
    // "last" and the ordinals only in a noun phrase ("the last office", not "at last"; "the second
    // office", not "first go to ...").
    if (lw != "last" || np) out.superlative_axes |= superlative_axis(lw);
    // An adjective of distance before a noun means the extreme: "the far staircase", "the near kitchen";
    // not before a noun that names a relation itself ("the far end (of the hall)": the back, not the farthest).
    if (np && w.pos == "JJ" && (lw == "far" || lw == "near") && !names_relation) out.superlative_axes |= lw == "far" ? 2u : 1u;
    if (int n = ordinal_of(lw); n > 0 && np) out.superlative_rank = n, out.ordinal = n, ordinal = true;
  }
  // An ordinal alone counts from the robot: "the second office" is the second nearest.
  if (ordinal && !out.superlative_axes) out.superlative_axes = 1u;
  for (const Word* w : r.head) {
    const std::string lw = lower(w->text);
    out.head_axes |= superlative_axis(lw);
    if (int n = ordinal_of(lw); n > 0) out.head_rank = n;
    if (lw == "nearest" || lw == "closest") out.reference_words |= 1u;
    if (lw == "farthest" || lw == "furthest") out.reference_words |= 2u;
  }
  // The superlative's complement: "the nearest stairs (to the lab)", "the farthest office (from the lab)".
  if (out.reference_words & out.superlative_axes)
    for (size_t c = 0; c < p.children.size() && out.complement_child < 0; ++c) {
      const hdcg::Phrase& k = p.children[c];
      if (k.label != "PP" || k.words.empty()) continue;
      const std::string lw = lower(k.words.front().text);
      if (lw == "to" || lw == "from") out.complement_child = static_cast<int>(c);
    }
}

void Ranks::begin_phrase(const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws) {
  Context& c = ws.ranks;
  c.phrase = pf.ranks;
  c.word_axis = 0;
  for (const auto& [v, axis] : cs.ranks_tables().axis_values)
    if (ws.words.word_mark[static_cast<size_t>(v)] == ws.words.word_epoch) c.word_axis |= axis;
}

void Ranks::begin_context(const CompiledSpace&, Workspace& ws) {
  ws.ranks.child_axis = 0;
  ws.ranks.child_index = 0;
}

void Ranks::child_item(const CompiledSpace& cs, int id, Workspace& ws) {
  Context& c = ws.ranks;
  const Item& it = cs.item(id);
  const KindFeatures& kf = cs.kind_features(it.kind);
  for (int a = 0; a < it.nargs; ++a)
    if (!(it.entity_mask & (1u << a)) && (kf.arg_domains[a] & cs.index_domains()) && cs.value_int(it.arg[a]) > 0 && !c.child_index)
      c.child_index = cs.value_int(it.arg[a]);
  if (it.relation_arg >= 0) c.child_axis |= cs.ranks_tables().relation_axis[static_cast<size_t>(it.arg[it.relation_arg])];
}

void Ranks::end_context(const CompiledSpace& cs, const std::vector<const std::vector<int>*>& child_sets, Workspace& ws) {
  Context& c = ws.ranks;
  // Several axes named by the children: a side or the centre wins over distance ("the farthest block"
  // with "on the left" is the leftmost: H2SL's annotators read "the second farthest to the left" so).
  if (const unsigned lateral = c.child_axis & (4u | 8u | 16u)) c.child_axis = lateral;
  c.child_named_index = c.child_index > 0;
  if (!c.child_index) c.child_index = 1;
  // "The office closest to the lab": nearest/farthest said outside the PPs (the phrase's own words, or an
  // ADJP or relative clause below it) with a near/far relation a child expressed, measured from its reference.
  // The superlative's complement ("to the lab") gives its entities as references too.
  c.reference_entities.clear();
  c.reference_axes = 0;
  if (!c.phrase.reference_words) return;
  // The robot (or a part of it) is no reference: "the barrel farthest (away) from the robot" is the
  // superlative from the robot, judged by the robot's own ranks.
  const auto& geo = cs.geometry_tables();
  for (const auto& [rel, other] : ws.geometry.child_relations)
    if (Geometry::distance_relation(geo, rel) && !cs.is_robot(other)) c.reference_entities.push_back(other);
  const int complement = c.phrase.complement_child;
  if (complement >= 0 && static_cast<size_t>(complement) < child_sets.size())
    for (int id : *child_sets[static_cast<size_t>(complement)]) {
      const Item& it = cs.item(id);
      for (int a = 0; a < it.nargs; ++a)
        if ((it.entity_mask & (1u << a)) && !cs.is_set(it.arg[a]) && !cs.is_robot(it.arg[a])) c.reference_entities.push_back(it.arg[a]);
    }
  if (!c.reference_entities.empty()) c.reference_axes = c.phrase.reference_words;
}

}  // namespace family
}  // namespace hdcg
