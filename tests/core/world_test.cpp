#include "core/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.h"

using namespace hdcg;

TEST(World, FindAndRobot) {
  World w = test::fig2_world();
  ASSERT_NE(w.find("r5"), nullptr);
  EXPECT_EQ(w.find("r5")->type, "hallway");
  EXPECT_EQ(w.find("r9"), nullptr);
  ASSERT_NE(w.robot(), nullptr);
  EXPECT_EQ(w.robot()->id, "robot");
  EXPECT_EQ(w.types(EntityClass::Region), (std::vector<std::string>{"lobby", "kitchen", "office", "hallway", "stairs"}));
}

TEST(World, GeometryOfRectsAndPolygons) {
  World w = test::fig2_world();
  Vec2 c = w.find("r5")->centre();
  EXPECT_DOUBLE_EQ(c.x, 10);
  EXPECT_DOUBLE_EQ(c.y, 2);
  std::vector<Vec2> tri = {{0, 0}, {4, 0}, {0, 3}};
  EXPECT_DOUBLE_EQ(polygon_area(tri), 6);
  Vec2 g = polygon_centroid(tri);
  EXPECT_NEAR(g.x, 4.0 / 3, 1e-12);
  EXPECT_NEAR(g.y, 1.0, 1e-12);
  EXPECT_NEAR(yaw_of(quat_from_yaw(1.2)), 1.2, 1e-12);
}

TEST(World, EqualityIgnoresLines) {
  World a = test::fig2_world(), b = test::fig2_world();
  b.entities[0].line = 17;
  EXPECT_EQ(a, b);
  b.entities[0].rect[2] = 5;
  EXPECT_NE(a, b);
}
