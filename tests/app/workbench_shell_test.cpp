// The workbench shell driven headless, as a person would: shortcuts, the
// unsaved-changes prompt, the status bar, saving, settings, the panel table.
#include "app/workbench.h"

#include <gtest/gtest.h>
#include <imgui_internal.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../test_util.h"
#include "../viz/ui_driver.h"
#include "corpus/formats.h"
#include "annotator/autosave.h"
#include "annotator/training.h"
#include "viz/annotation_panel.h"
#include "viz/corpus_panel.h"
#include "viz/guide_panel.h"
#include "viz/map_canvas.h"

using namespace hdcg;
namespace fs = std::filesystem;

struct Shell : ::testing::Test {
  fs::path dir;
  std::string corpus = test::source_dir() + "/assets/corpus/navigation";
  void SetUp() override {
    dir = test::test_dir("hdcg_shell_");
    setenv("HDCG_CONFIG_DIR", (dir / "config").c_str(), 1);
    write_file_atomic((dir / "w.json").string(), world_to_json_text(test::fig2_world()));
  }
  void TearDown() override { fs::remove_all(dir); }
};

// Draws the whole workbench each frame, as the window does.
struct Frames {
  app::Workbench& wb;
  ImVec2 size;
  void operator()() const {
    ImGui::NewFrame();
    wb.draw(size);
    ImGui::Render();
  }
  void chord(int key, bool shift = false) const {  // GLFW letter keys are their ASCII codes
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = true, io.KeyShift = shift;
    io.KeysDown[key] = true;
    (*this)();
    io.KeysDown[key] = false;
    io.KeyCtrl = io.KeyShift = false;
    (*this)();
  }
  void key(ImGuiKey k) const {
    ImGuiIO& io = ImGui::GetIO();
    io.KeysDown[io.KeyMap[k]] = true;
    (*this)();
    io.KeysDown[io.KeyMap[k]] = false;
    (*this)();
  }
  // Clicks the button `label` of the open popup `popup`, found where the mouse hovers it (as a person aims).
  bool click_button(const char* popup, const char* label) const {
    ImGuiWindow* w = ImGui::FindWindowByName(popup);
    if (!w) return false;
    ImGuiID id = w->GetID(label);
    ImGuiIO& io = ImGui::GetIO();
    for (float y = w->Pos.y + 2; y < w->Pos.y + w->Size.y; y += 5)
      for (float x = w->Pos.x + 2; x < w->Pos.x + w->Size.x; x += 8) {
        io.MousePos = ImVec2(x, y);
        (*this)();
        if (ImGui::GetHoveredID() == id) {
          io.MouseDown[0] = true;
          (*this)();
          io.MouseDown[0] = false;
          (*this)();
          return true;
        }
      }
    return false;
  }
  void click(ImVec2 p) const {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = p;
    (*this)();
    io.MouseDown[0] = true;
    (*this)();
    io.MouseDown[0] = false;
    (*this)();
  }
};

TEST_F(Shell, ShortcutsUndoAndRedoAndQuitAsksWhenThereAreUnsavedChanges) {
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "w.json").string());
  Frames frame{wb, ImVec2(1300, 800)};
  ExampleDocument& doc = wb.session().doc;
  frame();
  ASSERT_EQ(doc.world().entities.size(), 8u);
  doc.execute(remove_entities({"r7"}));
  EXPECT_TRUE(doc.dirty());
  frame.chord('Z');
  EXPECT_NE(doc.world().find("r7"), nullptr);
  EXPECT_FALSE(doc.dirty());
  frame.chord('Y');
  EXPECT_EQ(doc.world().find("r7"), nullptr);
  // Quitting with unsaved changes asks instead of quitting.
  EXPECT_FALSE(wb.request_quit());
  frame();
  EXPECT_TRUE(ImGui::IsPopupOpen("Unsaved changes", ImGuiPopupFlags_AnyPopupId));
  EXPECT_FALSE(wb.quit_now());
  frame.key(ImGuiKey_Escape);
  EXPECT_FALSE(ImGui::IsPopupOpen("Unsaved changes", ImGuiPopupFlags_AnyPopupId));
  // Saving (Ctrl+S) writes the world; then quitting is immediate.
  frame.chord('S');
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(read_world((dir / "w.json").string()).entities.size(), 7u);
  EXPECT_TRUE(wb.request_quit());
}

