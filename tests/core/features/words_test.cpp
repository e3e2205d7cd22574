// Tests of core/features/words.h: word identity
#include "core/features/words.h"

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

// "The hall closet" is a closet: a noun before another noun of the same domain modifies it (compounds are
// headed on the right); of different domains ("the cone row": a row of cones) both count.
TEST(WordFeatures, ACompoundNounNamesItsHead) {
  Schema s = test::navigation_schema();
  s.domains.push_back({"region_type", {"kitchen", "hallway", "lobby", "office", "stairs", "closet"}, EntityClass::Region, "type",
                       {{"hallway", {"hall"}}}});
  World w = test::fig2_world();
  w.entities.insert(w.entities.end() - 1, test::rect_region("c1", "closet", 4, 3, 6, 4));
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  auto has = [&](const std::vector<int>& values, const char* v) { return std::find(values.begin(), values.end(), cs.value_id(v)) != values.end(); };
  const PhraseFeatures compound = phrase_features(parse_ptb("(NP (DT the) (NN hall) (NN closet))"), growing(lang), cs);
  EXPECT_TRUE(has(compound.words.word_values, "closet"));
  EXPECT_FALSE(has(compound.words.word_values, "hallway"));
  EXPECT_FALSE(has(compound.words.yield_values, "hallway"));
  const PhraseFeatures above = phrase_features(parse_ptb("(PP (TO to) (NP (DT the) (NN hall) (NN closet)))"), growing(lang), cs);
  EXPECT_TRUE(has(above.words.yield_values, "closet"));
  EXPECT_FALSE(has(above.words.yield_values, "hallway")) << "nor over the subtree";
  const PhraseFeatures apart = phrase_features(parse_ptb("(NP (NP (DT the) (NN closet)) (PP (IN by) (NP (DT the) (NN hall))))"), growing(lang), cs);
  EXPECT_TRUE(has(apart.words.yield_values, "hallway")) << "two NPs: no compound";
  // The words said with the head (head_is) read compounds within their own phrase: "the hall closet (near
  // the lobby)" says a closet with its head, and no hall; "(the closet) (hall)", two phrases, no compound.
  const PhraseFeatures head = phrase_features(parse_ptb("(NP (NP (DT the) (NN hall) (NN closet)) (PP (IN near) (NP (DT the) (NN lobby))))"), growing(lang), cs);
  EXPECT_TRUE(has(head.words.head_values, "closet"));
  EXPECT_FALSE(has(head.words.head_values, "hallway"));
  EXPECT_FALSE(has(head.words.head_values, "lobby")) << "said inside the PP";
  const PhraseFeatures two = phrase_features(parse_ptb("(NP (NP (DT the) (NN closet)) (NP (NN hall)))"), growing(lang), cs);
  EXPECT_TRUE(has(two.words.head_values, "closet"));
  EXPECT_TRUE(has(two.words.head_values, "hallway")) << "nouns of two phrases are no compound";
  // Different domains: both named.
  Schema c = test::container_schema();
  c.domains.push_back({"object_type", {"cone", "barrel"}, EntityClass::Object, "type", {}});
  World cones = test::cone_row_world();
  SymbolSpace csp = SymbolSpace::build(c, cones);
  Vocab g2;
  CompiledSpace ccs = CompiledSpace::symbols(c, cones, csp, growing(g2));
  const PhraseFeatures row = phrase_features(parse_ptb("(NP (DT the) (NN cone) (NN row))"), growing(lang), ccs);
  EXPECT_NE(std::find(row.words.word_values.begin(), row.words.word_values.end(), ccs.value_id("cone")), row.words.word_values.end());
  EXPECT_NE(std::find(row.words.word_values.begin(), row.words.word_values.end(), ccs.value_id("row")), row.words.word_values.end());
}

// The phrase's own words and its subtree's name an entity's type: word_is (per kind and whatever the kind)
// for the phrase that says it, yield_is for every phrase above it too; an entity of another type neither.
TEST(WordFeatures, OwnWordsAndTheSubtreesNameAnEntitysType) {
  Schema s = test::navigation_schema();
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  FeatureProbe feats_of{sp, cs, lang, ground};
  const auto np = feats_of("(NP (DT the) (NN kitchen))", "region(r2)");  // r2 is a kitchen
  EXPECT_TRUE(np.count("region.0:word_is"));
  EXPECT_TRUE(np.count("any.entity:word_is"));
  EXPECT_TRUE(np.count("region.0:yield_is"));
  const auto vp = feats_of("(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))", "region(r2)");
  EXPECT_FALSE(vp.count("region.0:word_is")) << "the verb phrase's own words say no kitchen";
  EXPECT_FALSE(vp.count("any.entity:word_is"));
  EXPECT_TRUE(vp.count("region.0:yield_is")) << "its subtree does";
  const auto hall = feats_of("(NP (DT the) (NN kitchen))", "region(r5)");  // r5 is the hallway
  EXPECT_FALSE(hall.count("region.0:word_is"));
  EXPECT_FALSE(hall.count("region.0:yield_is"));
  EXPECT_TRUE(hall.count("region.region.type=hallway")) << "its type, static";
}

// The words said with the head, outside its PPs, name what the phrase is about: "the row of three cones"
// is the row (its head names the container's type), "the cone in the row" is a cone, though its subtree
// names the row too (issue 25, fifth round, for "the group of four blocks on the right" and "all the
// blocks in front", whose containers H2SL's annotators give at the root; held out they are still lost).
TEST(WordFeatures, TheWordsSaidWithTheHeadNameTheContainersType) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  t.phrase("(NP (NP (DT the) (NN row)) (PP (IN of) (NP (CD three) (NNS cones))))", {{}, {"number(3)"}});
  EXPECT_TRUE(t.has("container(row,c0+c1+c2)", "container.0:head_is"));
  EXPECT_FALSE(t.has("container(group,c0+c1+c2)", "container.0:head_is")) << "the head names a row, not a group";
  t.phrase("(NP (NP (DT the) (NN cone)) (PP (IN in) (NP (DT the) (NN row))))", {{}, {"container(row,c0+c1+c2)"}});
  EXPECT_FALSE(t.has("container(row,c0+c1+c2)", "container.0:head_is")) << "the row is said inside the PP";
  EXPECT_TRUE(t.has("container(row,c0+c1+c2)", "container.0:yield_is"));
  EXPECT_TRUE(t.has("object(c1)", "object.0:head_is")) << "the head names the cones";
  EXPECT_TRUE(t.has("container(row,c0+c1+c2)", "container.1:head_is")) << "its members' type, cone, the head names";
  EXPECT_FALSE(t.has("object(b0)", "object.0:head_is")) << "a barrel is not a cone";
}
