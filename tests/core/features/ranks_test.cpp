// Tests of core/features/ranks.h: ranks and superlatives
#include "core/features/ranks.h"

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

// Scale-free superlatives and ranks (issue 13): the same features whether a type has two members or ten.
TEST(RankFeatures, SuperlativesNameTheExtremeWhateverTheNumberOfPeers) {
  Schema s = test::navigation_schema();
  World w = test::fig2_world();
  // Eight more kitchens in a row beyond r2: ten in all, the farthest at x = 52.
  for (int k = 0; k < 8; ++k)
    w.entities.insert(w.entities.end() - 1, test::rect_region("k" + std::to_string(k), "kitchen", 24 + 4 * k, 0, 26 + 4 * k, 2));
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  FeatureProbe feats_of{sp, cs, lang, ground, {}, {}};
  const char* nearest = "(NP (DT the) (JJS nearest) (NN kitchen))";
  const char* furthest = "(NP (DT the) (JJS furthest) (NN kitchen))";
  const char* closest = "(NP (DT the) (JJS closest) (NN kitchen))";
  // r3 (at 2, 6) is the nearest kitchen to the robot at (1, 1); k7 the farthest; k3 lies between.
  EXPECT_TRUE(feats_of(nearest, "region(r3)").count("region.0:superlative_named"));
  EXPECT_TRUE(feats_of(closest, "region(r3)").count("region.0:superlative_named"));  // a paraphrase, the same feature
  EXPECT_TRUE(feats_of(nearest, "region(k3)").count("region.0:superlative_other"));
  EXPECT_TRUE(feats_of(nearest, "region(k7)").count("region.0:superlative_other"));
  EXPECT_TRUE(feats_of(furthest, "region(k7)").count("region.0:superlative_named"));
  EXPECT_TRUE(feats_of(furthest, "region(k3)").count("region.0:superlative_other"));
  EXPECT_TRUE(feats_of(furthest, "region(r3)").count("region.0:superlative_other"));
  // No superlative: neither; a type with one member (the office): neither.
  auto plain = feats_of("(NP (DT the) (NN kitchen))", "region(k3)");
  EXPECT_FALSE(plain.count("region.0:superlative_named") || plain.count("region.0:superlative_other"));
  auto office = feats_of("(NP (DT the) (JJS nearest) (NN office))", "region(r4)");
  EXPECT_FALSE(office.count("region.0:superlative_named") || office.count("region.0:superlative_other"));
  // Ranks: "=other" for every member but the first; no "near=2" in a pair (the second nearest of two is the farthest).
  auto mid = feats_of("(NP (DT the) (NN kitchen))", "region(k3)");
  EXPECT_TRUE(mid.count("region.region:rank_near=other"));
  EXPECT_TRUE(mid.count("region.region:rank_far=other"));
  EXPECT_FALSE(mid.count("region.region:rank_near=1"));
  // In a superlative phrase the ranks are off: the superlative feature alone judges it, so that what
  // "the furthest" taught is what "the second nearest" uses.
  for (const auto& f : feats_of(nearest, "region(k3)")) EXPECT_EQ(f.find(":rank_"), std::string::npos) << f;
  // An ordinal with a superlative names the n-th: the second nearest kitchen, computed here from the geometry.
  std::vector<std::pair<double, std::string>> by_distance;
  const Entity* robot = w.robot();
  ASSERT_NE(robot, nullptr);
  for (const auto& e : w.entities)
    if (e.type == "kitchen") by_distance.emplace_back(std::hypot(e.centre().x - robot->position.x, e.centre().y - robot->position.y), e.id);
  std::sort(by_distance.begin(), by_distance.end());
  ASSERT_EQ(by_distance.size(), 10u);
  const char* second = "(NP (DT the) (JJ second) (JJS nearest) (NN kitchen))";
  const std::string second_id = "region(" + by_distance[1].second + ")", first_id = "region(" + by_distance[0].second + ")";
  EXPECT_TRUE(feats_of(second, second_id.c_str()).count("region.0:superlative_named"));
  EXPECT_TRUE(feats_of(second, first_id.c_str()).count("region.0:superlative_other"));
  const std::string third_far = "region(" + by_distance[7].second + ")";  // the third farthest of ten
  EXPECT_TRUE(feats_of("(NP (DT the) (JJ third) (JJS farthest) (NN kitchen))", third_far.c_str()).count("region.0:superlative_named"));
  // An ordinal alone counts from the robot ("the second kitchen" is the second nearest), but only in a
  // noun phrase: "first go to the kitchen" says nothing of which kitchen.
  EXPECT_TRUE(feats_of("(NP (DT the) (JJ second) (NN kitchen))", second_id.c_str()).count("region.0:superlative_named"));
  auto first_go = feats_of("(VP (RB first) (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))", first_id.c_str());
  EXPECT_FALSE(first_go.count("region.0:superlative_named") || first_go.count("region.0:superlative_other"));
  EXPECT_TRUE(feats_of("(NP (DT the) (JJ last) (NN kitchen))", ("region(" + by_distance[9].second + ")").c_str()).count("region.0:superlative_named"));
  EXPECT_TRUE(feats_of("(NP (DT the) (JJ far) (NN kitchen))", ("region(" + by_distance[9].second + ")").c_str()).count("region.0:superlative_named"));
    EXPECT_EQ(ordinal_of("2nd"), 2);
  EXPECT_EQ(ordinal_of("tenth"), 10);
  EXPECT_EQ(ordinal_of("kitchen"), 0);
  auto far_stairs = feats_of("(NP (DT the) (NN stairs))", "region(r7)");  // two stairs: r7 is the farther
  EXPECT_TRUE(far_stairs.count("region.region:rank_far=1"));
  EXPECT_TRUE(far_stairs.count("region.region:rank_near=other"));
  EXPECT_FALSE(far_stairs.count("region.region:rank_near=2"));
}

