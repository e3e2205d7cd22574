#include "core/schema.h"

#include <gtest/gtest.h>

#include "../test_util.h"

using namespace hdcg;

TEST(Schema, NavigationSchemaIsSound) {
  Schema s = test::navigation_schema();
  EXPECT_TRUE(s.problems().empty());
  EXPECT_EQ(s.rule_categories(), (std::vector<std::string>{"region_type", "spatial_relation"}));
}

TEST(Schema, ProblemsNameDanglingDomains) {
  Schema s = test::navigation_schema();
  s.kinds[1].args[0].domain = "nowhere";
  auto p = s.problems();
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("unknown domain 'nowhere'"), std::string::npos);
}

TEST(Schema, CheckConstituentExplainsWhatIsWrong) {
  Schema s = test::navigation_schema();
  World w = test::fig2_world();
  EXPECT_FALSE(check_constituent(s, w, parse_constituent("region(r2)")));
  EXPECT_NE(check_constituent(s, w, parse_constituent("region(r9)"))->find("not in the world"), std::string::npos);
  EXPECT_NE(check_constituent(s, w, parse_constituent("region(robot)"))->find("needs a region"), std::string::npos);
  EXPECT_NE(check_constituent(s, w, parse_constituent("spatial_relation(down,r5)"))->find("not a value"), std::string::npos);
  EXPECT_NE(check_constituent(s, w, parse_constituent("path(r5)"))->find("unknown constituent kind"), std::string::npos);
  EXPECT_NE(check_constituent(s, w, parse_constituent("goal(r1,r2)"))->find("arguments"), std::string::npos);
}

TEST(Schema, DeriveRulesPerPhraseAndUnionAtRoot) {
  Schema s = test::navigation_schema();
  World w = test::fig2_world();
  Phrase root = parse_ptb("(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (PP (IN down) (NP (DT the) (NN hall))))))");
  Phrase& pp = root.children[0];
  Phrase& np = pp.children[0];
  np.children[0].groundings = {parse_constituent("region(r2)"), parse_constituent("region(r3)")};
  np.children[1].children[0].groundings = {parse_constituent("region(r5)")};
  np.children[1].groundings = {parse_constituent("spatial_relation(back,r5)")};
  np.groundings = {parse_constituent("region(r2)")};
  pp.groundings = {parse_constituent("region(r2)")};
  root.groundings = {parse_constituent("goal(r2)")};
  derive_rules(s, w, root);
  EXPECT_EQ(np.children[1].rules, (std::vector<Rule>{{"spatial_relation", "back"}, {"region_type", "hallway"}}));
  EXPECT_EQ(root.rules, (std::vector<Rule>{{"region_type", "kitchen"}, {"region_type", "hallway"}, {"spatial_relation", "back"}}));
  derive_rules(s, w, root, DeriveOptions{false});
  EXPECT_EQ(root.rules, (std::vector<Rule>{{"region_type", "kitchen"}}));
}

TEST(Schema, CheckConstituentExplainsWhatIsWrongWithASet) {
  Schema s = test::container_schema();
  World w = test::cone_row_world();
  EXPECT_FALSE(check_constituent(s, w, parse_constituent("container(row,c0+c1)")).has_value());
  auto why = [&](const char* c) { return check_constituent(s, w, parse_constituent(c)).value_or(""); };
  EXPECT_NE(why("container(row,c0)").find("a set of at least 2"), std::string::npos) << why("container(row,c0)");
  EXPECT_NE(why("container(row,c1+c0)").find("world order"), std::string::npos) << why("container(row,c1+c0)");
  EXPECT_NE(why("container(row,c0+c0)").find("twice"), std::string::npos) << why("container(row,c0+c0)");
  EXPECT_NE(why("container(row,c0+b0)").find("one type"), std::string::npos) << why("container(row,c0+b0)");
  EXPECT_NE(why("container(row,c0+zz)").find("'zz' is not in the world"), std::string::npos) << why("container(row,c0+zz)");
  EXPECT_EQ(split_members("c0+c1"), (std::vector<std::string>{"c0", "c1"}));
  EXPECT_EQ(join_members({"c0", "c1"}), "c0+c1");
  EXPECT_EQ(ids_named(parse_constituent("container(row,c0+c1)")), (std::vector<std::string>{"row", "c0", "c1"}));
}