TEST_F(Shell, TheStatusBarShowsEachNewMessageNotTheLastMapMessage) {
  // Bug 2: after a map edit, "saved", "undo" and open errors never appeared.
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "w.json").string());
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  auto* map = wb.panel_as<viz::MapCanvas>("map");
  ASSERT_NE(map, nullptr);
  map->tool = viz::MapCanvas::Tool::AddObject;
  frame.click(map->to_screen({12, 1}));
  ASSERT_NE(wb.session().doc.world().find("o1"), nullptr);
  EXPECT_EQ(wb.session().status.current()->text, "added object o1");
  frame.chord('S');
  EXPECT_EQ(wb.session().status.current()->text, "saved " + (dir / "w.json").string());
  frame.chord('Z');
  EXPECT_EQ(wb.session().status.current()->text, "undid add object o1");
  // A refused save shows its reason, and it stays until dismissed.
  wb.session().doc.execute(add_entity(test::fig2_world().entities[0]));  // a second r1
  frame.chord('S');
  ASSERT_EQ(wb.session().status.current()->level, StatusLevel::Error);
  EXPECT_NE(wb.session().status.current()->text.find("duplicate entity id 'r1'"), std::string::npos);
  frame.chord('Z');
  EXPECT_EQ(wb.session().status.current()->level, StatusLevel::Error);
}

TEST_F(Shell, DiscardWithAFailingOpenKeepsTheEditsTheHistoryAndTheUnsavedMarker) {
  // Bug 4: move an object, open a path that does not exist, Discard: the edit stayed, the marker and history went.
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "w.json").string());
  Frames frame{wb, ImVec2(1300, 800)};
  ExampleDocument& doc = wb.session().doc;
  frame();
  doc.execute(move_entities({"robot"}, 1, 0));
  std::string missing = (dir / "gone.json").string();
  wb.guard([&] { wb.session().open(missing); });
  frame();
  ASSERT_TRUE(ImGui::IsPopupOpen("Unsaved changes", ImGuiPopupFlags_AnyPopupId));
  ASSERT_TRUE(frame.click_button("Unsaved changes", "Discard"));
  EXPECT_FALSE(ImGui::IsPopupOpen("Unsaved changes", ImGuiPopupFlags_AnyPopupId));
  EXPECT_TRUE(doc.dirty()) << "the edit is still there and still unsaved";
  EXPECT_TRUE(doc.history().can_undo());
  EXPECT_DOUBLE_EQ(doc.world().find("robot")->position.x, test::fig2_world().find("robot")->position.x + 1);
  ASSERT_EQ(wb.session().status.current()->level, StatusLevel::Error);
  EXPECT_NE(wb.session().status.current()->text.find("gone.json"), std::string::npos);
}

TEST_F(Shell, CancelInThePromptLeavesTheShownExampleHighlighted) {
  // Bug 7: the clicked row stayed highlighted while the old example was shown.
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb(corpus);
  wb.session().wait_for_jobs();
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  ASSERT_EQ(wb.session().shown_example(), 0);
  std::string shown = wb.session().doc.path();
  wb.session().doc.execute(move_entities({"r1"}, 1, 0));
  auto* corpus_panel = wb.panel_as<viz::CorpusPanel>("corpus");
  ASSERT_NE(corpus_panel, nullptr);
  ASSERT_GT(corpus_panel->rows.size(), 3u);
  // The third row of the table: under the filter, the header and two rows.
  ImVec2 row(corpus_panel->filter_min.x + 60, corpus_panel->filter_max.y + ImGui::GetFrameHeightWithSpacing() * 3.1f);
  frame.click(row);
  ASSERT_TRUE(ImGui::IsPopupOpen("Unsaved changes", ImGuiPopupFlags_AnyPopupId));
  frame.key(ImGuiKey_Escape);  // Cancel
  EXPECT_FALSE(ImGui::IsPopupOpen("Unsaved changes", ImGuiPopupFlags_AnyPopupId));
  EXPECT_EQ(wb.session().shown_example(), 0) << "the highlighted row is the example shown";
  EXPECT_EQ(wb.session().doc.path(), shown);
  EXPECT_TRUE(wb.session().doc.dirty());
}