// Ties: with two kitchens equally far from the robot, one is the nearest and the other the farthest.
TEST(RankFeatures, TiedExtremesGoToDifferentEntities) {
  Schema s = test::navigation_schema();
  World w;
  w.entities = {test::rect_region("a", "kitchen", 4, -1, 6, 1), test::rect_region("b", "kitchen", -6, -1, -4, 1)};
  Entity robot;
  robot.id = "robot";
  robot.type = "robot";
  robot.position = {0, 0, 0};
  w.entities.push_back(robot);
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab g;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(g));
  EXPECT_EQ(cs.extreme_axes(0) & 3u, 1u);  // a: the nearest only
  EXPECT_EQ(cs.extreme_axes(1) & 3u, 2u);  // b: the farthest only
}

// With no row named: "the two leftmost cones" is any of the first two on the axis among the cones, and
// "the two middle cones" the central pair of them along their own line.
TEST(RankFeatures, ACountWithASuperlativeAndTheMiddleAmongTheirType) {
  Schema s = test::container_schema();
  for (auto& d : s.domains)
    if (d.name == "spatial_relation") d.words = {{"center", {"middle"}}};
    else if (d.name == "number") d.words["2"] = {"two"};
  World w = test::cone_row_world();
  for (auto& e : w.entities)
    if (e.id == "c3") e.position = {4, 4, 0};  // four cones in a line across the robot's view: c0 .. c3 to its left
  SetProbe t(s, w);
  t.phrase("(NP (DT the) (CD two) (JJS leftmost) (NNS cones))", {});
  EXPECT_TRUE(t.has("object(c3)", "object.0:superlative_named"));
  EXPECT_TRUE(t.has("object(c2)", "object.0:superlative_named"));
  EXPECT_TRUE(t.has("object(c1)", "object.0:superlative_other"));
  t.phrase("(NP (DT the) (JJS leftmost) (NN cone))", {});
  EXPECT_TRUE(t.has("object(c3)", "object.0:superlative_named"));
  EXPECT_TRUE(t.has("object(c2)", "object.0:superlative_other"));
  // Entities are numbered in world order: c0 .. c3 are 0 .. 3.
  EXPECT_FALSE(t.cs.central(0));
  EXPECT_TRUE(t.cs.central(1));
  EXPECT_TRUE(t.cs.central(2));
  EXPECT_FALSE(t.cs.central(3));
  t.phrase("(NP (DT the) (CD two) (JJ middle) (NNS cones))", {});
  EXPECT_TRUE(t.has("container(group,c1+c2)", "container.1:extreme_named"));
  EXPECT_TRUE(t.has("container(group,c0+c1)", "container.1:extreme_other"));
  EXPECT_TRUE(t.has("container(group,c2+c3)", "container.1:extreme_other"));
  // A child's set of another type (barrels) leaves the cones judged among their type.
  t.phrase("(NP (NP (DT the) (CD two) (JJ middle) (NNS cones)) (PP (IN by) (NP (DT the) (NNS barrels))))",
           {{"spatial_relation(center)"}, {"container(group,b0+b1)"}});
  EXPECT_TRUE(t.has("container(group,c1+c2)", "container.1:extreme_named"));
  EXPECT_TRUE(t.has("container(group,c0+c1)", "container.1:extreme_other"));
}

