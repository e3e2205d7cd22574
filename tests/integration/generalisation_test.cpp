// Generalisation (issue 13), measured, not assumed: a model trained on the bundled corpus (14-region
// worlds, at most two regions of a type) grounds instructions over 100-region generated worlds, where
// "the nearest kitchen" is one among ten. Seeds 21-23 were not used while the features were developed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "../test_util.h"
#include "core/engine.h"
#include "core/evaluation.h"
#include "core/parser.h"
#include "core/train.h"
#include "corpus/kinds.h"
#include "core/raw_text.h"
#include "corpus/formats.h"
#include "corpus/generator.h"

using namespace hdcg;

TEST(Generalisation, TheBundledModelGroundsHundredRegionWorlds) {
  Corpus nav = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
  ASSERT_EQ(nav.examples.size(), 77u);
  std::vector<const Example*> train_set;
  for (const auto& e : nav.examples) train_set.push_back(&e);
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  Model m = train(train_set, s, TrainOptions{});
  int correct[2] = {0, 0}, n = 0;
  long long evaluations[2] = {0, 0};
  for (uint64_t seed : {21u, 22u, 23u}) {
    GeneratorOptions go;
    go.regions = 100;
    go.seed = seed;
    go.examples = 40;
    go.worlds = 4;
    go.prefix = "g";
    GeneratedCorpus gc = generate_corpus(go, s);
    ASSERT_EQ(gc.examples.size(), 40u);
    std::vector<const Example*> test_set;
    for (const auto& e : gc.examples) test_set.push_back(&e);
    auto rows = evaluate(m, s, test_set, {Engine::DCG, Engine::HDCG}, EngineOptions{});
    for (const auto& r : rows) {
      ASSERT_TRUE(r.error.empty()) << r.error;
      correct[r.engine == Engine::HDCG] += r.root_correct;
      evaluations[r.engine == Engine::HDCG] += r.factor_evaluations;
    }
    n += 40;
  }
  std::cout << "100-region generated worlds (seeds 21-23): DCG " << correct[0] << "/" << n << ", HDCG " << correct[1] << "/" << n
            << " root correct; factor evaluations DCG " << evaluations[0] << ", HDCG " << evaluations[1] << " (HDCG/DCG "
            << static_cast<double>(evaluations[1]) / static_cast<double>(std::max(1LL, evaluations[0])) << ")\n";
  EXPECT_LT(evaluations[1], evaluations[0]);  // the point of HDCG, at this accuracy
  // Issue 13's acceptance: HDCG >= 80 % at the default rule threshold (0-2 % before the scale-free features).
  EXPECT_GE(correct[1], 96);  // 80 % of 120
  EXPECT_GE(correct[0], 96);
}

// Raw text written by hand (not by the generator), end to end: the robust parser with the generated corpus's
// grammar (its best trees reranked by their grounding, core/raw_text.h), then DCG and HDCG with a model trained on the bundled corpus, scored against the goals a person
// means (tests/data/handwritten/fig2_expected.tsv). Every sentence must get a tree.
TEST(Generalisation, HandWrittenInstructionsFromRawTextInTheFig2World) {
  Corpus nav = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
  ASSERT_EQ(nav.examples.size(), 77u);
  std::vector<const Example*> train_set;
  std::vector<const Phrase*> trees;
  for (const auto& e : nav.examples) train_set.push_back(&e), trees.push_back(&e.tree);
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  Model m = train(train_set, s, TrainOptions{});
  Pcfg g = Pcfg::estimate(trees);
  World w = read_world_any(test::source_dir() + "/assets/corpus/navigation/worlds/fig2.json");
  Grounder gr(m, s, w);
  Workspace ws;
  std::istringstream in(read_file(test::source_dir() + "/tests/data/handwritten/fig2_expected.tsv"));
  std::string line;
  int n = 0, correct[2] = {0, 0}, exact_parse = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    size_t tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    std::vector<std::string> words = tokenize(line.substr(0, tab));
    std::set<std::string> want;
    std::istringstream gs(line.substr(tab + 1));
    for (std::string c; gs >> c;) want.insert(c);
    for (Engine e : {Engine::DCG, Engine::HDCG}) {
      RawGrounding rg = ground_raw_text(gr, g, words, e, EngineOptions{}, ws);  // as infer and annotate do
      ASSERT_TRUE(rg.found) << line;                                           // never "no parse"
      if (e == Engine::HDCG) exact_parse += rg.parse.fallback.empty();
      std::set<std::string> got;
      for (const auto& c : rg.result.groundings) got.insert(c.str());
      bool ok = got == want;
      correct[e == Engine::HDCG] += ok;
      if (!ok && e == Engine::HDCG) std::cout << "  wrong: \"" << line.substr(0, tab) << "\" " << to_ptb(rg.parse.tree) << "\n";
    }
    ++n;
  }
  ASSERT_EQ(n, 36);
  std::cout << "hand-written, fig2, raw text: " << exact_parse << "/" << n << " parsed by the exact grammar; root correct DCG "
            << correct[0] << "/" << n << ", HDCG " << correct[1] << "/" << n << "\n";
  // A floor under what was measured (see docs/engines.md), so that a regression shows.
  EXPECT_GE(correct[1], 33);
  EXPECT_GE(correct[0], 33);
}

