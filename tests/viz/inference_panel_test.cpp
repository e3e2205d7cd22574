// The inference inspector driven headless, as a person uses it: DCG and HDCG side by side on the paper's
// example, a phrase selected everywhere by a click, stepping forwards and back, the rule sets (70 -> 9).
#include "viz/inference_panel.h"

#include <gtest/gtest.h>

#include "../test_util.h"
#include "core/train.h"
#include "ui_driver.h"
#include "viz/map_canvas.h"
#include "viz/tree_panel.h"

using namespace hdcg;

namespace {

struct InferencePanelTest : ::testing::Test {
  test::UiDriver ui{ImVec2(1400, 800)};
  Session s;
  viz::InferencePanel panel;
  viz::ImmediateHost host;
  std::function<void()> body = [this] {
    s.poll();
    panel.draw(s, host);
  };
  void SetUp() override {
    s.open_example_file(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
    s.wait_for_jobs();
    std::vector<const Example*> ex;
    for (const auto& e : s.corpus()->entries) ex.push_back(&e.example);
    s.set_model(std::make_shared<Model>(train(ex, *s.doc.schema(), TrainOptions{}, nullptr)), "test");
    ui.frame(body);  // starts the inspection
    s.wait_for_jobs();
    ui.frame(body);
    ui.frame(body);
  }
  static ImVec2 mid(ImVec2 a, ImVec2 b) { return ImVec2((a.x + b.x) / 2, (a.y + b.y) / 2); }
  const viz::InferencePanel::Row* row(int side, int phrase) const {
    for (const auto& r : panel.rows[side])
      if (r.phrase == phrase) return &r;
    return nullptr;
  }
  // The beam a phrase recorded at a step, as the table writes it.
  std::vector<std::pair<double, std::vector<std::string>>> beam_of(const EngineRun& r, size_t step) {
    const TraceBeam& b = std::get<TraceBeam>(r.result->trace.events[r.steps[step].event]);
    std::vector<std::pair<double, std::vector<std::string>>> out;
    for (const auto& e : b.entries) {
      std::vector<std::string> on;
      for (int id : e.on) on.push_back(b.pass == 1 ? s.inspection()->grounder->space().rules()[id].str() : s.inspection()->grounder->space()[id].str());
      out.push_back({e.log_prob, on});
    }
    return out;
  }
};

}  // namespace

TEST_F(InferencePanelTest, ClickingAPhraseSelectsItInBothGraphsTheTreeAndTheMap) {
  auto in = s.inspection();
  ASSERT_NE(in, nullptr);
  ASSERT_TRUE(in->dcg.result && in->hdcg.result);
  int kitchen = in->index_of({0, 0, 0});  // NP "the kitchen"
  const auto* r = row(0, kitchen);
  ASSERT_NE(r, nullptr);
  ui.click(mid(r->a, r->b), body);
  ASSERT_TRUE(s.selection.phrase_selected);
  EXPECT_EQ(s.selection.phrase, (PhrasePath{0, 0, 0}));
  // The other graph, the tree panel and the map follow the session's selection.
  EXPECT_EQ(panel.beam_rows(s, 1).front().second, (std::vector<std::string>{"region(r2)", "region(r3)"}));
  EXPECT_EQ(panel.beam_rows(s, 0).front().second, (std::vector<std::string>{"region(r2)", "region(r3)"}));
  std::vector<std::string> outlined = viz::MapCanvas::outlined(s);
  EXPECT_EQ(outlined, (std::vector<std::string>{"r2", "r3"}));  // the map outlines the phrase's groundings
  viz::TreePanel tree;
  ui.frame([&] { tree.draw(s, host); });
  EXPECT_EQ(s.selection.phrase, (PhrasePath{0, 0, 0}));  // and the tree panel shows the same selection
  // Both graphs mark the same row selected: the rows exist for that phrase on each side.
  EXPECT_NE(row(1, kitchen), nullptr);
}

TEST_F(InferencePanelTest, SteppingShowsEachStateForwardsAndBack) {
  auto in = s.inspection();
  ASSERT_GE(in->dcg.steps.size(), 3u);
  panel.lockstep = false;
  panel.step_by(s, 0, -1000000);  // the start
  EXPECT_EQ(panel.shown_step(s, 0), 0u);
  int third = in->dcg.steps[2].phrase, second = in->dcg.steps[1].phrase;
  s.selection.select_phrase(in->paths[static_cast<size_t>(third)]);
  for (int i = 0; i < 3; ++i) panel.step_by(s, 0, 1);
  ui.frame(body);
  EXPECT_EQ(panel.shown_step(s, 0), 3u);
  EXPECT_EQ(panel.beam_rows(s, 0), beam_of(in->dcg, 2)) << "the beam table shows the third state";
  panel.step_by(s, 0, -1);
  ui.frame(body);
  EXPECT_TRUE(panel.beam_rows(s, 0).empty()) << "the third phrase has not run at step 2";
  s.selection.select_phrase(in->paths[static_cast<size_t>(second)]);
  EXPECT_EQ(panel.beam_rows(s, 0), beam_of(in->dcg, 1)) << "the second state";
  // In lockstep both engines move; the keys do the same ('.' forward, ',' back).
  panel.lockstep = true;
  ui.click(mid(panel.rows[0].front().a, panel.rows[0].front().b), body);  // focus the panel (selects the root)
  size_t hd = panel.shown_step(s, 1), dc = panel.shown_step(s, 0);
  ImGuiIO& io = ImGui::GetIO();
  io.KeysDown[','] = true;
  ui.frame(body);
  io.KeysDown[','] = false;
  ui.frame(body);
  EXPECT_EQ(panel.shown_step(s, 0), dc - 1);
  EXPECT_EQ(panel.shown_step(s, 1), hd - 1);
}

// HDCG's solutions list marks the answer's row; none is passed over when the best grounds to something.
TEST_F(InferencePanelTest, TheSolutionsListMarksTheAnswer) {
  ui.frame(body);
  auto in = s.inspection();
  ASSERT_TRUE(in && in->hdcg.result);
  ASSERT_FALSE(panel.solution_rows.empty());
  int answers = 0;
  for (const auto& r : panel.solution_rows) {
    answers += r.answer;
    EXPECT_FALSE(r.passed_over);
    if (r.answer) {
      EXPECT_EQ(r.root, in->hdcg.result->phrases.back().chosen);
    }
  }
  EXPECT_EQ(answers, 1);
  EXPECT_TRUE(panel.solution_rows.front().answer) << "the most probable, the paper's goal(r2)";
  EXPECT_FALSE(in->hdcg.result->empty_root_passed_over);
}

TEST_F(InferencePanelTest, ThePapersExampleShowsItsSeventyToNineAndTheThreeAdmittedRelations) {
  auto in = s.inspection();
  const InferenceResult& h = *in->hdcg.result;
  ASSERT_GE(h.best_reduced, 0);
  EXPECT_EQ(h.space_size, 70);
  EXPECT_EQ(h.reduced[static_cast<size_t>(h.best_reduced)].size, 9);
  // The HDCG side shows the winning Γ(P) pass: with every variable drawn, 9 per phrase.
  panel.only_active = false;
  panel.zoom = 0.5f;  // every square of the root's row on screen (the rest of a row is culled)
  ui.frame(body);
  int root = static_cast<int>(in->paths.size()) - 1;
  std::vector<std::string> relations;
  int per_root = 0;
  for (const auto& c : panel.chips[1])
    if (c.phrase == root) {
      ++per_root;
      std::string n = in->grounder->space()[c.item].str();
      if (n.rfind("spatial_relation", 0) == 0) relations.push_back(n);
    }
  EXPECT_EQ(per_root, 9);
  EXPECT_EQ(relations, (std::vector<std::string>{"spatial_relation(back,r2)", "spatial_relation(back,r3)", "spatial_relation(back,r5)"}));
  int dcg_root = 0;
  for (const auto& c : panel.chips[0]) dcg_root += c.phrase == root;
  EXPECT_EQ(dcg_root, 70);
  // The rule pass (Fig. 8): the root's active rules are the three of P.
  panel.hdcg_pass = 1;
  panel.only_active = true;
  ui.frame(body);
  std::vector<std::string> root_rules;
  for (const auto& c : panel.chips[1])
    if (c.phrase == root) root_rules.push_back(in->grounder->space().rules()[c.item].str());
  std::sort(root_rules.begin(), root_rules.end());
  EXPECT_EQ(root_rules, (std::vector<std::string>{"region_type:hallway", "region_type:kitchen", "spatial_relation:back"}));
}

TEST_F(InferencePanelTest, SteppingFactorByFactorShowsTheFactorBeingEvaluatedAndFarOutCollapsesToCounts) {
  auto in = s.inspection();
  panel.lockstep = false;
  panel.by_factor = true;
  panel.step_by(s, 0, -1000000);
  for (int i = 0; i < 5; ++i) panel.step_by(s, 0, 1);
  ui.frame(body);
  EXPECT_EQ(panel.shown_step(s, 0), 5u);
  EXPECT_EQ(panel.phrase_steps(s, 0), 0u) << "the first phrase has 70 factors: it has not finished after 5";
  EXPECT_EQ(panel.evaluations_done(s, 0), 5);
  // After its 70th factor and the beam, the first phrase is done.
  panel.step_by(s, 0, 70);
  EXPECT_EQ(panel.phrase_steps(s, 0), 1u);
  EXPECT_EQ(panel.evaluations_done(s, 0), 75) << "the first phrase's 70 and 5 of the next";
  panel.by_factor = false;
  panel.step[0] = panel.step[1] = viz::InferencePanel::kEnd;
  EXPECT_EQ(panel.evaluations_done(s, 0), in->dcg.result->factor_evaluations);
  EXPECT_EQ(panel.evaluations_done(s, 1), in->hdcg.result->factor_evaluations) << "every pass";
  // Far out, every phrase's variables collapse into a count.
  panel.by_factor = false;
  panel.step[0] = panel.step[1] = viz::InferencePanel::kEnd;
  panel.only_active = false;
  panel.zoom = 0.4f;
  ui.frame(body);
  EXPECT_TRUE(panel.chips[0].empty());
  EXPECT_EQ(panel.rows[0].size(), in->paths.size());
}

// A trace that left the later factors out (a large world's: the inspector keeps 250,000): stepping by factor
// reaches the last one kept as a step of its own, with the phrases as they were then, and one more step is
// the end; the counter adds the phrase steps' own counts, so the end shows every evaluation.
TEST_F(InferencePanelTest, SteppingByFactorThroughATraceThatLeftFactorsOut) {
  s.inspect_options.trace_factor_limit = 3;
  s.inspect();
  s.wait_for_jobs();
  auto in = s.inspection();
  ASSERT_NE(in, nullptr);
  ASSERT_TRUE(in->dcg.result && in->dcg.result->trace.factors_truncated);
  ASSERT_EQ(in->dcg.factors.size(), 3u);
  panel.lockstep = false;
  panel.set_by_factor(s, true);
  panel.step_by(s, 0, -1000000);
  panel.step_by(s, 0, 3);
  ui.frame(body);
  EXPECT_EQ(panel.shown_step(s, 0), 3u);
  EXPECT_NE(panel.step[0], viz::InferencePanel::kEnd) << "the last factor kept is not the end";
  EXPECT_EQ(panel.phrase_steps(s, 0), 0u) << "the first phrase has 70 factors";
  EXPECT_EQ(panel.evaluations_done(s, 0), 3);
  panel.step_by(s, 0, 1);
  EXPECT_EQ(panel.step[0], viz::InferencePanel::kEnd);
  EXPECT_EQ(panel.phrase_steps(s, 0), in->dcg.steps.size());
  EXPECT_EQ(panel.evaluations_done(s, 0), in->dcg.result->factor_evaluations);
  ui.frame(body);  // drawn with the note
  // Back by phrase: the phrase steps are all there.
  panel.set_by_factor(s, false);
  EXPECT_EQ(panel.phrase_steps(s, 0), in->dcg.steps.size());
  panel.step_by(s, 0, -1);
  EXPECT_EQ(panel.evaluations_done(s, 0), in->dcg.result->factor_evaluations - in->dcg.result->phrases.back().factor_evaluations)
      << "all but the root's";
}

TEST_F(InferencePanelTest, AWorldEditRunsItAgainAndTheRowsShowTheAnswerNotTheBestEntries) {
  auto before = s.inspection();
  ASSERT_NE(before, nullptr);
  // Delete r3 (the second kitchen): the inspection reruns on the new world.
  s.doc.execute(remove_entities({"r3"}));
  ui.frame(body);
  s.wait_for_jobs();
  ui.frame(body);
  auto after = s.inspection();
  ASSERT_NE(after, nullptr);
  EXPECT_NE(after, before);
  EXPECT_EQ(after->dcg.result->space_size, 60);
  // Each row shows the returned solution's set for its phrase (as the CLI prints it).
  for (const auto& c : panel.chips[0]) {
    const auto& chosen = after->dcg.result->phrases[static_cast<size_t>(c.phrase)].chosen;
    EXPECT_TRUE(std::binary_search(chosen.begin(), chosen.end(), c.item)) << after->grounder->space()[c.item].str();
  }
  size_t on = 0;
  for (const auto& p : after->dcg.result->phrases) on += p.chosen.size();
  EXPECT_EQ(panel.chips[0].size(), on);
  // Playback keeps the window drawing by itself.
  EXPECT_FALSE(panel.animating());
  panel.playing = true;
  EXPECT_TRUE(panel.animating());
}

// Issue 26, item 4: Export DOT wrote both graphs into the corpus folder without asking. Now a menu
// of the two graphs, each asked where in a Save dialog that starts beside the example.
TEST(InferencePanelExport, ExportDotAsksWhereAndWritesTheGraphChosen) {
  namespace fs = std::filesystem;
  fs::path dir = test::test_dir("hdcg_export_dot_");
  fs::create_directories(dir / "worlds");
  const std::string nav = test::source_dir() + "/assets/corpus/navigation";
  fs::copy_file(nav + "/paper_fig6.json", dir / "paper_fig6.json");
  fs::copy_file(nav + "/worlds/fig2.json", dir / "worlds" / "fig2.json");
  test::UiDriver ui{ImVec2(1400, 800)};
  Session s;
  viz::InferencePanel panel;
  viz::ImmediateHost host;
  auto body = [&] {
    s.poll();
    panel.draw(s, host);
  };
  s.open_example_file((dir / "paper_fig6.json").string());
  s.wait_for_jobs();
  std::vector<const Example*> ex = {&s.doc.example()};
  s.set_model(std::make_shared<Model>(train(ex, *s.doc.schema(), TrainOptions{}, nullptr)), "test");
  ui.frame(body);
  s.wait_for_jobs();
  ui.frame(body);
  ui.frame(body);
  auto centre = [](const ImVec2* box) { return ImVec2((box[0].x + box[1].x) / 2, (box[0].y + box[1].y) / 2); };
  ui.click(centre(panel.export_button), body);
  ui.frame(body);
  ASSERT_GT(panel.export_item[1][1].x, panel.export_item[1][0].x) << "the menu lists the HDCG graph";
  ui.click(centre(panel.export_item[1]), body);
  ui.frame(body);
  ui.frame(body);
  ASSERT_TRUE(panel.dot_dialog.is_open()) << "asked where, nothing written yet";
  EXPECT_EQ(panel.dot_dialog.dir(), fs::weakly_canonical(dir).string());
  EXPECT_EQ(panel.dot_dialog.name(), "paper_fig6.hdcg.dot");
  EXPECT_FALSE(fs::exists(dir / "paper_fig6.hdcg.dot"));
  ui.key(ImGuiKey_Enter, body);
  ui.frame(body);
  EXPECT_FALSE(panel.dot_dialog.is_open());
  ASSERT_TRUE(fs::exists(dir / "paper_fig6.hdcg.dot"));
  EXPECT_NE(read_file((dir / "paper_fig6.hdcg.dot").string()).find("graph factor_graph {"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "paper_fig6.dcg.dot")) << "only the graph chosen";
  fs::remove_all(dir);
}