// The children name a distance and a side: the side decides ("the second farthest block to the left in
// the row" is the second leftmost of the row, as H2SL's manipulation corpus annotates it).
TEST(RankFeatures, ASideNamedByAChildWinsOverADistance) {
  Schema s = test::container_schema();
  s.domains[0].values.push_back("far");
  SetProbe t(s, test::cone_row_world());
  t.phrase("(NP (NP (DT the) (JJ second) (JJS farthest) (NN cone)) (PP (TO to) (NP (DT the) (NN left))) (PP (IN in) (NP (DT the) (NN row))))",
           {{"index(2)", "spatial_relation(far)"}, {"spatial_relation(left)"}, {"container(row,c0+c1+c2)"}});
  // Facing +x, left is +y: c2 the leftmost of the row, c1 the second; the second farthest would be c0 or c2.
  EXPECT_TRUE(t.has("object(c1)", "object.0:set_rank_named"));
  EXPECT_TRUE(t.has("object(c0)", "object.0:set_rank_other"));
  EXPECT_TRUE(t.has("object(c2)", "object.0:set_rank_other"));
}

// "The fourth block": an index value against the phrase's own ordinal, whatever the number, so a rank seen
// rarely in training is named as the common ones are; and with a child naming a rank the items' static
// ranks are off (set_rank judges them), as they are in a superlative phrase.
TEST(RankFeatures, AnOrdinalNamesItsIndexAndAChildsRankSwitchesTheStaticRanksOff) {
  Schema s = test::container_schema();
  s.domains[1].values = {"1", "2", "3", "4"};
  SetProbe t(s, test::cone_row_world());
  t.phrase("(NP (DT the) (JJ fourth) (NN cone))", {});
  EXPECT_TRUE(t.has("index(4)", "index.0:ordinal_named"));
  EXPECT_TRUE(t.has("index(2)", "index.0:ordinal_other"));
  t.phrase("(NP (DT the) (NN cone))", {});
  EXPECT_FALSE(t.has("index(4)", "index.0:ordinal_named") || t.has("index(4)", "index.0:ordinal_other")) << "no ordinal said";
  const std::string near_rank = "object.object:rank_near=1";  // c1 is the cone nearest the robot
  t.phrase("(NP (NP (DT the) (NN cone)) (PP (IN in) (NP (DT the) (NN row))))", {{"index(1)"}, {"container(row,c0+c1+c2)"}});
  EXPECT_FALSE(ranks_dropped(t.ws)) << "index 1 on no axis: H2SL's plain 'the cone'";
  EXPECT_TRUE(t.has("object(c1)", near_rank));
  t.phrase("(NP (NP (DT the) (JJ second) (NN cone)) (PP (IN in) (NP (DT the) (NN row))))", {{"index(2)"}, {"container(row,c0+c1+c2)"}});
  EXPECT_TRUE(ranks_dropped(t.ws));
  EXPECT_FALSE(t.has("object(c1)", near_rank));
}