TEST_F(Shell, CtrlFFocusesTheCorpusFilter) {
  // Bug 6: advertised in the filter's placeholder, did nothing.
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb(corpus);
  wb.session().wait_for_jobs();
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  auto* cp = wb.panel_as<viz::CorpusPanel>("corpus");
  size_t all = cp->rows.size();
  frame.chord('F');
  ImGui::GetIO().AddInputCharactersUTF8("kitchen");
  frame();
  frame();
  EXPECT_STREQ(cp->filter, "kitchen");
  EXPECT_LT(cp->rows.size(), all);
  EXPECT_GT(cp->rows.size(), 0u);
}

TEST_F(Shell, NewWorldAndNewExampleFromTheKeyboard) {
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "w.json").string());
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  frame.chord('N');  // new example on the open world
  EXPECT_EQ(wb.session().doc.world(), test::fig2_world());
  EXPECT_FALSE(wb.session().doc.has_tree());
  frame.chord('N', true);  // new world
  EXPECT_EQ(wb.session().doc.world().entities.size(), 1u);
  EXPECT_NE(wb.session().doc.world().robot(), nullptr);
  // Save as opens the file dialog in the document's folder, never the process's working directory.
  wb.session().open((dir / "w.json").string());
  frame.chord('S', true);
  EXPECT_TRUE(wb.dialog().is_open());
  EXPECT_EQ(fs::path(wb.dialog().dir()), dir);
}

TEST_F(Shell, LayoutFitsFrom1024x640To2560x1440) {
  for (ImVec2 size : {ImVec2(1024, 640), ImVec2(2560, 1440)}) {
    test::UiDriver ui(size);
    app::Workbench wb(corpus);
    wb.session().wait_for_jobs();
    Frames frame{wb, size};
    frame();
    frame();
    // The map keeps at least 40 % of the width; every area lies inside the window.
    ImGuiWindow* root = ImGui::FindWindowByName("HDCG Workbench");
    ASSERT_NE(root, nullptr);
    int areas = 0;
    for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
      std::string name = w->Name;
      if (name.find("/area") == std::string::npos || w->ParentWindow != root) continue;
      ++areas;
      EXPECT_GE(w->Pos.x, 0);
      EXPECT_LE(w->Pos.x + w->Size.x, size.x + 1) << name;
      EXPECT_LE(w->Pos.y + w->Size.y, size.y + 1) << name;
      if (name.find("area1") != std::string::npos) {
        EXPECT_GE(w->Size.x, size.x * 0.39f) << "the map area";
      }
    }
    EXPECT_EQ(areas, 4);
  }
}

TEST_F(Shell, ThePanelTableDrivesTheViewMenuAndTheSettings) {
  test::UiDriver ui;
  app::Workbench wb((dir / "w.json").string());
  for (const auto& spec : viz::panel_table()) EXPECT_NE(wb.panel(spec.id), nullptr) << spec.id;
  wb.settings().visible["tree"] = false;
  wb.settings().save();
  app::Settings s;
  s.load();
  EXPECT_FALSE(s.shown(*viz::find_panel("tree")));
  EXPECT_TRUE(s.shown(*viz::find_panel("map")));
}

TEST_F(Shell, SettingsPersistBetweenRuns) {
  {
    test::UiDriver ui;
    app::Workbench wb((dir / "w.json").string());
    wb.settings().left = 321;
    wb.settings().font_scale = 1.5f;
    wb.settings().save();
  }
  app::Settings s;
  s.load();
  EXPECT_FLOAT_EQ(s.left, 321);
  EXPECT_FLOAT_EQ(s.font_scale, 1.5f);
  ASSERT_FALSE(s.recent.empty());
  EXPECT_EQ(s.recent.front(), (dir / "w.json").string());
}

