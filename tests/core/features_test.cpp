// Tests of core/features.h: the templates, vocabularies, the family table and the one flat loop.
#include "core/features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "../test_util.h"
#include "core/features.h"
#include "core/model.h"
#include "features/probe.h"

using namespace hdcg;
using test::FeatureProbe;
using test::SetProbe;

TEST(Features, TemplatesAreDeclaredOnceWithHelp) {
  for (const auto* list : {&language_templates(), &grounding_templates()})
    for (const auto& t : *list) {
      EXPECT_GT(std::string(t.help).size(), 10u) << t.name;
    }
}

TEST(Vocab, InternsAndLooksUp) {
  Vocab v;
  EXPECT_EQ(v.intern("a"), 0);
  EXPECT_EQ(v.intern("b"), 1);
  EXPECT_EQ(v.intern("a"), 0);
  EXPECT_EQ(lookup(v)("c"), -1);
  EXPECT_EQ(v.size(), 2);
}

// The one table: every family's templates are listed once, by name, in the table's order.
TEST(Features, EveryFamilysTemplatesAreListedOnce) {
  std::set<std::string> names;
  for (const auto* list : {&language_templates(), &grounding_templates()})
    for (const auto& t : *list) EXPECT_TRUE(names.insert(t.name).second) << t.name << " is listed twice";
  // One template of each family: children, words, classes (a language template), geometry, counts, ranks, sets.
  for (const char* n : {"child_expressed", "word_is", "names", "in_child_relation", "counted_member", "superlative", "set_rank"})
    EXPECT_TRUE(names.count(n)) << n;
}

// What core/train.cpp relies on: an item's features start with its static ones (less the ranks when they
// are dropped) and end with the kinds the children expressed; the score is the sum of u over them, and
// explain's terms sum to it.
TEST(Features, StaticFeaturesFirstTheChildrensKindsLastAndTheScoreTheirSum) {
  Schema s = test::navigation_schema();
  World w = test::fig2_world();
  SymbolSpace sp = SymbolSpace::build(s, w);
  FactorModel m;
  CompiledSpace cs = CompiledSpace::symbols(s, w, sp, growing(m.ground));
  PhraseFeatures pf = phrase_features(parse_ptb("(NP (NP (DT the) (NN kitchen)) (PP (IN down) (NP (DT the) (NN hall))))"), growing(m.lang), cs);
  m.resize_weights();
  for (size_t k = 0; k < m.w.size(); ++k) m.w[k] = std::sin(static_cast<double>(k) * 0.7);  // any weights
  Workspace ws;
  begin_phrase(m, cs, pf, ws);
  std::vector<int> kitchens = {sp.find(parse_constituent("region(r2)"))};
  std::vector<int> back = {sp.find(parse_constituent("spatial_relation(back,r5)"))};
  begin_context(cs, {&kitchens, &back}, ws);
  const size_t G = static_cast<size_t>(m.ground.size());
  for (int i = 0; i < cs.size(); ++i) {
    item_features(cs, i, ws);
    const size_t n_static = static_cast<size_t>(cs.static_end(i) - cs.static_begin(i) - (ranks_dropped(ws) ? cs.item(i).rank_feats : 0));
    ASSERT_GE(ws.feats.size(), n_static + 2);
    EXPECT_TRUE(std::equal(cs.static_begin(i), cs.static_begin(i) + n_static, ws.feats.begin()));
    // Two kinds expressed (region, spatial_relation): the last two features.
    for (size_t k = ws.feats.size() - 2; k < ws.feats.size(); ++k)
      EXPECT_NE(m.ground[ws.feats[k]].find(":child_kind="), std::string::npos) << m.ground[ws.feats[k]];
    double sum = 0;
    for (int g : ws.feats) sum += ws.u[static_cast<size_t>(g)];
    EXPECT_DOUBLE_EQ(item_score(cs, i, ws), sum);
    double terms = 0;
    for (const auto& c : explain(m, cs, pf, i, ws)) terms += c.weight;
    EXPECT_NEAR(terms, sum, 1e-9);
    EXPECT_LT(static_cast<size_t>(ws.feats.back()), G);
  }
}