// A PP led by a superlative says the head's superlative: H2SL parses "the two blocks nearest the robot"
// with "nearest" as the PP's preposition (manipulation example_0022, "the two blocks nearest the robot in the
// vertical column of four blocks": the column's two nearest, which no rank feature saw before).
TEST(RankFeatures, APrepositionalPhraseLedByASuperlativeIsTheHeadsSuperlative) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  Vocab lang;
  PhraseFeatures pf = phrase_features(parse_ptb("(NP (NP (DT the) (NNS barrels)) (PP (IN nearest) (NP (DT the) (NN robot))))"), growing(lang), t.cs);
  EXPECT_EQ(pf.ranks.head_axes, 1u);
  EXPECT_EQ(pf.ranks.reference_words, 1u);
  PhraseFeatures near = phrase_features(parse_ptb("(NP (NP (DT the) (NNS barrels)) (PP (IN near) (NP (DT the) (NN robot))))"), growing(lang), t.cs);
  EXPECT_EQ(near.ranks.head_axes, 0u) << "'near' is a relation, not a superlative";
  PhraseFeatures inside = phrase_features(parse_ptb("(NP (NP (DT the) (NNS barrels)) (PP (IN by) (NP (DT the) (JJS nearest) (NN cone))))"), growing(lang), t.cs);
  EXPECT_EQ(inside.ranks.head_axes, 0u) << "a superlative inside the PP's noun phrase is that phrase's";
}

// The head's superlative beside a set a child chose ranks within the set: "the two blocks nearest the robot
// in the vertical column of four blocks" (manipulation example_0022, 0023) took the column's farthest block
// too, its static "farthest of all" weighing more than its rank in the column; with no child's set ("the
// cone nearest the robot") the static ranks are what names it.
TEST(RankFeatures, TheHeadsSuperlativeBesideAChildsSetSwitchesTheStaticRanksOff) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  const std::string near_rank = "object.object:rank_near=1";  // c1 is the cone nearest the robot
  const char* alone = "(NP (NP (DT the) (NN cone)) (PP (IN nearest) (NP (DT the) (NN robot))))";
  t.phrase(alone, {{"index(1)"}, {"object(robot)"}});
  EXPECT_FALSE(ranks_dropped(t.ws)) << "no child chose a set";
  EXPECT_TRUE(t.has("object(c1)", near_rank));
  t.phrase((std::string("(NP ") + alone + " (PP (IN in) (NP (DT the) (NN row))))").c_str(), {{"object(c1)"}, {"container(row,c0+c1+c2)"}});
  EXPECT_TRUE(ranks_dropped(t.ws));
  EXPECT_FALSE(t.has("object(c1)", near_rank));
  EXPECT_TRUE(t.has("object(c1)", "object.0:set_rank_named")) << "the row's nearest, judged in the row";
  t.phrase("(NP (NP (DT the) (NN cone)) (PP (IN in) (NP (DT the) (NN row))))", {{"index(1)"}, {"container(row,c0+c1+c2)"}});
  EXPECT_FALSE(ranks_dropped(t.ws)) << "no superlative said";
}

