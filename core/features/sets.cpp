#include "core/features/sets.h"

#include <cmath>
#include <map>

#include "core/features.h"

namespace hdcg::family {

void Sets::templates(std::vector<FeatureTemplate>&, std::vector<FeatureTemplate>& ground) {
  ground.insert(ground.end(), {
      {"set", "a set argument's shape and size, static: shape=line/pair/spread, line=lateral/depth, closed, all_of_type, count=N, "
              "a shared colour, the shape with each enumerated argument before it"},
      {"members_expressed", "a set is the objects of its type the children expressed"},
      {"within_child_set", "a set is a proper part of a set a child expressed"},
      {"extreme", "a set's members are the first that many on the axis named, in a child's set or among their type (\"the two "
                  "closest\"), or not"},
      {"in_child_set", "an entity is a member of a set a child expressed"},
      {"set_rank", "an entity is the n-th member of a child's set on the axis named (or, with a child's index, of its type): "
                   "\"the second cone from the left\", or another"},
  });
}

void Sets::intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf) {
  Ids& f = kf.sets;
  for (int a = 0; a < k.nargs; ++a) {
    const std::string an = k.arg_prefix(a);
    if (k.set_args & (1u << a)) {
      f.members_expressed[a] = g(an + ":members_expressed");
      f.within_child_set[a] = g(an + ":within_child_set");
      f.extreme_named[a] = g(an + ":extreme_named");
      f.extreme_other[a] = g(an + ":extreme_other");
    } else if (k.entity_args & (1u << a)) {
      f.in_child_set[a] = g(an + ":in_child_set");
      f.set_rank_named[a] = g(an + ":set_rank_named");
      f.set_rank_other[a] = g(an + ":set_rank_other");
    }
  }
}

void Sets::build(Tables& t, const World& w) {
  t.entity_bit.assign(w.entities.size(), 0);
  std::map<std::pair<int, std::string>, std::vector<int>> groups;
  for (size_t e = 0; e < w.entities.size(); ++e) groups[{static_cast<int>(w.entities[e].cls), w.entities[e].type}].push_back(static_cast<int>(e));
  for (const auto& kv : groups)
    if (kv.second.size() <= 64)
      for (size_t k = 0; k < kv.second.size(); ++k) t.entity_bit[static_cast<size_t>(kv.second[k])] = uint64_t{1} << k;
}

