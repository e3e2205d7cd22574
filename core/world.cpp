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

EntityIndex::EntityIndex(const World& w) : world_(&w) {
  at_.reserve(w.entities.size());
  for (size_t i = 0; i < w.entities.size(); ++i) at_.try_emplace(w.entities[i].id, static_cast<int>(i));
}

const Entity* EntityIndex::find(const std::string& id) const {
  auto it = at_.find(id);
  return it == at_.end() ? nullptr : &world_->entities[static_cast<size_t>(it->second)];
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

int relation_code(const std::string& v) {
  static const char* names[] = {"left", "right", "front", "back", "near", "far", "above", "below"};
  for (int i = 0; i < 8; ++i)
    if (v == names[i]) return i;
  return -1;
}

double entity_radius(const Entity& e) {
  if (e.shape == Shape::None) return 0.5;
  Vec2 c = e.centre();
  double r = 0;
  for (const auto& p : e.outline()) r = std::max(r, std::hypot(p.x - c.x, p.y - c.y));
  return r;
}

bool relation_holds(int code, Vec2 ca, double ra, Vec2 cb, double rb, Vec2 robot, double yaw) {
  if (code < 0) return false;
  double dx = cb.x - robot.x, dy = cb.y - robot.y;
  double n = std::hypot(dx, dy);
  if (n < 1e-9) dx = std::cos(yaw), dy = std::sin(yaw), n = 1;
  dx /= n, dy /= n;
  double ex = ca.x - cb.x, ey = ca.y - cb.y;
  double along = ex * dx + ey * dy;    // > 0: beyond b, seen from the robot
  double lateral = dx * ey - dy * ex;  // > 0: to the robot's left of b
  double dist = std::hypot(ex, ey);
  double near = 1.5 * (ra + rb) + 1.0;
  switch (code) {
    case 0: return lateral > 0 && std::fabs(lateral) >= 0.5 * std::fabs(along);
    case 1: return lateral < 0 && std::fabs(lateral) >= 0.5 * std::fabs(along);
    case 2: return along < 0;
    case 3: return along > 0;
    case 4: return dist <= near;
    case 5: return dist > near;
    case 6: return ey > 0;
    case 7: return ey < 0;
  }
  return false;
}

bool relation_holds(const World& w, const std::string& rel, const Entity& a, const Entity& b) {
  if (&a == &b || a.id == b.id) return false;
  Vec2 robot{0, 0};
  double yaw = 0;
  if (const Entity* r = w.robot()) robot = {r->position.x, r->position.y}, yaw = yaw_of(r->orientation);
  return relation_holds(relation_code(rel), a.centre(), entity_radius(a), b.centre(), entity_radius(b), robot, yaw);
}

}  // namespace hdcg

namespace hdcg {

std::string entity_id_problem(const std::string& id) {
  if (id.empty()) return "an id cannot be empty";
  if (id.size() > 64) return "id '" + id.substr(0, 20) + "...' is longer than 64 characters";
  for (char c : id) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    if (!ok) {
      std::string what = c == ' ' ? "a space" : std::string("'") + c + "'";
      return "id '" + id + "' contains " + what + " (use letters, digits, '_', '-' and '.')";
    }
  }
  return "";
}

}  // namespace hdcg