// The robot is no reference: "the farthest barrel from the robot" is the robot's own superlative (H2SL
// navigation-objects-in-groups example_0050, "the red barrel farthest away from the robot", was lost when
// the robot's ranks were turned off for a reference that was the robot itself).
TEST(RankFeatures, TheRobotAsTheReferenceIsTheRobotsOwnSuperlative) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  ASSERT_GE(t.id("object(robot)"), 0);
  t.phrase("(NP (DT the) (JJS farthest) (NN barrel) (PP (IN from) (NP (DT the) (NN robot))))", {{"object(robot)"}});
  // b1 (-3, -5) is farther from the robot at the origin than b0 (-3, -3).
  EXPECT_TRUE(t.has("object(b1)", "object.0:superlative_named"));
  EXPECT_TRUE(t.has("object(b0)", "object.0:superlative_other"));
  EXPECT_FALSE(t.has("object(b1)", "object.0:ref_superlative_named") || t.has("object(b0)", "object.0:ref_superlative_other"));
  EXPECT_TRUE(t.ws.ranks.reference_entities.empty());
}

// A superlative measured from a reference (issue 28): "the stairs closest to the office" is the nearest
// stairs to the office, not to the robot; the ranks from the robot are off in such a phrase.
TEST(RankFeatures, ASuperlativeWithAReferenceIsMeasuredFromIt) {
  Schema s = test::navigation_schema();
  s.domains.push_back({"number", {"2", "3"}, EntityClass::Object, "", {{"2", {"two"}}}});  // for the count below
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  // The geometry, independently: distances from the office r4 and from the robot to the two stairs.
  auto centre = [&](const char* id) {
    for (const auto& e : w.entities)
      if (e.id == id) return e.centre();
    ADD_FAILURE() << id;
    return Vec2{0, 0};
  };
  auto dist = [](Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); };
  const Vec2 office = centre("r4"), robot{w.robot()->position.x, w.robot()->position.y};
  const bool r7_nearer_office = dist(centre("r7"), office) < dist(centre("r6"), office);
  const bool r6_nearer_robot = dist(centre("r6"), robot) < dist(centre("r7"), robot);
  ASSERT_TRUE(r7_nearer_office && r6_nearer_robot);  // the world makes the two readings differ
  FactorModel m;
  Workspace ws;
  auto feats = [&](const char* ptb, const std::vector<int>& a, const std::vector<int>& b, const char* constituent) {
    Phrase p = parse_ptb(ptb);
    PhraseFeatures pf = phrase_features(p, growing(lang), cs);
    begin_phrase(m, cs, pf, ws);
    begin_context(cs, {&a, &b}, ws);
    item_features(cs, sp.find(parse_constituent(constituent)), ws);
    std::set<std::string> out;
    for (int g : ws.feats) out.insert(ground[g]);
    return out;
  };
  const std::vector<int> stairs = {sp.find(parse_constituent("region(r6)")), sp.find(parse_constituent("region(r7)"))};
  const std::vector<int> near_office = {sp.find(parse_constituent("spatial_relation(near,r4)"))};
  const char* closest = "(NP (NP (DT the) (NNS stairs)) (ADJP (JJS closest) (PP (TO to) (NP (DT the) (NN office)))))";
  auto r7 = feats(closest, stairs, near_office, "region(r7)");
  auto r6 = feats(closest, stairs, near_office, "region(r6)");
  EXPECT_TRUE(r7.count("region.0:ref_superlative_named"));
  EXPECT_TRUE(r6.count("region.0:ref_superlative_other"));
  for (const auto& f : r6) EXPECT_EQ(f.find(":rank_"), std::string::npos) << f;  // no robot ranks
  // The near relation is the superlative's measure, not a filter: no in_child_relation for it (both stairs
  // may be near the office; one is the closest).
  EXPECT_FALSE(r7.count("region.0:in_child_relation") || r6.count("region.0:in_child_relation"));
  // Said before the noun, the superlative's complement PP ("to the office", grounding to the office
  // itself) is the reference, and the shared superlative feature is measured from it too.
  const std::vector<int> the_office = {sp.find(parse_constituent("region(r4)"))};
  const char* before = "(NP (DT the) (JJS nearest) (NNS stairs) (PP (TO to) (NP (DT the) (NN office))))";
  auto b7 = feats(before, the_office, {}, "region(r7)");
  auto b6 = feats(before, the_office, {}, "region(r6)");
  EXPECT_TRUE(b7.count("region.0:ref_superlative_named") && b7.count("region.0:superlative_named"));
  EXPECT_TRUE(b6.count("region.0:ref_superlative_other") && b6.count("region.0:superlative_other"));
  auto not_complement = feats("(NP (DT the) (JJS nearest) (NNS stairs) (PP (IN near) (NP (DT the) (NN office))))", the_office, {}, "region(r6)");
  EXPECT_TRUE(not_complement.count("region.0:superlative_named")) << "'near the office' is no complement: the robot's nearest (r6)";
  EXPECT_FALSE(not_complement.count("region.0:ref_superlative_named") || not_complement.count("region.0:ref_superlative_other"));
  // "Farthest from": the other end of the same order; in a relative clause too.
  const char* farthest = "(NP (NP (DT the) (NNS stairs)) (SBAR (WHNP (WDT that)) (S (VP (VBP are) (ADJP (JJS farthest) (PP (IN from) (NP (DT the) (NN office))))))))";
  EXPECT_TRUE(feats(farthest, stairs, near_office, "region(r6)").count("region.0:ref_superlative_named"));
  EXPECT_TRUE(feats(farthest, stairs, near_office, "region(r7)").count("region.0:ref_superlative_other"));
  // A superlative inside a PP is not the phrase's ("to the nearest office"), and without a child's
  // relation there is no reference: neither feature.
  auto plain = feats("(NP (NP (DT the) (NNS stairs)) (PP (IN near) (NP (DT the) (JJS nearest) (NN office))))", stairs, near_office, "region(r7)");
  EXPECT_FALSE(plain.count("region.0:ref_superlative_named") || plain.count("region.0:ref_superlative_other"));
  auto no_ref = feats(closest, stairs, {}, "region(r7)");
  EXPECT_FALSE(no_ref.count("region.0:ref_superlative_named") || no_ref.count("region.0:ref_superlative_other"));
  EXPECT_TRUE(std::any_of(no_ref.begin(), no_ref.end(), [](const std::string& f) { return f.find(":rank_") != std::string::npos; }))
      << "without a reference the robot's ranks stay";
  // A relation that is no distance ("the nearest stairs left of the office"): the superlative is the robot's.
  const std::vector<int> left_office = {sp.find(parse_constituent("spatial_relation(left,r4)"))};
  const char* nearest_left = "(NP (NP (DT the) (JJS nearest) (NNS stairs)) (PP (IN left) (PP (IN of) (NP (DT the) (NN office)))))";
  auto left = feats(nearest_left, stairs, left_office, "region(r7)");
  EXPECT_FALSE(left.count("region.0:ref_superlative_named") || left.count("region.0:ref_superlative_other"));
  // An ordinal and a count said with it: the second closest is r6; "the two stairs closest to" names both.
  const char* second = "(NP (NP (DT the) (JJ second) (JJS closest) (NNS stairs)) (PP (TO to) (NP (DT the) (NN office))))";
  EXPECT_TRUE(feats(second, stairs, near_office, "region(r6)").count("region.0:ref_superlative_named"));
  EXPECT_TRUE(feats(second, stairs, near_office, "region(r7)").count("region.0:ref_superlative_other"));
  const char* two = "(NP (NP (DT the) (CD two) (NNS stairs)) (ADJP (JJS closest) (PP (TO to) (NP (DT the) (NN office)))))";
  EXPECT_TRUE(feats(two, stairs, near_office, "region(r6)").count("region.0:ref_superlative_named"));
  EXPECT_TRUE(feats(two, stairs, near_office, "region(r7)").count("region.0:ref_superlative_named"));
  // The table itself: r7 is the nearest stairs to r4 and the farthest of the two; r4 (one office) has no peers.
  auto index = [&](const char* id) {
    for (size_t e = 0; e < w.entities.size(); ++e)
      if (w.entities[e].id == id) return static_cast<int>(e);
    ADD_FAILURE() << id;
    return 0;
  };
  const int r4i = index("r4"), r6i = index("r6"), r7i = index("r7");
  EXPECT_EQ(cs.reference_rank(r7i, r4i)[0], 1);
  EXPECT_EQ(cs.reference_rank(r6i, r4i)[0], 2);
  EXPECT_EQ(cs.reference_rank(r6i, r4i)[1], 1);
  EXPECT_EQ(cs.reference_rank(r4i, r7i)[0], 0);
}

