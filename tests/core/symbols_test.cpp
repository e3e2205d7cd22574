#include "core/symbols.h"

#include <gtest/gtest.h>

#include <set>

#include "../test_util.h"

using namespace hdcg;

// The paper's worked example (Figs. 2-7): 7 regions, 8 relations.
TEST(SymbolSpace, PaperWorkedExampleHas70ConstituentsAnd13Rules) {
  SymbolSpace sp = SymbolSpace::build(test::navigation_schema(), test::fig2_world());
  EXPECT_EQ(sp.size(), 70);
  EXPECT_EQ(sp.count_per_kind(), (std::vector<int>{7, 56, 7}));
  EXPECT_EQ(sp.rules().size(), 13);  // 5 region types + 8 relations
  // γ1-γ7 the regions, γ8-γ63 the relations, γ64-γ70 the goals.
  EXPECT_EQ(sp[0].str(), "region(r1)");
  EXPECT_EQ(sp[7].kind, "spatial_relation");
  EXPECT_EQ(sp[62].kind, "spatial_relation");
  EXPECT_EQ(sp[63].str(), "goal(r1)");
  EXPECT_EQ(sp[69].str(), "goal(r7)");
}

TEST(SymbolSpace, KitchenHallwayBackAdmitsExactlyNine) {
  SymbolSpace sp = SymbolSpace::build(test::navigation_schema(), test::fig2_world());
  std::vector<int> ids =
      sp.admitted(std::vector<Rule>{{"region_type", "kitchen"}, {"region_type", "hallway"}, {"spatial_relation", "back"}});
  std::set<std::string> got;
  for (int id : ids) got.insert(sp[id].str());
  std::set<std::string> want = {"region(r2)", "region(r3)", "region(r5)",
                                "spatial_relation(back,r2)", "spatial_relation(back,r3)", "spatial_relation(back,r5)",
                                "goal(r2)", "goal(r3)", "goal(r5)"};
  EXPECT_EQ(got, want);
  // Goals keep the paper's numbering: γ65, γ66, γ68.
  EXPECT_EQ(sp.find(parse_constituent("goal(r2)")), 64);
  EXPECT_EQ(sp.find(parse_constituent("goal(r3)")), 65);
  EXPECT_EQ(sp.find(parse_constituent("goal(r5)")), 67);
}

TEST(SymbolSpace, IdsAreStableAndFindInvertsIndexing) {
  SymbolSpace a = SymbolSpace::build(test::navigation_schema(), test::fig2_world());
  SymbolSpace b = SymbolSpace::build(test::navigation_schema(), test::fig2_world());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i], b[i]);
    EXPECT_EQ(a.find(a[i]), i);
  }
  EXPECT_EQ(a.find(parse_constituent("region(r9)")), -1);
}

TEST(SymbolSpace, EmptyRuleSetAdmitsNothingAndFullSetAdmitsAll) {
  SymbolSpace sp = SymbolSpace::build(test::navigation_schema(), test::fig2_world());
  EXPECT_TRUE(sp.admitted(std::vector<int>{}).empty());
  std::vector<int> all;
  for (int r = 0; r < sp.rules().size(); ++r) all.push_back(r);
  EXPECT_EQ(static_cast<int>(sp.admitted(all).size()), sp.size());
  // A rule unknown to the space admits nothing extra.
  EXPECT_TRUE(sp.admitted(std::vector<Rule>{{"region_type", "garage"}}).empty());
}

TEST(SymbolSpace, RequiredRulesFollowTheSchema) {
  SymbolSpace sp = SymbolSpace::build(test::navigation_schema(), test::fig2_world());
  int id = sp.find(parse_constituent("spatial_relation(back,r5)"));
  ASSERT_GE(id, 0);
  std::set<std::string> req;
  for (int r : sp.required(id)) req.insert(sp.rules()[r].str());
  EXPECT_EQ(req, (std::set<std::string>{"spatial_relation:back", "region_type:hallway"}));
}

TEST(SymbolSpace, DistinctEntitiesDropsRepeatedArguments) {
  Schema s;
  s.name = "t";
  ArgSpec obj{"o", ArgSpec::Type::Entity, EntityClass::Object, ""};
  s.kinds.push_back({"pair", "", {obj, obj}, {}, true});
  World w;
  for (const char* id : {"a", "b", "c"}) {
    Entity e;
    e.id = id;
    e.type = "box";
    w.entities.push_back(e);
  }
  SymbolSpace sp = SymbolSpace::build(s, w);
  EXPECT_EQ(sp.size(), 6);  // 3 x 2 ordered pairs without repeats
  EXPECT_EQ(sp.find(parse_constituent("pair(a,a)")), -1);
}

// Reliability (issue 14, item 8): the size is known before building and a space over the limit is
// refused at once, naming the kinds; large worlds build in linear time (look-ups by index).
namespace {
World many_regions(int n) {
  World w;
  w.name = "grid";
  const char* types[] = {"kitchen", "office", "hallway", "lobby", "staircase"};
  for (int i = 0; i < n; ++i)
    w.entities.push_back(test::rect_region("r" + std::to_string(i), types[i % 5], (i % 300) * 2.0, (i / 300) * 2.0,
                                           (i % 300) * 2.0 + 1, (i / 300) * 2.0 + 1));
  Entity robot;
  robot.id = "robot";
  robot.cls = EntityClass::Object;
  robot.type = "robot";
  w.entities.push_back(robot);
  return w;
}
}  // namespace

