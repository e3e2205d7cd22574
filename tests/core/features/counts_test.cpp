// Tests of core/features/counts.h: counts
#include "core/features/counts.h"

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

// A count inside a PP sizes the set the PP names, not the selection: "the leftmost cone from the row of
// three cones" is one cone, whereas "the three leftmost cones" takes three.
TEST(CountFeatures, ACountInsideAPrepositionalPhraseDoesNotWidenTheRank) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  const std::vector<std::vector<const char*>> children = {{"spatial_relation(left)", "index(1)"}, {"container(row,c0+c1+c2)"}};
  t.phrase("(NP (NP (DT the) (JJS leftmost) (NN cone)) (PP (IN from) (NP (NP (DT the) (NN row)) (PP (IN of) (NP (CD three) (NNS cones))))))",
           children);
  EXPECT_TRUE(t.has("object(c2)", "object.0:set_rank_named"));
  EXPECT_TRUE(t.has("object(c1)", "object.0:set_rank_other")) << "three counts the row's cones, not the ones chosen";
  EXPECT_TRUE(t.has("object(c0)", "object.0:set_rank_other"));
  // The same count in the head noun phrase does choose that many.
  t.phrase("(NP (NP (DT the) (CD three) (JJS leftmost) (NNS cones)) (PP (IN in) (NP (DT the) (NN row))))", children);
  EXPECT_TRUE(t.has("object(c0)", "object.0:set_rank_named"));
  EXPECT_TRUE(t.has("object(c1)", "object.0:set_rank_named"));
}

// "The column of four red blocks" with only an abstract container below (a count and a container type):
// the objects of the closed line of that many, in the direction named, are the members meant.
TEST(CountFeatures, AMemberOfAClosedLineOfTheCountAndDirectionTheChildrenName) {
  Schema s = test::container_schema();
  for (auto& d : s.domains)
    if (d.name == "container_type") d.values.push_back("column");
  s.kinds.push_back({"container_type", "", {ArgSpec{"container_type", ArgSpec::Type::Enum, EntityClass::Object, "container_type"}},
                     {{"container_type", 0, ""}}, false});
  SetProbe t(s, test::cone_row_world());  // c0 c1 c2 a row across the robot's view, c3 far off
  t.phrase("(NP (NP (DT the) (NN row)) (PP (IN of) (NP (CD three) (NNS cones))))", {{"container_type(row)"}, {"number(3)"}});
  EXPECT_TRUE(t.has("object(c1)", "object.0:counted_member_named"));
  EXPECT_TRUE(t.has("object(c3)", "object.0:counted_member_other"));
  t.phrase("(NP (NP (DT the) (NN column)) (PP (IN of) (NP (CD three) (NNS cones))))", {{"container_type(column)"}, {"number(3)"}});
  EXPECT_TRUE(t.has("object(c1)", "object.0:counted_member_other")) << "the three run across the robot's view: a row, not a column";
  t.phrase("(NP (CD three) (NNS cones))", {{"number(3)"}});
  EXPECT_TRUE(t.has("object(c0)", "object.0:counted_member_named")) << "no type named: a closed group of three";
  t.phrase("(NP (CD two) (NNS cones))", {{"number(2)"}});
  EXPECT_TRUE(t.has("object(c0)", "object.0:counted_member_other")) << "no two cones stand apart from the others";
  t.phrase("(NP (CD four) (NNS cones))", {{"number(4)"}});
  EXPECT_TRUE(t.has("object(c3)", "object.0:counted_member_named")) << "all four cones are a group of four";
  t.phrase("(NP (DT the) (NNS cones))", {{"index(1)"}});
  EXPECT_FALSE(t.has("object(c0)", "object.0:counted_member_named") || t.has("object(c0)", "object.0:counted_member_other"))
      << "no count named: the feature is off";
}

// The count said with the head, outside the PPs ("the 2 leftmost cones in the row of 3 cones": 2, the 3
// sizes the row), never an ordinal; a singular head noun naming an entity type with no count names one
// entity, which a plural, a count or a container noun does not.
TEST(CountFeatures, TheHeadsCountAndASingularHeadAreReadOutsideThePrepositionalPhrases) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  auto counts = [&](const char* ptb) { return phrase_features(parse_ptb(ptb), growing(t.lang), t.cs).counts; };
  EXPECT_EQ(counts("(NP (NP (DT the) (CD 2) (JJS leftmost) (NNS cones)) (PP (IN in) (NP (NP (DT the) (NN row)) (PP (IN of) (NP (CD 3) (NNS cones))))))")
                .head_count,
            2);
  EXPECT_EQ(counts("(NP (NP (DT the) (JJS leftmost) (NN cone)) (PP (IN in) (NP (NP (DT the) (NN row)) (PP (IN of) (NP (CD three) (NNS cones))))))")
                .head_count,
            0) << "three is inside a PP";
  EXPECT_EQ(counts("(NP (DT the) (JJ second) (NN cone))").head_count, 0) << "an ordinal is no count";
  EXPECT_TRUE(counts("(NP (DT the) (JJS leftmost) (NN cone))").head_singular);
  EXPECT_FALSE(counts("(NP (DT the) (CD 2) (JJS leftmost) (NNS cones))").head_singular);
  EXPECT_FALSE(counts("(NP (DT the) (JJS leftmost) (NNS cones))").head_singular) << "a plural";
  EXPECT_FALSE(counts("(NP (DT the) (NN row))").head_singular) << "a container noun names no entity type";
}
