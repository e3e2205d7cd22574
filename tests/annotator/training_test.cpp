// Training and evaluation as session tasks: the curve while it runs, the
// model swap, cancel, refusals. Also run under ThreadSanitizer (tsan preset).
#include "annotator/training.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "../test_util.h"
#include "corpus/formats.h"

using namespace hdcg;

struct TrainingTest : ::testing::Test {
  Session s;
  void SetUp() override {
    s.open(test::source_dir() + "/assets/corpus/navigation");
    s.wait_for_jobs();
    ASSERT_GT(s.corpus()->entries.size(), 50u);
  }
  // The UI thread's view while the task runs: polls, reads progress and the curve, as frames would.
  void run_frames(const std::shared_ptr<TrainingCurve>& curve, std::vector<float>* fractions = nullptr) {
    while (s.busy()) {
      s.poll();
      for (const auto& t : s.tasks())
        if (fractions && t.name == "training") fractions->push_back(t.progress.fraction);
      if (curve) (void)curve->points();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    s.poll();
  }
};

TEST_F(TrainingTest, TrainingSwapsInANewModelAndTheCurveGrowsWhileItRuns) {
  TrainOptions opt;
  opt.max_iterations = 40;
  auto curve = std::make_shared<TrainingCurve>();
  long before = s.model_generation();
  ASSERT_EQ(start_training(s, opt, {}, curve), "");
  EXPECT_TRUE(s.task_running("training"));
  std::vector<float> fractions;
  run_frames(curve, &fractions);
  ASSERT_NE(s.model(), nullptr);
  EXPECT_EQ(s.model_generation(), before + 1);
  EXPECT_TRUE(s.model()->has_rule_model());
  EXPECT_EQ(s.model()->training_examples, static_cast<int>(s.corpus()->entries.size()));
  auto pts = curve->points();
  ASSERT_GT(pts.size(), 10u);
  EXPECT_EQ(pts.front().model, 0);
  EXPECT_EQ(pts.back().model, 1) << "the rule model trains after the symbol model";
  EXPECT_LT(pts[5].objective, pts[0].objective) << "the objective falls";
  for (size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i] + 1e-6f, fractions[i - 1]) << "progress never goes back";
}

TEST_F(TrainingTest, CancelKeepsTheOldModel) {
  TrainOptions quick;
  quick.max_iterations = 5;
  ASSERT_EQ(start_training(s, quick, {}, nullptr), "");
  run_frames(nullptr);
  std::shared_ptr<const Model> old = s.model();
  long gen = s.model_generation();
  TrainOptions slow;
  slow.max_iterations = 100000;
  slow.tolerance = 1e-12;
  auto curve = std::make_shared<TrainingCurve>();
  ASSERT_EQ(start_training(s, slow, {}, curve), "");
  while (curve->size() < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  s.cancel_task("training");
  run_frames(curve);
  EXPECT_EQ(s.model(), old);
  EXPECT_EQ(s.model_generation(), gen);
  EXPECT_EQ(s.status.current()->level, StatusLevel::Warning);
  EXPECT_NE(s.status.current()->text.find("cancelled"), std::string::npos);
}

TEST_F(TrainingTest, RefusalsNameTheReasonAndStartNothing) {
  TrainOptions bad;
  bad.lambda = -1;
  EXPECT_NE(start_training(s, bad, {}, nullptr).find("lambda must be between"), std::string::npos);
  EXPECT_FALSE(s.busy());
  EXPECT_NE(start_training(s, TrainOptions{}, {0, "no instruction says this"}, nullptr).find("no examples"), std::string::npos);
  EvaluationRequest req;
  EXPECT_NE(start_evaluation(s, req, nullptr).find("no model"), std::string::npos);
  TrainOptions dcg;
  dcg.train_rules = false;
  dcg.max_iterations = 5;
  ASSERT_EQ(start_training(s, dcg, {}, nullptr), "");
  run_frames(nullptr);
  EXPECT_NE(start_evaluation(s, req, nullptr).find("no rule model"), std::string::npos);
}

TEST_F(TrainingTest, EvaluationOfTheHeldOutPartMapsRowsToCorpusEntries) {
  TrainOptions opt;
  opt.max_iterations = 30;
  TrainingSelection sel{5, ""};
  ASSERT_EQ(start_training(s, opt, sel, nullptr), "");
  run_frames(nullptr);
  EXPECT_EQ(s.model()->training_examples, static_cast<int>(s.corpus()->entries.size() - s.corpus()->entries.size() / 5));
  EvaluationRequest req;
  req.held_out_only = true;
  req.selection = sel;
  std::shared_ptr<const EvaluationOutcome> got;
  ASSERT_EQ(start_evaluation(s, req, [&](Session&, std::shared_ptr<const EvaluationOutcome> r) { got = r; }), "");
  run_frames(nullptr);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->rows.size(), 2 * (s.corpus()->entries.size() / 5));
  for (const auto& r : got->rows) {
    int entry = got->entry[static_cast<size_t>(r.index)];
    EXPECT_EQ((entry + 1) % 5, 0);
    EXPECT_EQ(r.file, s.corpus()->entries[static_cast<size_t>(entry)].example.source_path);
    EXPECT_EQ(r.error, "");
  }
  EXPECT_EQ(got->model_generation, s.model_generation());
}

TEST_F(TrainingTest, CrossValidationFromTheSessionGivesPerFoldRows) {
  EvaluationRequest req;
  req.folds = 3;
  req.engines = {Engine::DCG};
  req.train.max_iterations = 20;
  std::shared_ptr<const EvaluationOutcome> got;
  ASSERT_EQ(start_evaluation(s, req, [&](Session&, std::shared_ptr<const EvaluationOutcome> r) { got = r; }), "");
  run_frames(nullptr);
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->rows.size(), s.corpus()->entries.size());
  for (const auto& r : got->rows) EXPECT_EQ(r.fold, r.index % 3);
}

TEST_F(TrainingTest, ModelFilesRoundTripAndBadOnesAreRefusedWithTheReason) {
  TrainOptions quick;
  quick.max_iterations = 10;
  ASSERT_EQ(start_training(s, quick, {}, nullptr), "");
  run_frames(nullptr);
  EXPECT_TRUE(s.model_unsaved());
  std::filesystem::path d = test::test_dir("hdcg_training_models_");
  std::filesystem::create_directories(d);
  ASSERT_EQ(save_model(s, (d / "m.json").string()), "");
  EXPECT_FALSE(s.model_unsaved());
  long gen = s.model_generation();
  std::shared_ptr<const Model> before = s.model();
  ASSERT_EQ(open_model(s, (d / "m.json").string()), "");
  EXPECT_EQ(s.model_generation(), gen + 1);
  EXPECT_EQ(s.model()->symbols.w, before->symbols.w);
  EXPECT_EQ(s.model_trained_on(), nullptr) << "from a file: which examples trained it is unknown";
  hdcg::write_file_atomic((d / "empty.json").string(), "");
  EXPECT_NE(open_model(s, (d / "empty.json").string()).find("empty, not a model"), std::string::npos);
  EXPECT_EQ(s.model_generation(), gen + 1) << "a refused file leaves the model as it was";
  std::filesystem::remove_all(d);
}
