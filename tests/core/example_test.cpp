#include "core/example.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.h"

using namespace hdcg;

static Example paper_example() {
  Example ex;
  ex.schema = "navigation";
  ex.instruction = "go to the kitchen down the hall";
  ex.world = test::fig2_world();
  ex.tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (PP (IN down) (NP (DT the) (NN hall))))))");
  ex.tree.groundings = {parse_constituent("goal(r2)")};
  derive_rules(test::navigation_schema(), ex.world, ex.tree);  // rules that follow the groundings
  return ex;
}

static bool mentions(const std::vector<Problem>& ps, const std::string& s) {
  for (const auto& p : ps)
    if (p.message.find(s) != std::string::npos) return true;
  return false;
}

TEST(Validate, CleanExampleHasNoProblems) {
  EXPECT_TRUE(validate_example(paper_example(), test::navigation_schema()).empty());
}

TEST(Validate, ARuleOnlyTreeIsNotComparedWithGroundings) {
  // H2SL's rule_examples/ files hold rules and no groundings: the rules are the data.
  Example ex = paper_example();
  ex.tree.visit_postorder_mut([](Phrase& q) { q.groundings.clear(); });
  EXPECT_TRUE(validate_example(ex, test::navigation_schema()).empty());
}

TEST(Validate, AGroundingWithoutTheRulesItRequiresIsAStaleRulesWarning) {
  Example ex = paper_example();
  ex.tree.rules.clear();  // goal(r2) requires region_type:kitchen
  auto ps = validate_example(ex, test::navigation_schema());
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_TRUE(ps[0].warning);
  EXPECT_TRUE(mentions(ps, "stale rules on phrase 'VP': its groundings require region_type:kitchen")) << ps[0].message;
}

TEST(Validate, FindsEachKindOfProblem) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  ex.tree.groundings.push_back(parse_constituent("goal(r9)"));
  ex.tree.groundings.push_back(parse_constituent("teleport(r1)"));
  ex.tree.groundings.push_back(parse_constituent("goal(r2)"));
  ex.tree.rules.push_back({"colour", "red"});
  ex.tree.children[0].children.push_back(Phrase{"NP"});
  ex.world.entities.push_back(ex.world.entities[0]);
  auto ps = validate_example(ex, s);
  EXPECT_TRUE(mentions(ps, "'r9' is not in the world"));
  EXPECT_TRUE(mentions(ps, "unknown constituent kind 'teleport'"));
  EXPECT_TRUE(mentions(ps, "listed twice"));
  EXPECT_TRUE(mentions(ps, "category 'colour'"));
  EXPECT_TRUE(mentions(ps, "empty phrase"));
  EXPECT_TRUE(mentions(ps, "duplicate entity id 'r1'"));
}

TEST(Validate, WordOrderAgainstTheInstruction) {
  Example ex = paper_example();
  ex.instruction = "go to the hall down the kitchen";
  auto ps = validate_example(ex, test::navigation_schema());
  ASSERT_TRUE(mentions(ps, "word order broken"));
}

TEST(Validate, DegenerateGeometry) {
  World w = test::fig2_world();
  w.entities[0].rect[2] = w.entities[0].rect[0];
  w.entities[1].shape = Shape::Polygon;
  w.entities[1].polygon = {{0, 0}, {1, 1}, {2, 2}};
  auto ps = validate_world(w);
  EXPECT_TRUE(mentions(ps, "degenerate rectangle"));
  EXPECT_TRUE(mentions(ps, "degenerate polygon"));
}

// Reliability (issue 14, item 12): numbers no writer can write are problems of the world.
TEST(Validate, NonFiniteTimesOrientationsAndPolygonPointsAreProblems) {
  World w = test::fig2_world();
  EXPECT_TRUE(validate_world(w).empty());
  for (double bad : {std::nan(""), double(INFINITY), -double(INFINITY)}) {
    World t = w;
    t.time = bad;
    ASSERT_EQ(validate_world(t).size(), 1u);
    EXPECT_EQ(validate_world(t)[0].message, "the world's time is not a finite number");
    World o = w;
    o.entities[0].orientation.z = bad;
    ASSERT_EQ(validate_world(o).size(), 1u);
    EXPECT_NE(validate_world(o)[0].message.find("non-finite orientation"), std::string::npos);
  }
}

// The annotation checker (issue 26): a rule that names no value its category takes, rules set by hand that
// do not admit the phrase's groundings (errors: the save is a draft); a root that grounds to nothing while
// its phrases ground to something, and word order broken (warnings: listed, the example loads).
TEST(Validate, RulesMustNameValuesAndAdmitTheGroundings) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  Phrase& kitchen = ex.tree.children[0].children[0].children[0];  // NP "the kitchen"
  kitchen.groundings = {parse_constituent("region(r4)")};           // an office
  kitchen.rules = {{"region_type", "kitchen"}};
  kitchen.rules_override = true;
  auto ps = validate_example(ex, s);
  ASSERT_TRUE(mentions(ps, "the rules set by hand do not admit region(r4) (it requires region_type:office)"));
  EXPECT_TRUE(has_errors(ps));
  kitchen.rules = {{"region_type", "office"}};
  EXPECT_FALSE(has_errors(validate_example(ex, s))) << "rules that admit the grounding";
  kitchen.rules = {{"region_type", "office"}, {"region_type", "bogus"}};
  ps = validate_example(ex, s);
  EXPECT_TRUE(mentions(ps, "rule region_type:bogus: 'bogus' is not a value of region_type"));
  EXPECT_TRUE(has_errors(ps));
  EXPECT_EQ(rule_value_problem(s, ex.world, {"region_type", "kitchen"}), "");
  EXPECT_EQ(rule_value_problem(s, ex.world, {"spatial_relation", "back"}), "");
  EXPECT_NE(rule_value_problem(s, ex.world, {"colour", "red"}), "");
}

TEST(Validate, ARootGroundingToNothingAndBrokenWordOrderAreWarnings) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  ex.tree.groundings.clear();
  ex.tree.visit_postorder_mut([](Phrase& q) { q.rules.clear(); });
  auto plain = validate_example(ex, s);
  ASSERT_EQ(plain.size(), 1u) << "nothing annotated at all: a draft";
  EXPECT_TRUE(plain[0].warning);
  EXPECT_TRUE(mentions(plain, "nothing is annotated"));
  ex.tree.children[0].groundings = {parse_constituent("goal(r2)")};
  auto ps = validate_example(ex, s);
  ASSERT_TRUE(mentions(ps, "the root grounds to nothing"));
  EXPECT_FALSE(has_errors(ps));
  ex = paper_example();
  ex.instruction = "go to the hall down the kitchen";
  ps = validate_example(ex, s);
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_TRUE(ps[0].warning);
  EXPECT_FALSE(has_errors(ps));
}