// Open domains (Domain::open): values the schema does not list are accepted when well formed, collected
// from a tree, and appended by extend_open_domains; a closed domain still refuses them.
static Schema numbers_schema() {
  Schema s;
  s.name = "numbers";
  Domain n;
  n.name = "number";
  n.values = {"1", "2"};
  n.open = Domain::Open::Integer;
  Domain c;
  c.name = "colour";
  c.values = {"red"};
  s.domains = {n, c};
  Kind k;
  k.name = "number";
  ArgSpec a;
  a.name = "number";
  a.type = ArgSpec::Type::Enum;
  a.domain = "number";
  k.args = {a};
  k.required = {{"number", 0, ""}};
  Kind kc = k;
  kc.name = "colour";
  kc.args[0].name = "colour";
  kc.args[0].domain = "colour";
  kc.required = {{"colour", 0, ""}};
  s.kinds = {k, kc};
  return s;
}

TEST(Schema, AnOpenDomainOfWholeNumbersAcceptsUnlistedNumbersOnly) {
  Schema s = numbers_schema();
  World w;
  EXPECT_FALSE(check_constituent(s, w, parse_constituent("number(2)")));
  EXPECT_FALSE(check_constituent(s, w, parse_constituent("number(12)")));
  EXPECT_NE(check_constituent(s, w, parse_constituent("number(seven)"))->find("open domain of whole numbers"), std::string::npos);
  EXPECT_TRUE(check_constituent(s, w, parse_constituent("number(0)")));
  EXPECT_TRUE(check_constituent(s, w, parse_constituent("number(007)")));
  EXPECT_TRUE(check_constituent(s, w, parse_constituent("number(1001)")));
  EXPECT_NE(check_constituent(s, w, parse_constituent("colour(blue)"))->find("is not a value of colour"), std::string::npos);
}

TEST(Schema, OpenValuesAreCollectedFromATreeAndExtendTheDomainInNumericOrder) {
  Schema s = numbers_schema();
  Phrase t = parse_ptb("(NP (NP (CD twelve)) (NP (CD seven)))");
  t.groundings = {parse_constituent("number(12)"), parse_constituent("number(2)")};
  t.children[0].groundings = {parse_constituent("number(7)"), parse_constituent("colour(blue)")};
  OpenValues ov;
  collect_open_values(s, t, ov);
  ASSERT_EQ(ov.size(), 1u);  // the closed colour's "blue" is not a value to add
  EXPECT_EQ(ov["number"], (std::vector<std::string>{"7", "12"}));
  Schema x = extend_open_domains(s, ov);
  EXPECT_EQ(x.domains[0].values, (std::vector<std::string>{"1", "2", "7", "12"}));
  EXPECT_EQ(x.domains[1].values, s.domains[1].values);
  EXPECT_TRUE(unseen_open_values(x, World{}, t).empty());
  EXPECT_EQ(unseen_open_values(s, World{}, t), (std::vector<std::string>{"number 7", "number 12"}));
  EXPECT_EQ(with_open_values_of(s, t).domains[0].values, x.domains[0].values);
}

// Issue 27, item 14: a world of another domain is named, not grounded to nothing.
TEST(Schema, AWorldOfAnotherDomainDoesNotFitAndSaysWhy) {
  Schema nav = test::navigation_schema();
  World w = test::fig2_world();
  EXPECT_EQ(world_fit_problem(nav, w), "") << "the robot is the viewpoint, not an entity to ground";
  Schema objects_only = test::container_schema();
  std::string why = world_fit_problem(objects_only, w);
  EXPECT_NE(why.find("no kind takes regions; their types: lobby, kitchen, office, hallway, stairs"), std::string::npos) << why;
  nav.domains.push_back({"region_type", {"lobby", "kitchen", "office", "hallway", "stairs"}});
  EXPECT_EQ(world_fit_problem(nav, w), "");
  w.entities.push_back(test::rect_region("r8", "garage", 30, 0, 34, 4));
  why = world_fit_problem(nav, w);
  EXPECT_NE(why.find("region types that region_type does not list: garage"), std::string::npos) << why;
}