TEST_F(Shell, SavingOverAWorldOtherExamplesShareAsksFirst) {
  // A copy of three examples that share worlds/fig2.json.
  fs::create_directories(dir / "c" / "worlds");
  fs::copy_file(corpus + "/worlds/fig2.json", dir / "c" / "worlds" / "fig2.json");
  for (const char* f : {"fig2_0001.json", "fig2_0002.json", "fig2_0003.json"}) fs::copy_file(corpus + "/" + f, dir / "c" / f);
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "c" / "fig2_0002.json").string());
  wb.session().wait_for_jobs();
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  ASSERT_EQ(wb.session().world_sharers(), 2);
  std::string before = read_file((dir / "c" / "worlds" / "fig2.json").string());
  wb.session().doc.execute(move_entities({"r1"}, 1, 0));
  frame.chord('S');
  ASSERT_TRUE(ImGui::IsPopupOpen("Shared world", ImGuiPopupFlags_AnyPopupId));
  EXPECT_EQ(read_file((dir / "c" / "worlds" / "fig2.json").string()), before) << "nothing written before the answer";
  frame.key(ImGuiKey_Escape);
  EXPECT_TRUE(wb.session().doc.dirty());
  frame.chord('S');
  ASSERT_TRUE(frame.click_button("Shared world", "Save anyway"));
  EXPECT_FALSE(wb.session().doc.dirty());
  EXPECT_NE(read_file((dir / "c" / "worlds" / "fig2.json").string()), before);
}

TEST_F(Shell, TheActionWaitingOnASaveRunsAfterTheSecondQuestion) {
  // Found trying it: unsaved prompt > Save > Shared world > Save anyway saved, but the clicked example never opened.
  fs::create_directories(dir / "c" / "worlds");
  fs::copy_file(corpus + "/worlds/fig2.json", dir / "c" / "worlds" / "fig2.json");
  for (const char* f : {"fig2_0001.json", "fig2_0002.json"}) fs::copy_file(corpus + "/" + f, dir / "c" / f);
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "c" / "fig2_0001.json").string());
  wb.session().wait_for_jobs();
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  wb.session().doc.execute(move_entities({"r1"}, 1, 0));
  int other = wb.session().shown_example() == 0 ? 1 : 0;
  wb.guard([&wb, other] { wb.session().open_example(other); });
  EXPECT_TRUE(wb.animating()) << "a prompt is about to open: the window keeps drawing until it shows";
  frame();
  ASSERT_TRUE(frame.click_button("Unsaved changes", "Save"));
  frame();
  ASSERT_TRUE(ImGui::IsPopupOpen("Shared world", ImGuiPopupFlags_AnyPopupId));
  ASSERT_TRUE(frame.click_button("Shared world", "Save anyway"));
  EXPECT_EQ(wb.session().shown_example(), other);
  EXPECT_FALSE(wb.session().doc.dirty());
}

TEST_F(Shell, QuitAfterSaveAsQuits) {
  // Found trying it: New world, add an object, Ctrl+Q > Save > Save world as: saved, but kept running.
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb("");
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  wb.new_world();
  Entity box;
  box.id = "o1", box.type = "box";
  wb.session().doc.execute(add_entity(box));
  EXPECT_FALSE(wb.request_quit());
  frame();
  ASSERT_TRUE(frame.click_button("Unsaved changes", "Save"));
  frame();
  ASSERT_TRUE(wb.dialog().is_open());
  ImGui::GetIO().AddInputCharactersUTF8((dir / "quitsave").c_str());
  frame();
  frame.key(ImGuiKey_Enter);
  frame();
  EXPECT_TRUE(fs::exists(dir / "quitsave.json"));
  EXPECT_TRUE(wb.quit_now());
}

