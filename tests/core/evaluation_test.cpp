// Per-example evaluation and cross-validation.
#include "core/evaluation.h"

#include <gtest/gtest.h>

#include "../test_util.h"
#include "core/train.h"

using namespace hdcg;

static Example go_to(const char* noun, const char* region) {
  Example ex;
  ex.schema = "navigation";
  ex.world = test::fig2_world();
  ex.source_path = std::string("go_to_") + noun + ".json";
  ex.instruction = std::string("go to the ") + noun;
  ex.tree = parse_ptb(std::string("(VP (VB go) (PP (TO to) (NP (DT the) (NN ") + noun + "))))");
  ex.tree.groundings = {parse_constituent(std::string("goal(") + region + ")")};
  ex.tree.children[0].groundings = ex.tree.children[0].children[0].groundings = {parse_constituent(std::string("region(") + region + ")")};
  derive_rules(test::navigation_schema(), ex.world, ex.tree);
  return ex;
}

TEST(Evaluation, PerExampleResultsCarryWhatWasExpectedAndInferred) {
  Schema s = test::navigation_schema();
  Example office = go_to("office", "r4"), lobby = go_to("lobby", "r1");
  Model m = train({&office, &lobby}, s, TrainOptions{});
  auto rows = evaluate(m, s, {&office, &lobby}, {Engine::DCG, Engine::HDCG}, EngineOptions{});
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& r : rows) {
    EXPECT_EQ(r.error, "");
    EXPECT_TRUE(r.root_correct) << r.file << " " << to_string(r.engine);
    EXPECT_EQ(r.expected, r.inferred);
    EXPECT_GT(r.factor_evaluations, 0);
  }
  EXPECT_EQ(rows[0].expected, (std::vector<std::string>{"goal(r4)"}));
  EXPECT_EQ(rows[2].index, 1);
  EvaluationTotals t = totals(rows, Engine::HDCG);
  EXPECT_EQ(t.examples, 2);
  EXPECT_EQ(t.root_correct, 2);
}

TEST(Evaluation, AModelThatDoesNotFitIsRefusedPerExampleNeverSilentlyWrong) {
  Schema s = test::navigation_schema();
  Example office = go_to("office", "r4");
  TrainOptions dcg_only;
  dcg_only.train_rules = false;
  Model m = train({&office}, s, dcg_only);
  ExampleResult r = evaluate(m, s, {&office}, {Engine::HDCG}, EngineOptions{})[0];
  EXPECT_NE(r.error.find("no rule model"), std::string::npos);
  EXPECT_FALSE(r.root_correct);
  Example other = office;
  other.schema = "h2sl";
  r = evaluate(m, s, {&other}, {Engine::DCG}, EngineOptions{})[0];
  EXPECT_NE(r.error.find("schema 'h2sl'"), std::string::npos);
  EXPECT_EQ(totals({r}, Engine::DCG).refused, 1);
}

TEST(Evaluation, CrossValidationTestsEachExampleOnceInItsFold) {
  Schema s = test::navigation_schema();
  std::vector<Example> ex = {go_to("office", "r4"), go_to("lobby", "r1"), go_to("hallway", "r5"),
                             go_to("office", "r4")};
  std::vector<const Example*> p;
  for (const auto& e : ex) p.push_back(&e);
  auto rows = cross_validate(p, s, TrainOptions{}, 2, {Engine::DCG}, EngineOptions{});
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& r : rows) EXPECT_EQ(r.fold, r.index % 2);
  EXPECT_THROW(cross_validate(p, s, TrainOptions{}, 5, {Engine::DCG}, EngineOptions{}), std::invalid_argument);
  // Cancelling returns what it has.
  int calls = 0;
  auto part = cross_validate(p, s, TrainOptions{}, 2, {Engine::DCG}, EngineOptions{}, [&](long, long, const std::string&) { return ++calls < 3; });
  EXPECT_LT(part.size(), 4u);
}

// End to end (issue 13): held-out examples parsed from their instruction with the fold's grammar; the
// train_also examples are in every training part and never tested.
TEST(Evaluation, RawTextCrossValidationParsesTheHeldOutInstructionsAndNeverTestsTrainAlso) {
  Schema s = test::navigation_schema();
  std::vector<Example> ex = {go_to("office", "r4"), go_to("lobby", "r1"), go_to("hallway", "r5"), go_to("office", "r4")};
  std::vector<Example> extra = {go_to("lobby", "r1"), go_to("hallway", "r5")};
  std::vector<const Example*> p, also;
  for (const auto& e : ex) p.push_back(&e);
  for (const auto& e : extra) also.push_back(&e);
  CrossValidation cv;
  cv.raw_text = true;
  cv.train_also = also;
  auto rows = cross_validate(p, s, TrainOptions{}, 2, {Engine::DCG, Engine::HDCG}, EngineOptions{}, cv);
  ASSERT_EQ(rows.size(), 8u);  // the 4 examples, each engine; never the 2 of train_also
  for (const auto& r : rows) {
    EXPECT_EQ(r.parse, "exact") << r.instruction;
    EXPECT_TRUE(r.root_correct) << r.instruction << " " << to_string(r.engine);
    EXPECT_FALSE(r.complete_correct);  // not defined on the parser's trees
    EXPECT_NE(r.file.find("go_to_"), std::string::npos);
  }
  // An instruction of words the grammar has never seen still gets a tree (the backoff), never a crash.
  Example odd = go_to("office", "r4");
  odd.instruction = "zorp blick the office";
  std::vector<const Example*> q = {&odd, p[1], p[2], p[3]};
  auto rows2 = cross_validate(q, s, TrainOptions{}, 2, {Engine::DCG}, EngineOptions{}, cv);
  ASSERT_EQ(rows2.size(), 4u);
  EXPECT_NE(rows2[0].parse, "exact");
  EXPECT_NE(rows2[0].parse, "");
  // Without raw_text the annotated trees are used and parse stays empty.
  auto plain = cross_validate(p, s, TrainOptions{}, 2, {Engine::DCG}, EngineOptions{}, CrossValidation{});
  for (const auto& r : plain) EXPECT_EQ(r.parse, "");
}