TEST(SymbolSpace, AKindOfFourRegionArgumentsOnThreeHundredRegionsIsRefusedAtOnce) {
  Schema s = test::navigation_schema();
  ArgSpec region{"region", ArgSpec::Type::Entity, EntityClass::Region, ""};
  s.kinds.push_back({"between4", "", {region, region, region, region}, {}, false});
  World w = many_regions(300);
  EXPECT_DOUBLE_EQ(SymbolSpace::size_per_kind(s, w).back(), 300.0 * 300 * 300 * 300);
  test::Bounded b = test::run_bounded(10, [&] {
    try {
      SymbolSpace::build(s, w);
      ADD_FAILURE() << "8.1e9 constituents should be refused";
    } catch (const SpaceError& e) {
      std::string m = e.what();
      EXPECT_NE(m.find("world 'grid'"), std::string::npos) << m;
      EXPECT_NE(m.find("between4 8.1e+09"), std::string::npos) << m;
      EXPECT_NE(m.find("over the limit of 1000000"), std::string::npos) << m;
    }
  });
  EXPECT_TRUE(b.ok) << b.why;
  EXPECT_LT(b.peak_mb, 512);
  // A smaller limit applies the same way.
  EXPECT_THROW(SymbolSpace::build(test::navigation_schema(), test::fig2_world(), 69), SpaceError);
  EXPECT_EQ(SymbolSpace::build(test::navigation_schema(), test::fig2_world(), 70).size(), 70);
}

TEST(SymbolSpace, FiftyThousandRegionsBuildInBoundedTime) {
  World w = many_regions(50000);
  test::Bounded b = test::run_bounded(30, [&] {
    SymbolSpace sp = SymbolSpace::build(test::navigation_schema(), w);
    EXPECT_EQ(sp.size(), 50000 * 10);
    EXPECT_EQ(sp.required(sp.find(parse_constituent("goal(r49999)"))).size(), 1u);
  });
  EXPECT_TRUE(b.ok) << b.why;
}

// Sets (issue 15): a set argument takes every subset of at least two objects of one type, members in world
// order; the count is known before anything is enumerated, and a set over many objects is refused at once.
TEST(SymbolSpace, SetArgumentsAreEverySubsetOfOneType) {
  Schema s = test::container_schema();
  World w = test::cone_row_world();
  // Per container type: 4 cones give C(4,2)+C(4,3)+C(4,4) = 11 sets, 2 barrels 1; the robot none.
  const std::vector<double> sizes = SymbolSpace::size_per_kind(s, w);
  EXPECT_DOUBLE_EQ(sizes[static_cast<size_t>(s.kind_index("container"))], 2.0 * 12);
  SymbolSpace sp = SymbolSpace::build(s, w);
  EXPECT_EQ(sp.count_per_kind()[static_cast<size_t>(s.kind_index("container"))], 24);
  EXPECT_GE(sp.find(parse_constituent("container(row,c0+c1+c2)")), 0);
  EXPECT_GE(sp.find(parse_constituent("container(group,b0+b1)")), 0);
  EXPECT_EQ(sp.find(parse_constituent("container(row,c2+c0)")), -1);    // members in world order only
  EXPECT_EQ(sp.find(parse_constituent("container(row,c0+b0)")), -1);    // one type per set
  EXPECT_EQ(sp.find(parse_constituent("container(row,c0)")), -1);       // at least two
  // Rules: the container type, the members' type, each member colour.
  std::set<std::string> req;
  for (int r : sp.required(sp.find(parse_constituent("container(group,b0+b1)")))) req.insert(sp.rules()[r].str());
  EXPECT_EQ(req, (std::set<std::string>{"container_type:group", "object_type:barrel", "object_color:red", "object_color:white"}));
}

TEST(SymbolSpace, ASetOverFortyObjectsIsRefusedAtOnceNamingTheKind) {
  Schema s = test::container_schema();
  World w;
  w.name = "many cones";
  for (int i = 0; i < 40; ++i) {
    Entity e;
    e.id = "c" + std::to_string(i), e.type = "cone", e.position = {static_cast<double>(i), 0, 0};
    w.entities.push_back(e);
  }
  // 2 container types x (2^40 - 40 - 1) sets.
  EXPECT_DOUBLE_EQ(SymbolSpace::size_per_kind(s, w)[static_cast<size_t>(s.kind_index("container"))], 2.0 * (1099511627776.0 - 41));
  test::Bounded b = test::run_bounded(10, [&] {
    try {
      SymbolSpace::build(s, w);
      ADD_FAILURE() << "2.2e12 constituents should be refused";
    } catch (const SpaceError& e) {
      std::string m = e.what();
      EXPECT_NE(m.find("container 2.2e+12"), std::string::npos) << m;
      EXPECT_NE(m.find("over the limit of 1000000"), std::string::npos) << m;
    }
  });
  EXPECT_TRUE(b.ok) << b.why;
  EXPECT_LT(b.peak_mb, 256);
}
