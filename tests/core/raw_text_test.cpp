// Grounding raw text over the grammar's best trees (core/raw_text.h).
#include "core/raw_text.h"

#include <gtest/gtest.h>

#include <cmath>

#include <functional>

#include "../test_util.h"
#include "core/train.h"

using namespace hdcg;

// The contract, checked against an independent computation: the tree kept is the first of those whose
// root grounds to something with the highest log p(tree) + log p(Φ*|tree), among at most n trees.
TEST(RawText, KeepsTheTreeTheModelGroundsBestAmongTheGrammarsBest) {
  Schema s = test::navigation_schema();
  const char* to_office = "(VP (VB go) (PP (TO to) (NP (DT the) (NN office))))";
  const char* to_lobby = "(VP (VB go) (PP (TO to) (NP (DT the) (NN lobby))))";
  const char* to_hallway = "(VP (VB go) (PP (TO to) (NP (DT the) (NN hallway))))";
  const char* path = "(VP (VB go) (PP (IN down) (NP (DT the) (NN hallway))) (PP (TO to) (NP (DT the) (NN office))))";
  std::vector<Example> ex = {test::annotated_fig2(to_office, {{"goal(r4)"}, {"region(r4)"}, {"region(r4)"}}),
                             test::annotated_fig2(to_lobby, {{"goal(r1)"}, {"region(r1)"}, {"region(r1)"}}),
                             test::annotated_fig2(to_hallway, {{"goal(r5)"}, {"region(r5)"}, {"region(r5)"}}),
                             test::annotated_fig2(path, {{"goal(r4)"}, {"spatial_relation(back,r5)"}, {"region(r5)"}, {"region(r4)"}, {"region(r4)"}}),
                             test::annotated_fig2(to_office, {{"goal(r4)"}, {"region(r4)"}, {"region(r4)"}})};
  std::vector<const Example*> p;
  std::vector<const Phrase*> trees;
  for (const auto& e : ex) p.push_back(&e), trees.push_back(&e.tree);
  Model m = train(p, s, TrainOptions{});
  Pcfg g = Pcfg::estimate(trees);
  Grounder gr(m, s, test::fig2_world());
  Workspace ws;
  for (const char* sentence : {"go down the hallway to the office", "go to the office", "go to the hallway", "go down the lobby"}) {
    auto words = tokenize(sentence);
    for (Engine e : {Engine::DCG, Engine::HDCG}) {
      RawGrounding rg = ground_raw_text(gr, g, words, e, EngineOptions{}, ws, 4);
      ASSERT_TRUE(rg.found) << sentence;
      auto parses = g.parse_robust(words, 4);
      ASSERT_EQ(rg.trees, static_cast<int>(parses.size()));
      ASSERT_LE(rg.trees, 4);
      int want = -1;
      double best = 0;
      bool best_grounds = false;
      std::vector<std::pair<double, std::string>> answers;  // joint probability (unnormalised), root answer
      for (size_t i = 0; i < parses.size(); ++i) {
        InferenceResult r = gr.infer(parses[i].tree, e, EngineOptions{}, ws);
        bool grounds = !r.groundings.empty();
        double score = parses[i].log_prob + r.log_prob;
        std::string root;
        for (const auto& c : r.groundings) root += c.str() + " ";
        answers.emplace_back(std::exp(score), root);
        if (want < 0 || (grounds && !best_grounds) || (grounds == best_grounds && score > best))
          want = static_cast<int>(i), best = score, best_grounds = grounds;
      }
      EXPECT_EQ(rg.chosen, want) << sentence;
      EXPECT_EQ(to_ptb(rg.parse.tree), to_ptb(parses[static_cast<size_t>(want)].tree));
      // The parses' agreement: the share of the joint probability giving the chosen answer, over the trees
      // that ground to something when the answer is something.
      const std::string mine = answers[static_cast<size_t>(want)].second;
      double same = 0, total = 0;
      for (const auto& [prob, root] : answers) {
        if (!mine.empty() && root.empty()) continue;
        total += prob;
        if (root == mine) same += prob;
      }
      EXPECT_NEAR(rg.agreement, same / total, 1e-9) << sentence;
      EXPECT_GT(rg.agreement, 0);
      EXPECT_LE(rg.agreement, 1);
      // The same choice over the trees already parsed (the workbench's parse list).
      RawGrounding again = choose_tree(gr, parses, e, EngineOptions{}, ws);
      EXPECT_EQ(again.chosen, rg.chosen);
      EXPECT_DOUBLE_EQ(again.agreement, rg.agreement);
    }
  }
  // The path before the goal: whatever the grammar prefers, the tree kept grounds the lobby.
  RawGrounding down = ground_raw_text(gr, g, tokenize("go down the hallway to the office"), Engine::HDCG, EngineOptions{}, ws);
  ASSERT_TRUE(down.found);
  ASSERT_EQ(down.result.groundings.size(), 1u);
  EXPECT_EQ(down.result.groundings[0].str(), "goal(r4)");
  // No words, or too many: no tree, and no inference run.
  EXPECT_FALSE(ground_raw_text(gr, g, {}, Engine::DCG, EngineOptions{}, ws).found);
  std::vector<std::string> many(5000, "go");
  RawGrounding none = ground_raw_text(gr, g, many, Engine::DCG, EngineOptions{}, ws);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.trees, 0);
  EXPECT_FALSE(choose_tree(gr, {}, Engine::DCG, EngineOptions{}, ws).found);
}
