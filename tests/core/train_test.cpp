#include "core/train.h"

#include <gtest/gtest.h>

#include <random>

#include "../test_util.h"
#include "core/engine.h"

using namespace hdcg;

static Example paper_example() {
  Example ex;
  ex.schema = "navigation";
  ex.world = test::fig2_world();
  ex.tree = parse_ptb(
      "(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (SBAR (WHNP (WDT that)) (S (VP (VBZ is) (PP (IN down) "
      "(NP (DT the) (NN hall)))))))))");
  Phrase& pp = ex.tree.children[0];
  Phrase& np = pp.children[0];
  Phrase& sbar = np.children[1];
  Phrase& s = sbar.children[1];
  Phrase& vp = s.children[0];
  Phrase& down = vp.children[0];
  ex.tree.groundings = {parse_constituent("goal(r2)")};
  pp.groundings = np.groundings = {parse_constituent("region(r2)")};
  np.children[0].groundings = {parse_constituent("region(r2)"), parse_constituent("region(r3)")};
  sbar.groundings = s.groundings = vp.groundings = down.groundings = {parse_constituent("spatial_relation(back,r5)")};
  down.children[0].groundings = {parse_constituent("region(r5)")};
  derive_rules(test::navigation_schema(), ex.world, ex.tree);
  return ex;
}

TEST(Objective, GradientEqualsFiniteDifferences) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  std::vector<const Example*> corpus = {&ex};
  for (bool rules : {false, true}) {
    FactorModel m;
    Objective obj(corpus, s, m, rules);
    ASSERT_GT(obj.dimension(), 100u);
    std::mt19937 rng(3);
    std::normal_distribution<double> n(0, 0.3);
    std::vector<double> w(obj.dimension()), g(obj.dimension()), g2(obj.dimension());
    for (auto& x : w) x = n(rng);
    double lambda = 0.1;
    obj.evaluate(w.data(), g.data(), lambda);
    std::uniform_int_distribution<size_t> pick(0, w.size() - 1);
    int checked = 0;
    for (int t = 0; t < 200 && checked < 40; ++t) {
      size_t i = pick(rng);
      double h = 1e-5, old = w[i];
      w[i] = old + h;
      double fp = obj.evaluate(w.data(), g2.data(), lambda);
      w[i] = old - h;
      double fm = obj.evaluate(w.data(), g2.data(), lambda);
      w[i] = old;
      double fd = (fp - fm) / (2 * h);
      EXPECT_NEAR(g[i], fd, 1e-5 * std::max(1.0, std::fabs(fd))) << "weight " << i << (rules ? " (rules)" : "");
      if (std::fabs(fd) > 1e-8) ++checked;
    }
    EXPECT_GE(checked, 10) << "enough weights with a non-zero gradient were checked";
  }
}

TEST(Train, ReproducesItsTrainingLabelsOnTheWorkedExample) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  TrainReport sr, rr;
  int calls = 0;
  Model m = train({&ex}, s, TrainOptions{}, [&](const TrainProgress& p) {
    EXPECT_GT(p.iteration, 0);
    ++calls;
    return true;
  }, &sr, &rr);
  EXPECT_TRUE(sr.failure.empty()) << sr.failure;
  EXPECT_GT(sr.iterations, 1);
  EXPECT_EQ(calls, sr.iterations + rr.iterations);
  EXPECT_EQ(sr.pairs, 10u * 70u);  // 10 phrases × 70 constituents
  Grounder g(m, s, ex.world);
  Workspace ws;
  for (Engine e : {Engine::DCG, Engine::HDCG}) {
    InferenceResult r = g.infer(ex.tree, e, EngineOptions{}, ws);
    std::vector<const Phrase*> post;
    ex.tree.visit_postorder([&](const Phrase& p) { post.push_back(&p); });
    for (size_t j = 0; j < post.size(); ++j) {
      std::vector<Constituent> got;
      for (int id : r.phrases[j].chosen) got.push_back(g.space()[id]);
      std::sort(got.begin(), got.end());
      std::vector<Constituent> want = post[j]->groundings;
      std::sort(want.begin(), want.end());
      EXPECT_EQ(got, want) << to_string(e) << " phrase " << post[j]->label << " \"" << post[j]->text() << "\"";
    }
  }
  EXPECT_EQ(m.training_examples, 1);
  EXPECT_EQ(m.empty_roots, 0);  // its root grounds to goal(r2): the engines answer something (core/engine.h)
  // HDCG's best rule set is the paper's {kitchen, hallway, back}: 9 constituents.
  InferenceResult h = g.infer(ex.tree, Engine::HDCG, EngineOptions{}, ws);
  ASSERT_FALSE(h.reduced.empty());
  EXPECT_EQ(h.reduced[0].size, 9);
  EXPECT_LT(h.factor_evaluations, g.infer(ex.tree, Engine::DCG, EngineOptions{}, ws).factor_evaluations);
}

