#include "core/features.h"

#include <gtest/gtest.h>

#include "../test_util.h"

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

TEST(Vocab, InternsAndLooksUp) {
  Vocab v;
  EXPECT_EQ(v.intern("a"), 0);
  EXPECT_EQ(v.intern("b"), 1);
  EXPECT_EQ(v.intern("a"), 0);
  EXPECT_EQ(lookup(v)("c"), -1);
  EXPECT_EQ(v.size(), 2);
}