int Sets::compile(CompiledSpace& cs, const World& w, const std::string& value, const std::unordered_map<std::string, int>& entity_index,
                  std::vector<std::string>& out) {
  Tables& t = cs.sets_;
  out.clear();
  auto [found, fresh] = t.set_index.try_emplace(value, cs.entity_count());
  const int self = found->second;
  if (!fresh) {
    out = t.set_strings[static_cast<size_t>(self - cs.real_entities_)];
    return self;
  }
  const std::vector<Vec2>& centres = cs.geometry_.centres;
  const std::vector<double>& radius = cs.geometry_.radius;
  SetInfo si;
  for (const auto& id : split_members(value)) si.members.push_back(entity_index.at(id));
  const size_t n = si.members.size();
  // Geometry: the centre, the spread about it, the principal axis, and the spacing along it.
  const auto [c, axis] = Geometry::principal_axis(centres, si.members);
  const double ax = axis.x, ay = axis.y;
  double reach = 0;
  for (int m : si.members)
    reach = std::max(reach, std::hypot(centres[static_cast<size_t>(m)].x - c.x, centres[static_cast<size_t>(m)].y - c.y) + radius[static_cast<size_t>(m)]);
  std::vector<double> along, across;
  for (int m : si.members) {
    const double dx = centres[static_cast<size_t>(m)].x - c.x, dy = centres[static_cast<size_t>(m)].y - c.y;
    along.push_back(dx * ax + dy * ay), across.push_back(-dx * ay + dy * ax);
  }
  std::vector<double> sorted = along;
  std::sort(sorted.begin(), sorted.end());
  const double span = sorted.back() - sorted.front();
  double thick = 0;
  for (double v : across) thick = std::max(thick, std::fabs(v));
  double mean_gap = n > 1 ? span / static_cast<double>(n - 1) : 0, var_gap = 0;
  for (size_t k = 1; k < n; ++k) var_gap += std::pow(sorted[k] - sorted[k - 1] - mean_gap, 2) / static_cast<double>(n - 1);
  // A line: members spread along one axis (each within a fifth of the span of it) at regular spacing
  // (gaps within 40% of their mean). Two members are a pair, always in line.
  std::string shape = n == 2 ? "pair" : (span > 0 && thick <= 0.2 * span && std::sqrt(var_gap) <= 0.4 * mean_gap) ? "line" : "spread";
  const double hx = std::cos(cs.geometry_.robot_yaw), hy = std::sin(cs.geometry_.robot_yaw);
  const bool lateral = std::fabs(ax * hx + ay * hy) < 0.5;  // across the robot's line of sight: a row as it sees it
  // Closed (a pair or a spread set): no other object of the type lies nearer the set than 1.5 times the
  // widest gap between members. A line's own rule is below.
  const Entity& first = w.entities[static_cast<size_t>(si.members.front())];
  const bool is_line = shape == "line";
  double widest = 0;  // not needed for a line
  for (size_t k = 0; k < n && !is_line; ++k) {
    const int a = si.members[k];
    double nearest = 1e300;
    for (int b : si.members)
      if (a != b)
        nearest = std::min(nearest, std::hypot(centres[static_cast<size_t>(a)].x - centres[static_cast<size_t>(b)].x,
                                               centres[static_cast<size_t>(a)].y - centres[static_cast<size_t>(b)].y));
    widest = std::max(widest, nearest);
  }
  // A line is closed along its own axis: no other object of the type continues it (within half a gap of
  // its axis, or the line's thickness if wider, between 1.5 gaps before one end and 1.5 gaps past the
  // other: one between its members opens it too); one beside it ("the column" with a block next to it)
  // does not open it.
  bool closed = true, all = true, one_color = true;
  for (size_t e = 0; e < w.entities.size(); ++e) {
    const Entity& o = w.entities[e];
    if (o.cls != first.cls || o.type != first.type) continue;
    if (std::find(si.members.begin(), si.members.end(), static_cast<int>(e)) != si.members.end()) {
      one_color &= o.color == first.color;
      continue;
    }
    all = false;
    if (is_line) {
      const double dx = centres[e].x - c.x, dy = centres[e].y - c.y;
      const double a = dx * ax + dy * ay, x = -dx * ay + dy * ax;
      if (std::fabs(x) <= std::max(thick, 0.5 * mean_gap) && a >= sorted.front() - 1.5 * mean_gap && a <= sorted.back() + 1.5 * mean_gap) closed = false;
      continue;
    }
    for (int m : si.members)
      if (std::hypot(centres[e].x - centres[static_cast<size_t>(m)].x, centres[e].y - centres[static_cast<size_t>(m)].y) <= 1.5 * widest) closed = false;
  }
  bool one_type = true;
  for (int m : si.members) one_type &= w.entities[static_cast<size_t>(m)].type == first.type;
  // Bits are numbered within a type's group: a set of mixed types has no mask (its member features stay off).
  if (one_type)
    for (int m : si.members) si.mask |= t.entity_bit[static_cast<size_t>(m)];
  else
    closed = all = false;
  si.group_value = cs.intern_value(first.type);
  si.count_value = cs.intern_value(std::to_string(n));
  si.closed = one_type && closed;
  si.line = is_line ? (lateral ? 1 : 2) : 0;
  // Each member's rank in the set: by distance to the robot, by lateral position as the robot faces, and
  // the middle of the set along its own axis.
  si.member_rank.assign(n, {0, 0, 0, 0, 0});
  auto rank = [&](int slot, auto key_of) {
    std::vector<size_t> order(n);
    for (size_t k = 0; k < n; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key_of(a) < key_of(b); });
    for (size_t r = 0; r < n; ++r) {
      si.member_rank[order[r]][static_cast<size_t>(slot)] = static_cast<uint8_t>(std::min<size_t>(r + 1, 255));
      si.member_rank[order[r]][static_cast<size_t>(slot + 1)] = static_cast<uint8_t>(std::min<size_t>(n - r, 255));
    }
  };
  const Vec2 robot = cs.geometry_.robot;
  auto dist = [&](size_t k) {
    const Vec2& p = centres[static_cast<size_t>(si.members[k])];
    return std::hypot(p.x - robot.x, p.y - robot.y);
  };
  auto lat = [&](size_t k) {
    const Vec2& p = centres[static_cast<size_t>(si.members[k])];
    return -((p.y - robot.y) * hx - (p.x - robot.x) * hy);
  };
  rank(0, dist);
  rank(2, lat);
  {
    std::vector<size_t> order(n);
    for (size_t k = 0; k < n; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return along[a] < along[b]; });
    si.member_rank[order[(n - 1) / 2]][4] = 1;
    if (n % 2 == 0) si.member_rank[order[n / 2]][4] = 1;
  }
  out.push_back("count=" + std::to_string(std::min<size_t>(n, 6)) + (n >= 6 ? "+" : ""));
  out.push_back("shape=" + shape);
  if (shape != "spread") out.push_back(std::string("line=") + (lateral ? "lateral" : "depth"));
  if (all) out.push_back("all_of_type");
  if (closed) out.push_back("closed");
  if (one_color && first.color != "na") out.push_back("color=" + first.color);
  cs.add_entity(c, std::max(reach, 0.5), si.group_value);
  t.sets.push_back(std::move(si));
  t.set_strings.push_back(out);
  return self;
}