TEST_F(Shell, NewExampleAfterDiscardStartsFromTheSavedWorld) {
  // Found trying it: Discard kept the world's edits but dropped their unsaved marker.
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "w.json").string());
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  wb.session().doc.execute(remove_entities({"r7"}));
  frame.chord('N');
  ASSERT_TRUE(ImGui::IsPopupOpen("Unsaved changes", ImGuiPopupFlags_AnyPopupId));
  ASSERT_TRUE(frame.click_button("Unsaved changes", "Discard"));
  EXPECT_EQ(wb.session().doc.world(), test::fig2_world());
  EXPECT_FALSE(wb.session().doc.dirty());
  EXPECT_FALSE(wb.session().doc.has_tree());
}

TEST_F(Shell, SaveWithNoChangesWritesNothingAndAsksNothing) {
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "w.json").string());
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  auto before = fs::last_write_time(dir / "w.json");
  frame.chord('S');
  EXPECT_EQ(wb.session().status.current()->text, "no changes to save");
  EXPECT_EQ(fs::last_write_time(dir / "w.json"), before);
  EXPECT_EQ(wb.window_title(), "w.json - HDCG Workbench");
  wb.session().doc.execute(remove_entities({"r7"}));
  EXPECT_EQ(wb.window_title(), "*w.json - HDCG Workbench");
}

TEST_F(Shell, QuittingWithAnUnsavedTrainedModelAsksFirst) {
  // Found trying it: Ctrl+Q right after training lost the model without a word.
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb(corpus);
  wb.session().wait_for_jobs();
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  TrainOptions quick;
  quick.max_iterations = 10;
  ASSERT_EQ(start_training(wb.session(), quick, {}, nullptr), "");
  wb.session().wait_for_jobs();
  ASSERT_TRUE(wb.session().model_unsaved());
  EXPECT_FALSE(wb.request_quit());
  frame();
  ASSERT_TRUE(ImGui::IsPopupOpen("Quit", ImGuiPopupFlags_AnyPopupId));
  frame.key(ImGuiKey_Escape);
  EXPECT_FALSE(wb.quit_now());
  ASSERT_EQ(save_model(wb.session(), (dir / "m.json").string()), "");
  EXPECT_TRUE(wb.request_quit()) << "saved: nothing to ask";
}

// Issue 26, "the model is forgotten": the window reopens the last model file at start (when it fits the
// schema) and keeps the training options (hold out every K) in the settings.
TEST_F(Shell, TheLastModelAndTheTrainingOptionsAreKeptBetweenRuns) {
  const std::string model = (dir / "m.json").string();
  {
    test::UiDriver ui(ImVec2(1300, 800));
    app::Workbench wb(corpus, /*journal=*/true);
    wb.session().wait_for_jobs();
    TrainOptions quick;
    quick.max_iterations = 10;
    ASSERT_EQ(start_training(wb.session(), quick, {}, nullptr), "");
    wb.session().wait_for_jobs();
    ASSERT_EQ(save_model(wb.session(), model), "");
    EXPECT_EQ(wb.session().model_file(), model);
    wb.session().train_options.lambda = 0.05;
    wb.session().training_selection.exclude_every = 5;
    wb.save_settings();
  }
  {
    test::UiDriver ui(ImVec2(1300, 800));
    app::Workbench wb(corpus, /*journal=*/true);
    EXPECT_DOUBLE_EQ(wb.session().train_options.lambda, 0.05);
    EXPECT_EQ(wb.session().training_selection.exclude_every, 5);
    Frames frame{wb, ImVec2(1300, 800)};
    for (int i = 0; i < 3; ++i) wb.session().wait_for_jobs(), frame();
    ASSERT_NE(wb.session().model(), nullptr) << "the last model was not reopened";
    EXPECT_EQ(wb.session().model_file(), model);
    EXPECT_FALSE(wb.session().model_unsaved());
  }
  {
    // A corpus of another schema: the model does not fit it and is left closed, with a word why.
    test::UiDriver ui(ImVec2(1300, 800));
    fs::path other = dir / "other";
    fs::create_directories(other);
    write_file_atomic((other / "w.json").string(), world_to_json_text(test::cone_row_world()));  // objects only: schema h2sl
    app::Workbench wb((other / "w.json").string(), /*journal=*/true);
    Frames frame{wb, ImVec2(1300, 800)};
    for (int i = 0; i < 3; ++i) wb.session().wait_for_jobs(), frame();
    EXPECT_EQ(wb.session().model(), nullptr);
    bool said = false;
    for (const auto& e : wb.session().status.entries()) said |= e.text.find("does not fit") != std::string::npos;
    EXPECT_TRUE(said);
  }
}

