// Inter-annotator agreement (corpus/agreement.h) on the bundled corpus and on
// the paper's Fig. 6 example over the Fig. 2 world, with κ computed by hand.
#include "corpus/agreement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.h"

using namespace hdcg;

namespace {

std::string nav(const std::string& p) {
  return test::source_dir() + "/assets/corpus/navigation/" + p;
}

Example fig6() { return read_example(nav("paper_fig6.json")); }

// The paper_fig6.json tree:
// (VP go (PP to (NP (NP the kitchen) (SBAR (WHNP that) (S (VP is (PP down (NP the hall))))))))
Phrase& np_kitchen_that(Phrase& root) { return root.children[0].children[0]; }
Phrase& sbar(Phrase& root) { return np_kitchen_that(root).children[1]; }
Phrase& np_the_hall(Phrase& root) {
  return sbar(root).children[1].children[0].children[0].children[0];
}

}  // namespace

TEST(Agreement, TheBundledCorpusAgainstItselfAgreesFully) {
  Corpus c = load_corpus({nav("")});
  ASSERT_TRUE(c.issues.empty());
  ASSERT_EQ(c.examples.size(), 77u);
  Agreement a = agreement(c.examples, c.examples);
  EXPECT_EQ(a.pairs.size(), 77u);
  EXPECT_EQ(a.compared, 77);
  EXPECT_EQ(a.refused, 0);
  EXPECT_TRUE(a.unmatched_a.empty());
  EXPECT_TRUE(a.unmatched_b.empty());
  EXPECT_GT(a.phrases, 77);
  EXPECT_EQ(a.groundings.kappa(), 1.0);
  EXPECT_EQ(a.rules.kappa(), 1.0);
  EXPECT_EQ(a.grounding_exact_rate(), 1.0);
  EXPECT_EQ(a.rule_exact_rate(), 1.0);
  EXPECT_EQ(a.mean_bracket_f1, 1.0);
  EXPECT_EQ(a.groundings.n10 + a.groundings.n01, 0);
}

TEST(Agreement, OneChangedGroundingGivesTheKappaComputedByHand) {
  Example a = fig6(), b = fig6();
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  // B grounds "the hall" to the lobby r1 instead of the hallway r5; its rules are derived again.
  Phrase& hall = np_the_hall(b.tree);
  ASSERT_EQ(hall.text(), "the hall");
  ASSERT_EQ(hall.groundings, std::vector<Constituent>{parse_constituent("region(r5)")});
  hall.groundings = {parse_constituent("region(r1)")};
  derive_rules(s, b.world, b.tree);

  Agreement r = agreement({a}, {b});
  ASSERT_EQ(r.compared, 1);
  EXPECT_EQ(r.phrases, 10);
  EXPECT_TRUE(r.pairs[0].same_tree);
  EXPECT_EQ(r.mean_bracket_f1, 1.0);

  // Groundings: 10 phrases × 70 constituents of Γ(Υ) = 700 variables. A's 1s: the root goal(r2), PP
  // region(r2), NP region(r2), NP "the kitchen" region(r2) region(r3), SBAR, S, VP, PP
  // spatial_relation(back,r5), NP "the hall" region(r5); WHNP none: 10. B moves one 1 (region(r5)
  // -> region(r1)):
  //   n11 = 9, n10 = 1, n01 = 1, n00 = 700 - 11 = 689
  //   p_o = 698/700, pA(1) = pB(1) = 10/700, p_e = (10·10 + 690·690)/700² = 476200/490000
  //   κ = (p_o - p_e)/(1 - p_e) = (698·700 - 476200)/(490000 - 476200) = 12400/13800 = 62/69 ≈
  //   0.8986
  EXPECT_EQ(r.groundings.n11, 9);
  EXPECT_EQ(r.groundings.n10, 1);
  EXPECT_EQ(r.groundings.n01, 1);
  EXPECT_EQ(r.groundings.n00, 689);
  EXPECT_NEAR(r.groundings.kappa(), 62.0 / 69.0, 1e-12);
  EXPECT_EQ(r.grounding_exact, 9);  // every phrase but "the hall"

  // Rules: 10 phrases × 13 rules of Γ_ρ (5 region types, 8 spatial relations) = 130 variables. A's
  // 1s: root 3, PP 1, NP 1, NP "the kitchen" 1, SBAR 2, S 2, VP 2, PP 2, NP "the hall" 1, WHNP
  // 0: 15. B: "the hall" has region_type:lobby for region_type:hallway, and the root (the union
  // over the tree) gains region_type:lobby:
  //   n11 = 14, n10 = 1, n01 = 2, n00 = 130 - 17 = 113
  //   p_o = 127/130, pA(1) = 15/130, pB(1) = 16/130, p_e = (15·16 + 115·114)/130² = 13350/16900
  //   κ = (127·130 - 13350)/(16900 - 13350) = 3160/3550 = 316/355 ≈ 0.8901
  EXPECT_EQ(r.rules.n11, 14);
  EXPECT_EQ(r.rules.n10, 1);
  EXPECT_EQ(r.rules.n01, 2);
  EXPECT_EQ(r.rules.n00, 113);
  EXPECT_NEAR(r.rules.kappa(), 316.0 / 355.0, 1e-12);
  EXPECT_EQ(r.rule_exact, 8);  // "the hall" and the root differ
}

