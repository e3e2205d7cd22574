#include "core/features/geometry.h"

#include <cmath>

#include "core/features.h"

namespace hdcg::family {

void Geometry::templates(std::vector<FeatureTemplate>&, std::vector<FeatureTemplate>& ground) {
  ground.push_back({"in_child_relation", "an entity argument stands in a spatial relation a child expressed (geometry)"});
}

void Geometry::intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf) {
  for (int a = 0; a < k.nargs; ++a) kf.geometry.in_child_relation[a] = g(k.arg_prefix(a) + ":in_child_relation");
}

void Geometry::build(Tables& t, const World& w, bool world_frame) {
  t.centres.clear();
  t.radius.clear();
  for (const auto& e : w.entities) {
    t.centres.push_back(e.centre());
    t.radius.push_back(entity_radius(e));
  }
  t.robot_type = -1;
  if (const Entity* rb = w.robot()) {
    t.robot = {rb->position.x, rb->position.y};
    t.robot_yaw = world_frame ? 0.0 : yaw_of(rb->orientation);
    // A robot given as parts (H2SL's Baxter: a left and a right hand, in the frame of its base) stands at
    // the frame's origin, facing +x: "the nearest block" is nearest the base, not the first hand listed.
    int parts = 0;
    for (const auto& e : w.entities) parts += e.cls == EntityClass::Object && e.type == rb->type;
    if (world_frame && parts >= 2) t.robot = {0, 0};
  }
}

std::pair<Vec2, Vec2> Geometry::principal_axis(const std::vector<Vec2>& centres, const std::vector<int>& members) {
  Vec2 c{0, 0};
  const double n = static_cast<double>(members.size());
  for (int m : members) c.x += centres[static_cast<size_t>(m)].x / n, c.y += centres[static_cast<size_t>(m)].y / n;
  double sxx = 0, syy = 0, sxy = 0;
  for (int m : members) {
    const double dx = centres[static_cast<size_t>(m)].x - c.x, dy = centres[static_cast<size_t>(m)].y - c.y;
    sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  return {c, Vec2{std::cos(angle), std::sin(angle)}};
}

void Geometry::finish(CompiledSpace& cs, const Schema&, const World&) {
  auto& codes = cs.geometry_.relation_code;
  codes.clear();
  for (int v = 0; v < cs.value_count(); ++v) codes.push_back(static_cast<int8_t>(relation_code(cs.value(v))));
}

void Geometry::begin_context(const CompiledSpace&, Workspace& ws) { ws.geometry.child_relations.clear(); }

void Geometry::child_item(const CompiledSpace& cs, int id, Workspace& ws) {
  const Item& it = cs.item(id);
  if (it.relation_arg < 0) return;
  int entity = -1;  // the reference: the item's last entity argument
  for (int a = 0; a < it.nargs; ++a)
    if (it.entity_mask & (1u << a)) entity = it.arg[a];
  if (entity >= 0) ws.geometry.child_relations.emplace_back(it.arg[it.relation_arg], entity);
}

}  // namespace hdcg::family
