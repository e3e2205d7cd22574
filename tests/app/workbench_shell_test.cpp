// The workbench shell driven headless: shortcuts, the unsaved-changes prompt, settings.
#include "app/workbench.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "../test_util.h"
#include "../viz/ui_driver.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

struct Shell : ::testing::Test {
  fs::path dir;
  void SetUp() override {
    dir = fs::temp_directory_path() /
          (std::string("hdcg_shell_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    setenv("HDCG_CONFIG_DIR", (dir / "config").c_str(), 1);
    write_file_atomic((dir / "w.json").string(), world_to_json_text(test::fig2_world()));
  }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(Shell, ShortcutsUndoAndRedoAndQuitAsksWhenThereAreUnsavedChanges) {
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "w.json").string());
  auto body = [&] {};
  auto frame = [&] {
    ImGui::NewFrame();
    wb.draw(ImVec2(1300, 800));
    ImGui::Render();
  };
  frame();
  ASSERT_EQ(wb.doc.world.entities.size(), 8u);
  wb.doc.execute(remove_entities({"r7"}));
  EXPECT_TRUE(wb.doc.dirty());
  // Ctrl+Z undoes, Ctrl+Y redoes (GLFW letter keys are their ASCII codes).
  ImGuiIO& io = ImGui::GetIO();
  auto chord = [&](int key) {
    io.KeyCtrl = true;
    io.KeysDown[key] = true;
    frame();
    io.KeysDown[key] = false;
    io.KeyCtrl = false;
    frame();
  };
  chord('Z');
  EXPECT_NE(wb.doc.world.find("r7"), nullptr);
  EXPECT_FALSE(wb.doc.dirty());
  chord('Y');
  EXPECT_EQ(wb.doc.world.find("r7"), nullptr);
  // Quitting with unsaved changes asks instead of quitting.
  EXPECT_FALSE(wb.request_quit());
  frame();
  EXPECT_TRUE(ImGui::IsPopupOpen("Unsaved changes", ImGuiPopupFlags_AnyPopupId));
  EXPECT_FALSE(wb.quit_now());
  (void)body;
  // Saving (Ctrl+S) writes the world; then quitting is immediate.
  ui.key(ImGuiKey_Escape, [&] { wb.draw(ImVec2(1300, 800)); });
  chord('S');
  EXPECT_FALSE(wb.doc.dirty()) << wb.status;
  EXPECT_EQ(read_world((dir / "w.json").string()).entities.size(), 7u);
  EXPECT_TRUE(wb.request_quit());
}

TEST_F(Shell, SettingsPersistBetweenRuns) {
  {
    test::UiDriver ui;
    app::Workbench wb((dir / "w.json").string());
    wb.settings.left = 321;
    wb.settings.font_scale = 1.5f;
    wb.settings.save();
  }
  app::Settings s;
  s.load();
  EXPECT_FLOAT_EQ(s.left, 321);
  EXPECT_FLOAT_EQ(s.font_scale, 1.5f);
  ASSERT_FALSE(s.recent.empty());
  EXPECT_EQ(s.recent.front(), (dir / "w.json").string());
}
