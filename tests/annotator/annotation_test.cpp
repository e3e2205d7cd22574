// Tree editing and per-phrase annotation: every operation, its undo through the document, the PTB text
// round trip, the annotation that survives a retyped tree, derived rules and their overrides.
#include "annotator/annotation.h"

#include <gtest/gtest.h>

#include "../test_util.h"
#include "annotator/example_document.h"

using namespace hdcg;

namespace {

const char* kFig6 =
    "(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (SBAR (WHNP (WDT that)) (S (VP (VBZ is) (PP (RB down) (NP (DT the) (NN hall)))))))))";

struct Annotating : ::testing::Test {
  Schema schema = test::navigation_schema();
  World world = test::fig2_world();
  ExampleDocument doc;
  void SetUp() override {
    Example ex;
    ex.schema = "navigation";
    ex.world = world;
    ex.instruction = "go to the kitchen that is down the hall";
    ex.tree = parse_ptb(kFig6);
    doc.reset(ex, &schema, "", "");
  }
  // Applies an edit as the session does (one set_tree command) and checks that undo restores the tree exactly.
  Phrase apply_and_undo(const Phrase& after, const std::string& what) {
    Phrase before = doc.tree();
    doc.execute(set_tree(after, doc.example().instruction, what));
    EXPECT_EQ(doc.tree(), after);
    EXPECT_TRUE(doc.undo());
    EXPECT_EQ(doc.tree(), before) << what << ": undo did not restore the tree";
    EXPECT_TRUE(doc.redo());
    EXPECT_EQ(doc.tree(), after) << what << ": redo did not reapply it";
    return after;
  }
};

const PhrasePath kPP = {0}, kNP = {0, 0}, kKitchen = {0, 0, 0}, kSbar = {0, 0, 1}, kHall = {0, 0, 1, 1, 0, 0, 0};

}  // namespace

TEST_F(Annotating, NavigationFollowsTheTree) {
  const Phrase& t = doc.tree();
  EXPECT_EQ(phrase_paths(t).size(), t.phrase_count());
  EXPECT_EQ(phrase_paths(t).front(), PhrasePath{});
  EXPECT_EQ(phrase_paths_postorder(t).back(), PhrasePath{});
  EXPECT_EQ(*first_child_path(t, {}), kPP);
  EXPECT_EQ(*parent_path(kKitchen), kNP);
  EXPECT_FALSE(parent_path({}).has_value());
  EXPECT_EQ(*sibling_path(t, kKitchen, +1), kSbar);
  EXPECT_FALSE(sibling_path(t, kSbar, +1).has_value());
  EXPECT_FALSE(first_child_path(t, kKitchen).has_value());
  EXPECT_EQ(path_str(kSbar), "0.0.1");
}

TEST_F(Annotating, RetagAndRelabelAndTheirUndo) {
  Phrase t = apply_and_undo(retag_word(doc.tree(), kKitchen, 1, "NNS"), "retag");
  EXPECT_EQ(phrase_at(t, kKitchen)->words[1].pos, "NNS");
  t = apply_and_undo(relabel_phrase(doc.tree(), kSbar, "S"), "relabel");
  EXPECT_EQ(phrase_at(t, kSbar)->label, "S");
  EXPECT_THROW(relabel_phrase(doc.tree(), kSbar, ""), TreeEditError);
  EXPECT_THROW(relabel_phrase(doc.tree(), kSbar, "N P"), TreeEditError);
  EXPECT_THROW(retag_word(doc.tree(), kKitchen, 5, "NN"), TreeEditError);
  EXPECT_THROW(retag_word(doc.tree(), {9}, 0, "NN"), TreeEditError);
}

