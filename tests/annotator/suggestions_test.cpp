// A model's suggestions for a tree: per phrase, with probabilities; accepting only adds; a changed phrase
// has none; `hdcg annotate`'s whole-tree annotation.
#include "annotator/suggestions.h"

#include <gtest/gtest.h>

#include "../test_util.h"
#include "annotator/annotation.h"
#include "core/train.h"
#include "corpus/formats.h"

using namespace hdcg;

namespace {

struct Suggesting : ::testing::Test {
  static inline Model model;
  static inline Example fig6;
  const Schema& schema = SchemaLibrary::builtin().get("navigation");
  static void SetUpTestSuite() {
    Corpus c = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
    std::vector<const Example*> ex;
    for (const auto& e : c.examples) ex.push_back(&e);
    model = train(ex, SchemaLibrary::builtin().get("navigation"), TrainOptions{}, nullptr);
    fig6 = read_example(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
  }
  Phrase bare() const {
    Phrase t = fig6.tree;
    t.visit_postorder_mut([](Phrase& p) { p.groundings.clear(), p.rules.clear(); });
    return t;
  }
};

}  // namespace

TEST_F(Suggesting, EveryPhraseGetsASuggestionWithProbabilitiesAndTheRootIsThePapersAnswer) {
  for (Engine e : {Engine::HDCG, Engine::DCG}) {
    Suggestions sg = suggest(model, schema, fig6.world, bare(), e, EngineOptions{});
    EXPECT_EQ(sg.phrases.size(), fig6.tree.phrase_count());
    const PhraseSuggestion* root = suggestion_for(sg, fig6.tree, {});
    ASSERT_NE(root, nullptr);
    ASSERT_EQ(root->on.size(), 1u) << to_string(e);
    EXPECT_EQ(root->on[0].constituent.str(), "goal(r2)");
    for (const auto& ps : sg.phrases)
      for (const auto& sc : ps.on) EXPECT_TRUE(sc.p > 0 && sc.p <= 1) << sc.constituent.str() << " " << sc.p;
  }
}

TEST_F(Suggesting, AnnotatingWithTheSuggestionsReproducesThePapersAnnotationUnreviewed) {
  Suggestions sg = suggest(model, schema, fig6.world, bare(), Engine::HDCG, EngineOptions{});
  Phrase t = annotate_with(schema, fig6.world, bare(), sg);
  t.visit_postorder([](const Phrase& p) { EXPECT_FALSE(p.reviewed) << p.label; });
  t.visit_postorder_mut([](Phrase& p) { p.reviewed = true; });
  EXPECT_EQ(to_ptb(t), to_ptb(fig6.tree));
  EXPECT_EQ(t, fig6.tree) << "the model's annotation differs from the bundled one";
}

TEST_F(Suggesting, AcceptingAddsToTheHumansChoicesAndNeverRemovesThem) {
  Suggestions sg = suggest(model, schema, fig6.world, bare(), Engine::HDCG, EngineOptions{});
  PhrasePath np = {0, 0, 0};  // "the kitchen": the model says both kitchens
  Phrase human = set_grounding(schema, fig6.world, bare(), np, parse_constituent("region(r4)"), true);  // a (wrong) human choice
  const PhraseSuggestion* ps = suggestion_for(sg, human, np);
  ASSERT_NE(ps, nullptr);
  Phrase accepted = accept_phrase(schema, fig6.world, human, *ps);
  const auto& g = phrase_at(accepted, np)->groundings;
  EXPECT_EQ(g.front().str(), "region(r4)");  // the human's stays, first
  EXPECT_EQ(g.size(), 1 + ps->on.size());
  // Accepting the whole tree fills only the phrases without groundings.
  int filled = 0, kept = 0;
  Phrase all = accept_all(schema, fig6.world, human, sg, &filled, &kept);
  EXPECT_EQ(kept, 1);
  EXPECT_EQ(phrase_at(all, np)->groundings, phrase_at(human, np)->groundings);
  EXPECT_EQ(all.groundings, fig6.tree.groundings);
  EXPECT_GT(filled, 5);
}

// A tree of the model's unreviewed proposals (hdcg annotate, the annotation queue): accepting the whole
// tree reviews them (the queue's trial: Shift+A said "kept your own groundings" of the model's proposals).
TEST_F(Suggesting, AcceptingTheWholeTreeReviewsTheModelsProposalsButKeepsAPersons) {
  Suggestions sg = suggest(model, schema, fig6.world, bare(), Engine::HDCG, EngineOptions{});
  Phrase proposed = annotate_with(schema, fig6.world, bare(), sg);
  PhrasePath np = {0, 0, 0};
  Phrase mixed = set_grounding(schema, fig6.world, proposed, np, parse_constituent("region(r4)"), true);  // a person's edit
  ASSERT_TRUE(phrase_at(mixed, np)->reviewed);
  int filled = 0, kept = 0;
  Phrase all = accept_all(schema, fig6.world, mixed, sg, &filled, &kept);
  EXPECT_EQ(kept, 1) << "the phrase the person edited";
  EXPECT_EQ(filled, static_cast<int>(fig6.tree.phrase_count()) - 1 - [&] {
    int empty = 0;  // phrases the model suggests nothing for stay as they are
    for (const auto& ps : sg.phrases) empty += ps.on.empty();
    return empty;
  }());
  EXPECT_EQ(phrase_at(all, np)->groundings, phrase_at(mixed, np)->groundings);
  all.visit_postorder([&](const Phrase& p) {
    if (!p.groundings.empty()) {
      EXPECT_TRUE(p.reviewed) << p.label << " \"" << p.text() << "\"";
    }
  });
  EXPECT_EQ(all.groundings, fig6.tree.groundings);
}

TEST_F(Suggesting, AChangedPhraseHasNoSuggestion) {
  Suggestions sg = suggest(model, schema, fig6.world, bare(), Engine::DCG, EngineOptions{});
  Phrase t = relabel_phrase(bare(), {0, 0, 1}, "S");
  EXPECT_EQ(suggestion_for(sg, t, {0, 0, 1}), nullptr);
  EXPECT_NE(suggestion_for(sg, t, {0, 0, 0}), nullptr);
  EXPECT_EQ(suggestion_for(sg, t, {7, 7}), nullptr);
}

TEST_F(Suggesting, HdcgWithoutARuleModelIsRefusedWithTheReason) {
  Model dcg_only = model;
  dcg_only.trained_with.train_rules = false;
  try {
    suggest(dcg_only, schema, fig6.world, bare(), Engine::HDCG, EngineOptions{});
    FAIL() << "HDCG ran without a rule model";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("rule model"), std::string::npos);
  }
}