// "The far end of the hall" names the back of the hall (the schema's "end"), not the farthest of anything:
// "far" before a noun that names a relation is no superlative; before a region type it still is.
TEST(RankFeatures, TheFarEndIsARelationNotASuperlative) {
  Schema s = test::navigation_schema();
  s.domains[0].words["back"] = {"behind", "beyond", "end"};  // as the shipped schema's
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  auto pf = [&](const char* ptb) { return phrase_features(parse_ptb(ptb), growing(lang), cs); };
  EXPECT_EQ(pf("(NP (DT the) (JJ far) (NN end))").ranks.superlative_axes, 0u);
  EXPECT_EQ(pf("(NP (DT the) (JJ far) (NN staircase))").ranks.superlative_axes, 2u);
  const PhraseFeatures end = pf("(NP (DT the) (NN end))");
  EXPECT_NE(std::find(end.words.word_values.begin(), end.words.word_values.end(), cs.value_id("back")), end.words.word_values.end());
}

// reference_rank from its table (small worlds) and counted on the fly (over kMaxReferenceRanked entities)
// agree with a brute-force order of the peers by distance.
TEST(RankFeatures, ReferenceRanksInSmallAndLargeWorlds) {
  Schema s = test::navigation_schema();
  for (int extra : {0, CompiledSpace::kMaxReferenceRanked}) {
    World w = test::fig2_world();
    const char* types[] = {"kitchen", "office", "stairs"};
    for (int k = 0; k < extra; ++k)  // a scatter of regions, some at equal distances (a grid)
      w.entities.insert(w.entities.end() - 1, test::rect_region("x" + std::to_string(k), types[k % 3], 30 + 3 * (k % 20), 3 * (k / 20), 31 + 3 * (k % 20), 1 + 3 * (k / 20)));
    SymbolSpace sp = SymbolSpace::build(s, w);
    Vocab ground;
    CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
    const int n = static_cast<int>(w.entities.size());
    for (int a = 0; a < n; a += (extra ? 37 : 1))
      for (int b = 0; b < n; b += (extra ? 41 : 1)) {
        std::vector<std::pair<double, int>> peers;
        const Entity& ea = w.entities[static_cast<size_t>(a)];
        for (int x = 0; x < n; ++x) {
          const Entity& ex = w.entities[static_cast<size_t>(x)];
          if (x != b && ex.cls == ea.cls && ex.type == ea.type && ea.type != "robot")
            peers.emplace_back(std::hypot(ex.centre().x - w.entities[static_cast<size_t>(b)].centre().x, ex.centre().y - w.entities[static_cast<size_t>(b)].centre().y), x);
        }
        std::sort(peers.begin(), peers.end());
        std::array<uint8_t, 2> want{0, 0};
        const auto at = std::find_if(peers.begin(), peers.end(), [&](const auto& p) { return p.second == a; });
        if (peers.size() >= 2 && at != peers.end() && a != b) {
          const size_t r = static_cast<size_t>(at - peers.begin());
          want = {static_cast<uint8_t>(std::min<size_t>(r + 1, 255)), static_cast<uint8_t>(std::min<size_t>(peers.size() - r, 255))};
        }
        ASSERT_EQ(cs.reference_rank(a, b), want) << "extra " << extra << ": " << ea.id << " from " << w.entities[static_cast<size_t>(b)].id;
      }
  }
}
