// The training panel driven headless, as a person uses it: Train, watch the
// progress over frames, Cancel (the old model stays), Train to the end (a
// new model generation, which the evaluation panel then uses).
#include "viz/training_panel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "../test_util.h"
#include "ui_driver.h"
#include "viz/evaluation_panel.h"

using namespace hdcg;

struct TrainingPanelTest : ::testing::Test {
  test::UiDriver ui{ImVec2(1200, 500)};
  Session s;
  viz::TrainingPanel panel;
  viz::EvaluationPanel eval;
  viz::ImmediateHost host;
  bool show_eval = false;
  std::function<void()> body = [this] {
    s.poll();
    if (show_eval) eval.draw(s, host);
    else panel.draw(s, host);
  };
  void SetUp() override {
    s.open(test::source_dir() + "/assets/corpus/navigation");
    s.wait_for_jobs();
    ui.frame(body);
  }
  static ImVec2 mid(ImVec2 a, ImVec2 b) { return ImVec2((a.x + b.x) / 2, (a.y + b.y) / 2); }
  float training_fraction() {
    for (const auto& t : s.tasks())
      if (t.name == "training") return t.progress.fraction;
    return -1;
  }
  void frames_until(const std::function<bool()>& done) {
    for (int i = 0; i < 20000 && !done(); ++i) {
      ui.frame(body);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ui.frame(body);
  }
};

TEST_F(TrainingPanelTest, ProgressAdvancesCancelKeepsTheOldModelAndACompleteRunSwapsItIn) {
  s.train_options.max_iterations = 100000;
  s.train_options.tolerance = 1e-12;
  ui.click(mid(panel.train_min, panel.train_max), body);
  ASSERT_TRUE(s.task_running("training")) << "the Train button started the task";
  ASSERT_NE(panel.curve, nullptr);
  frames_until([&] { return panel.curve->size() >= 2; });
  size_t seen = panel.curve->size();
  frames_until([&] { return panel.curve->size() >= seen + 3; });
  EXPECT_GT(panel.curve->size(), seen) << "progress advances over frames";
  EXPECT_GT(training_fraction(), 0.0f);
  ui.click(mid(panel.cancel_min, panel.cancel_max), body);
  frames_until([&] { return !s.task_running("training"); });
  EXPECT_EQ(s.model(), nullptr) << "cancelled: the old model (none) stays";
  EXPECT_EQ(s.model_generation(), 0);
  EXPECT_NE(s.status.current()->text.find("cancelled"), std::string::npos);
  // Train again, to completion.
  s.train_options.max_iterations = 25;
  s.train_options.tolerance = 1e-5;
  ui.click(mid(panel.train_min, panel.train_max), body);
  frames_until([&] { return !s.task_running("training"); });
  ASSERT_NE(s.model(), nullptr);
  EXPECT_EQ(s.model_generation(), 1);
  ASSERT_NE(panel.last, nullptr) << "the panel shows the finished run's reports";
  EXPECT_EQ(panel.last->examples, 77);
  EXPECT_GT(panel.last->symbols.iterations, 0);
  // The evaluation panel evaluates the new model.
  show_eval = true;
  ui.frame(body);
  ui.click(mid(eval.run_min, eval.run_max), body);
  frames_until([&] { return eval.result != nullptr && !s.task_running("evaluation"); });
  ASSERT_NE(eval.result, nullptr);
  EXPECT_EQ(eval.result->model_generation, 1);
  EXPECT_EQ(eval.result->rows.size(), 2u * 77);
}

TEST_F(TrainingPanelTest, OptionsOutOfRangeDisableTrain) {
  s.train_options.lambda = -1;
  ui.frame(body);
  ui.click(mid(panel.train_min, panel.train_max), body);
  EXPECT_FALSE(s.task_running("training"));
  EXPECT_EQ(panel.curve, nullptr);
}

TEST_F(TrainingPanelTest, ClickingAnEvaluationRowOpensThatExample) {
  TrainOptions quick;
  quick.max_iterations = 20;
  ASSERT_EQ(start_training(s, quick, {}, nullptr), "");
  frames_until([&] { return !s.task_running("training"); });
  show_eval = true;
  eval.hdcg = false;
  s.training_selection.exclude_every = 7;
  eval.held_out = true;
  ui.frame(body);
  ui.click(mid(eval.run_min, eval.run_max), body);
  frames_until([&] { return eval.result != nullptr && !s.task_running("evaluation"); });
  ASSERT_NE(eval.result, nullptr);
  ASSERT_EQ(eval.result->rows.size(), 77u / 7);
  ASSERT_FALSE(eval.shown.empty());
  // The first row of the table (sorted by instruction): under the header.
  float row_h = ImGui::GetTextLineHeight() + ImGui::GetStyle().CellPadding.y * 2;
  ui.click(ImVec2(eval.table_min.x + 40, eval.table_min.y + row_h * 1.5f), body);
  const ExampleResult& first = eval.result->rows[static_cast<size_t>(eval.shown[0])];
  int entry = eval.result->entry[static_cast<size_t>(first.index)];
  EXPECT_EQ(s.shown_example(), entry);
  EXPECT_EQ(s.doc.path(), first.file);
}

TEST_F(TrainingPanelTest, EvaluationWarnsWhenTheHeldOutPartTrainedTheModelAndCrossValidationUsesTheTrainingOptions) {
  // Found trying it: a model trained on all 77 examples reported 100 % on "held out" examples; cross-validation
  // ignored the Training tab's options.
  s.train_options.max_iterations = 20;
  ASSERT_EQ(start_training(s, s.train_options, {}, nullptr), "");
  frames_until([&] { return !s.task_running("training"); });
  s.training_selection.exclude_every = 5;
  show_eval = true;
  eval.held_out = true;
  eval.hdcg = false;
  ui.frame(body);
  ui.click(mid(eval.run_min, eval.run_max), body);
  frames_until([&] { return eval.result != nullptr && !s.task_running("evaluation"); });
  ASSERT_NE(eval.result, nullptr);
  EXPECT_EQ(eval.result->trained_on_overlap, 77 / 5) << "every held-out example trained this model";
  // Trained with the hold-out: no overlap.
  ASSERT_EQ(start_training(s, s.train_options, s.training_selection, nullptr), "");
  frames_until([&] { return !s.task_running("training"); });
  eval.result.reset();
  ui.click(mid(eval.run_min, eval.run_max), body);
  frames_until([&] { return eval.result != nullptr && !s.task_running("evaluation"); });
  ASSERT_NE(eval.result, nullptr);
  EXPECT_EQ(eval.result->trained_on_overlap, 0);
  // Cross-validation trains with the Training tab's options: without the rule model, HDCG is refused per example.
  s.train_options.train_rules = false;
  eval.hdcg = true;
  eval.dcg = false;
  eval.folds = 2;
  eval.result.reset();
  ui.frame(body);
  ui.click(mid(eval.run_min, eval.run_max), body);
  frames_until([&] { return eval.result != nullptr && !s.task_running("evaluation"); });
  ASSERT_NE(eval.result, nullptr);
  ASSERT_EQ(eval.result->rows.size(), 77u) << "the held-out box does not apply to cross-validation";
  EXPECT_NE(eval.result->rows[0].error.find("no rule model"), std::string::npos);
}
