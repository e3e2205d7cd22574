// Tests of core/features/sets.h: sets and containers
#include "core/features/sets.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

#include "../../test_util.h"
#include "core/features.h"
#include "core/model.h"
#include "probe.h"

using namespace hdcg;
using test::FeatureProbe;
using test::SetProbe;

// Sets (issue 15): a set's geometry and count are static features computed once per world; its members
// are judged against the children's objects and sets, and a member's rank in a child's set against the
// axis and index the children name ("the second cone from the left in the row").
TEST(SetFeatures, SetsJudgeTheirShapeAndCount) {
  Schema s = test::container_schema();
  World w = test::cone_row_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  FeatureProbe probe{sp, cs, lang, ground, {}, {}};
  auto row = probe("(NP (CD three) (NNS cones))", "container(row,c0+c1+c2)");
  EXPECT_TRUE(row.count("container.objects:shape=line")) << "evenly spaced along one axis";
  EXPECT_TRUE(row.count("container.objects:line=lateral")) << "across the robot's line of sight";
  EXPECT_TRUE(row.count("container.objects:shape=line&container_type=row"));
  EXPECT_TRUE(row.count("container.objects:closed")) << "the fourth cone is far off";
  EXPECT_FALSE(row.count("container.objects:all_of_type"));
  EXPECT_TRUE(row.count("container.objects:count=3"));
  EXPECT_TRUE(row.count("container.objects:color=orange"));
  EXPECT_TRUE(row.count("container.1:count_named")) << "'three' names its count";
  auto four = probe("(NP (CD three) (NNS cones))", "container(group,c0+c1+c2+c3)");
  EXPECT_TRUE(four.count("container.objects:shape=spread"));
  EXPECT_TRUE(four.count("container.objects:all_of_type"));
  EXPECT_TRUE(four.count("container.1:count_other")) << "'three' names another count";
  EXPECT_TRUE(probe("(NP (NNS cones))", "container(row,c0+c2)").count("container.objects:shape=pair"));
  auto barrels = probe("(NP (NNS barrels))", "container(group,b0+b1)");
  EXPECT_FALSE(barrels.count("container.objects:color=red")) << "two colours: no colour of the set";
  // The set is an entity of its type: "cones" names it.
  EXPECT_TRUE(row.count("container.1:word_is") || row.count("container.1:yield_is"));
}

// A line's shape and closure as a person sees a row or column of blocks (issue 25, fifth round): three
// blocks at gaps of 1.25 : 2.75 along one axis are still a line ("the column of three blocks on the
// leftmost", manipulation example_0002); a block beside a line does not open it, one that continues it
// does ("the column of four red blocks" with a fifth block next to it, example_0015 and 0016).
TEST(SetFeatures, ALineToleratesUnevenGapsAndIsClosedAlongItsOwnAxis) {
  Schema s = test::container_schema();
  auto probe_of = [&](World w) {
    auto t = std::make_unique<SetProbe>(s, w);
    t->phrase("(NP (CD three) (NNS cones))", {});
    return t;
  };
  World uneven = test::cone_row_world();
  for (auto& e : uneven.entities)
    if (e.id == "c1") e.position = {4, -0.75, 0};  // gaps 1.25 and 2.75: 37.5 % off their mean
  EXPECT_TRUE(probe_of(uneven)->has("container(row,c0+c1+c2)", "container.objects:shape=line"));
  World beside = test::cone_row_world();
  for (auto& e : beside.entities)
    if (e.id == "c3") e.position = {5.5, 0, 0};  // 1.5 beside the middle cone, nearer than the row's gaps of 2
  auto b = probe_of(beside);
  EXPECT_TRUE(b->has("container(row,c0+c1+c2)", "container.objects:closed")) << "a cone beside the row is not in it";
  EXPECT_FALSE(b->has("container(group,c0+c1+c3)", "container.objects:closed")) << "a spread set is judged by distance: c2 is near";
  // On the row's axis (the row runs from y = -2 to 2 at gaps of 2): up to 1.5 gaps past either end, or
  // between its members, another cone continues it.
  auto closed_with_c3_at = [&](double x, double y) {
    World w = test::cone_row_world();
    for (auto& e : w.entities)
      if (e.id == "c3") e.position = {x, y, 0};
    return probe_of(w)->has("container(row,c0+c1+c2)", "container.objects:closed");
  };
  EXPECT_FALSE(closed_with_c3_at(4, 4.5)) << "2.5 past the end continues the row";
  EXPECT_FALSE(closed_with_c3_at(4, -4.5)) << "past the other end too";
  EXPECT_FALSE(closed_with_c3_at(4.5, 1)) << "between two members, half a unit off the axis";
  EXPECT_TRUE(closed_with_c3_at(4, 5.5)) << "3.5 past the end, more than 1.5 gaps: the row ends before it";
}

