// geometry.h — geometry between entities, judged from the robot's viewpoint (DESIGN.md §6).
//
// Per world: every entity's centre and radius (a set's too, when sets compiles it), where the robot
// stands and faces (a robot given as parts, H2SL's Baxter hands in the frame of its base, stands at
// the frame's origin), and which geometric relation each value names. In context: the relations the
// children expressed, with their reference entities; an entity argument stands in one of them
// (in_child_relation: back = beyond the reference as seen from the robot, front = before it,
// left/right across the line of sight, near/far by distance relative to the sizes). A near/far
// relation a superlative measures from is no filter ("the office nearest the lab": core/features/ranks.h).
#pragma once

#include <utility>
#include <vector>

#include "core/features/family.h"
#include "core/world.h"

namespace hdcg::family {

struct Geometry {
  struct Ids {
    ArgIds in_child_relation = {-1, -1, -1, -1, -1, -1};
  };
  struct Tables {
    std::vector<Vec2> centres;           // per entity (sets after the world's)
    std::vector<double> radius;
    Vec2 robot{0, 0};
    double robot_yaw = 0;
    int robot_type = -1;                 // the value of the robot's type (its parts share it), -1 without a robot
    std::vector<int8_t> relation_code;   // per value: which geometric relation it names (-1: none)
  };
  struct Phrase {};
  struct Context {
    std::vector<std::pair<int, int>> child_relations;  // (relation value, reference entity) from children
  };

  static void templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>& ground);
  static void intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf);
  static void finish(CompiledSpace& cs, const Schema& s, const World& w);
  static void read_phrase(const PhraseReading&, const CompiledSpace&, PhraseFeatures&) {}
  static void begin_phrase(const CompiledSpace&, const PhraseFeatures&, Workspace&) {}
  static void begin_context(const CompiledSpace& cs, Workspace& ws);
  static void child_item(const CompiledSpace& cs, int id, Workspace& ws);
  static void end_context(const CompiledSpace&, const std::vector<const std::vector<int>*>&, Workspace&) {}

  // The world's entities and the robot's pose (world_frame: the schema's "frame": "world").
  static void build(Tables& t, const World& w, bool world_frame);
  // The centre of `members`' centres and the unit vector of their principal axis (the direction of most spread).
  static std::pair<Vec2, Vec2> principal_axis(const std::vector<Vec2>& centres, const std::vector<int>& members);
  static bool relation_holds(const Tables& t, int rel, int a, int b) {
    if (rel < 0 || rel >= static_cast<int>(t.relation_code.size()) || a == b) return false;
    const size_t i = static_cast<size_t>(a), j = static_cast<size_t>(b);
    return hdcg::relation_holds(t.relation_code[static_cast<size_t>(rel)], t.centres[i], t.radius[i], t.centres[j], t.radius[j], t.robot, t.robot_yaw);
  }
  static bool distance_relation(const Tables& t, int v) {  // near or far
    if (v < 0 || v >= static_cast<int>(t.relation_code.size())) return false;
    const int8_t code = t.relation_code[static_cast<size_t>(v)];
    return code == 4 || code == 5;
  }

  template <class Space, class K, class Ws, class F>
  static void item(const Space&, const K&, int, const Item&, const Ws&, F&&) {}
  template <class Space, class K, class Ws, class F>
  static void arg(const Space& cs, const K& kf, const Item&, const Arg& x, const Ws& ws, ItemScratch&, F&& f) {
    if (!x.ent) return;
    const Tables& t = cs.geometry_tables();
    for (const auto& [rel, other] : ws.geometry.child_relations)
      if (!(ws.ranks.reference_axes && distance_relation(t, rel)) && relation_holds(t, rel, x.e, other)) {
        f(kf.geometry.in_child_relation[x.a]);
        break;
      }
  }
  template <class Space, class K, class Ws, class F>
  static void item_end(const Space&, const K&, const Item&, const Ws&, const ItemScratch&, F&&) {}
};

}  // namespace hdcg::family
