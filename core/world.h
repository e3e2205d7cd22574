// world.h — the world model Υ: typed entities with geometry.
//
// [SECTION] Geometry
// [SECTION] Entity
// [SECTION] World
//
// Contract
// - A World is a value: copy it, compare it, edit it. It owns its entities.
// - Entities are identified by `id` (unique within a world; validate() reports
//   duplicates). Index-based lookups are only valid until the world changes.
// - Regions live on the 2-D map (a rectangle or a polygon); objects have a 3-D
//   position and an orientation quaternion. The robot is an object of type
//   "robot" (H2SL's convention); robot() finds it.
// - `line` fields record where an entity was read from (0 when unknown); they
//   never take part in equality.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace hdcg {

// [SECTION] Geometry
struct Vec2 {
  double x = 0, y = 0;
  bool operator==(const Vec2&) const = default;
};
struct Vec3 {
  double x = 0, y = 0, z = 0;
  bool operator==(const Vec3&) const = default;
};
struct Quat {
  double x = 0, y = 0, z = 0, w = 1;
  bool operator==(const Quat&) const = default;
};

double yaw_of(const Quat& q);                          // heading about +z, radians
Quat quat_from_yaw(double yaw);                        // rotation about +z
double polygon_area(const std::vector<Vec2>& poly);    // signed (CCW positive)
Vec2 polygon_centroid(const std::vector<Vec2>& poly);  // area centroid (vertex mean if degenerate)

// [SECTION] Entity
enum class EntityClass { Region, Object };
const char* to_string(EntityClass c);                      // "region" | "object"
std::optional<EntityClass> entity_class_from(const std::string& s);

enum class Shape { None, Rect, Polygon };

struct Entity {
  std::string id;                     // unique name: "r1", "o2", "husky"
  EntityClass cls = EntityClass::Object;
  std::string type;                   // semantic type: "kitchen", "box", "robot"
  std::string color = "na";           // H2SL's object_color ("na" when none)
  // Regions
  Shape shape = Shape::None;
  double rect[4] = {0, 0, 0, 0};      // x-min, y-min, x-max, y-max (Shape::Rect)
  std::vector<Vec2> polygon;          // Shape::Polygon, in order
  // Objects (and a region's optional height)
  Vec3 position;
  Quat orientation;
  std::map<std::string, std::string> extra;  // attributes kept verbatim (velocities, ...)
  int line = 0;                       // source line, 0 when unknown

  bool operator==(const Entity& o) const;
  std::vector<Vec2> outline() const;  // a region's polygon (rect as 4 corners); empty for objects
  Vec2 centre() const;                // region centroid, or the object's (x, y)
};

// [SECTION] World
struct World {
  std::string name;
  double time = 0;
  std::vector<Entity> entities;
  int line = 0;

  bool operator==(const World& o) const { return name == o.name && time == o.time && entities == o.entities; }
  const Entity* find(const std::string& id) const;   // nullptr when absent
  int index_of(const std::string& id) const;         // -1 when absent
  const Entity* robot() const;                        // first object of type "robot"
  std::vector<std::string> types(EntityClass c) const;  // distinct types, first-seen order
};

// An id -> entity index over a world that does not change while the index lives: O(1) look-ups for
// loops over large worlds (World::find is a linear scan).
class EntityIndex {
 public:
  explicit EntityIndex(const World& w);
  const Entity* find(const std::string& id) const;  // nullptr when absent (the first entity of that id)

 private:
  const World* world_;
  std::unordered_map<std::string, int> at_;
};

// Spatial relations, judged from the robot's viewpoint (DESIGN.md §6): the back
// of b is beyond it as the robot sees it, its front before it, left/right across
// the line of sight (left/right need the lateral offset to dominate), near/far
// by distance relative to the two sizes, above/below by map y.
int relation_code(const std::string& name);  // 0-7 for left right front back near far above below; -1 otherwise
bool relation_holds(int code, Vec2 a, double radius_a, Vec2 b, double radius_b, Vec2 robot, double robot_yaw);
bool relation_holds(const World& w, const std::string& rel, const Entity& a, const Entity& b);
double entity_radius(const Entity& e);  // half the region's largest extent; 0.5 for objects

// Limits every editor and validate_world() agree on.
constexpr double kMinRegionSize = 0.1;  // metres: a rectangle's width and height, a polygon's extent
// Why `id` cannot name an entity ("" when it can): non-empty, at most 64
// characters of letters, digits, '_', '-' and '.' (constituents are written
// kind(arg,...), so spaces, commas and parentheses would break them).
std::string entity_id_problem(const std::string& id);

}  // namespace hdcg