// Issue 26, "suggestions visible where one looks": the phrases with a pending suggestion (for the phrase as
// it is, not yet ticked, not rejected), in reading order, and N's next one (wrapping); a rejected phrase is
// not pending and accept_all leaves it and says so in its counts.
TEST_F(Suggesting, PendingSuggestionsAreTheUnacceptedUnrejectedOnesInReadingOrder) {
  Suggestions sg = suggest(model, schema, fig6.world, bare(), Engine::HDCG, EngineOptions{});
  Phrase t = bare();
  std::vector<PhrasePath> expect;
  for (const PhrasePath& p : phrase_paths(t)) {
    const PhraseSuggestion* ps = suggestion_for(sg, t, p);
    ASSERT_NE(ps, nullptr);
    if (!ps->on.empty()) expect.push_back(p);
  }
  ASSERT_GE(expect.size(), 3u);
  EXPECT_EQ(pending_suggestions(sg, t), expect);
  EXPECT_EQ(next_pending(sg, t, expect[0]), expect[1]);
  EXPECT_EQ(next_pending(sg, t, expect.back()), expect[0]) << "wraps";
  // Accepted: no longer pending.
  t = accept_phrase(schema, fig6.world, t, *suggestion_for(sg, t, expect[1]));
  auto now = pending_suggestions(sg, t);
  EXPECT_EQ(std::find(now.begin(), now.end(), expect[1]), now.end());
  EXPECT_EQ(next_pending(sg, t, expect[0]), expect[2]);
  // Rejected: not pending, and accept_all skips it and counts it.
  for (auto& ps : sg.phrases)
    if (ps.path == expect[0]) ps.rejected = true;
  now = pending_suggestions(sg, t);
  EXPECT_EQ(std::find(now.begin(), now.end(), expect[0]), now.end());
  int filled = 0, kept = 0, rejected = 0;
  Phrase all = accept_all(schema, fig6.world, t, sg, &filled, &kept, &rejected);
  EXPECT_EQ(rejected, 1);
  EXPECT_EQ(kept, 1);
  EXPECT_EQ(filled, static_cast<int>(expect.size()) - 2);
  EXPECT_TRUE(phrase_at(all, expect[0])->groundings.empty());
  EXPECT_TRUE(pending_suggestions(sg, all).empty());
  EXPECT_EQ(next_pending(sg, all, {}), std::nullopt);
}