TEST_F(Shell, AWarningsGuideLinkOpensTheAnnotationGuideAtItsSection) {
  // An example whose root lost its rules (edited outside the workbench): a stale-rules warning.
  Example ex = read_example(corpus + "/paper_fig6.json");
  ex.tree.rules.clear();
  write_file_atomic((dir / "stale.json").string(), example_to(ex, "json"));
  fs::create_directories(dir / "worlds");
  fs::copy_file(corpus + "/worlds/fig2.json", dir / "worlds" / "fig2.json");
  test::UiDriver ui(ImVec2(1400, 860));
  app::Workbench wb((dir / "stale.json").string());
  Frames frame{wb, ImVec2(1400, 860)};
  wb.session().selection.select_phrase({});
  frame();
  frame();
  EXPECT_FALSE(wb.settings().shown(*viz::find_panel("guide"))) << "hidden until asked for";
  auto* ap = wb.panel_as<viz::AnnotationPanel>("annotation");
  ASSERT_NE(ap, nullptr);
  ASSERT_GE(ap->guide_link.x, 0) << "the warning has a guide link; status: " << (wb.session().status.current() ? wb.session().status.current()->text : "");
  frame.click(ap->guide_link);
  frame();
  frame();
  EXPECT_TRUE(wb.settings().shown(*viz::find_panel("guide")));
  auto* g = wb.panel_as<viz::GuidePanel>("guide");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->error(), "");
  EXPECT_EQ(g->scrolled_to(), "Stale rules");
}

// Issue 27, item 1: a journal whose written_at is a number but no time (1e300) crashed every start.
TEST_F(Shell, AJournalWithAnAbsurdTimeIsOfferedForRestoreWithoutACrash) {
  ExampleDocument d;
  d.reset_world(test::fig2_world(), SchemaLibrary::builtin().find("navigation"), (dir / "w.json").string());
  d.execute(add_entity(test::rect_region("r8", "office", 30, 30, 34, 34)));
  const std::string journal = (dir / "config" / "journal.json").string();
  fs::create_directories(dir / "config");
  ASSERT_EQ(Autosave::write(journal, d, ""), "");
  std::string text = read_file(journal);
  size_t at = text.find("\"written_at\""), colon = text.find(':', at), end = text.find_first_of(",}\n", colon);
  write_file_atomic(journal, text.substr(0, colon + 1) + " 1e300" + text.substr(end));
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb(corpus, /*journal=*/true);
  Frames frame{wb, ImVec2(1300, 800)};
  for (int i = 0; i < 3; ++i) wb.session().wait_for_jobs(), frame();
  ASSERT_TRUE(frame.click_button("Restore unsaved work", "Restore"));
  frame();
  EXPECT_TRUE(wb.session().doc.world().find("r8")) << "the journalled work is back";
  bool said = false;
  for (const auto& e : wb.session().status.entries()) said |= e.text.find("journalled at an unknown time") != std::string::npos;
  EXPECT_TRUE(said);
}