// Honest figures (issue 13): λ is chosen inside each training fold, so the held-out fold cannot move it.
TEST(Evaluation, NestedCrossValidationChoosesLambdaInsideTheTrainingFoldsOnly) {
  Schema s = test::navigation_schema();
  std::vector<Example> ex = {go_to("office", "r4"), go_to("lobby", "r1"), go_to("hallway", "r5"),
                             go_to("office", "r4"), go_to("lobby", "r1"), go_to("hallway", "r5")};
  std::vector<const Example*> p;
  for (const auto& e : ex) p.push_back(&e);
  LambdaSelection sel{{0.001, 1, 1000}, 2};
  auto rows = cross_validate(p, s, TrainOptions{}, 3, {Engine::DCG}, EngineOptions{}, sel);
  ASSERT_EQ(rows.size(), 6u);
  std::vector<double> chosen(3, -1);
  for (const auto& r : rows) {
    EXPECT_NE(std::find(sel.grid.begin(), sel.grid.end(), r.lambda), sel.grid.end()) << r.lambda;
    if (chosen[r.fold] < 0) chosen[r.fold] = r.lambda;
    EXPECT_EQ(r.lambda, chosen[r.fold]) << "one lambda per fold";
  }
  for (int f = 0; f < 3; ++f) {
    std::vector<const Example*> tr;
    for (size_t i = 0; i < p.size(); ++i)
      if (static_cast<int>(i % 3) != f) tr.push_back(p[i]);
    EXPECT_EQ(chosen[f], select_lambda(tr, s, TrainOptions{}, {Engine::DCG}, EngineOptions{}, sel)) << "fold " << f;
  }
  // Replacing fold 0's test examples (indices 0 and 3) changes nothing about fold 0's λ.
  std::vector<Example> ex2 = ex;
  ex2[0] = go_to("hallway", "r5");
  ex2[3] = go_to("lobby", "r1");
  std::vector<const Example*> p2;
  for (const auto& e : ex2) p2.push_back(&e);
  auto rows2 = cross_validate(p2, s, TrainOptions{}, 3, {Engine::DCG}, EngineOptions{}, sel);
  for (const auto& r : rows2)
    if (r.fold == 0) {
      EXPECT_EQ(r.lambda, chosen[0]);
    }
  // No grid: the options' λ, recorded.
  auto fixed = cross_validate(p, s, TrainOptions{}, 3, {Engine::DCG}, EngineOptions{});
  for (const auto& r : fixed) EXPECT_EQ(r.lambda, TrainOptions{}.lambda);
}

// Calibration (issue 13): bins by confidence, ECE = Σ n_bin/n |accuracy − mean confidence|, refused rows left out.
TEST(Evaluation, CalibrationBinsConfidenceAndComputesTheExpectedCalibrationError) {
  auto row = [](double conf, bool correct) {
    ExampleResult r;
    r.engine = Engine::DCG;
    r.confidence = conf;
    r.root_correct = correct;
    return r;
  };
  std::vector<ExampleResult> rows = {row(0.95, true), row(0.95, false), row(0.97, true), row(0.99, true),  // 90-100 %: 3/4, mean 0.965
                                     row(0.55, true), row(0.51, false),                                     // 50-60 %: 1/2, mean 0.53
                                     row(1.0, true)};                                                       // 1.0 goes in the top bin
  ExampleResult refused = row(0.9, false);
  refused.error = "refused";
  rows.push_back(refused);
  ExampleResult other = row(0.1, true);
  other.engine = Engine::HDCG;
  rows.push_back(other);
  Calibration c = calibration(rows, Engine::DCG);
  EXPECT_EQ(c.examples, 7);
  ASSERT_EQ(c.bins.size(), 2u);
  EXPECT_DOUBLE_EQ(c.bins[0].low, 0.5);
  EXPECT_EQ(c.bins[0].examples, 2);
  EXPECT_EQ(c.bins[0].correct, 1);
  EXPECT_NEAR(c.bins[0].mean_confidence, 0.53, 1e-12);
  EXPECT_EQ(c.bins[1].examples, 5);
  EXPECT_EQ(c.bins[1].correct, 4);
  double top_mean = (0.95 + 0.95 + 0.97 + 0.99 + 1.0) / 5;
  EXPECT_NEAR(c.bins[1].mean_confidence, top_mean, 1e-12);
  EXPECT_NEAR(c.ece, 2.0 / 7 * std::fabs(0.5 - 0.53) + 5.0 / 7 * std::fabs(0.8 - top_mean), 1e-12);
  // A confidence is a share of the kept solutions: in [0, 1], and 1 with a beam of one.
  Schema s = test::navigation_schema();
  Example office = go_to("office", "r4");
  Model m = train({&office}, s, TrainOptions{});
  for (int beam : {1, 4}) {
    EngineOptions opt;
    opt.beam = beam;
    ExampleResult r = evaluate(m, s, {&office}, {Engine::DCG}, opt)[0];
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_GT(r.confidence, 0.0);
    EXPECT_LE(r.confidence, 1.0);
    if (beam == 1) {
      EXPECT_DOUBLE_EQ(r.confidence, 1.0);
    }
  }
}
