// The engines issue's acceptance on H2SL's corpora (skipped when absent):
// accuracy on example-34 and paper-32, the held-out split, HDCG's savings.
#include <gtest/gtest.h>

#include <iostream>
#include <set>

#include "../test_util.h"
#include "core/engine.h"
#include "core/evaluation.h"
#include "core/parser.h"
#include "core/train.h"
#include "corpus/formats.h"

using namespace hdcg;

namespace {

struct Score {
  int root = 0, n = 0;
  std::vector<long long> evals;
  std::vector<int> sizes;
};

std::set<std::string> strs(const std::vector<Constituent>& v) {
  std::set<std::string> s;
  for (const auto& c : v) s.insert(c.str());
  return s;
}

Score evaluate(const Model& m, const std::vector<const Example*>& test, Engine e) {
  Score sc;
  Workspace ws;
  for (const Example* ex : test) {
    const Schema& s = SchemaLibrary::builtin().get(ex->schema);
    Grounder g(m, s, ex->world);
    InferenceResult r = g.infer(ex->tree, e, EngineOptions{}, ws);
    sc.root += strs(r.groundings) == strs(ex->tree.groundings);
    ++sc.n;
    sc.evals.push_back(r.factor_evaluations);
    sc.sizes.push_back(r.space_size);
  }
  return sc;
}

std::vector<const Example*> all(const Corpus& c) {
  std::vector<const Example*> v;
  for (const auto& e : c.examples) v.push_back(&e);
  return v;
}

}  // namespace

TEST(H2slAccuracy, Example34TrainedAndTestedOnItself) {
  HDCG_REQUIRE_CORPUS(dir, "example-34");
  Corpus c = load_corpus({dir});
  ASSERT_EQ(c.examples.size(), 34u);
  Model m = train(all(c), SchemaLibrary::builtin().get("h2sl"), TrainOptions{});
  Score d = evaluate(m, all(c), Engine::DCG), h = evaluate(m, all(c), Engine::HDCG);
  std::cout << "example-34: DCG " << d.root << "/34, HDCG " << h.root << "/34\n";
  EXPECT_GE(d.root, 33);
  EXPECT_GE(h.root, 33);
  // HDCG evaluates fewer factors than DCG on every space above 200 constituents.
  for (size_t i = 0; i < d.evals.size(); ++i)
    if (d.sizes[i] > 200) {
      EXPECT_LT(h.evals[i], d.evals[i]) << c.examples[i].source_path;
    }
}

TEST(H2slAccuracy, Paper32TrainedAndTestedOnItself) {
  HDCG_REQUIRE_CORPUS(dir, "paper-32");
  Corpus c = load_corpus({dir});
  ASSERT_EQ(c.examples.size(), 32u);
  Model m = train(all(c), SchemaLibrary::builtin().get("h2sl"), TrainOptions{});
  Score d = evaluate(m, all(c), Engine::DCG), h = evaluate(m, all(c), Engine::HDCG);
  std::cout << "paper-32: DCG " << d.root << "/32, HDCG " << h.root << "/32\n";
  EXPECT_GE(d.root, 31);
  EXPECT_GE(h.root, 31);
}

TEST(H2slAccuracy, HeldOutEveryThirdExampleOfExample34) {
  HDCG_REQUIRE_CORPUS(dir, "example-34");
  Corpus c = load_corpus({dir});
  std::vector<const Example*> tr, te;
  for (size_t i = 0; i < c.examples.size(); ++i) ((i + 1) % 3 == 0 ? te : tr).push_back(&c.examples[i]);
  ASSERT_EQ(te.size(), 11u);
  Model m = train(tr, SchemaLibrary::builtin().get("h2sl"), TrainOptions{});
  Score d = evaluate(m, te, Engine::DCG), h = evaluate(m, te, Engine::HDCG);
  std::cout << "held-out (3, 6, ..., 33): DCG " << d.root << "/11, HDCG " << h.root << "/11 (H2SL: 6/11, 5/11)\n";
  EXPECT_GE(d.root, 8);
  EXPECT_GE(h.root, 8);
}

// Issue 13's held-out goal, with λ fixed at its default (hdcg eval --folds 5 chooses it inside each fold;
// docs/engines.md gives those figures): ≥ 80% root accuracy on both corpora, both engines. The object words
// no other example uses (desk, seat, counter, stool, refrigerator, mallet) are what WordNet supplies.
TEST(H2slAccuracy, FiveFoldCrossValidatedRootAccuracyIsAtLeast80Percent) {
  for (const char* sub : {"example-34", "paper-32"}) {
    const std::string dir = test::h2sl_corpus(sub);
    if (dir.empty()) GTEST_SKIP() << "../shared/h2sl-corpus/" << sub << " is absent: skipping this test";
    Corpus c = load_corpus({dir});
    const int n = static_cast<int>(c.examples.size());
    ASSERT_EQ(n, std::string(sub) == "paper-32" ? 32 : 34);
    const Schema& s = SchemaLibrary::builtin().get("h2sl");
    auto rows = cross_validate(all(c), s, TrainOptions{}, 5, {Engine::DCG, Engine::HDCG}, EngineOptions{});
    for (Engine e : {Engine::DCG, Engine::HDCG}) {
      EvaluationTotals t = totals(rows, e);
      std::cout << sub << " 5-fold, " << to_string(e) << ": root " << t.root_correct << "/" << t.examples << "\n";
      EXPECT_EQ(t.examples, n);
      EXPECT_GE(t.root_correct * 5, n * 4) << sub << " " << to_string(e);
    }
    // The synonyms are grounded as the types they name (two instructions, two engines).
    int synonyms = 0;
    for (const auto& r : rows)
      if (r.instruction == "walk to the counter and the stool" || r.instruction == "exit the right of the refrigerator") {
        EXPECT_TRUE(r.root_correct) << sub << ": " << r.instruction << " (" << to_string(r.engine) << ")";
        ++synonyms;
      }
    EXPECT_EQ(synonyms, 4) << sub;
  }
}

