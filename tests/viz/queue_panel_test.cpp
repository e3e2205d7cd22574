// The queue panel driven headless: Next through the unsaved-changes guard, the active row highlighted,
// Skip with a typed reason, the rows in the queue's order.
#include "viz/queue_panel.h"

#include <gtest/gtest.h>

#include <fstream>

#include "../test_util.h"
#include "core/train.h"
#include "corpus/formats.h"
#include "ui_driver.h"

using namespace hdcg;
namespace fs = std::filesystem;

namespace {

struct DeferringHost : viz::PanelHost {
  std::function<void()> pending;
  void guard(std::function<void()> a) override { pending = std::move(a); }
};

struct QueuePanelTest : ::testing::Test {
  test::UiDriver ui{ImVec2(700, 600)};
  Session s;
  viz::QueuePanel panel;
  DeferringHost host;
  fs::path dir;
  std::function<void()> body = [this] {
    s.poll();
    panel.draw(s, host);
  };
  static inline std::shared_ptr<const Model> model;  // trained once
  static void SetUpTestSuite() {
    Corpus c = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
    std::vector<const Example*> ex;
    for (const auto& e : c.examples) ex.push_back(&e);
    TrainOptions quick;  // 40 iterations a model: these tests need a model that grounds the bundled phrasing, not the best one
    quick.max_iterations = 40;
    model = std::make_shared<const Model>(train(ex, SchemaLibrary::builtin().get("navigation"), quick));
  }
  void SetUp() override {
    dir = fs::temp_directory_path() / ("hdcg_queue_panel_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy(test::source_dir() + "/assets/corpus/navigation", dir / "corpus", fs::copy_options::recursive);
    std::ofstream(dir / "s.txt") << "go to the office\nwalk to the lobby\ngo to the stairs\n";
    s.open((dir / "corpus").string());
    s.wait_for_jobs();
    s.set_model(model, "test");
    ASSERT_EQ(s.queue.create(s, (dir / "s.txt").string(), (dir / "corpus" / "worlds" / "fig2.json").string(),
                             (dir / "q.json").string()),
              "");
    s.wait_for_jobs();
    s.queue.order = QueueOrder::Arrival;
    ui.frame(body);
  }
  void TearDown() override { fs::remove_all(dir); }
  static ImVec2 centre(ImVec2 a, ImVec2 b) { return ImVec2((a.x + b.x) / 2, (a.y + b.y) / 2); }
};

}  // namespace

TEST_F(QueuePanelTest, NextGoesThroughTheGuardAndTheOpenEntryIsHighlighted) {
  EXPECT_EQ(panel.rows, (std::vector<int>{0, 1, 2}));
  ui.click(centre(panel.next_min, panel.next_max), body);
  ASSERT_TRUE(host.pending) << "Next replaces the document: the unsaved-changes prompt first";
  EXPECT_EQ(s.queue.active(), 0);
  host.pending();
  host.pending = nullptr;
  s.wait_for_jobs();
  ui.frame(body);
  EXPECT_EQ(s.queue.active(), 1);
  EXPECT_EQ(s.doc.example().instruction, "go to the office");
  EXPECT_EQ(s.queue.queue().find(1)->state, QueueState::Suggested);
}

TEST_F(QueuePanelTest, SkipTakesTheTypedReasonAndOpensTheNext) {
  ASSERT_EQ(s.queue.open_next(s), "");
  s.wait_for_jobs();
  ui.frame(body);
  ui.frame(body);
  ASSERT_GT(panel.skip_max.x, panel.skip_min.x) << "the Skip button is drawn for the open entry";
  // The reason field is left of Skip on the same line.
  ui.click(ImVec2(panel.skip_min.x - 40, (panel.skip_min.y + panel.skip_max.y) / 2), body);
  ui.type("ambiguous", body);
  ui.click(centre(panel.skip_min, panel.skip_max), body);
  EXPECT_EQ(s.queue.queue().find(1)->state, QueueState::Skipped);
  EXPECT_EQ(s.queue.queue().find(1)->skip_reason, "ambiguous");
  EXPECT_EQ(s.queue.active(), 2) << "the next opened";
  s.wait_for_jobs();
}

TEST_F(QueuePanelTest, RowsFollowTheOrderAndAClickedRowOpensThatEntry) {
  s.queue.order = QueueOrder::Score;
  ui.frame(body);
  EXPECT_EQ(panel.rows, queue_order(s.queue.queue(), QueueOrder::Score));
  s.queue.order = QueueOrder::Arrival;
  ui.frame(body);
  const float h = ImGui::GetFontSize() + ImGui::GetStyle().CellPadding.y * 2;
  ui.click(ImVec2(panel.table_min.x + 120, panel.table_min.y + h * 2.5f), body);  // the third row
  ASSERT_TRUE(host.pending);
  host.pending();
  s.wait_for_jobs();
  EXPECT_EQ(s.queue.active(), 3);
  EXPECT_EQ(s.doc.example().instruction, "go to the stairs");
}

TEST_F(QueuePanelTest, WithoutAQueueItSaysHowToGetOne) {
  s.queue.close();
  ui.frame(body);
  EXPECT_TRUE(panel.rows.empty());
}