// Issue 26, item 4: after a crash restore, Ctrl+S rewrote the shared world without the question;
// Save example as wrote it too. Every save path that writes the shared world asks first.
TEST_F(Shell, EverySavePathThatWritesASharedWorldAsksFirstRestoreAndSaveAsIncluded) {
  fs::create_directories(dir / "c" / "worlds");
  fs::copy_file(corpus + "/worlds/fig2.json", dir / "c" / "worlds" / "fig2.json");
  for (const char* f : {"fig2_0001.json", "fig2_0002.json", "fig2_0003.json"}) fs::copy_file(corpus + "/" + f, dir / "c" / f);
  const std::string world = (dir / "c" / "worlds" / "fig2.json").string();
  const std::string before = read_file(world);
  {  // A journal of fig2_0002 with a region moved, as a crash leaves it.
    ExampleDocument d;
    const std::string path = (dir / "c" / "fig2_0002.json").string();
    d.reset(read_example(path), SchemaLibrary::builtin().find("navigation"), path, world);
    d.execute(move_entities({"r1"}, 1, 0));
    fs::create_directories(dir / "config");
    ASSERT_EQ(Autosave::write((dir / "config" / "journal.json").string(), d, (dir / "c").string()), "");
  }
  {
    test::UiDriver ui(ImVec2(1300, 800));
    app::Workbench wb((dir / "c").string(), /*journal=*/true);
    Frames frame{wb, ImVec2(1300, 800)};
    for (int i = 0; i < 3; ++i) wb.session().wait_for_jobs(), frame();
    ASSERT_TRUE(frame.click_button("Restore unsaved work", "Restore"));
    frame();
    ASSERT_TRUE(wb.session().doc.dirty());
    frame.chord('S');
    ASSERT_TRUE(ImGui::IsPopupOpen("Shared world", ImGuiPopupFlags_AnyPopupId)) << "asked after the restore";
    EXPECT_EQ(read_file(world), before);
    frame.key(ImGuiKey_Escape);
  }
  {
    test::UiDriver ui(ImVec2(1300, 800));
    app::Workbench wb((dir / "c" / "fig2_0003.json").string());
    wb.session().wait_for_jobs();
    Frames frame{wb, ImVec2(1300, 800)};
    frame();
    wb.session().doc.execute(move_entities({"r1"}, 1, 0));
    wb.save(/*as=*/true);
    frame();
    frame();
    {  // a new name in the dialog's name field (it has the keyboard): Ctrl+A, then type
      ImGuiIO& io = ImGui::GetIO();
      io.KeyCtrl = true, io.KeysDown[io.KeyMap[ImGuiKey_A]] = true;
      frame();
      io.KeyCtrl = false, io.KeysDown[io.KeyMap[ImGuiKey_A]] = false;
      io.AddInputCharactersUTF8("copy.json");
      frame();
    }
    frame.key(ImGuiKey_Enter);
    frame();
    EXPECT_FALSE(fs::exists(dir / "c" / "copy.json"));
    ASSERT_TRUE(ImGui::IsPopupOpen("Shared world", ImGuiPopupFlags_AnyPopupId)) << "asked on Save example as";
    EXPECT_EQ(read_file(world), before) << "nothing written before the answer";
    frame();
    ASSERT_TRUE(frame.click_button("Shared world", "Save anyway"));
    EXPECT_NE(read_file(world), before);
    EXPECT_TRUE(fs::exists(dir / "c" / "copy.json"));
    EXPECT_FALSE(wb.session().doc.dirty());
  }
}

// Issue 26, item 3: no control clipped at 1024x640, 1366x768, 1400x860 and 1920x1080 ("any kin",
// "Dissolve (De", "no model: ... f..." were). A widget that runs past its window's right edge pushes
// the window's content past its inner rectangle: no window of the annotate layout may do that.
TEST_F(Shell, NoWidgetRunsPastItsPanelAtLaptopAndDesktopSizes) {
  for (ImVec2 size : {ImVec2(1024, 640), ImVec2(1366, 768), ImVec2(1400, 860), ImVec2(1920, 1080)}) {
    test::UiDriver ui(size);
    app::Workbench wb(corpus + "/paper_fig6.json");
    wb.session().wait_for_jobs();
    wb.session().selection.select_phrase({0, 0});
    Frames frame{wb, size};
    for (int i = 0; i < 4; ++i) frame();
    ImGuiContext& g = *ImGui::GetCurrentContext();
    int looked = 0;
    for (ImGuiWindow* w : g.Windows) {
      if (!w->Active || w->Hidden || !(w->Flags & ImGuiWindowFlags_ChildWindow)) continue;
      if (w->ScrollbarX || (w->Flags & ImGuiWindowFlags_HorizontalScrollbar)) continue;  // meant to scroll sideways
      const std::string name = w->Name;
      // Tables clip their cells by design (the whole text on hover); the canvases draw, they do not lay out.
      if (name.find("##") != std::string::npos && name.find("Table") != std::string::npos) continue;
      if (name.find("/##ptb") != std::string::npos) continue;  // the PTB text editor: long lines scroll inside it
      ++looked;
      EXPECT_LE(w->DC.CursorMaxPos.x, w->InnerRect.Max.x + 1.0f)
          << size.x << "x" << size.y << ": " << name << " runs " << (w->DC.CursorMaxPos.x - w->InnerRect.Max.x) << " px past its edge";
    }
    EXPECT_GT(looked, 5) << "the panels' windows were found";
  }
}

