// The annotation queue's uncertainty (core/uncertainty.h).
#include "core/uncertainty.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../test_util.h"
#include "core/raw_text.h"
#include "core/train.h"

using namespace hdcg;

namespace {

struct Fixture {
  Schema s = test::navigation_schema();
  std::vector<Example> ex;
  Model m;
  Pcfg g;
  Fixture() {
    const char* to_office = "(VP (VB go) (PP (TO to) (NP (DT the) (NN office))))";
    const char* to_lobby = "(VP (VB go) (PP (TO to) (NP (DT the) (NN lobby))))";
    const char* to_hallway = "(VP (VB go) (PP (TO to) (NP (DT the) (NN hallway))))";
    const char* path = "(VP (VB go) (PP (IN down) (NP (DT the) (NN hallway))) (PP (TO to) (NP (DT the) (NN office))))";
    ex = {test::annotated_fig2(to_office, {{"goal(r4)"}, {"region(r4)"}, {"region(r4)"}}),
          test::annotated_fig2(to_lobby, {{"goal(r1)"}, {"region(r1)"}, {"region(r1)"}}),
          test::annotated_fig2(to_hallway, {{"goal(r5)"}, {"region(r5)"}, {"region(r5)"}}),
          test::annotated_fig2(path, {{"goal(r4)"}, {"spatial_relation(back,r5)"}, {"region(r5)"}, {"region(r4)"}, {"region(r4)"}}),
          test::annotated_fig2(to_office, {{"goal(r4)"}, {"region(r4)"}, {"region(r4)"}})};
    std::vector<const Example*> p;
    std::vector<const Phrase*> trees;
    for (const auto& e : ex) p.push_back(&e), trees.push_back(&e.tree);
    m = train(p, s, TrainOptions{});
    g = Pcfg::estimate(trees);
  }
};

}  // namespace

TEST(Uncertainty, ScoreCombinesTheSignalsAsDocumented) {
  EXPECT_DOUBLE_EQ(uncertainty_score(0, 0, 0, 0), 0);
  EXPECT_DOUBLE_EQ(uncertainty_score(0.5, 0, 0, 0), 0.5);
  EXPECT_DOUBLE_EQ(uncertainty_score(0, 0, 1, 0), 0.5);
  EXPECT_DOUBLE_EQ(uncertainty_score(0.5, 0.5, 1, 0), 1 - 0.5 * 0.5 * 0.5);
  EXPECT_DOUBLE_EQ(uncertainty_score(0, 0, 0, 1), 1);  // an empty root under phrases that name something: the most doubtful
  EXPECT_DOUBLE_EQ(uncertainty_score(0, 0, 0, 0.5), 0.5);  // nothing grounds at all
  // Monotone in every signal.
  for (double a : {0.0, 0.3, 0.9})
    for (double b : {0.0, 0.3, 0.9}) {
      EXPECT_LE(uncertainty_score(a, b, 0, 0), uncertainty_score(a + 0.1, b, 0, 0));
      EXPECT_LE(uncertainty_score(a, b, 0, 0), uncertainty_score(a, b + 0.1, 0, 0));
      EXPECT_LE(uncertainty_score(a, b, 0, 0), uncertainty_score(a, b, 1, 0));
    }
}

TEST(Uncertainty, MarginIsOneMinusTheGapBetweenTheBestTwoKeptSolutions) {
  InferenceResult r;
  EXPECT_EQ(margin_doubt(r), 0);
  r.solutions.resize(1);
  EXPECT_EQ(margin_doubt(r), 0);  // one solution kept: no rival
  r.solutions.resize(3);
  r.solutions[0].log_prob = std::log(0.6), r.solutions[1].log_prob = std::log(0.3), r.solutions[2].log_prob = std::log(0.1);
  EXPECT_NEAR(margin_doubt(r), 1 - (0.6 - 0.3), 1e-12);
  // Normalised over the kept ones only; the order they are kept in does not matter.
  std::swap(r.solutions[0], r.solutions[2]);
  for (auto& s : r.solutions) s.log_prob += 5;
  EXPECT_NEAR(margin_doubt(r), 0.7, 1e-12);
  r.solutions[0].log_prob = r.solutions[1].log_prob = r.solutions[2].log_prob = -2;  // a three-way tie
  EXPECT_NEAR(margin_doubt(r), 1, 1e-12);
  // An answer below a more probable empty root that was passed over (core/engine.h): no margin at all.
  r.solutions[0].log_prob = std::log(0.9), r.solutions[1].log_prob = std::log(0.05), r.solutions[2].log_prob = std::log(0.05);
  r.log_prob = std::log(0.05);
  r.empty_root_passed_over = std::log(0.9);
  EXPECT_EQ(margin_doubt(r), 1);
}

