// Tests of core/features/children.h: the children's context
#include "core/features/children.h"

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

TEST(ChildFeatures, ContextFeaturesFollowTheChildren) {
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
  // What a child expressed is also one feature for every kind (any:child_expressed): "in a row" passes up
  // the container type "a row" expressed as PPs pass up regions and objects, though no PP of the training
  // corpus passed up a container type (manipulation 0048, 0049).
  EXPECT_TRUE(has(r2, "any:child_expressed"));
  EXPECT_TRUE(has(back[0], "any:child_expressed")) << "the same feature for a relation as for a region";
  EXPECT_TRUE(has(back[0], "spatial_relation:child_expressed"));
  const int r1 = sp.find(parse_constituent("region(r1)")), back_r4 = sp.find(parse_constituent("spatial_relation(back,r4)"));
  ASSERT_GE(r1, 0);
  ASSERT_GE(back_r4, 0);
  EXPECT_FALSE(has(r1, "any:child_expressed"));
  EXPECT_FALSE(has(back_r4, "any:child_expressed"));
}