TEST(Train, ProgressCanCancel) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  TrainReport sr;
  train({&ex}, s, TrainOptions{}, [](const TrainProgress& p) { return p.iteration < 3; }, &sr);
  EXPECT_TRUE(sr.cancelled);
  EXPECT_EQ(sr.iterations, 3);
}

// The progress fraction a bar shows: within [0, 1], never decreasing; training to convergence ends well
// along and short of the bound; stopped at the bound it is 1 and the report says so.
TEST(Train, ProgressRisesTowardsConvergenceAndTheBoundIsReported) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  std::vector<double> seen;
  auto record = [&](const TrainProgress& p) {
    if (p.model[0] == 's') seen.push_back(p.fraction);
    return true;
  };
  TrainReport converged;
  train({&ex}, s, TrainOptions{}, record, &converged);
  ASSERT_GT(seen.size(), 2u);
  for (size_t k = 0; k < seen.size(); ++k) {
    EXPECT_GE(seen[k], 0.0);
    EXPECT_LE(seen[k], 1.0);
    if (k) {
      EXPECT_GE(seen[k], seen[k - 1]);
    }
  }
  EXPECT_GT(seen.back(), 0.3) << "the gradient fell most of the way to the tolerance";
  EXPECT_FALSE(converged.at_cap);
  EXPECT_LT(converged.iterations, TrainOptions{}.max_iterations);
  seen.clear();
  TrainOptions bounded;
  bounded.max_iterations = 3;
  TrainReport capped;
  train({&ex}, s, bounded, record, &capped);
  EXPECT_TRUE(capped.at_cap);
  ASSERT_FALSE(seen.empty());
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
}

TEST(Train, HonoursMaxIterationsAndLambda) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  TrainOptions a;
  a.max_iterations = 2;
  TrainReport r;
  train({&ex}, s, a, {}, &r);
  EXPECT_LE(r.iterations, 2);
  TrainOptions strong, weak;
  strong.lambda = 10;
  weak.lambda = 0.001;
  Model ms = train({&ex}, s, strong), mw = train({&ex}, s, weak);
  double ns = 0, nw = 0;
  for (double w : ms.symbols.w) ns += w * w;
  for (double w : mw.symbols.w) nw += w * w;
  EXPECT_LT(ns, nw) << "a larger lambda shrinks the weights";
}

TEST(Train, RefusesAnnotationsOutsideTheSpace) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  ex.tree.groundings.push_back(parse_constituent("goal(r42)"));
  EXPECT_THROW(train({&ex}, s, TrainOptions{}), std::invalid_argument);
}

TEST(Score, RootAndCompleteAgainstTheAnnotation) {
  Schema s = test::navigation_schema();
  Example ex = paper_example();
  Model m = train({&ex}, s, TrainOptions{});
  Grounder g(m, s, ex.world);
  Workspace ws;
  InferenceResult r = g.infer(ex.tree, Engine::DCG, EngineOptions{}, ws);
  Correctness ok = score(r, g.space(), ex.tree);
  EXPECT_TRUE(ok.root);
  EXPECT_TRUE(ok.complete);
  Phrase other = ex.tree;
  other.children[0].children[0].children[0].groundings.pop_back();  // "the kitchen": one kitchen only
  Correctness inner = score(r, g.space(), other);
  EXPECT_TRUE(inner.root);
  EXPECT_FALSE(inner.complete);
  other.groundings = {parse_constituent("goal(r3)")};
  EXPECT_FALSE(score(r, g.space(), other).root);
  other.groundings = {parse_constituent("goal(r42)")};  // outside the space
  EXPECT_FALSE(score(r, g.space(), other).root);
}

TEST(Train, IsDeterministicForFixedOptions) {
  Example ex = paper_example();
  Schema s = test::navigation_schema();
  Model a = train({&ex}, s, TrainOptions{}), b = train({&ex}, s, TrainOptions{});
  ASSERT_FALSE(a.symbols.w.empty());
  EXPECT_EQ(a.symbols.w, b.symbols.w) << "bit for bit";
  EXPECT_EQ(a.rules.w, b.rules.w);
  EXPECT_TRUE(a.has_rule_model());
  TrainOptions dcg_only;
  dcg_only.train_rules = false;
  EXPECT_FALSE(train({&ex}, s, dcg_only).has_rule_model());
}