TEST_F(Annotating, GroupAdjacentItemsIntoANewPhraseAndDissolveItAgain) {
  // In "(NP (DT the) (NN kitchen))" group the two words into an NX: the NP then has one child.
  PhrasePath made;
  Phrase t = apply_and_undo(group_items(doc.tree(), kKitchen, 0, 1, "NX", &made), "group");
  EXPECT_EQ(made, (PhrasePath{0, 0, 0, 0}));
  EXPECT_EQ(phrase_at(t, made)->text(), "the kitchen");
  EXPECT_TRUE(phrase_at(t, kKitchen)->words.empty());
  EXPECT_EQ(t.text(), doc.example().instruction);  // word order kept
  // Group the PP's word "to" with its NP: items 0..1 of the PP.
  PhrasePath made2;
  Phrase t2 = group_items(doc.tree(), kPP, 0, 1, "PP", &made2);
  EXPECT_EQ(made2, (PhrasePath{0, 0}));
  EXPECT_EQ(to_ptb(*phrase_at(t2, kPP)).substr(0, 14), "(PP (PP (TO to");
  // Dissolving the NX gives back the original tree.
  Phrase back = apply_and_undo(dissolve_phrase(t, made), "dissolve");
  EXPECT_EQ(to_ptb(back), kFig6);
  EXPECT_THROW(dissolve_phrase(doc.tree(), {}), TreeEditError);
  EXPECT_THROW(group_items(doc.tree(), kKitchen, 1, 3, "NP", nullptr), TreeEditError);
}

TEST_F(Annotating, DissolvingAPhraseSplicesItsItemsInPlaceAndDropsItsAnnotation) {
  Phrase t = doc.tree();
  phrase_at_mut(t, kSbar)->groundings = {parse_constituent("spatial_relation(back,r5)")};
  Phrase d = dissolve_phrase(t, kSbar);
  EXPECT_EQ(d.text(), t.text());
  const Phrase* np = phrase_at(d, kNP);
  ASSERT_EQ(np->children.size(), 3u);  // NP, WHNP, S
  EXPECT_EQ(np->children[1].label, "WHNP");
  d.visit_postorder([](const Phrase& p) { EXPECT_TRUE(p.groundings.empty()) << p.label; });
}

TEST_F(Annotating, MovingABoundaryTakesOrGivesOneItemAndKeepsWordOrder) {
  // "(PP (RB down) (NP (DT the) (NN hall)))": the NP grows left to take "down", then gives it back.
  PhrasePath moved;
  PhrasePath pp_down = {0, 0, 1, 1, 0, 0};
  Phrase grown = apply_and_undo(move_boundary(doc.tree(), kHall, -1, true, &moved), "grow left");
  EXPECT_EQ(moved, kHall);
  EXPECT_EQ(phrase_at(grown, moved)->text(), "down the hall");
  EXPECT_TRUE(phrase_at(grown, pp_down)->words.empty());
  EXPECT_EQ(grown.text(), doc.example().instruction);
  Phrase shrunk = move_boundary(grown, moved, -1, false, &moved);
  EXPECT_EQ(to_ptb(shrunk), kFig6);
  // The first NP "the kitchen" grows right: it takes the SBAR.
  Phrase np = move_boundary(doc.tree(), kKitchen, +1, true, &moved);
  EXPECT_EQ(phrase_at(np, moved)->text(), "the kitchen that is down the hall");
  EXPECT_EQ(np.text(), doc.example().instruction);
  // Refusals: nothing to the right of the SBAR; a one-item phrase cannot shrink; the root has no edges to move.
  EXPECT_THROW(move_boundary(doc.tree(), kSbar, +1, true, nullptr), TreeEditError);
  EXPECT_THROW(move_boundary(doc.tree(), {0, 0, 1, 0}, -1, false, nullptr), TreeEditError);
  EXPECT_THROW(move_boundary(doc.tree(), {}, -1, true, nullptr), TreeEditError);
}