// Each signal against its own computation: the raw-text choice's agreement, the kept solutions, DCG's root.
TEST(Uncertainty, SignalsMatchTheirDefinitionsOnATrainedModel) {
  Fixture f;
  Grounder gr(f.m, f.s, test::fig2_world());
  Workspace ws;
  for (const char* sentence : {"go to the office", "go down the hallway to the office", "go to the kitchen", "walk past the lobby"}) {
    auto words = tokenize(sentence);
    Uncertainty u = assess_uncertainty(gr, f.g, words, Engine::HDCG, EngineOptions{}, ws);
    ASSERT_TRUE(u.found) << sentence;
    RawGrounding rg = ground_raw_text(gr, f.g, words, Engine::HDCG, EngineOptions{}, ws);
    EXPECT_NEAR(u.parse_doubt, 1 - rg.agreement, 1e-12) << sentence;
    EXPECT_NEAR(u.margin_doubt, margin_doubt(rg.result), 1e-12) << sentence;
    InferenceResult dcg = gr.infer(rg.parse.tree, Engine::DCG, EngineOptions{}, ws);
    std::string a, b;
    for (const auto& c : rg.result.groundings) a += c.str() + " ";
    for (const auto& c : dcg.groundings) b += c.str() + " ";
    EXPECT_EQ(u.disagreement, a == b ? 0 : 1) << sentence;
    EXPECT_EQ(u.answer.empty(), rg.result.groundings.empty());
    EXPECT_NEAR(u.score, uncertainty_score(u.parse_doubt, u.margin_doubt, u.disagreement, u.empty_root), 1e-12);
    // Deterministic: the same sentence scores the same again.
    Uncertainty again = assess_uncertainty(gr, f.g, words, Engine::HDCG, EngineOptions{}, ws);
    EXPECT_EQ(again.score, u.score);
    EXPECT_EQ(again.answer, u.answer);
  }
}

TEST(Uncertainty, ATrainingSentenceIsSurerThanOneTheModelNeverSaw) {
  Fixture f;
  Grounder gr(f.m, f.s, test::fig2_world());
  Workspace ws;
  Uncertainty seen = assess_uncertainty(gr, f.g, tokenize("go to the office"), Engine::HDCG, EngineOptions{}, ws);
  Uncertainty unseen = assess_uncertainty(gr, f.g, tokenize("proceed beyond the big kitchen near the lobby"), Engine::HDCG,
                                          EngineOptions{}, ws);
  ASSERT_TRUE(seen.found);
  ASSERT_TRUE(unseen.found);
  EXPECT_EQ(seen.answer, "goal(r4)");
  EXPECT_LT(seen.score, unseen.score);
}

TEST(Uncertainty, ASentenceWithoutATreeIsTheMostDoubtfulAndSaysWhy) {
  Fixture f;
  Grounder gr(f.m, f.s, test::fig2_world());
  Workspace ws;
  Uncertainty none = assess_uncertainty(gr, f.g, {}, Engine::HDCG, EngineOptions{}, ws);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.score, 1);
  EXPECT_EQ(none.problem, "no words");
  std::vector<std::string> long_words(Pcfg::kMaxWords + 1, "go");
  Uncertainty too_long = assess_uncertainty(gr, f.g, long_words, Engine::HDCG, EngineOptions{}, ws);
  EXPECT_FALSE(too_long.found);
  EXPECT_EQ(too_long.score, 1);
  EXPECT_EQ(too_long.problem, Pcfg::length_problem(long_words.size()));
  EXPECT_FALSE(too_long.problem.empty());
}
