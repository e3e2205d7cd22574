// The corpus panel driven headless: the highlighted row is the example shown,
// filtering, and the list of files that did not load.
#include "viz/corpus_panel.h"

#include <gtest/gtest.h>
#include <imgui_internal.h>

#include "../test_util.h"
#include "ui_driver.h"

using namespace hdcg;

// A host that remembers the action instead of running it: the unsaved-changes prompt is open.
struct DeferringHost : viz::PanelHost {
  std::function<void()> pending;
  void guard(std::function<void()> a) override { pending = std::move(a); }
};

struct CorpusPanelTest : ::testing::Test {
  test::UiDriver ui{ImVec2(700, 600)};
  Session session;
  viz::CorpusPanel panel;
  DeferringHost host;
  std::function<void()> body = [this] {
    session.poll();
    panel.draw(session, host);
  };
  void SetUp() override {
    session.open(test::source_dir() + "/assets/corpus/navigation");
    session.wait_for_jobs();
    ui.frame(body);
  }
  ImVec2 row(int r) const {
    float h = ImGui::GetFontSize() + ImGui::GetStyle().CellPadding.y * 2;
    return ImVec2(panel.filter_min.x + 80, panel.filter_max.y + ImGui::GetStyle().ItemSpacing.y + h * (static_cast<float>(r) + 1.5f));
  }
};

TEST_F(CorpusPanelTest, AClickAsksTheHostAndOnlyAnOpenedExampleIsHighlighted) {
  ASSERT_EQ(session.shown_example(), 0);
  ASSERT_GT(panel.rows.size(), 3u);
  int third = panel.rows[2];
  ui.click(row(2), body);
  ASSERT_TRUE(host.pending) << "the click went through the unsaved-changes guard";
  EXPECT_EQ(session.shown_example(), 0) << "nothing changes until the prompt says so";
  host.pending();  // the user chose Discard
  host.pending = nullptr;
  ui.frame(body);
  EXPECT_EQ(session.shown_example(), third);
  EXPECT_EQ(session.doc.path(), session.corpus()->entries[static_cast<size_t>(third)].example.source_path);
}

TEST_F(CorpusPanelTest, TheFilterKeepsMatchingInstructionsOnly) {
  size_t all = panel.rows.size();
  EXPECT_EQ(all, session.corpus()->entries.size());
  ui.click(ImVec2((panel.filter_min.x + panel.filter_max.x) / 2, (panel.filter_min.y + panel.filter_max.y) / 2), body);
  ui.type("STAIRS", body);
  ui.frame(body);
  ASSERT_GT(panel.rows.size(), 0u);
  EXPECT_LT(panel.rows.size(), all);
  for (int i : panel.rows) {
    std::string text = session.corpus()->entries[static_cast<size_t>(i)].example.instruction;
    EXPECT_NE(text.find("stair"), std::string::npos) << text;
  }
}

TEST_F(CorpusPanelTest, FilesThatDidNotLoadAreListed) {
  session.open(test::source_dir() + "/tests/data/bad");
  session.wait_for_jobs();
  ui.frame(body);
  ASSERT_FALSE(session.corpus()->issues.empty());
  EXPECT_FALSE(panel.show_issues);
  ui.click(ImVec2((panel.issues_min.x + panel.issues_max.x) / 2, (panel.issues_min.y + panel.issues_max.y) / 2), body);
  EXPECT_TRUE(panel.show_issues);
  ui.frame(body);
  // One line per file that did not load, in a child window under the table.
  ImGuiWindow* list = nullptr;
  for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
    if (std::string(w->Name).find("/issues") != std::string::npos) list = w;
  ASSERT_NE(list, nullptr);
  EXPECT_GE(list->ContentSize.y, ImGui::GetTextLineHeight() * static_cast<float>(session.corpus()->issues.size()));
}