// Issue 26, item 5: Save world as started in the folder of whatever was open; a new world now starts
// in the corpus's worlds/ folder, named from the world.
TEST_F(Shell, SaveWorldAsStartsInTheCorpusWorldsFolderNamedFromTheWorld) {
  fs::create_directories(dir / "c" / "worlds");
  fs::copy_file(corpus + "/worlds/fig2.json", dir / "c" / "worlds" / "fig2.json");
  fs::copy_file(corpus + "/fig2_0001.json", dir / "c" / "fig2_0001.json");
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb((dir / "c").string());
  wb.session().wait_for_jobs();
  Frames frame{wb, ImVec2(1300, 800)};
  frame();
  wb.new_world();
  frame();
  wb.session().doc.execute(rename_world("garage"));
  wb.save(/*as=*/false);  // a world never saved: Save asks where
  frame();
  frame();
  ASSERT_TRUE(wb.dialog().is_open());
  EXPECT_EQ(wb.dialog().dir(), fs::weakly_canonical(dir / "c" / "worlds").string());
  EXPECT_EQ(wb.dialog().name(), "garage.json");
}

// Issue 29: a crash in the middle of a queue's sentence. Restore brings back the document and the queue,
// following its entry: saving it marks that entry annotated.
TEST_F(Shell, RestoreAfterACrashReopensTheQueueAndItsEntry) {
  const std::string queue = (dir / "batch.queue.json").string();
  std::ofstream(dir / "s.txt") << "go to the office\nwalk to the lobby\n";
  Queue q = queue_from_text((dir / "s.txt").string(), read_file((dir / "s.txt").string()), dir.string(), (dir / "w.json").string(), nullptr);
  q.entries[1].state = QueueState::Suggested;
  write_file_atomic(queue, write_queue(q, queue));
  ExampleDocument d;
  d.reset_world(test::fig2_world(), SchemaLibrary::builtin().find("navigation"), (dir / "w.json").string());
  Example ex = d.example();
  ex.instruction = "walk to the lobby";
  ex.tree = parse_ptb("(VP (VB walk) (PP (TO to) (NP (DT the) (NN lobby))))");
  d.restore(ex, SchemaLibrary::builtin().find("navigation"), "", (dir / "w.json").string());
  const std::string journal = (dir / "config" / "journal.json").string();
  fs::create_directories(dir / "config");
  ASSERT_EQ(Autosave::write(journal, d, "", queue, 2), "");
  test::UiDriver ui(ImVec2(1300, 800));
  app::Workbench wb(corpus, /*journal=*/true);
  Frames frame{wb, ImVec2(1300, 800)};
  for (int i = 0; i < 3; ++i) wb.session().wait_for_jobs(), frame();
  ASSERT_TRUE(frame.click_button("Restore unsaved work", "Restore"));
  frame();
  Session& s = wb.session();
  EXPECT_EQ(s.doc.example().instruction, "walk to the lobby");
  ASSERT_TRUE(s.queue.is_open());
  EXPECT_EQ(s.queue.path(), queue);
  EXPECT_EQ(s.queue.active(), 2);
  EXPECT_TRUE(s.queue.follows(s));
  ASSERT_EQ(s.save_example((dir / "walk_to_the_lobby.json").string()), "");
  frame();
  EXPECT_EQ(s.queue.queue().find(2)->state, QueueState::Reviewed) << "saved, every phrase a person's";
  EXPECT_EQ(read_queue(queue, read_file(queue)).find(2)->state, QueueState::Reviewed);
}