// The corpus issue's acceptance 2: text in, groundings out, the example held out.
TEST(EndToEnd, ThePapersExampleGroundsFromRawTextWithItselfHeldOut) {
  Corpus c = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
  std::vector<const Example*> rest;
  std::vector<const Phrase*> trees;
  const Example* paper = nullptr;
  for (const auto& e : c.examples) {
    if (e.id == "paper_fig6") {
      paper = &e;
      continue;
    }
    rest.push_back(&e);
    trees.push_back(&e.tree);
  }
  ASSERT_NE(paper, nullptr);
  Pcfg grammar = Pcfg::estimate(trees);
  auto parses = grammar.parse(tokenize("go to the kitchen that is down the hall"), 1);
  ASSERT_FALSE(parses.empty());
  EXPECT_EQ(to_ptb(parses[0].tree), to_ptb(paper->tree));
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  Model m = train(rest, s, TrainOptions{});
  Grounder g(m, s, paper->world);
  Workspace ws;
  for (Engine e : {Engine::DCG, Engine::HDCG}) {
    InferenceResult r = g.infer(parses[0].tree, e, EngineOptions{}, ws);
    ASSERT_EQ(r.groundings.size(), 1u) << to_string(e);
    EXPECT_EQ(r.groundings[0].str(), "goal(r2)") << to_string(e);
  }
}

// H2SL's navigation corpora (issue 15): 114 examples with containers, trained together and tested on
// themselves. Measured 112/114 with both engines (docs/benchmarks.md: a mirrored annotation and a pair
// of ordinals); HDCG far cheaper than DCG over the set-valued spaces.
TEST(H2slAccuracy, NavigationContainersTrainedAndTestedOnThemselves) {
  HDCG_REQUIRE_CORPUS(groups, "navigation-groups");
  HDCG_REQUIRE_CORPUS(objects, "navigation-objects-in-groups");
  Corpus c = load_corpus({groups, objects});
  ASSERT_EQ(c.examples.size(), 114u);
  Model m = train(all(c), SchemaLibrary::builtin().get("h2sl"), TrainOptions{});
  Score d = evaluate(m, all(c), Engine::DCG), h = evaluate(m, all(c), Engine::HDCG);
  long long de = 0, he = 0;
  for (long long e : d.evals) de += e;
  for (long long e : h.evals) he += e;
  std::cout << "navigation (114): DCG " << d.root << "/114, HDCG " << h.root << "/114; factor evaluations DCG " << de
            << ", HDCG " << he << "\n";
  EXPECT_GE(d.root, 109);  // 95%, the issue's goal
  EXPECT_GE(h.root, 109);
  EXPECT_LT(he * 10, de);
}

// H2SL's manipulation corpus (issue 25): every one of the 92 files loads (the three whose tree reads its
// words in another order than the instruction are warnings, not errors), the open domains take the
// numbers and indices the corpus uses (7, 10, 12; 4), and the model trained on all 92 grounds them
// as docs/benchmarks.md records (DCG 84/92, HDCG 85/92 at the time of writing; the issue's goal is 95%).
// The figures are a floor under which a change is a regression. Release builds only: under the
// sanitizers the 28 M training pairs take minutes and the figures are the release build's.
#if !defined(__SANITIZE_ADDRESS__)
TEST(H2slAccuracy, ManipulationLoadsWholeAndIsTrainedAndTestedOnItself) {
  HDCG_REQUIRE_CORPUS(manip, "manipulation");
  Corpus c = load_corpus({manip});
  EXPECT_TRUE(c.issues.empty()) << to_string(c.issues.front());
  ASSERT_EQ(c.examples.size(), 92u);
  const Schema& s = SchemaLibrary::builtin().get("h2sl");
  int errors = 0, warnings = 0;
  for (const auto& ex : c.examples)
    for (const auto& p : validate_example(ex, s)) {
      (p.warning ? warnings : errors)++;
      if (!p.warning) ADD_FAILURE() << ex.source_path << ":" << p.line << ": " << p.message;
    }
  EXPECT_EQ(errors, 0);
  EXPECT_EQ(warnings, 3);  // examples 0107, 0119, 0125: word order broken
  Model m = train(all(c), s, TrainOptions{});
  EXPECT_EQ(m.training_examples, 92);
  EXPECT_EQ(m.empty_roots, 0);  // every root grounds to something: so do the engines' answers (core/engine.h)
  EXPECT_EQ(m.open_values["number"], (std::vector<std::string>{"7", "10", "12"}));
  EXPECT_EQ(m.open_values["index"], (std::vector<std::string>{"4"}));
  Score d = evaluate(m, all(c), Engine::DCG), h = evaluate(m, all(c), Engine::HDCG);
  std::cout << "manipulation (92): DCG " << d.root << "/92, HDCG " << h.root << "/92\n";
  EXPECT_GE(d.root, 84);
  EXPECT_GE(h.root, 85);
}
#endif
