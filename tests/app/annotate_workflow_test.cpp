// A whole annotation in the workbench, driven headless as a person does it: new example on fig2, type the
// paper's sentence, pick the first parse, tick constituents on three phrases by keyboard, accept the
// model's suggestions for the rest, undo twice, redo once, save. Also: the crash journal survives SIGKILL.
#include <gtest/gtest.h>
#include <imgui_internal.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

#include "../test_util.h"
#include "../viz/ui_driver.h"
#include "annotator/annotation.h"
#include "app/workbench.h"
#include "core/train.h"
#include "corpus/formats.h"
#include "corpus/generator.h"
#include "viz/annotation_panel.h"
#include "viz/file_dialog.h"
#include "viz/tree_panel.h"

using namespace hdcg;
namespace fs = std::filesystem;

namespace {

const char* kSentence = "go to the kitchen that is down the hall";

struct Workflow : ::testing::Test {
  fs::path dir, corpus;
  void SetUp() override {
    dir = test::test_dir("hdcg_workflow_");
    setenv("HDCG_CONFIG_DIR", (dir / "config").c_str(), 1);
    corpus = dir / "navigation";
    fs::copy(test::source_dir() + "/assets/corpus/navigation", corpus, fs::copy_options::recursive);
    fs::remove(corpus / "paper_fig6.json");  // the example the user is about to write
  }
  void TearDown() override { fs::remove_all(dir); }
};

// The whole workbench drawn each frame, as the window does; input as a person gives it.
struct Person {
  app::Workbench& wb;
  ImVec2 size;
  void frame() const {
    ImGui::NewFrame();
    wb.draw(size);
    ImGui::Render();
  }
  void click(ImVec2 p) const {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = p;
    frame();
    io.MouseDown[0] = true;
    frame();
    io.MouseDown[0] = false;
    frame();
  }
  void key(ImGuiKey k, bool ctrl = false, bool shift = false) const { press(ImGui::GetIO().KeyMap[k], ctrl, shift); }
  void press(int code, bool ctrl = false, bool shift = false) const {  // GLFW letter keys are their ASCII codes
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl, io.KeyShift = shift;
    io.KeysDown[code] = true;
    frame();
    io.KeysDown[code] = false;
    frame();
    io.KeyCtrl = io.KeyShift = false;
    frame();
  }
  void type(const char* text) const {
    ImGui::GetIO().AddInputCharactersUTF8(text);
    frame();
  }
  void settle() const {  // background tasks end and are published; a few frames show them
    for (int i = 0; i < 3; ++i) wb.session().wait_for_jobs(), frame();
  }
  void new_example(const char* sentence) const {  // Ctrl+N, type the instruction, Enter, and the parse settles
    press('N', /*ctrl=*/true);
    type(sentence);
    key(ImGuiKey_Enter);
    settle();
  }
};

Model bundled_model() {
  Corpus c = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
  std::vector<const Example*> ex;
  for (const auto& e : c.examples) ex.push_back(&e);
  return train(ex, SchemaLibrary::builtin().get("navigation"), TrainOptions{}, nullptr);
}

// The workbench over a corpus folder in a 1366x768 window, loaded (the ImGui context first, then the
// workbench, then the person using it).
struct Laptop {
  test::UiDriver ui{ImVec2(1366, 768)};
  app::Workbench wb;
  Person me{wb, ImVec2(1366, 768)};
  Session& s = wb.session();
  explicit Laptop(const fs::path& corpus) : wb(corpus.string()) { me.settle(); }
  void with_bundled_model() { s.set_model(std::make_shared<Model>(bundled_model()), "trained on the bundled corpus"); }
};


}  // namespace