TEST(SetFeatures, MembersAreJudgedAgainstTheChildrensSets) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  // "the second cone from the left in the row of cones": children express the row, the left and the index 2.
  t.phrase("(NP (NP (DT the) (JJ second) (NN cone)) (PP (IN from) (NP (DT the) (NN left))) (PP (IN in) (NP (DT the) (NN row))))",
           {{"index(2)"}, {"spatial_relation(left)"}, {"container(row,c0+c1+c2)"}});
  // Facing +x, left is +y: c2 is the leftmost of the row, c1 the second.
  EXPECT_TRUE(t.has("object(c1)", "object.0:in_child_set"));
  EXPECT_TRUE(t.has("object(c1)", "object.0:set_rank_named"));
  EXPECT_TRUE(t.has("object(c0)", "object.0:set_rank_other"));
  EXPECT_FALSE(t.has("object(c0)", "object.0:set_rank_named"));
  EXPECT_FALSE(t.has("object(c3)", "object.0:in_child_set"));
  EXPECT_TRUE(t.has("container(group,c1+c2)", "container.1:within_child_set"));
  // "The second cone" is one cone: no set is the extreme it names, though c1+c2 are the row's two leftmost.
  EXPECT_TRUE(t.has("container(group,c1+c2)", "container.1:extreme_other")) << "a singular head names no set";
  EXPECT_TRUE(t.has("container(group,c0+c1)", "container.1:extreme_other"));
  EXPECT_TRUE(t.has("container(group,c0+c1+c2)", "container.1:referenced")) << "the same set as the child's row";
  // With a count and a plural head the set is named: "the two leftmost cones in the row".
  t.phrase("(NP (NP (DT the) (CD two) (JJS leftmost) (NNS cones)) (PP (IN in) (NP (DT the) (NN row))))",
           {{"spatial_relation(left)"}, {"container(row,c0+c1+c2)"}});
  EXPECT_TRUE(t.has("container(group,c1+c2)", "container.1:extreme_named")) << "the two leftmost of the row";
  EXPECT_TRUE(t.has("container(group,c0+c1)", "container.1:extreme_other"));
  // The same with a singular head noun and no count: one cone, not the set of the four farthest (H2SL
  // manipulation example_0021, "the farthest block from the robot in the column of four blocks").
  t.phrase("(NP (NP (DT the) (JJS leftmost) (NN cone)) (PP (IN in) (NP (DT the) (NN row))))",
           {{"spatial_relation(left)"}, {"container(row,c0+c1+c2)"}});
  EXPECT_TRUE(t.has("container(group,c1+c2)", "container.1:extreme_other"));
  EXPECT_TRUE(t.has("container(group,c2+c3)", "container.1:extreme_other"));
  // Children that express the objects themselves: the set of exactly those members.
  t.phrase("(NP (NP (DT the) (JJ second) (NN cone)) (PP (IN from) (NP (DT the) (NN left))) (PP (IN in) (NP (DT the) (NN row))))",
           {{"object(c0)", "object(c1)", "object(c2)"}});
  EXPECT_TRUE(t.has("container(row,c0+c1+c2)", "container.1:members_expressed"));
  EXPECT_FALSE(t.has("container(row,c0+c1)", "container.1:members_expressed"));
  EXPECT_FALSE(t.has("container(row,c0+c1+c2+c3)", "container.1:members_expressed"));
}

// Outside the set a child chose no rank is named: "the farthest block of the column of three blocks on the
// right" (manipulation example_0004) is the column's farthest, but the table's farthest block, which the
// first child chose, was judged by its rank among all blocks because that child named an index.
TEST(SetFeatures, OutsideTheChildrensSetNoRankIsNamed) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  const char* tree = "(NP (NP (DT the) (JJS farthest) (NN cone)) (PP (IN of) (NP (DT the) (NN row))))";
  t.phrase(tree, {{"object(c3)", "index(1)"}, {"container(row,c0+c1+c2)"}});
  // c3 (-10, 12) is the farthest cone of all; c1 (4, 0) the row's nearest.
  EXPECT_FALSE(t.has("object(c3)", "object.0:set_rank_named") || t.has("object(c3)", "object.0:set_rank_other"));
  EXPECT_TRUE(t.has("object(c1)", "object.0:set_rank_other"));
  // With no set chosen, a child's index ranks among the type: c3 is "the farthest cone".
  t.phrase("(NP (DT the) (JJS farthest) (NN cone))", {{"object(c3)", "index(1)"}});
  EXPECT_TRUE(t.has("object(c3)", "object.0:set_rank_named"));
  t.phrase("(NP (NP (DT the) (JJS farthest) (NN cone)) (PP (IN on) (NP (DT the) (NN left))))", {{"object(c3)", "index(1)"}, {"spatial_relation(left)"}});
  EXPECT_TRUE(t.has("object(c3)", "object.0:set_rank_named")) << "the leftmost cone of all";
}