TEST_F(Annotating, PtbTextRoundTripsAndKeepsTheAnnotationOfUnchangedPhrases) {
  Phrase t = doc.tree();
  phrase_at_mut(t, kKitchen)->groundings = {parse_constituent("region(r2)"), parse_constituent("region(r3)")};
  phrase_at_mut(t, kHall)->groundings = {parse_constituent("region(r5)")};
  EXPECT_EQ(tree_from_ptb(t, to_ptb(t)), t);  // text -> tree -> text is exact, annotation included
  // Retyped: the SBAR becomes an S over the same words; "the kitchen" and "the hall" keep their groundings.
  std::string text = to_ptb(t);
  text.replace(text.find("(SBAR"), 5, "(S");
  Phrase r = tree_from_ptb(t, text);
  EXPECT_EQ(phrase_at(r, kSbar)->label, "S");
  EXPECT_EQ(phrase_at(r, kKitchen)->groundings.size(), 2u);
  EXPECT_EQ(phrase_at(r, kHall)->groundings, phrase_at(t, kHall)->groundings);
  try {
    tree_from_ptb(t, "(VP (VB go) (PP (TO to)");
    FAIL() << "an unbalanced text was accepted";
  } catch (const PtbError& e) {
    EXPECT_GT(e.offset, 0u);
  }
}

TEST_F(Annotating, TickingDerivesThePhrasesRulesAndTheRootsUnion) {
  Phrase t = set_grounding(schema, world, doc.tree(), kHall, parse_constituent("region(r5)"), true);
  EXPECT_EQ(phrase_at(t, kHall)->rules, (std::vector<Rule>{{"region_type", "hallway"}}));
  t = set_grounding(schema, world, t, kSbar, parse_constituent("spatial_relation(back,r5)"), true);
  EXPECT_EQ(phrase_at(t, kSbar)->rules, (std::vector<Rule>{{"spatial_relation", "back"}, {"region_type", "hallway"}}));
  t = set_grounding(schema, world, t, {}, parse_constituent("goal(r2)"), true);
  // The root: its own rules first, then the union over the tree (paper, Fig. 8).
  EXPECT_EQ(t.rules, (std::vector<Rule>{{"region_type", "kitchen"}, {"region_type", "hallway"}, {"spatial_relation", "back"}}));
  // Unticking removes the rule again.
  t = set_grounding(schema, world, t, kHall, parse_constituent("region(r5)"), false);
  EXPECT_TRUE(phrase_at(t, kHall)->rules.empty());
  EXPECT_THROW(set_grounding(schema, world, t, kHall, parse_constituent("region(r99)"), true), TreeEditError);
}

TEST_F(Annotating, AnOverrideIsMarkedAndKeptWhenGroundingsChange) {
  Phrase t = override_rules(doc.tree(), kHall, {{"region_type", "kitchen"}, {"region_type", "kitchen"}});
  EXPECT_TRUE(phrase_at(t, kHall)->rules_override);
  EXPECT_EQ(phrase_at(t, kHall)->rules.size(), 1u);  // duplicates dropped
  t = set_grounding(schema, world, t, kHall, parse_constituent("region(r5)"), true);
  EXPECT_EQ(phrase_at(t, kHall)->rules, (std::vector<Rule>{{"region_type", "kitchen"}}));  // kept
  t = clear_rules_override(schema, world, t, kHall);
  EXPECT_FALSE(phrase_at(t, kHall)->rules_override);
  EXPECT_EQ(phrase_at(t, kHall)->rules, (std::vector<Rule>{{"region_type", "hallway"}}));  // derived again
  // derive_rules (batch) keeps overrides too.
  Phrase o = override_rules(t, {}, {{"region_type", "office"}});
  derive_rules(schema, world, o);
  EXPECT_EQ(o.rules, (std::vector<Rule>{{"region_type", "office"}}));
}

TEST_F(Annotating, TheReviewedMarkAndTheOverrideAreCompared) {
  Phrase a = doc.tree(), b = mark_reviewed(doc.tree(), kSbar, false);
  EXPECT_NE(a, b);
  EXPECT_FALSE(phrase_at(b, kSbar)->reviewed);
  // Ticking a constituent reviews the phrase.
  Phrase c = set_grounding(schema, world, b, kSbar, parse_constituent("spatial_relation(back,r5)"), true);
  EXPECT_TRUE(phrase_at(c, kSbar)->reviewed);
}