TEST(Agreement, DifferingTreesGiveBracketF1BelowOneAndCompareOnlySharedSpans) {
  Example a = fig6(), b = fig6();
  // B: the S over "is down the hall" is dissolved (SBAR -> WHNP VP), and "that" is an NP, not a
  // WHNP, grounded to the lobby. Neither of A's S and WHNP has a partner: only the 8 shared spans
  // are compared.
  Phrase& sb = sbar(b.tree);
  ASSERT_EQ(sb.label, "SBAR");
  Phrase vp = sb.children[1].children[0];
  sb.children[1] = vp;
  sb.children[0].label = "NP";
  sb.children[0].groundings = {parse_constituent("region(r1)")};

  Agreement r = agreement({a}, {b});
  ASSERT_EQ(r.compared, 1);
  const PairAgreement& p = r.pairs[0];
  EXPECT_FALSE(p.same_tree);
  EXPECT_EQ(p.phrases_a, 10);
  EXPECT_EQ(p.phrases_b, 9);
  EXPECT_EQ(p.phrases, 8);
  // 8 matched brackets of 9 (B) and 10 (A): F1 = 2·8/(9 + 10) = 16/19.
  EXPECT_EQ(p.brackets.matched, 8);
  EXPECT_NEAR(p.brackets.f1(), 16.0 / 19.0, 1e-12);
  EXPECT_LT(r.mean_bracket_f1, 1.0);
  // The shared phrases agree; the NP "that" grounding is not counted.
  EXPECT_EQ(r.groundings.total(), 8 * 70);
  EXPECT_EQ(r.groundings.kappa(), 1.0);
  EXPECT_EQ(r.grounding_exact, 8);
}

TEST(Agreement, DifferingWorldsAndSchemasAreRefusedWithTheReason) {
  Example a = fig6(), moved = fig6(), other_schema = fig6();
  ASSERT_EQ(moved.world.entities[1].id, "r2");
  moved.world.entities[1].rect[0] += 1;  // an annotator moved the kitchen r2
  Agreement w = agreement({a}, {moved});
  ASSERT_EQ(w.pairs.size(), 1u);
  EXPECT_EQ(w.compared, 0);
  EXPECT_EQ(w.refused, 1);
  EXPECT_NE(w.pairs[0].refused.find("the worlds differ"), std::string::npos) << w.pairs[0].refused;
  EXPECT_NE(w.pairs[0].refused.find("region 'r2' differs"), std::string::npos)
      << w.pairs[0].refused;
  EXPECT_EQ(w.phrases, 0);
  EXPECT_TRUE(std::isnan(w.groundings.kappa()));

  other_schema.schema = "h2sl";
  Agreement s = agreement({a}, {other_schema});
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.refused, 1);
  EXPECT_NE(s.pairs[0].refused.find("the schemas differ"), std::string::npos) << s.pairs[0].refused;
}

TEST(Agreement, ExamplesWithoutAPartnerAreUnmatchedAndNotCounted) {
  Example a = fig6(), b = fig6(), renamed = fig6();
  b.instruction = "go to the kitchen down the hall";
  renamed.world.name = "elsewhere";
  renamed.world.entities[1].rect[0] += 1;
  Agreement r = agreement({a, a}, {b, renamed});
  EXPECT_TRUE(r.pairs.empty());
  EXPECT_EQ(r.unmatched_a.size(), 2u);
  EXPECT_EQ(r.unmatched_b.size(), 2u);
  EXPECT_EQ(r.phrases, 0);
}

TEST(Agreement, KappaIsOneWhenBothAnnotationsAreConstantAndEqual) {
  AgreementTable t;
  for (int i = 0; i < 5; ++i) t.add(false, false);
  EXPECT_EQ(t.expected(), 1.0);
  EXPECT_EQ(t.kappa(), 1.0);
  t.add(true, false);  // p_o = 5/6, p_e = 5/6 · 1 + 1/6 · 0 = 5/6: no better than chance
  EXPECT_NEAR(t.kappa(), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(AgreementTable{}.kappa()));
}
