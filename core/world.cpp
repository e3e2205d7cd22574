#include "core/world.h"

#include <algorithm>
#include <cmath>

namespace hdcg {

double yaw_of(const Quat& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Quat quat_from_yaw(double yaw) { return Quat{0, 0, std::sin(yaw / 2), std::cos(yaw / 2)}; }

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return a / 2;
}

Vec2 polygon_centroid(const std::vector<Vec2>& p) {
  if (p.empty()) return {};
  double a = polygon_area(p);
  if (std::fabs(a) < 1e-12) {
    Vec2 m;
    for (const auto& q : p) m.x += q.x, m.y += q.y;
    return {m.x / p.size(), m.y / p.size()};
  }
  double cx = 0, cy = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    double c = u.x * v.y - v.x * u.y;
    cx += (u.x + v.x) * c;
    cy += (u.y + v.y) * c;
  }
  return {cx / (6 * a), cy / (6 * a)};
}

const char* to_string(EntityClass c) { return c == EntityClass::Region ? "region" : "object"; }

std::optional<EntityClass> entity_class_from(const std::string& s) {
  if (s == "region") return EntityClass::Region;
  if (s == "object") return EntityClass::Object;
  return std::nullopt;
}

bool Entity::operator==(const Entity& o) const {
  return id == o.id && cls == o.cls && type == o.type && color == o.color && shape == o.shape &&
         std::equal(rect, rect + 4, o.rect) && polygon == o.polygon && position == o.position &&
         orientation == o.orientation && extra == o.extra;
}

std::vector<Vec2> Entity::outline() const {
  if (shape == Shape::Rect)
    return {{rect[0], rect[1]}, {rect[2], rect[1]}, {rect[2], rect[3]}, {rect[0], rect[3]}};
  if (shape == Shape::Polygon) return polygon;
  return {};
}

Vec2 Entity::centre() const {
  if (shape == Shape::None) return {position.x, position.y};
  return polygon_centroid(outline());
}

const Entity* World::find(const std::string& id) const {
  int i = index_of(id);
  return i < 0 ? nullptr : &entities[i];
}

int World::index_of(const std::string& id) const {
  for (size_t i = 0; i < entities.size(); ++i)
    if (entities[i].id == id) return static_cast<int>(i);
  return -1;
}

const Entity* World::robot() const {
  for (const auto& e : entities)
    if (e.cls == EntityClass::Object && e.type == "robot") return &e;
  return nullptr;
}

std::vector<std::string> World::types(EntityClass c) const {
  std::vector<std::string> out;
  for (const auto& e : entities)
    if (e.cls == c && std::find(out.begin(), out.end(), e.type) == out.end()) out.push_back(e.type);
  return out;
}

}  // namespace hdcg