// The centre named by a child, with no set named: the middle one of its type ("the block in the center").
TEST(SetFeatures, TheCentreWithNoSetIsTheMiddleOfItsType) {
  World w = test::cone_row_world();
  for (auto& e : w.entities)
    if (e.id == "c3") e.position = {4, 4, 0};  // c0 .. c3 in a line: c1 and c2 the middle pair
  SetProbe t(test::container_schema(), w);
  t.phrase("(NP (NP (DT the) (NN cone)) (PP (IN in) (NP (DT the) (NN center))))", {{"index(1)"}, {"spatial_relation(center)"}});
  EXPECT_TRUE(t.has("object(c1)", "object.0:set_rank_named"));
  EXPECT_TRUE(t.has("object(c2)", "object.0:set_rank_named"));
  EXPECT_TRUE(t.has("object(c0)", "object.0:set_rank_other"));
  EXPECT_TRUE(t.has("object(c3)", "object.0:set_rank_other"));
}

// A set a child places something relative to ("in front of the robot": region_container(front, the hands))
// is a reference: its members are not members to choose or rank, as a container's are.
TEST(SetFeatures, ASetUsedAsAReferenceIsNotASetToChooseFrom) {
  Schema s = test::container_schema();
  ArgSpec set{"objects", ArgSpec::Type::EntitySet, EntityClass::Object, ""};
  auto en = [](const char* name, const char* domain) { return ArgSpec{name, ArgSpec::Type::Enum, EntityClass::Object, domain}; };
  s.kinds.push_back({"region_container", "", {en("spatial_relation", "spatial_relation"), en("container_type", "container_type"), set},
                     {{"spatial_relation", 0, ""}, {"container_type", 1, ""}, {"object_type", 2, "type"}}, false});
  SetProbe t(s, test::cone_row_world());
  t.phrase("(NP (NP (DT the) (NN cone)) (PP (IN in) (NP (DT the) (NN row))))", {{"index(1)", "spatial_relation(left)"}, {"container(row,c0+c1+c2)"}});
  EXPECT_TRUE(t.has("object(c2)", "object.0:in_child_set"));
  EXPECT_TRUE(t.has("object(c2)", "object.0:set_rank_named")) << "the leftmost of the row";
  t.phrase("(NP (NP (DT the) (NN barrel)) (PP (TO to) (NP (DT the) (NN left) (PP (IN of) (NP (DT the) (NN row))))))",
           {{"index(1)"}, {"region_container(left,row,c0+c1+c2)"}});
  EXPECT_FALSE(t.has("object(c2)", "object.0:in_child_set")) << "the row is where the barrel is, not what it is picked from";
  EXPECT_TRUE(t.has("object(c3)", "object.0:set_rank_named")) << "ranked among its type instead: c3 (at y 12) is the leftmost cone";
  EXPECT_TRUE(t.has("object(c2)", "object.0:set_rank_other"));
}

// "The two nearest blocks (from the robot) in the column of four": the superlative said in the head noun
// phrase, the count with it, ranked within the PP's set (the largest child set holding each member), and
// the first child's own pair of "the two nearest" is no choice within itself.
TEST(SetFeatures, ACountedPartOfAContainerIsRankedWithinTheContainer) {
  Schema s = test::container_schema();
  for (auto& d : s.domains)
    if (d.name == "number") d.words["2"] = {"two"};
  SetProbe t(s, test::cone_row_world());
  t.phrase("(NP (NP (DT the) (CD two) (JJS nearest) (NNS cones)) (PP (IN in) (NP (DT the) (NN row))))",
           {{"container(group,c0+c3)", "object(c0)", "object(c3)"}, {"container(row,c0+c1+c2)"}});
  // Nearest the robot (at the origin) in the row: c1 (4 m), then c0 and c2 (4.5 m; c0 first in world order).
  EXPECT_TRUE(t.has("object(c1)", "object.0:set_rank_named"));
  EXPECT_TRUE(t.has("object(c0)", "object.0:set_rank_named")) << "ranked in the row (the larger set), second";
  EXPECT_TRUE(t.has("object(c2)", "object.0:set_rank_other"));
  EXPECT_TRUE(t.has("object(c3)", "object.0:set_rank_other")) << "the first two of a pair are no choice";
  EXPECT_TRUE(t.has("container(group,c0+c1)", "container.1:within_child_set"));
  EXPECT_TRUE(t.has("container(group,c0+c1)", "container.1:extreme_named"));
  EXPECT_TRUE(t.has("container(group,c1+c2)", "container.1:extreme_other"));
  EXPECT_TRUE(t.has("container(group,c1+c3)", "container.1:extreme_other")) << "the row's nearest with the pair's second";
}
