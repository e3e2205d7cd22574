// Tests of core/features/geometry.h: geometry between entities
#include "core/features/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "../../test_util.h"
#include "core/features.h"
#include "core/model.h"
#include "probe.h"

using namespace hdcg;
using test::FeatureProbe;
using test::SetProbe;

TEST(GeometryFeatures, GeometryFromTheRobotsViewpoint) {
  Schema s = test::navigation_schema();
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab v;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(v));
  int back = cs.value_id("back"), front = cs.value_id("front");
  // r2 (index 1) lies at the back of the hallway r5 (index 4); r3 (index 2) at its front.
  EXPECT_TRUE(cs.relation_holds(back, 1, 4));
  EXPECT_FALSE(cs.relation_holds(back, 2, 4));
  EXPECT_TRUE(cs.relation_holds(front, 2, 4));
  EXPECT_FALSE(cs.relation_holds(back, 4, 4));
}

// A robot given as parts (H2SL's Baxter: two hands, in the frame of its base) stands at the frame's
// origin: the nearest block is the one nearest the base, not the one nearest the first hand listed.
TEST(GeometryFeatures, ARobotGivenAsPartsStandsAtTheFramesOrigin) {
  Schema s = test::container_schema();
  s.world_frame = true;
  World w;
  auto object = [&](const std::string& id, const std::string& type, double x, double y) {
    Entity e;
    e.id = id, e.cls = EntityClass::Object, e.type = type, e.color = "na", e.position = {x, y, 0};
    w.entities.push_back(e);
  };
  object("left_hand", "robot", 0.8, 1.0);
  object("right_hand", "robot", 0.8, -1.0);
  object("a", "block", 0.3, 0.0);   // 0.3 from the base, 1.12 from the left hand
  object("b", "block", 0.8, 0.05);  // 0.8 from the base, 0.95 from the left hand
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  EXPECT_EQ(cs.axis_rank(2, 0), 1) << "a is the nearest block";
  EXPECT_EQ(cs.axis_rank(3, 0), 2);
  // One robot entity is the robot itself, wherever it is.
  w.entities.erase(w.entities.begin() + 1);
  w.entities[0].position = {0.8, 0.2, 0};
  SymbolSpace sp1 = SymbolSpace::build(s, w);
  CompiledSpace one = CompiledSpace::symbols(s, w, sp1, growing(ground));
  EXPECT_EQ(one.axis_rank(2, 0), 1) << "b is the nearest block to a robot at (0.8, 0.2)";
}