void Sets::finish(CompiledSpace& cs, const Schema&, const World&) {
  // The direction a container type names: a row runs across the robot's view, a column along it.
  auto& dirs = cs.sets_.line_dir;
  dirs.clear();
  for (int v = 0; v < cs.value_count(); ++v) {
    const std::string& s = cs.value(v);
    dirs.push_back(s == "row" ? 1 : s == "column" ? 2 : s == "group" ? 4 : 0);
  }
}

void Sets::begin_context(const CompiledSpace&, Workspace& ws) {
  Context& c = ws.sets;
  const auto& ch = ws.children;  // its begin_context ran first: marks sized, epoch 1 after a reset
  if (ch.epoch == 1 || c.member_mark.size() < ch.entity_mark.size() || c.group_mark.size() < ch.value_mark.size()) {
    c.member_mark.assign(ch.entity_mark.size(), 0);
    c.member_rank.assign(ch.entity_mark.size(), {0, 0, 0, 0, 0});
    c.member_size.assign(ch.entity_mark.size(), 0);
    c.group_mark.assign(ch.value_mark.size(), 0);
    c.group_objects.assign(ch.value_mark.size(), 0);
    c.group_set_members.assign(ch.value_mark.size(), 0);
  }
  c.largest_child_set = 0;
  c.child_dirs = 0;
  c.child_sets = false;
}

void Sets::child_item(const CompiledSpace& cs, int id, Workspace& ws) {
  Context& c = ws.sets;
  const uint32_t epoch = ws.children.epoch;
  auto group = [&](int type) {
    const size_t t = static_cast<size_t>(type);
    if (c.group_mark[t] != epoch) c.group_mark[t] = epoch, c.group_objects[t] = 0, c.group_set_members[t] = 0;
    return t;
  };
  const Item& it = cs.item(id);
  for (int a = 0; a < it.nargs; ++a) {
    if (!(it.entity_mask & (1u << a))) {
      c.child_dirs |= cs.sets_tables().line_dir[static_cast<size_t>(it.arg[a])];
      continue;
    }
    const int e = it.arg[a];
    // A set a child places something relative to ("in front of the robot": region_container(front, the
    // hands)) is a reference, not a set to choose members from.
    if (cs.is_set(e) && it.relation_arg < 0) {
      c.child_sets = true;
      const SetInfo& si = cs.set_info(e);
      for (size_t m = 0; m < si.members.size(); ++m) {
        const size_t x = static_cast<size_t>(si.members[m]);
        // Ranked in the largest child set that holds it: "the two nearest (of them) in the column" ranks
        // within the column, not within the pair the first child already chose.
        const uint16_t n = static_cast<uint16_t>(std::min<size_t>(si.members.size(), 65535));
        c.largest_child_set = std::max(c.largest_child_set, n);
        if (c.member_mark[x] != epoch || c.member_size[x] < n) c.member_mark[x] = epoch, c.member_rank[x] = si.member_rank[m], c.member_size[x] = n;
      }
      c.group_set_members[group(si.group_value)] |= si.mask;
    } else {
      c.group_objects[group(cs.entity_type_value(e))] |= cs.is_set(e) ? 0 : cs.sets_tables().entity_bit[static_cast<size_t>(e)];
    }
  }
}

}  // namespace hdcg::family
