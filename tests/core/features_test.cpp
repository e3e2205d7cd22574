#include "core/features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "../test_util.h"
#include "core/model.h"

using namespace hdcg;

TEST(Features, TemplatesAreDeclaredOnceWithHelp) {
  for (const auto* list : {&language_templates(), &grounding_templates()})
    for (const auto& t : *list) {
      EXPECT_GT(std::string(t.help).size(), 10u) << t.name;
    }
}

TEST(Features, GeometryFromTheRobotsViewpoint) {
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

TEST(Features, ContextFeaturesFollowTheChildren) {
  Schema s = test::navigation_schema();
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  Phrase p = parse_ptb("(NP (NP (DT the) (NN kitchen)) (PP (IN down) (NP (DT the) (NN hall))))");
  PhraseFeatures pf = phrase_features(p, growing(lang), cs);
  FactorModel m;
  Workspace ws;
  begin_phrase(m, cs, pf, ws);
  std::vector<int> kitchens = {sp.find(parse_constituent("region(r2)")), sp.find(parse_constituent("region(r3)"))};
  std::vector<int> back = {sp.find(parse_constituent("spatial_relation(back,r5)"))};
  begin_context(cs, {&kitchens, &back}, ws);
  auto has = [&](int item, const std::string& f) {
    item_features(cs, item, ws);
    int id = ground.find(f);
    return id >= 0 && std::find(ws.feats.begin(), ws.feats.end(), id) != ws.feats.end();
  };
  int r2 = kitchens[0], r3 = kitchens[1];
  EXPECT_TRUE(has(r2, "region:child_expressed"));
  EXPECT_TRUE(has(r2, "region.0:in_child_relation"));   // r2 is at the back of r5
  EXPECT_FALSE(has(r3, "region.0:in_child_relation"));  // r3 is not
  EXPECT_TRUE(has(r2, "region.0:yield_is"));            // "kitchen" names its type
  EXPECT_TRUE(has(r2, "region.region.type=kitchen"));
  EXPECT_FALSE(has(sp.find(parse_constituent("region(r1)")), "region:child_expressed"));
}

// The grounding feature names of `constituent` in the phrase `ptb`, with no children.
struct FeatureProbe {
  const SymbolSpace& sp;
  const CompiledSpace& cs;
  Vocab& lang;
  const Vocab& ground;
  FactorModel m;
  Workspace ws;
  std::set<std::string> operator()(const char* ptb, const char* constituent) {
    Phrase p = parse_ptb(ptb);
    PhraseFeatures pf = phrase_features(p, growing(lang), cs);
    begin_phrase(m, cs, pf, ws);
    begin_context(cs, {}, ws);
    item_features(cs, sp.find(parse_constituent(constituent)), ws);
    std::set<std::string> out;
    for (int g : ws.feats) out.insert(ground[g]);
    return out;
  }
};

// Scale-free superlatives and ranks (issue 13): the same features whether a type has two members or ten.
TEST(Features, SuperlativesNameTheExtremeWhateverTheNumberOfPeers) {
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

// Word classes (issue 13): the words of a domain's value stand as that value, so paraphrases share what
// is learnt of each; an argument whose domain the subtree names otherwise is told so (yield_other).
TEST(Features, WordsOfAClassStandAsTheirValue) {
  Schema s = test::navigation_schema();
  s.domains[0].words = {{"near", {"by", "beside"}}, {"back", {"behind"}}};
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  auto strings = [&](const char* ptb) { return language_feature_strings(parse_ptb(ptb), &cs); };
  auto by = strings("(PP (IN by) (NP (DT the) (NN kitchen)))");
  auto beside = strings("(PP (IN beside) (NP (DT the) (NN kitchen)))");
  EXPECT_EQ(by, beside);
  EXPECT_TRUE(std::count(by.begin(), by.end(), "names=near"));
  EXPECT_TRUE(std::count(by.begin(), by.end(), "names_pos=near/IN"));
  EXPECT_FALSE(std::count(by.begin(), by.end(), "word=by"));
  // "near" itself is of the class; a word of no class keeps its own features.
  auto near = strings("(PP (IN near) (NP (DT the) (NN kitchen)))");
  EXPECT_EQ(near, by);
  auto to = strings("(PP (TO to) (NP (DT the) (NN kitchen)))");
  EXPECT_TRUE(std::count(to.begin(), to.end(), "word=to"));
  // Without a space there are no classes (the word stands as itself).
  auto plain = language_feature_strings(parse_ptb("(PP (IN by) (NP (DT the) (NN kitchen)))"));
  EXPECT_TRUE(std::count(plain.begin(), plain.end(), "word=by"));

  FeatureProbe feats_of{sp, cs, lang, ground, {}, {}};
  const char* behind = "(PP (IN behind) (NP (DT the) (NN kitchen)))";
  auto named = feats_of(behind, "spatial_relation(back,r3)");
  EXPECT_TRUE(named.count("spatial_relation.0:word_is"));
  EXPECT_TRUE(named.count("any.value:word_is"));  // the same feature whatever the kind
  EXPECT_FALSE(named.count("spatial_relation.0:yield_other"));
  auto other = feats_of(behind, "spatial_relation(near,r3)");
  EXPECT_TRUE(other.count("spatial_relation.0:yield_other"));
  EXPECT_FALSE(other.count("any.value:word_is"));
  // The kitchen's type is named by an own word of the NP: any.entity:word_is.
  EXPECT_TRUE(feats_of("(NP (DT the) (NN kitchen))", "region(r3)").count("any.entity:word_is"));
  // No relation word in the subtree: no yield_other.
  EXPECT_FALSE(feats_of("(NP (DT the) (NN kitchen))", "spatial_relation(near,r3)").count("spatial_relation.0:yield_other"));
}

// Domain::wordnet: a noun WordNet relates to a value names it, as the value's own name does; a domain word
// always wins; a tie names every value at the least distance; only nouns.
TEST(Features, WordNetNounsNameTheValueTheyAreNearest) {
  Schema s;
  s.name = "objects";
  Domain types{"object_type", {"table", "chair", "couch"}, EntityClass::Object, "type", {}, true};
  types.words = {{"chair", {"stool"}}};  // a domain word wins over WordNet (where a stool is as near a couch)
  s.domains.push_back(types);
  s.domains.push_back({"spatial_relation", {"near", "back"}, EntityClass::Object, "", {{"back", {"behind"}}}});
  ArgSpec object{"object", ArgSpec::Type::Entity, EntityClass::Object, ""};
  s.kinds.push_back({"object", "", {object}, {{"object_type", 0, "type"}}, false});
  World w;
  for (const char* t : {"robot", "table", "chair"}) {
    Entity e;
    e.id = t, e.type = t;
    w.entities.push_back(e);
  }
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  auto names = [&](const char* word, const char* pos) {
    std::vector<std::string> out;
    for (int v : cs.values_of_word(word, pos)) out.push_back(cs.value(v));
    std::sort(out.begin(), out.end());
    return out;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(names("desk", "NN"), V{"table"});
  EXPECT_EQ(names("desks", "NNS"), V{"table"});  // by its Snowball stem
  EXPECT_EQ(names("seat", "NN"), (V{"chair", "couch"}));   // one step up from both
  EXPECT_EQ(names("ottoman", "NN"), (V{"chair", "couch"}));  // a sibling of both
  EXPECT_EQ(names("sofa", "NN"), V{"couch"});
  EXPECT_EQ(names("stool", "NN"), V{"chair"});  // the schema's word
  EXPECT_EQ(names("chair", "NN"), V{"chair"});  // the value itself, now a class
  EXPECT_TRUE(names("desk", "VB").empty());     // WordNet's nouns only for a noun
  EXPECT_TRUE(names("kitchen", "NN").empty());  // related to no value
  EXPECT_EQ(names("behind", "IN"), V{"back"});
  // Issue 27, item 15: stems take off inflections, not derivations.
  EXPECT_EQ(names("tables", "NNS"), V{"table"});
  EXPECT_EQ(names("chairs", "NNS"), V{"chair"});
  EXPECT_TRUE(names("nearly", "RB").empty()) << "'nearly' is not near (Snowball stems it to 'near')";
  EXPECT_EQ(names("near", "IN"), V{"near"});
  EXPECT_TRUE(names("tabled", "VBD").empty()) << "Snowball stems it to 'tabl'";

  auto strings = [&](const char* ptb) { return language_feature_strings(parse_ptb(ptb), &cs); };
  auto desk = strings("(NP (DT the) (NN desk))");
  EXPECT_EQ(desk, strings("(NP (DT the) (NN table))"));  // what is learnt of one is known of the other
  EXPECT_TRUE(std::count(desk.begin(), desk.end(), "names=table"));
  EXPECT_FALSE(std::count(desk.begin(), desk.end(), "word=desk"));
  // The grounding side: the phrase's own word names the object's type.
  Vocab lang;
  FeatureProbe feats_of{sp, cs, lang, ground, {}, {}};
  EXPECT_TRUE(feats_of("(NP (DT the) (NN desk))", "object(table)").count("any.entity:word_is"));
  EXPECT_FALSE(feats_of("(NP (DT the) (NN desk))", "object(chair)").count("any.entity:word_is"));

  // Nothing of it depends on the world: objects of unlisted types "desk" and "stool" in it change no
  // phrase's language features (a world type's own name still names it on the grounding side).
  {
    World more = w;
    for (const char* t : {"desk", "stool"}) {
      Entity e;
      e.id = std::string(t) + "1", e.type = t;
      more.entities.push_back(e);
    }
    SymbolSpace spm = SymbolSpace::build(s, more);
    CompiledSpace csm = CompiledSpace::symbols(s, more, spm, growing(ground));
    for (const char* ptb : {"(NP (DT the) (NN desk))", "(NP (DT the) (NN seat))", "(NP (DT the) (NN ottoman))"}) {
      EXPECT_EQ(language_feature_strings(parse_ptb(ptb), &csm), strings(ptb)) << ptb;
    }
    Vocab l2;
    PhraseFeatures pf = phrase_features(parse_ptb("(NP (DT the) (NN desk))"), growing(l2), csm);
    std::vector<std::string> named;
    for (int v : pf.word_values) named.push_back(csm.value(v));
    std::sort(named.begin(), named.end());
    EXPECT_EQ(named, (V{"desk", "table"}));
  }

  // A space cut down to some symbols (the experiments' subsets: table dropped from the domain) keeps the
  // whole schema's classes when given it as the lexicon: a phrase's features do not depend on the cut.
  {
    Schema cut = s;
    cut.domains[0].values = {"chair"};
    cut.domains[0].world_attribute.clear();
    World wc = w;
    wc.entities.erase(wc.entities.begin() + 1);  // the table
    SymbolSpace spc = SymbolSpace::build(cut, wc);
    CompiledSpace kept = CompiledSpace::symbols(cut, wc, spc, growing(ground), &s);
    CompiledSpace lost = CompiledSpace::symbols(cut, wc, spc, growing(ground));
    for (const char* ptb : {"(NP (DT the) (NN desk))", "(NP (DT the) (NN seat))", "(NP (DT the) (NN couch))"}) {
      EXPECT_EQ(language_feature_strings(parse_ptb(ptb), &kept), strings(ptb)) << ptb;
    }
    EXPECT_NE(language_feature_strings(parse_ptb("(NP (DT the) (NN couch))"), &lost), strings("(NP (DT the) (NN couch))"));
  }

  // Without the flag the same words are only themselves.
  s.domains[0].wordnet = false;
  s.domains[0].words.clear();
  CompiledSpace plain = CompiledSpace::symbols(s, w, sp, growing(ground));
  EXPECT_TRUE(plain.values_of_word("desk", "NN").empty());
  // And a model trained with one is refused by the other.
  Schema with = s;
  with.domains[0].wordnet = true;
  EXPECT_NE(schema_signature(s), schema_signature(with));
  // The signature names the database and the rule's constants: another WordNet gives other classes.
  EXPECT_NE(schema_signature(with).find("wordnet object_type (WordNet 3.0, index.noun "), std::string::npos) << schema_signature(with);
  EXPECT_NE(schema_signature(with).find("usual senses 2, sibling class 40"), std::string::npos);
}

// Ties: with two kitchens equally far from the robot, one is the nearest and the other the farthest.
TEST(Features, TiedExtremesGoToDifferentEntities) {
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

TEST(Vocab, InternsAndLooksUp) {
  Vocab v;
  EXPECT_EQ(v.intern("a"), 0);
  EXPECT_EQ(v.intern("b"), 1);
  EXPECT_EQ(v.intern("a"), 0);
  EXPECT_EQ(lookup(v)("c"), -1);
  EXPECT_EQ(v.size(), 2);
}

// Sets (issue 15): a set's geometry and count are static features computed once per world; its members
// are judged against the children's objects and sets, and a member's rank in a child's set against the
// axis and index the children name ("the second cone from the left in the row").
TEST(Features, SetsJudgeTheirShapeAndCount) {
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

// A world's set-valued space and its features, probed phrase by phrase: `phrase` sets up a phrase and
// the constituents its children expressed, `has` tells whether a constituent gets a feature there.
struct SetProbe {
  SymbolSpace sp;
  Vocab lang, ground;
  CompiledSpace cs;
  FactorModel m;
  Workspace ws;
  SetProbe(const Schema& s, const World& w) : sp(SymbolSpace::build(s, w)), cs(CompiledSpace::symbols(s, w, sp, growing(ground))) {}
  int id(const char* c) const { return sp.find(parse_constituent(c)); }
  void phrase(const char* ptb, const std::vector<std::vector<const char*>>& children) {
    begin_phrase(m, cs, phrase_features(parse_ptb(ptb), growing(lang), cs), ws);
    std::vector<std::vector<int>> sets;
    for (const auto& c : children) {
      sets.emplace_back();
      for (const char* k : c) sets.back().push_back(id(k));
    }
    std::vector<const std::vector<int>*> ptrs;
    for (const auto& v : sets) ptrs.push_back(&v);
    begin_context(cs, ptrs, ws);
  }
  bool has(const char* c, const std::string& f) {
    item_features(cs, id(c), ws);
    int g = ground.find(f);
    return g >= 0 && std::find(ws.feats.begin(), ws.feats.end(), g) != ws.feats.end();
  }
};

TEST(Features, MembersAreJudgedAgainstTheChildrensSets) {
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

// A count inside a PP sizes the set the PP names, not the selection: "the leftmost cone from the row of
// three cones" is one cone, whereas "the three leftmost cones" takes three.
TEST(Features, ACountInsideAPrepositionalPhraseDoesNotWidenTheRank) {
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

// With no row named: "the two leftmost cones" is any of the first two on the axis among the cones, and
// "the two middle cones" the central pair of them along their own line.
TEST(Features, ACountWithASuperlativeAndTheMiddleAmongTheirType) {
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
TEST(Features, ASideNamedByAChildWinsOverADistance) {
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

// The centre named by a child, with no set named: the middle one of its type ("the block in the center").
TEST(Features, TheCentreWithNoSetIsTheMiddleOfItsType) {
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

// A robot given as parts (H2SL's Baxter: two hands, in the frame of its base) stands at the frame's
// origin: the nearest block is the one nearest the base, not the one nearest the first hand listed.
TEST(Features, ARobotGivenAsPartsStandsAtTheFramesOrigin) {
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

// "The column of four red blocks" with only an abstract container below (a count and a container type):
// the objects of the closed line of that many, in the direction named, are the members meant.
TEST(Features, AMemberOfAClosedLineOfTheCountAndDirectionTheChildrenName) {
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

// A set a child places something relative to ("in front of the robot": region_container(front, the hands))
// is a reference: its members are not members to choose or rank, as a container's are.
TEST(Features, ASetUsedAsAReferenceIsNotASetToChooseFrom) {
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
TEST(Features, ACountedPartOfAContainerIsRankedWithinTheContainer) {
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

// "The fourth block": an index value against the phrase's own ordinal, whatever the number, so a rank seen
// rarely in training is named as the common ones are; and with a child naming a rank the items' static
// ranks are off (set_rank judges them), as they are in a superlative phrase.
TEST(Features, AnOrdinalNamesItsIndexAndAChildsRankSwitchesTheStaticRanksOff) {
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
TEST(Features, APrepositionalPhraseLedByASuperlativeIsTheHeadsSuperlative) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  Vocab lang;
  PhraseFeatures pf = phrase_features(parse_ptb("(NP (NP (DT the) (NNS barrels)) (PP (IN nearest) (NP (DT the) (NN robot))))"), growing(lang), t.cs);
  EXPECT_EQ(pf.head_axes, 1u);
  EXPECT_EQ(pf.reference_words, 1u);
  PhraseFeatures near = phrase_features(parse_ptb("(NP (NP (DT the) (NNS barrels)) (PP (IN near) (NP (DT the) (NN robot))))"), growing(lang), t.cs);
  EXPECT_EQ(near.head_axes, 0u) << "'near' is a relation, not a superlative";
  PhraseFeatures inside = phrase_features(parse_ptb("(NP (NP (DT the) (NNS barrels)) (PP (IN by) (NP (DT the) (JJS nearest) (NN cone))))"), growing(lang), t.cs);
  EXPECT_EQ(inside.head_axes, 0u) << "a superlative inside the PP's noun phrase is that phrase's";
}

// The robot is no reference: "the farthest barrel from the robot" is the robot's own superlative (H2SL
// navigation-objects-in-groups example_0050, "the red barrel farthest away from the robot", was lost when
// the robot's ranks were turned off for a reference that was the robot itself).
TEST(Features, TheRobotAsTheReferenceIsTheRobotsOwnSuperlative) {
  SetProbe t(test::container_schema(), test::cone_row_world());
  ASSERT_GE(t.id("object(robot)"), 0);
  t.phrase("(NP (DT the) (JJS farthest) (NN barrel) (PP (IN from) (NP (DT the) (NN robot))))", {{"object(robot)"}});
  // b1 (-3, -5) is farther from the robot at the origin than b0 (-3, -3).
  EXPECT_TRUE(t.has("object(b1)", "object.0:superlative_named"));
  EXPECT_TRUE(t.has("object(b0)", "object.0:superlative_other"));
  EXPECT_FALSE(t.has("object(b1)", "object.0:ref_superlative_named") || t.has("object(b0)", "object.0:ref_superlative_other"));
  EXPECT_TRUE(t.ws.reference_entities.empty());
}

// A superlative measured from a reference (issue 28): "the stairs closest to the office" is the nearest
// stairs to the office, not to the robot; the ranks from the robot are off in such a phrase.
TEST(Features, ASuperlativeWithAReferenceIsMeasuredFromIt) {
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
TEST(Features, TheFarEndIsARelationNotASuperlative) {
  Schema s = test::navigation_schema();
  s.domains[0].words["back"] = {"behind", "beyond", "end"};  // as the shipped schema's
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab lang, ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  auto pf = [&](const char* ptb) { return phrase_features(parse_ptb(ptb), growing(lang), cs); };
  EXPECT_EQ(pf("(NP (DT the) (JJ far) (NN end))").superlative_axes, 0u);
  EXPECT_EQ(pf("(NP (DT the) (JJ far) (NN staircase))").superlative_axes, 2u);
  const PhraseFeatures end = pf("(NP (DT the) (NN end))");
  EXPECT_NE(std::find(end.word_values.begin(), end.word_values.end(), cs.value_id("back")), end.word_values.end());
}

// reference_rank from its table (small worlds) and counted on the fly (over kMaxReferenceRanked entities)
// agree with a brute-force order of the peers by distance.
TEST(Features, ReferenceRanksInSmallAndLargeWorlds) {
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

// "The hall closet" is a closet: a noun before another noun of the same domain modifies it (compounds are
// headed on the right); of different domains ("the cone row": a row of cones) both count.
TEST(Features, ACompoundNounNamesItsHead) {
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
  EXPECT_TRUE(has(compound.word_values, "closet"));
  EXPECT_FALSE(has(compound.word_values, "hallway"));
  EXPECT_FALSE(has(compound.yield_values, "hallway"));
  const PhraseFeatures above = phrase_features(parse_ptb("(PP (TO to) (NP (DT the) (NN hall) (NN closet)))"), growing(lang), cs);
  EXPECT_TRUE(has(above.yield_values, "closet"));
  EXPECT_FALSE(has(above.yield_values, "hallway")) << "nor over the subtree";
  const PhraseFeatures apart = phrase_features(parse_ptb("(NP (NP (DT the) (NN closet)) (PP (IN by) (NP (DT the) (NN hall))))"), growing(lang), cs);
  EXPECT_TRUE(has(apart.yield_values, "hallway")) << "two NPs: no compound";
  // Different domains: both named.
  Schema c = test::container_schema();
  c.domains.push_back({"object_type", {"cone", "barrel"}, EntityClass::Object, "type", {}});
  World cones = test::cone_row_world();
  SymbolSpace csp = SymbolSpace::build(c, cones);
  Vocab g2;
  CompiledSpace ccs = CompiledSpace::symbols(c, cones, csp, growing(g2));
  const PhraseFeatures row = phrase_features(parse_ptb("(NP (DT the) (NN cone) (NN row))"), growing(lang), ccs);
  EXPECT_NE(std::find(row.word_values.begin(), row.word_values.end(), ccs.value_id("cone")), row.word_values.end());
  EXPECT_NE(std::find(row.word_values.begin(), row.word_values.end(), ccs.value_id("row")), row.word_values.end());
}

// A noun WordNet relates equally to more than two values names none of them: "room" is as near a
// bathroom as a bedroom, a kitchen and a lobby (a word for what they share), where "stool" (two) is kept.
TEST(Features, ANounAsNearToMoreThanTwoValuesNamesNone) {
  Schema s;
  s.name = "rooms";
  s.domains.push_back({"region_type", {"bathroom", "bedroom", "kitchen", "lobby", "chair", "couch"}, EntityClass::Region, "type", {}, true});
  ArgSpec region{"region", ArgSpec::Type::Entity, EntityClass::Region, ""};
  s.kinds.push_back({"region", "", {region}, {{"region_type", 0, "type"}}, false});
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  Vocab ground;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(ground));
  EXPECT_TRUE(cs.values_of_word("room", "NN").empty());
  EXPECT_EQ(cs.values_of_word("stool", "NN").size(), 2u);  // chair and couch
  EXPECT_EQ(cs.values_of_word("kitchenette", "NN").size(), 1u);
}