// The hand-written corpus (assets/corpus/handwritten, 205 instructions over five worlds), held out by
// 5-fold cross-validation and grounded end to end from its raw instructions; each fold trained on the
// generated corpus and the other folds. λ fixed at the default here (the nested choice is in
// docs/engines.md, with the command), so that the test stays quick.
TEST(Generalisation, HandWrittenCorpusFromRawTextHeldOut) {
  Corpus nav = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
  Corpus hw = load_corpus({test::source_dir() + "/assets/corpus/handwritten"});
  ASSERT_EQ(hw.examples.size(), 205u);
  CrossValidation cv;
  cv.raw_text = true;
  for (const auto& e : nav.examples) cv.train_also.push_back(&e);
  std::vector<const Example*> held;
  for (const auto& e : hw.examples) held.push_back(&e);
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  auto rows = cross_validate(held, s, TrainOptions{}, 5, {Engine::DCG, Engine::HDCG}, EngineOptions{}, cv);
  ASSERT_EQ(rows.size(), 410u);
  // The second round's kinds (issue 28): relations, superlatives with a reference, loose type words.
  KindTable kinds = read_kind_table(test::source_dir() + "/tests/data/handwritten/second_round_kinds.tsv");
  ASSERT_EQ(kinds.size(), 80u);
  std::map<std::string, std::array<int, 3>> by_kind;  // kind -> examples, DCG correct, HDCG correct
  int correct[2] = {0, 0}, no_parse = 0;
  for (const auto& r : rows) {
    EXPECT_EQ(r.error, "") << r.file;
    correct[r.engine == Engine::HDCG] += r.root_correct;
    no_parse += r.parse == "no parse";
    auto& k = by_kind[kinds.kind_of(r.file)];
    k[0] += r.engine == Engine::HDCG;
    k[1 + (r.engine == Engine::HDCG)] += r.root_correct;
  }
  std::cout << "hand-written corpus, 5-fold, raw text: DCG " << correct[0] << "/205, HDCG " << correct[1] << "/205\n";
  EXPECT_EQ(no_parse, 0);
  // Floors under what was measured (docs/engines.md, λ chosen inside the folds).
  EXPECT_GE(correct[0], 195);  // 95%
  EXPECT_GE(correct[1], 195);
  ASSERT_EQ(by_kind.size(), 4u);  // the three kinds and the unlisted first round
  for (const auto& [kind, k] : by_kind) {
    std::cout << "  " << (kind.empty() ? "(first round)" : kind) << ": DCG " << k[1] << "/" << k[0] << ", HDCG " << k[2] << "/" << k[0] << "\n";
    EXPECT_GE(10 * k[1], 9 * k[0]) << kind;  // each >= 90%
    EXPECT_GE(10 * k[2], 9 * k[0]) << kind;
  }
}

// A path before the goal: "(down the hall) (to the stairs)", the to-PP on the verb. Before the grammar
// told a PP led by "to" apart (core/parser.cpp, grammar_label) it preferred "down (the hall to the
// stairs)", which no model grounds, and raw text kept its second tree; now its first is the one the model
// grounds (the choice among the trees is raw_text_test's).
TEST(Generalisation, RawTextKeepsTheTreeTheModelCanGround) {
  std::vector<const Example*> train_set;
  Corpus nav = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
  Corpus hw = load_corpus({test::source_dir() + "/assets/corpus/handwritten"});
  std::vector<const Phrase*> trees;
  for (const auto* c : {&nav, &hw})
    for (const auto& e : c->examples)
      if (e.instruction != "go down the hall to the stairs") train_set.push_back(&e), trees.push_back(&e.tree);
  ASSERT_EQ(train_set.size(), 77u + 205u - 1u);
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  Model m = train(train_set, s, TrainOptions{});
  Pcfg g = Pcfg::estimate(trees);
  Grounder gr(m, s, read_world_any(test::source_dir() + "/assets/corpus/handwritten/worlds/ring.json"));
  Workspace ws;
  auto words = tokenize("go down the hall to the stairs");
  auto parses = g.parse_robust(words, 1);
  ASSERT_FALSE(parses.empty());
  EXPECT_NE(to_ptb(parses[0].tree).find("(PP (IN down) (NP (DT the) (NN hall))) (PP (TO to)"), std::string::npos) << to_ptb(parses[0].tree);
  RawGrounding rg = ground_raw_text(gr, g, words, Engine::HDCG, EngineOptions{}, ws);
  ASSERT_TRUE(rg.found);
  EXPECT_EQ(rg.chosen, 0);
  EXPECT_NE(to_ptb(rg.parse.tree).find("(PP (IN down) (NP (DT the) (NN hall))) (PP (TO to)"), std::string::npos) << to_ptb(rg.parse.tree);
  ASSERT_EQ(rg.result.groundings.size(), 1u);
  EXPECT_EQ(rg.result.groundings[0].str(), "goal(r12)");
}