TEST_F(Workflow, AWholeAnnotationByKeyboardSavesTheExpectedFile) {
  test::UiDriver ui(ImVec2(1400, 900));
  app::Workbench wb(corpus.string());
  Person me{wb, ImVec2(1400, 900)};
  Session& s = wb.session();
  me.settle();
  ASSERT_EQ(s.doc.world().name, "fig2");  // the corpus's first example is on the Fig. 2 world
  s.set_model(std::make_shared<Model>(bundled_model()), "trained on the bundled corpus");

  // New example (Ctrl+N) on the open world; type the instruction; Enter parses it.
  me.press('N', /*ctrl=*/true);
  ASSERT_FALSE(s.doc.has_tree());
  auto* tree = wb.panel_as<viz::TreePanel>("tree");
  me.click(ImVec2((tree->field_min.x + tree->field_max.x) / 2, (tree->field_min.y + tree->field_max.y) / 2));
  me.type(kSentence);
  me.key(ImGuiKey_Enter);
  me.settle();
  ASSERT_TRUE(s.doc.has_tree());
  ASSERT_GE(s.parses().size(), 2u) << "the n best parses and the flat tree are offered";
  EXPECT_EQ(s.picked_parse(), 0);  // the first parse is kept
  EXPECT_EQ(s.doc.example().instruction, kSentence);
  Example gold = read_example(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
  ASSERT_EQ(to_ptb(s.doc.tree()), to_ptb(gold.tree)) << "the corpus grammar's best parse is the paper's Fig. 6 tree";

  // The suggestions ran by themselves in the background.
  me.settle();
  ASSERT_NE(s.suggestions(), nullptr);

  // Focus the Annotation panel and tick, by keyboard, constituents on three phrases.
  auto* ann = wb.panel_as<viz::AnnotationPanel>("annotation");
  me.click(ImVec2(ann->list_max.x - 6, ann->list_max.y - 6));
  auto tick = [&](const char* constituent) {
    int row = ann->row_of(parse_constituent(constituent));
    ASSERT_GE(row, 0) << constituent << " is not listed";
    while (ann->cursor < row) me.press('J');
    while (ann->cursor > row) me.press('K');
    me.key(ImGuiKey_Space);
  };
  me.key(ImGuiKey_Home);                                       // the root: "go to ..."
  me.key(ImGuiKey_DownArrow);                                  // PP "to the kitchen that is down the hall"
  EXPECT_EQ(s.selection.phrase, (PhrasePath{0}));
  tick("region(r2)");
  me.key(ImGuiKey_DownArrow);                                  // NP "the kitchen that is down the hall"
  tick("region(r2)");
  me.key(ImGuiKey_DownArrow);                                  // NP "the kitchen"
  EXPECT_EQ(s.selection.phrase, (PhrasePath{0, 0, 0}));
  tick("region(r2)");
  tick("region(r3)");
  const Phrase* kitchen = phrase_at(s.doc.tree(), {0, 0, 0});
  ASSERT_EQ(kitchen->groundings.size(), 2u);
  EXPECT_EQ(kitchen->rules, (std::vector<Rule>{{"region_type", "kitchen"}}));  // derived as ticked
  long after_ticks = s.doc.history().state();

  // Accept the model's suggestions for the rest of the tree (Shift+A): the human's ticks stay.
  me.press('A', false, /*shift=*/true);
  EXPECT_EQ(s.doc.tree().groundings, gold.tree.groundings);  // goal(r2) at the root, from the model
  EXPECT_EQ(phrase_at(s.doc.tree(), {0, 0, 0})->groundings, kitchen->groundings);
  EXPECT_EQ(s.doc.tree(), gold.tree) << "human ticks + the model's suggestions = the paper's annotation";

  // Undo twice (the acceptance, the last tick), redo once (the tick).
  me.press('Z', true);
  me.press('Z', true);
  EXPECT_EQ(phrase_at(s.doc.tree(), {0, 0, 0})->groundings.size(), 1u);
  EXPECT_TRUE(s.doc.tree().groundings.empty());
  me.press('Y', true);
  EXPECT_EQ(s.doc.history().state(), after_ticks);
  EXPECT_EQ(phrase_at(s.doc.tree(), {0, 0, 0})->groundings.size(), 2u);

  // Save (Ctrl+S): the dialog proposes a name from the instruction in the corpus folder; Enter saves.
  me.press('S', true);
  ASSERT_TRUE(wb.dialog().is_open());
  EXPECT_EQ(wb.dialog().name(), "go_to_the_kitchen_that_is_down_the_hall.json");
  me.key(ImGuiKey_Enter);
  me.settle();
  fs::path saved = corpus / "go_to_the_kitchen_that_is_down_the_hall.json";
  std::string log;  // why not, when not: the status line says
  for (const auto& e : s.status.entries()) log += e.text + "\n";
  ASSERT_TRUE(fs::exists(saved)) << log;
  EXPECT_FALSE(s.doc.dirty());
  const std::string expected = test::source_dir() + "/tests/data/annotated_by_keyboard.json";
  if (std::getenv("HDCG_UPDATE_EXPECTED")) write_file_atomic(expected, read_file(saved.string()));  // review, then commit
  EXPECT_EQ(read_file(saved.string()), read_file(expected)) << "compare " << saved << " with tests/data/annotated_by_keyboard.json";
  Example back = read_example(saved.string());
  // Valid; the undone acceptance left the root grounding to nothing, which the checker says as a warning.
  auto checked = validate_example(back, SchemaLibrary::builtin().get("navigation"));
  EXPECT_FALSE(has_errors(checked));
  ASSERT_EQ(checked.size(), 1u);
  EXPECT_NE(checked[0].message.find("the root grounds to nothing"), std::string::npos);
  // The corpus browser shows it at once, as the open example.
  ASSERT_GE(s.shown_example(), 0);
  EXPECT_EQ(fs::path(s.corpus()->entries[static_cast<size_t>(s.shown_example())].example.source_path).filename(), saved.filename());
}

// Issue 26, "one keyboard context": with the Training tab in front, Ctrl+N brings the Parse tree forward
// and its field takes the instruction at once (it was lost); after one click on the root in the drawn
// tree, the checklist's keys (J/K/Space) act on the selected phrase though the tree has the focus (they
// did nothing until a click into the Annotation panel); an undo selects the phrase it touched.
TEST_F(Workflow, ANewExampleIsAnnotatedByKeyboardAfterOneClickOnTheFirstPhrase) {
  Laptop l(corpus);
  l.with_bundled_model();
  app::Workbench& wb = l.wb;
  const Person& me = l.me;
  Session& s = l.s;
  wb.raise("training");
  me.frame();
  auto* tree = wb.panel_as<viz::TreePanel>("tree");
  auto* ann = wb.panel_as<viz::AnnotationPanel>("annotation");
  tree->field_min = tree->field_max = ImVec2(-1, -1);
  me.frame();
  ASSERT_EQ(tree->field_min.x, -1) << "the Parse tree tab is behind the Training tab";

  me.press('N', /*ctrl=*/true);
  ASSERT_FALSE(s.doc.has_tree());
  me.type(kSentence);  // no click: the field has the keys
  me.key(ImGuiKey_Enter);
  me.settle();
  ASSERT_TRUE(s.doc.has_tree()) << "the typed instruction was lost";
  EXPECT_EQ(s.doc.example().instruction, kSentence);
  me.settle();

  // The one click: the root's box in the drawn tree.
  auto boxes = viz::layout_tree(s.doc.tree(), [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()); }, tree->view.gap);
  ASSERT_FALSE(boxes.empty());
  me.click(tree->view.to_screen(ImVec2((boxes[0].x0 + boxes[0].x1) / 2, (boxes[0].y0 + boxes[0].y1) / 2)));
  ASSERT_TRUE(s.selection.phrase_selected);
  ASSERT_EQ(s.selection.phrase, PhrasePath{});
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(-1, -1);  // the pointer leaves; nothing but keys from here
  const long clicks_done = s.doc.history().state();

  auto tick = [&](const char* constituent) {
    int row = ann->row_of(parse_constituent(constituent));
    ASSERT_GE(row, 0) << constituent << " is not listed";
    while (ann->cursor < row) me.press('J');
    while (ann->cursor > row) me.press('K');
    me.key(ImGuiKey_Space);
  };
  me.key(ImGuiKey_DownArrow);  // PP
  EXPECT_EQ(s.selection.phrase, (PhrasePath{0}));
  tick("region(r2)");
  EXPECT_NE(s.doc.history().state(), clicks_done) << "Space did nothing while the tree had the focus";
  me.key(ImGuiKey_DownArrow);  // NP "the kitchen that is down the hall"
  tick("region(r2)");
  me.key(ImGuiKey_DownArrow);  // NP "the kitchen"
  ASSERT_EQ(s.selection.phrase, (PhrasePath{0, 0, 0}));
  tick("region(r2)");
  tick("region(r3)");
  ASSERT_EQ(phrase_at(s.doc.tree(), {0, 0, 0})->groundings.size(), 2u);

  // Away to the root, then undo: the tick of r3 is undone and "the kitchen" is selected again.
  me.key(ImGuiKey_Home);
  ASSERT_EQ(s.selection.phrase, PhrasePath{});
  me.press('Z', true);
  EXPECT_EQ(phrase_at(s.doc.tree(), {0, 0, 0})->groundings.size(), 1u);
  EXPECT_EQ(s.selection.phrase, (PhrasePath{0, 0, 0}));
  me.key(ImGuiKey_Home);
  me.press('Y', true);
  EXPECT_EQ(phrase_at(s.doc.tree(), {0, 0, 0})->groundings.size(), 2u);
  EXPECT_EQ(s.selection.phrase, (PhrasePath{0, 0, 0}));

  // A (the tree still focused) accepts the model's suggestion for the root; Shift+A the rest.
  me.key(ImGuiKey_Home);
  me.press('A');
  EXPECT_FALSE(s.doc.tree().groundings.empty());
  me.press('A', false, /*shift=*/true);
  Example gold = read_example(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
  EXPECT_EQ(s.doc.tree(), gold.tree) << "human ticks + the model's suggestions = the paper's annotation";
  EXPECT_FALSE(has_errors(validate_example(s.doc.example(), SchemaLibrary::builtin().get("navigation"))));
}

TEST_F(Workflow, AnUnparseableSentenceStillGivesATreeToCorrect) {
  test::UiDriver ui(ImVec2(1200, 800));
  app::Workbench wb(corpus.string());
  Person me{wb, ImVec2(1200, 800)};
  Session& s = wb.session();
  me.settle();
  me.press('N', true);
  s.parse_instruction("zork blorp the quux");
  me.settle();
  ASSERT_TRUE(s.doc.has_tree());
  EXPECT_EQ(s.doc.tree().text(), "zork blorp the quux");
  ASSERT_FALSE(s.parses().empty());
  EXPECT_TRUE(s.parses().back().fallback);
  // Correct it: pick the flat tree, select the root and group "the quux" as an NP with the edit column's keys.
  s.pick_parse(static_cast<int>(s.parses().size()) - 1);
  s.selection.select_phrase({});
  auto* tree = wb.panel_as<viz::TreePanel>("tree");
  tree->group_for = {};
  tree->group_first = 2, tree->group_last = 3;
  me.click(ImVec2(tree->view.view_max.x - 8, tree->view.view_max.y - 8));  // focus the tree panel (an empty part of the drawn tree)
  me.press('G');
  EXPECT_NE(to_ptb(s.doc.tree()).find("(NP (DT the) ("), std::string::npos) << to_ptb(s.doc.tree());
  EXPECT_EQ(s.doc.tree().text(), "zork blorp the quux");
  me.press('Z', true);
  EXPECT_TRUE(s.doc.tree().children.empty());
}

TEST_F(Workflow, EditingThePtbTextChangesTheTreeAndAnErrorIsShownInPlace) {
  test::UiDriver ui(ImVec2(1200, 800));
  app::Workbench wb(corpus.string());
  Person me{wb, ImVec2(1200, 800)};
  Session& s = wb.session();
  me.settle();
  std::string before = to_ptb(s.doc.tree());
  auto* tree = wb.panel_as<viz::TreePanel>("tree");
  me.frame();
  EXPECT_EQ(std::string(tree->ptb), to_ptb_indented(s.doc.tree()));  // the text follows the tree
  me.click(ImVec2((tree->ptb_min.x + tree->ptb_max.x) / 2, (tree->ptb_min.y + tree->ptb_max.y) / 2));
  me.key(ImGuiKey_End, true);  // Ctrl+End: the end of the text
  me.key(ImGuiKey_Backspace);  // one bracket fewer: unbalanced
  me.frame();
  EXPECT_NE(tree->ptb_error.find("line "), std::string::npos) << tree->ptb_error;
  EXPECT_EQ(to_ptb(s.doc.tree()), before);  // nothing applied
  me.type(")");
  me.key(ImGuiKey_Home, true);
  me.key(ImGuiKey_Delete);  // "(VP" -> "VP ...": still an error
  me.type("(");
  EXPECT_TRUE(tree->ptb_error.empty()) << tree->ptb_error;
  // Relabel the root by text: "(VP" -> "(S", Enter applies; one undo restores.
  me.key(ImGuiKey_Home, true);
  me.key(ImGuiKey_RightArrow);
  me.key(ImGuiKey_Delete);
  me.key(ImGuiKey_Delete);
  me.type("S");
  me.key(ImGuiKey_Enter);
  EXPECT_EQ(s.doc.tree().label, "S");
  EXPECT_EQ(to_ptb(s.doc.tree()).substr(2), before.substr(3));
  EXPECT_FALSE(s.doc.tree().groundings.empty()) << "the root kept its annotation (same span)";
  s.doc.undo();
  EXPECT_EQ(to_ptb(s.doc.tree()), before);
}

// The crash journal: a workbench in a child process is edited, killed with SIGKILL 2.5 s after the last edit,
// and the next start offers to restore every edit.
TEST_F(Workflow, AfterSigkillTheNextStartRestoresEveryEditMadeTwoSecondsBefore) {
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(ready[0]);
    {
      test::UiDriver ui(ImVec2(1200, 800));
      app::Workbench wb((corpus / "worlds" / "fig2.json").string(), /*journal=*/true);
      Person me{wb, ImVec2(1200, 800)};
      me.settle();
      // Edits as a person makes them: a new example, its instruction parsed, a tick on the root.
      me.press('N', true);
      auto* tree = wb.panel_as<viz::TreePanel>("tree");
      me.click(ImVec2((tree->field_min.x + tree->field_max.x) / 2, (tree->field_min.y + tree->field_max.y) / 2));
      me.type("go to the office");
      me.key(ImGuiKey_Enter);
      me.settle();
      const Schema& sc = *wb.session().doc.schema();
      wb.session().edit_tree([&](const Phrase& t) { return set_grounding(sc, wb.session().doc.world(), t, {}, parse_constituent("goal(r4)"), true); },
                             "tick goal(r4)");
      me.frame();
      if (write(ready[1], "e", 1) != 1) _exit(3);
      for (;;) {  // the window keeps drawing (the journal is due about a second later) until it is killed
        me.frame();
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }
  close(ready[1]);
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1) << "the child workbench did not get through its edits";
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  // The next start: the restore prompt is open; Restore gives back the document, unsaved.
  test::UiDriver ui(ImVec2(1200, 800));
  app::Workbench wb("", /*journal=*/true);
  Person me{wb, ImVec2(1200, 800)};
  me.frame();
  me.frame();
  ASSERT_TRUE(ImGui::IsPopupOpen("Restore unsaved work", ImGuiPopupFlags_AnyPopupId));
  ImGuiWindow* w = ImGui::FindWindowByName("Restore unsaved work");
  ASSERT_NE(w, nullptr);
  ImGuiID restore = w->GetID("Restore");
  bool clicked = false;
  for (float y = w->Pos.y + 2; y < w->Pos.y + w->Size.y && !clicked; y += 5)
    for (float x = w->Pos.x + 2; x < w->Pos.x + w->Size.x && !clicked; x += 8) {
      ImGui::GetIO().MousePos = ImVec2(x, y);
      me.frame();
      if (ImGui::GetHoveredID() == restore) me.click(ImVec2(x, y)), clicked = true;
    }
  ASSERT_TRUE(clicked);
  const ExampleDocument& doc = wb.session().doc;
  EXPECT_EQ(doc.example().instruction, "go to the office");
  EXPECT_EQ(doc.tree().text(), "go to the office");
  ASSERT_EQ(doc.tree().groundings.size(), 1u);
  EXPECT_EQ(doc.tree().groundings[0].str(), "goal(r4)");
  EXPECT_EQ(doc.world_path(), (corpus / "worlds" / "fig2.json").string());
  EXPECT_TRUE(doc.dirty());
}

// A manipulation example (H2SL's Baxter world, issue 25) from a typed sentence to a saved file: the
// constituent list of 100,000+ items narrowed by its kind and entity filters, ticks by keyboard, a save
// that validates and reads back.
TEST_F(Workflow, AManipulationExampleFromATypedSentenceToASavedFile) {
  HDCG_REQUIRE_CORPUS(manip, "manipulation");
  fs::path mdir = dir / "manipulation";
  fs::create_directories(mdir);
  fs::copy_file(fs::path(manip) / "example_0135.xml", mdir / "example_0135.xml");  // its world: seven blocks in a row, two hands
  test::UiDriver ui(ImVec2(1400, 900));
  app::Workbench wb(mdir.string());
  Person me{wb, ImVec2(1400, 900)};
  Session& s = wb.session();
  me.settle();
  ASSERT_NE(s.doc.world().find("O4-cube-cube-base"), nullptr);

  me.press('N', /*ctrl=*/true);
  auto* tree = wb.panel_as<viz::TreePanel>("tree");
  me.click(ImVec2((tree->field_min.x + tree->field_max.x) / 2, (tree->field_min.y + tree->field_max.y) / 2));
  me.type("the fourth block from the left");
  me.key(ImGuiKey_Enter);
  me.settle();
  ASSERT_TRUE(s.doc.has_tree());
  EXPECT_EQ(s.doc.tree().text(), "the fourth block from the left");

  // The root's checklist: every constituent of the world, then only objects, then only those naming O4.
  auto* ann = wb.panel_as<viz::AnnotationPanel>("annotation");
  s.selection.select_phrase({});
  me.settle();
  ASSERT_NE(ann->shown_space(), nullptr);
  const size_t all = ann->rows.size();
  EXPECT_GT(all, 10000u) << "the sets of seven blocks: thousands of containers";
  ann->kind = s.doc.schema()->kind_index("object");
  me.frame();
  EXPECT_EQ(ann->rows.size(), 10u) << "seven blocks, two hands, the table";
  ann->kind = -1;
  ann->entity = "O4-cube-cube-base";
  me.frame();
  EXPECT_LT(ann->rows.size(), all);
  EXPECT_GT(ann->rows.size(), 10u) << "the objects, regions and the containers holding O4";
  ann->kind = s.doc.schema()->kind_index("object");
  me.frame();
  ASSERT_EQ(ann->rows.size(), 1u);

  // Tick it by keyboard (the list focused, the cursor on the one row), on the root.
  me.click(ImVec2(ann->list_max.x - 6, ann->list_max.y - 6));
  s.selection.select_phrase({});
  me.frame();
  ann->cursor = 0;
  me.key(ImGuiKey_Space);
  ASSERT_EQ(s.doc.tree().groundings.size(), 1u);
  EXPECT_EQ(s.doc.tree().groundings[0].str(), "object(O4-cube-cube-base)");
  EXPECT_FALSE(s.doc.tree().rules.empty()) << "its rules derived as ticked";

  // A filter that hides the tick says so; the filters are the phrase's: another phrase starts without them,
  // unless pinned (issue 26: "filters stick").
  ann->entity.clear();
  ann->kind = s.doc.schema()->kind_index("container");
  me.frame();
  EXPECT_EQ(ann->ticked_hidden, 1);
  ASSERT_FALSE(s.doc.tree().children.empty());
  s.selection.select_phrase({0});
  me.frame();
  EXPECT_EQ(ann->kind, -1);
  EXPECT_TRUE(ann->entity.empty());
  EXPECT_EQ(ann->ticked_hidden, 0);
  ann->pin_filters = true;
  ann->kind = s.doc.schema()->kind_index("object");
  me.frame();
  s.selection.select_phrase({});
  me.frame();
  EXPECT_EQ(ann->kind, s.doc.schema()->kind_index("object")) << "pinned";
  ann->pin_filters = false;

  // Save (Ctrl+S, Enter): the file reads back, validates, and holds the grounding.
  me.press('S', true);
  ASSERT_TRUE(wb.dialog().is_open());
  EXPECT_EQ(wb.dialog().name(), "the_fourth_block_from_the_left.json");
  me.frame();
  me.key(ImGuiKey_Enter);
  me.settle();
  EXPECT_FALSE(wb.dialog().is_open());
  fs::path saved = mdir / wb.dialog().name();
  std::string log;  // why not, when not: the status line says
  for (const auto& e : s.status.entries()) log += e.text + "\n";
  ASSERT_TRUE(fs::exists(saved)) << saved << "\n" << log;
  EXPECT_FALSE(s.doc.dirty());
  Example back = read_example(saved.string());
  EXPECT_FALSE(has_errors(validate_example(back, SchemaLibrary::builtin().get("h2sl"))));
  EXPECT_EQ(back.tree.groundings, s.doc.tree().groundings);
}

// A phrase that suggests many constituents (every staircase of a 400-region world) lists the first
// kShownSuggestions and "+N more"; the button lists them all; another phrase starts short again.
TEST_F(Workflow, ALongSuggestionListsItsFirstItemsAndMoreOnRequest) {
  GeneratorOptions go;
  go.regions = 400, go.examples = 3, go.seed = 3;
  fs::path big = dir / "big";
  write_generated(generate_corpus(go, SchemaLibrary::builtin().get("navigation")), big.string());
  Laptop l(big);
  l.with_bundled_model();
  app::Workbench& wb = l.wb;
  const Person& me = l.me;
  Session& s = l.s;
  me.settle();
  auto* ann = wb.panel_as<viz::AnnotationPanel>("annotation");
  me.new_example(kSentence);  // a new example over the big world: "the kitchen" alone names every kitchen
  ASSERT_TRUE(s.doc.has_tree());
  // The phrases, depth first; the first whose suggestion is long.
  std::vector<PhrasePath> paths;
  std::function<void(const Phrase&, PhrasePath)> walk = [&](const Phrase& p, PhrasePath at) {
    paths.push_back(at);
    for (size_t i = 0; i < p.children.size(); ++i) {
      PhrasePath c = at;
      c.push_back(static_cast<int>(i));
      walk(p.children[i], c);
    }
  };
  walk(s.doc.tree(), {});
  const PhraseSuggestion* longest = nullptr;
  PhrasePath at;
  for (const auto& p : paths) {
    s.selection.select_phrase(p);
    me.settle();
    ASSERT_NE(s.suggestions(), nullptr);
    const PhraseSuggestion* ps = suggestion_for(*s.suggestions(), s.doc.tree(), p);
    if (ps && ps->on.size() > viz::AnnotationPanel::kShownSuggestions) {
      longest = ps, at = p;
      break;
    }
    EXPECT_EQ(ann->suggestions_listed, ps ? ps->on.size() : 0u);
  }
  ASSERT_NE(longest, nullptr) << "no phrase of '" << s.doc.example().instruction << "' suggests more than 12 constituents";
  const size_t total = longest->on.size();
  EXPECT_EQ(ann->suggestions_listed, viz::AnnotationPanel::kShownSuggestions);
  ASSERT_GE(ann->more_button.x, 0) << "no +N more button";
  me.click(ann->more_button);
  me.frame();
  EXPECT_EQ(ann->suggestions_listed, total) << "the button lists them all";
  EXPECT_LT(ann->more_button.x, 0);
  s.selection.select_phrase(at == paths.back() ? paths.front() : paths.back());
  me.settle();
  s.selection.select_phrase(at);
  me.settle();
  EXPECT_EQ(ann->suggestions_listed, viz::AnnotationPanel::kShownSuggestions) << "short again on another phrase";
}

// The model's doubts about its answer are said on the root (issue 28, "failure visible"), and only there:
// "the kitchen that overlooks the hallway" over the Fig. 2 world is a phrasing the bundled model does not
// know (its root comes back empty, or as every kitchen); either way the Annotation panel says why it
// doubts it. ("At the end of the hallway" was such a phrasing until the hand-written corpus's second round.)
TEST_F(Workflow, TheModelsDoubtsAboutItsAnswerAreSaidOnTheRoot) {
  Laptop l(corpus);
  l.with_bundled_model();
  app::Workbench& wb = l.wb;
  const Person& me = l.me;
  Session& s = l.s;
  me.new_example("go to the kitchen that overlooks the hallway");
  ASSERT_TRUE(s.doc.has_tree());
  s.selection.select_phrase({});
  me.settle();
  ASSERT_NE(s.suggestions(), nullptr);
  auto* ann = wb.panel_as<viz::AnnotationPanel>("annotation");
  const auto& warnings = s.suggestions()->warnings;
  ASSERT_FALSE(warnings.empty());
  EXPECT_EQ(ann->model_warnings_shown, warnings.size());
  const PhraseSuggestion* root = suggestion_for(*s.suggestions(), s.doc.tree(), {});
  ASSERT_NE(root, nullptr);
  std::string all;
  for (const auto& w : warnings) all += w + "\n";
  EXPECT_EQ(root->on.size() == 2, all.find("the answer is every kitchen of the world (2)") != std::string::npos) << all;
  EXPECT_EQ(root->on.empty(), all.find("grounds to nothing") != std::string::npos) << all;
  s.selection.select_phrase({0});
  me.settle();
  EXPECT_EQ(ann->model_warnings_shown, 0u) << "said on the root only";
}

// The checklist does not move up under the pointer while a phrase is ticked (a fresh-eyes trial clicked
// the wrong row when a warning above it went away); on another phrase the room above it starts afresh.
TEST_F(Workflow, TheChecklistStaysPutWhileAPhraseIsTicked) {
  Laptop l(corpus);
  app::Workbench& wb = l.wb;
  const Person& me = l.me;
  Session& s = l.s;
  me.new_example(kSentence);
  ASSERT_TRUE(s.doc.has_tree());
  auto* ann = wb.panel_as<viz::AnnotationPanel>("annotation");
  s.selection.select_phrase({});  // the root
  me.settle();
  ASSERT_FALSE(s.doc.example_problems().empty()) << "nothing is annotated yet: a warning above the list";
  const float before = ann->checklist_top;
  const size_t problems_before = s.doc.example_problems().size();
  int row = ann->row_of(parse_constituent("goal(r2)"));
  ASSERT_GE(row, 0);
  while (ann->cursor < row) me.press('J');
  me.key(ImGuiKey_Space);
  me.settle();
  ASSERT_EQ(s.doc.tree().groundings.size(), 1u);
  ASSERT_LT(s.doc.example_problems().size(), problems_before) << "the tick took the warning away";
  EXPECT_GE(ann->checklist_top, before) << "the list moved up under the pointer";
  EXPECT_LE(ann->checklist_top, before + 2 * ImGui::GetFrameHeightWithSpacing());
  // Another phrase and back: the room above the list starts afresh.
  const float with_rules = ann->checklist_top;
  ImGui::GetIO().MousePos = ImVec2(-1, -1);
  s.selection.select_phrase({0});
  me.settle();
  s.selection.select_phrase({});
  me.settle();
  EXPECT_LT(ann->checklist_top, with_rules) << "on coming back to the phrase, the room left by the warning is gone";
}

// The annotation queue by keyboard (issue 29): Ctrl+Enter opens the next sentence with the model's
// suggestions applied, Ctrl+S saves it into the corpus without a dialog and opens the next; the
// instruction field shows each sentence (it once kept the previous one: focused while the queue's parse ran).
TEST_F(Workflow, TheQueueByKeyboardSavesEachSentenceAndOpensTheNext) {
  std::ofstream(dir / "s.txt") << "go to the office\ngo to the kitchen near the lobby\nwalk to the lobby\n";
  Laptop l(corpus);
  l.with_bundled_model();
  ASSERT_EQ(l.s.queue.create(l.s, (dir / "s.txt").string(), (corpus / "worlds" / "fig2.json").string(),
                             (dir / "batch.queue.json").string()),
            "");
  l.s.queue.order = QueueOrder::Arrival;
  l.me.settle();  // ranked
  auto* tree = l.wb.panel_as<viz::TreePanel>("tree");
  ASSERT_NE(tree, nullptr);
  l.me.click(ImVec2(700, 200));  // the map: no text field has the keys
  l.me.key(ImGuiKey_Enter, /*ctrl=*/true);
  l.me.settle();
  EXPECT_EQ(l.s.queue.active(), 1);
  EXPECT_EQ(l.s.doc.example().instruction, "go to the office");
  EXPECT_STREQ(tree->instruction, "go to the office");
  EXPECT_FALSE(ImGui::GetIO().WantTextInput) << "the queue typed the sentence: the field does not take the keys";
  EXPECT_EQ(l.s.queue.queue().find(1)->state, QueueState::Suggested);
  for (int id : {2, 3}) {
    l.me.press('S', /*ctrl=*/true);  // saved straight into the corpus folder: no dialog
    l.me.settle();
    EXPECT_EQ(l.s.queue.active(), id);
    const char* want = id == 2 ? "go to the kitchen near the lobby" : "walk to the lobby";
    EXPECT_EQ(l.s.doc.example().instruction, want);
    EXPECT_STREQ(tree->instruction, want);
  }
  EXPECT_TRUE(fs::exists(corpus / "go_to_the_office.json"));
  EXPECT_TRUE(fs::exists(corpus / "go_to_the_kitchen_near_the_lobby.json"));
  EXPECT_EQ(progress_text(l.s.queue.progress()), "2 of 3 annotated");
  Queue on_disk = read_queue((dir / "batch.queue.json").string(), read_file((dir / "batch.queue.json").string()));
  EXPECT_EQ(on_disk.find(1)->example, (corpus / "go_to_the_office.json").string());
}
