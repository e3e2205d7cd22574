// Session: opening corpora, worlds and examples; failed opens change nothing;
// the status log; background tasks; the model generation.
#include "annotator/session.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "../test_util.h"
#include "annotator/annotation.h"
#include "core/train.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

struct SessionTest : ::testing::Test {
  fs::path dir;
  std::string corpus = test::source_dir() + "/assets/corpus/navigation";
  void SetUp() override {
    dir = test::test_dir("hdcg_session_");
    write_file_atomic((dir / "w.json").string(), world_to_json_text(test::fig2_world()));
  }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(SessionTest, OpeningAFolderLoadsItInTheBackgroundAndShowsTheFirstExample) {
  Session s;
  EXPECT_EQ(s.open(corpus), "");
  EXPECT_TRUE(s.busy() || s.corpus()->entries.size() > 0);
  s.wait_for_jobs();
  EXPECT_FALSE(s.busy());
  ASSERT_GT(s.corpus()->entries.size(), 50u);
  EXPECT_EQ(s.shown_example(), 0);
  EXPECT_TRUE(s.doc.has_tree());
  EXPECT_EQ(s.doc.path(), s.corpus()->entries[0].example.source_path);
  bool said = false;
  for (const auto& e : s.status.entries()) said |= e.text.find("loaded " + std::to_string(s.corpus()->entries.size()) + " examples") == 0;
  EXPECT_TRUE(said);
}

TEST_F(SessionTest, AnEmptyFolderFinishesAndSaysSo) {
  // Bug 8: "loading ..." forever, the previous world still shown.
  Session s;
  ASSERT_EQ(s.open((dir / "w.json").string()), "");
  fs::create_directories(dir / "empty");
  ASSERT_EQ(s.open((dir / "empty").string()), "");
  s.wait_for_jobs();
  EXPECT_FALSE(s.corpus_loading());
  EXPECT_TRUE(s.corpus()->entries.empty());
  ASSERT_NE(s.status.current(), nullptr);
  EXPECT_EQ(s.status.current()->level, StatusLevel::Warning);
  EXPECT_NE(s.status.current()->text.find("no examples found"), std::string::npos);
  EXPECT_TRUE(s.doc.world().entities.empty()) << "the previous world is not shown as if it were the folder's";
}

TEST_F(SessionTest, AFailedOpenChangesNothingAndTheErrorStaysUntilDismissed) {
  // Bug 4: Discard + a path that does not exist lost the history and the unsaved marker, with no error.
  Session s;
  ASSERT_EQ(s.open((dir / "w.json").string()), "");
  s.doc.execute(move_entities({"r1"}, 1, 0));
  Example before = s.doc.example();
  std::string err = s.open((dir / "nowhere.json").string());
  EXPECT_NE(err.find("no such file"), std::string::npos);
  EXPECT_EQ(s.doc.example(), before);
  EXPECT_TRUE(s.doc.dirty());
  EXPECT_TRUE(s.doc.history().can_undo());
  ASSERT_NE(s.status.current(), nullptr);
  EXPECT_EQ(s.status.current()->level, StatusLevel::Error);
  // Later messages do not hide the error (bug 2) ...
  s.status.info("moved r1");
  EXPECT_EQ(s.status.current()->level, StatusLevel::Error);
  EXPECT_EQ(s.status.open_errors(), 1);
  // ... until it is dismissed.
  s.status.dismiss(s.status.current()->id);
  EXPECT_EQ(s.status.current()->text, "moved r1");
  // A file that is no corpus file at all is refused with the reason, too.
  write_file_atomic((dir / "notes.txt").string(), "hello");
  EXPECT_NE(s.open((dir / "notes.txt").string()).find("not a corpus folder, world or example"), std::string::npos);
  EXPECT_EQ(s.doc.example(), before);
}

TEST_F(SessionTest, OpeningAWorldLeavesNoTreeOrGroundingsOfThePreviousExample) {
  // Bug 13.
  Session s;
  s.open(corpus);
  s.wait_for_jobs();
  ASSERT_TRUE(s.doc.has_tree());
  s.selection.select_phrase({});
  ASSERT_EQ(s.open((dir / "w.json").string()), "");
  EXPECT_FALSE(s.doc.has_tree());
  EXPECT_FALSE(s.selection.phrase_selected);
  EXPECT_EQ(s.shown_example(), -1);
  EXPECT_EQ(s.doc.world_path(), (dir / "w.json").string());
}

TEST_F(SessionTest, OpeningAnExampleFileLoadsItsFolderAndMarksItShown) {
  Session s;
  std::string ex = corpus + "/fig2_0003.json";
  ASSERT_EQ(s.open(ex), "");
  EXPECT_EQ(s.doc.path(), ex);  // at once, before the folder has loaded
  EXPECT_TRUE(s.doc.has_tree());
  s.wait_for_jobs();
  ASSERT_GE(s.shown_example(), 0);
  EXPECT_EQ(s.corpus()->entries[static_cast<size_t>(s.shown_example())].example.source_path, ex);
  EXPECT_EQ(s.doc.path(), ex) << "the folder's first example does not replace the one asked for";
  // Its world is a shared file: other examples use it too.
  EXPECT_FALSE(s.doc.world_path().empty());
  EXPECT_GT(s.world_sharers(), 0);
}

TEST_F(SessionTest, NewWorldHasARobotAndNewExampleKeepsTheWorld) {
  Session s;
  s.open((dir / "w.json").string());
  s.new_example();
  EXPECT_EQ(s.doc.world(), test::fig2_world());
  EXPECT_FALSE(s.doc.has_tree());
  EXPECT_EQ(s.doc.world_path(), (dir / "w.json").string());
  s.new_world();
  ASSERT_EQ(s.doc.world().entities.size(), 1u);
  EXPECT_NE(s.doc.world().robot(), nullptr);
  EXPECT_EQ(s.doc.world_path(), "");
  EXPECT_FALSE(s.doc.dirty());
  EXPECT_NE(s.save_world("").find("choose a file"), std::string::npos);
}

TEST_F(SessionTest, ATaskThatThrowsReachesTheStatusLogAsAnError) {
  Session s;
  s.run<int>("training", [](JobControl&) -> int { throw std::runtime_error("λ must be positive"); }, nullptr);
  s.wait_for_jobs();
  ASSERT_NE(s.status.current(), nullptr);
  EXPECT_EQ(s.status.current()->level, StatusLevel::Error);
  EXPECT_EQ(s.status.current()->text, "training failed: λ must be positive");
  int got = 0;
  s.run<int>("answer", [](JobControl& c) {
    c.report(0.5f, "half");
    return 42;
  }, [&](Session& ss, std::shared_ptr<const int> r) {
    got = *r;
    ss.status.info("answered");
  });
  s.wait_for_jobs();
  EXPECT_EQ(got, 42);
  EXPECT_TRUE(s.tasks().empty());
}

TEST_F(SessionTest, TheModelHasAGenerationAndOldHoldersKeepTheirModel) {
  Session s;
  EXPECT_EQ(s.model(), nullptr);
  auto m1 = std::make_shared<const Model>();
  s.set_model(m1, "first");
  long g1 = s.model_generation();
  std::shared_ptr<const Model> held = s.model();  // what a running job holds
  s.set_model(std::make_shared<const Model>(), "second");
  EXPECT_GT(s.model_generation(), g1);
  EXPECT_EQ(held, m1);
  EXPECT_NE(s.model(), m1);
}

TEST_F(SessionTest, SelectionTogglesAndIsPrunedWhenEntitiesGo) {
  Session s;
  s.open((dir / "w.json").string());
  s.selection.set("r1");
  s.selection.toggle("r2");
  s.selection.toggle("r2");
  s.selection.toggle("r2");
  EXPECT_EQ(s.selection.entities, (std::vector<std::string>{"r1", "r2"}));
  s.selection.toggle("r1");
  EXPECT_EQ(s.selection.entities, (std::vector<std::string>{"r2"}));
  s.doc.execute(remove_entities({"r2"}));
  s.poll();
  EXPECT_TRUE(s.selection.entities.empty());
}

// A copy of three bundled examples that share worlds/fig2.json.
static fs::path copy_fig2_corpus(const fs::path& dir, const std::string& corpus) {
  fs::path c = dir / "c";
  fs::create_directories(c / "worlds");
  fs::copy_file(corpus + "/worlds/fig2.json", c / "worlds" / "fig2.json");
  for (const char* f : {"fig2_0001.json", "fig2_0002.json", "fig2_0003.json"}) fs::copy_file(corpus + "/" + f, c / f);
  return c;
}

TEST_F(SessionTest, ASavedSharedWorldIsWhatTheOtherExamplesShowAfterwards) {
  // Found trying it: the corpus kept the old world, so opening another example and saving again undid the first save.
  fs::path c = copy_fig2_corpus(dir, corpus);
  Session s;
  s.open((c / "fig2_0001.json").string());
  s.wait_for_jobs();
  s.doc.execute(move_entities({"r5"}, 0, 2));
  ASSERT_EQ(s.save(), "");
  double moved = s.doc.world().find("r5")->rect[1];
  int other = s.shown_example() == 0 ? 1 : 0;
  ASSERT_EQ(s.open_example(other), "");
  EXPECT_DOUBLE_EQ(s.doc.world().find("r5")->rect[1], moved);
  EXPECT_DOUBLE_EQ(read_world_any((c / "worlds" / "fig2.json").string()).find("r5")->rect[1], moved);
}

TEST_F(SessionTest, SaveWritesTheExampleToo) {
  // Found trying it: a rename changed the example's groundings, but only the world was written and the marker went.
  fs::path c = copy_fig2_corpus(dir, corpus);
  Session s;
  std::string ex = (c / "fig2_0001.json").string();
  s.open(ex);
  s.wait_for_jobs();
  ASSERT_FALSE(s.doc.ids_in_tree("r4").empty());
  int i = s.doc.world().index_of("r4");
  Entity e = s.doc.world().entities[static_cast<size_t>(i)];
  e.id = "study4";
  s.doc.execute(replace_entity(i, e, "rename r4 to study4"));
  ASSERT_EQ(s.save(), "");
  EXPECT_FALSE(s.doc.dirty());
  Example back = read_example(ex);
  EXPECT_EQ(back.world_ref, "worlds/fig2.json");
  EXPECT_NE(back.world.find("study4"), nullptr);
  bool renamed = false;
  back.tree.visit_postorder([&](const Phrase& p) {
    for (const auto& g : p.groundings) renamed |= std::find(g.args.begin(), g.args.end(), "study4") != g.args.end();
  });
  EXPECT_TRUE(renamed);
  // Save as into a folder inside keeps the world by reference, relative to the new place; outside the
  // world's folder it is written inline (readers follow no reference out of the example's folder).
  fs::create_directories(dir / "c" / "sub");
  ASSERT_EQ(s.save_example((dir / "c" / "sub" / "mine.json").string()), "");
  EXPECT_EQ(read_example((dir / "c" / "sub" / "mine.json").string()).world_ref, "");
  fs::create_directories(dir / "elsewhere");
  ASSERT_EQ(s.save_example((dir / "elsewhere" / "mine.json").string()), "");
  Example inline_world = read_example((dir / "elsewhere" / "mine.json").string());
  EXPECT_EQ(inline_world.world_ref, "");
  EXPECT_NE(inline_world.world.find("study4"), nullptr);
  ASSERT_EQ(s.save_example((dir / "c" / "mine2.json").string()), "");
  EXPECT_EQ(read_example((dir / "c" / "mine2.json").string()).world_ref, "worlds/fig2.json");
}

TEST_F(SessionTest, AnExampleWhoseTreeDoesNotLoadIsAnErrorNotAWorld) {
  // Found trying it: it opened silently as a bare world, and Ctrl+S overwrote the example with that world.
  Session s;
  s.open((dir / "w.json").string());
  Example before = s.doc.example();
  std::string err = s.open(test::source_dir() + "/tests/data/bad/unknown_grounding.xml");
  EXPECT_NE(err, "");
  EXPECT_EQ(s.doc.example(), before);
  EXPECT_EQ(s.status.current()->level, StatusLevel::Error);
}

TEST_F(SessionTest, ATypedInstructionIsParsedWithTheCorpusGrammar) {
  Session s;
  s.open(corpus);
  s.wait_for_jobs();
  s.new_example();
  ASSERT_FALSE(s.doc.has_tree());
  s.parse_instruction("go to the kitchen");
  s.wait_for_jobs();
  ASSERT_TRUE(s.doc.has_tree());
  EXPECT_EQ(s.doc.example().instruction, "go to the kitchen");
  EXPECT_EQ(s.doc.tree().label, "VP");
  EXPECT_EQ(s.doc.tree().text(), "go to the kitchen");
  EXPECT_GT(s.doc.tree().phrase_count(), 2u);
  EXPECT_NE(s.status.current()->text.find("parsed with the grammar"), std::string::npos);
  ASSERT_TRUE(s.doc.undo());
  EXPECT_FALSE(s.doc.has_tree());
  // Words the grammar cannot put together still get a tree to correct, and say so.
  s.parse_instruction("zork blorp quux");
  s.wait_for_jobs();
  ASSERT_TRUE(s.doc.has_tree());
  EXPECT_EQ(s.doc.tree().text(), "zork blorp quux");
  // Over the session's length limit (60 words, below the parser's 100): refused at once, saying so,
  // and the tree is left as it was.
  std::string longer;
  for (int i = 0; i < 30; ++i) longer += "go to the kitchen and then ";
  s.parse_instruction(longer);
  s.wait_for_jobs();
  EXPECT_EQ(s.doc.tree().text(), "zork blorp quux");
  EXPECT_EQ(s.status.current()->text, "not parsed: 180 words (the limit is 60)");
}

TEST_F(SessionTest, BusyUntilAFinishedTaskIsPublished) {
  // Found trying it: the window went to sleep between a task's end and the poll() that shows its result,
  // leaving "training... iteration 81" on screen until the mouse moved.
  Session s;
  std::atomic<bool> ran{false};
  s.run<int>("quick", [&](JobControl&) { ran = true; return 1; }, nullptr);
  while (!ran) std::this_thread::yield();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the worker has returned
  // Its worker returned, but its result is not applied yet: it still counts as running (the annotation queue's
  // trial: a parse that ended between two frames let the instruction field take the keys over a tree not there yet).
  EXPECT_TRUE(s.task_running("quick"));
  EXPECT_TRUE(s.busy()) << "not yet published: the window must draw one more frame";
  s.poll();
  EXPECT_FALSE(s.busy());
  EXPECT_FALSE(s.task_running("quick"));
}

TEST_F(SessionTest, TheNBestParsesAreOfferedAndPickingOneKeepsTheAnnotationOfUnchangedPhrases) {
  Session s;
  s.open(corpus);
  s.wait_for_jobs();
  s.new_example();
  s.parse_instruction("go to the kitchen near the office near the lobby");  // two attachments of "near the lobby"
  s.wait_for_jobs();
  const auto& ps = s.parses();
  ASSERT_GE(ps.size(), 3u);
  for (size_t i = 1; i + 1 < ps.size(); ++i) EXPECT_LE(ps[i].log_prob, ps[i - 1].log_prob) << "most probable first";
  EXPECT_TRUE(ps.back().fallback);
  EXPECT_FALSE(ps.front().fallback);
  // Annotate the root, then pick the second parse: the root's span is the same, so its grounding stays.
  const Schema& sc = *s.doc.schema();
  ASSERT_EQ(s.edit_tree([&](const Phrase& t) { return set_grounding(sc, s.doc.world(), t, {}, parse_constituent("goal(r2)"), true); }, "tick"), "");
  ASSERT_EQ(s.pick_parse(1), "");
  EXPECT_EQ(s.picked_parse(), 1);
  EXPECT_EQ(to_ptb(s.doc.tree()), to_ptb(ps[1].tree));
  EXPECT_EQ(s.doc.tree().groundings, std::vector<Constituent>{parse_constituent("goal(r2)")});
  EXPECT_NE(s.pick_parse(99), "");
  // A refused edit changes nothing and says why.
  long rev = s.doc.revision();
  EXPECT_NE(s.edit_tree([](const Phrase& t) { return dissolve_phrase(t, {}); }, "dissolve"), "");
  EXPECT_EQ(s.doc.revision(), rev);
  EXPECT_EQ(s.status.current()->level, StatusLevel::Warning);  // a refusal, not a failure: it does not stick
  EXPECT_NE(s.status.current()->text.find("no parent"), std::string::npos);
  // Another document: its parses are not this one's.
  s.new_example();
  EXPECT_TRUE(s.parses().empty());
}

// With a model, the parse list preselects the tree the model grounds best (core/raw_text.h), as `hdcg infer`
// keeps it: the grammar prefers "(the nearest office) (from the elevator)", two noun phrases, which the
// model grounds to nothing; it grounds the flat "the nearest office from the elevator" to the office by
// the elevator (r8) in the corridor world. (Before the grammar's to-PP category this was "go down [the hall
// to the stairs]" in the ring world, then "go to the farthest office from the lab" until issue 25's head
// words: the first tree of each is now the one the model grounds.)
TEST_F(SessionTest, WithAModelTheTreeItGroundsIsPreselected) {
  // Both bundled corpora, neither of which says this sentence: a grammar with both attachments.
  const fs::path both = dir / "corpus";
  fs::copy(test::source_dir() + "/assets/corpus", both, fs::copy_options::recursive);
  Session s;
  s.open(both.string());
  s.wait_for_jobs();
  std::vector<const Example*> ex;
  for (const auto& e : s.corpus()->entries) {
    ASSERT_NE(e.example.instruction, "walk to the nearest office from the elevator");
    ex.push_back(&e.example);
  }
  const Schema& nav = SchemaLibrary::builtin().get("navigation");
  ASSERT_EQ(s.open((both / "handwritten" / "worlds" / "corridor.json").string()), "");
  s.wait_for_jobs();
  s.parse_instruction("walk to the nearest office from the elevator");
  s.wait_for_jobs();
  ASSERT_GE(s.parses().size(), 3u);
  const std::string grammar_first = to_ptb(s.parses()[0].tree);
  for (const auto& p : s.parses()) EXPECT_FALSE(p.model_choice) << "no model yet";
  EXPECT_EQ(s.picked_parse(), 0);

  TrainOptions quick;  // 60 iterations a model: a model that grounds the corpora's phrasing (the ThreadSanitizer pass runs this)
  quick.max_iterations = 60;
  s.set_model(std::make_shared<Model>(train(ex, nav, quick, nullptr)), "test");
  s.parse_instruction("walk to the nearest office from the elevator");
  s.wait_for_jobs();
  const auto& ps = s.parses();
  ASSERT_GE(ps.size(), 3u);
  EXPECT_EQ(to_ptb(ps[0].tree), grammar_first) << "the grammar's order is kept";
  int chosen = -1;
  for (size_t i = 0; i < ps.size(); ++i)
    if (ps[i].model_choice) chosen = static_cast<int>(i);
  ASSERT_GT(chosen, 0) << "the grammar's first tree: " << grammar_first;
  EXPECT_EQ(s.picked_parse(), chosen);
  EXPECT_EQ(ps[static_cast<size_t>(chosen)].answer, "goal(r8)");
  EXPECT_EQ(to_ptb(s.doc.tree()), to_ptb(ps[static_cast<size_t>(chosen)].tree));
  EXPECT_NE(s.status.current()->text.find("preselected: the model grounds it best (goal(r8))"), std::string::npos)
      << s.status.current()->text;
  // One undo goes back to the tree before the parse, as for any parse.
  ASSERT_TRUE(s.doc.undo());
  EXPECT_EQ(s.picked_parse(), 0);
}

TEST_F(SessionTest, SuggestionsRunInTheBackgroundAndAcceptingIsOneUndoableEdit) {
  Session s;
  s.open_example_file(corpus + "/paper_fig6.json");
  s.wait_for_jobs();
  Example gold = s.doc.example();
  // The annotation cleared (one command), a model trained on the corpus.
  Phrase bare = gold.tree;
  bare.visit_postorder_mut([](Phrase& p) { p.groundings.clear(), p.rules.clear(); });
  s.edit_tree([&](const Phrase&) { return bare; }, "clear");
  s.suggest();
  s.wait_for_jobs();
  EXPECT_EQ(s.suggestions(), nullptr) << "no model yet";
  std::vector<const Example*> ex;
  for (const auto& e : s.corpus()->entries) ex.push_back(&e.example);
  s.set_model(std::make_shared<Model>(train(ex, *s.doc.schema(), TrainOptions{}, nullptr)), "test");
  s.suggest_engine = Engine::DCG;
  s.suggest();
  EXPECT_TRUE(s.task_running("suggesting") || s.busy());
  s.wait_for_jobs();
  ASSERT_NE(s.suggestions(), nullptr);
  EXPECT_EQ(s.suggestions()->engine, Engine::DCG);
  // Reject the root's, accept the rest: the root stays empty; one undo takes the acceptance back.
  s.reject({});
  const PhraseSuggestion* root_s = suggestion_for(*s.suggestions(), s.doc.tree(), {});
  ASSERT_NE(root_s, nullptr);
  EXPECT_TRUE(root_s->rejected);
  EXPECT_FALSE(root_s->on.empty()) << "kept, to show and to restore";
  EXPECT_EQ(s.accept_phrase({}), "rejected");
  ASSERT_EQ(s.accept_all(), "");
  EXPECT_TRUE(s.doc.tree().groundings.empty());
  int suggesting = 0;
  for (const auto& ps : s.suggestions()->phrases) suggesting += !ps.on.empty();
  // Issue 26: a second Shift+A counted the rejected phrase as accepted.
  EXPECT_NE(s.status.entries().back().text.find("of " + std::to_string(suggesting - 1) + " phrase"), std::string::npos)
      << s.status.entries().back().text;
  EXPECT_NE(s.status.entries().back().text.find("left the 1 rejected"), std::string::npos) << s.status.entries().back().text;
  ASSERT_EQ(s.accept_all(), "");
  EXPECT_NE(s.status.entries().back().text.find("of 0 phrases"), std::string::npos) << s.status.entries().back().text;
  EXPECT_NE(s.status.entries().back().text.find("left the 1 rejected"), std::string::npos) << s.status.entries().back().text;
  EXPECT_EQ(phrase_at(s.doc.tree(), {0, 0, 0})->groundings, phrase_at(gold.tree, {0, 0, 0})->groundings);
  s.doc.undo();
  EXPECT_TRUE(phrase_at(s.doc.tree(), {0, 0, 0})->groundings.empty());
  ASSERT_EQ(s.accept({}, parse_constituent("goal(r2)")), "");
  EXPECT_EQ(s.doc.tree().groundings, gold.tree.groundings);
  ASSERT_EQ(s.accept_phrase({0}), "");
  EXPECT_EQ(phrase_at(s.doc.tree(), {0})->groundings, phrase_at(gold.tree, {0})->groundings);
  // A new document drops them.
  s.new_example();
  EXPECT_EQ(s.suggestions(), nullptr);
}

TEST_F(SessionTest, ANewExampleSavedIntoTheCorpusFolderJoinsTheCorpusAtOnce) {
  fs::path c = dir / "corpus";
  fs::create_directories(c / "worlds");
  write_file_atomic((c / "worlds" / "fig2.json").string(), world_to_json_text(test::fig2_world()));
  Session s;
  s.open_corpus(c.string());
  s.wait_for_jobs();
  ASSERT_EQ(s.open_world((c / "worlds" / "fig2.json").string()), "");
  s.new_example();
  s.parse_instruction("Go to the office, please!");
  s.wait_for_jobs();
  std::string to = s.proposed_example_path();
  EXPECT_EQ(fs::path(to).filename(), "go_to_the_office_please.json");
  EXPECT_EQ(fs::path(to).parent_path(), c) << "the corpus folder, not its worlds/";
  ASSERT_EQ(s.save_example(to), "");
  ASSERT_EQ(s.corpus()->entries.size(), 1u);
  EXPECT_EQ(s.shown_example(), 0);
  EXPECT_EQ(s.corpus()->entries[0].example.instruction, "Go to the office, please!");
  EXPECT_EQ(read_example(to).world_ref, "worlds/fig2.json");
  // The next proposal does not overwrite it.
  EXPECT_EQ(fs::path(s.proposed_example_path()).filename(), "go_to_the_office_please_2.json");
}

TEST_F(SessionTest, AnExampleWithProblemsIsSavedOnlyAsADraftAndTheCorpusMarksIt) {
  Session s;
  s.open(corpus);
  s.wait_for_jobs();
  s.new_example();
  s.parse_instruction("go to the kitchen");
  s.wait_for_jobs();
  Phrase bad = s.doc.tree();
  bad.groundings.push_back(parse_constituent("goal(r99)"));  // names no region of the world
  s.edit_tree([&](const Phrase&) { return bad; }, "bad");
  ASSERT_FALSE(s.doc.example_problems().empty());
  EXPECT_TRUE(s.doc.example_problems()[0].in_tree);
  fs::path to = dir / "draft.json";
  EXPECT_NE(s.save_example(to.string()), "");
  EXPECT_FALSE(fs::exists(to));
  ASSERT_EQ(s.save_example(to.string(), /*draft=*/true), "");
  EXPECT_TRUE(fs::exists(to));
  EXPECT_FALSE(s.doc.dirty());
}

TEST_F(SessionTest, TheRootsRulesFollowEveryTreeEditAndTheParseListFollowsTheWords) {
  Session s;
  s.open(corpus);
  s.wait_for_jobs();
  s.new_example();
  s.parse_instruction("go to the kitchen that is down the hall");
  s.wait_for_jobs();
  const Schema& sc = *s.doc.schema();
  const World& w = s.doc.world();
  PhrasePath hall = {0, 0, 1, 1, 0, 0, 0};
  ASSERT_EQ(s.edit_tree([&](const Phrase& t) { return set_grounding(sc, w, t, hall, parse_constituent("region(r5)"), true); }, "tick"), "");
  ASSERT_EQ(s.edit_tree([&](const Phrase& t) { return set_grounding(sc, w, t, {}, parse_constituent("goal(r2)"), true); }, "tick"), "");
  EXPECT_EQ(s.doc.tree().rules, (std::vector<Rule>{{"region_type", "kitchen"}, {"region_type", "hallway"}}));
  EXPECT_EQ(s.picked_parse(), 0);
  // The flat tree keeps the root's grounding (same span) but "the hall" is gone: so is its rule at the root.
  ASSERT_EQ(s.pick_parse(static_cast<int>(s.parses().size()) - 1), "");
  EXPECT_EQ(s.doc.tree().groundings, std::vector<Constituent>{parse_constituent("goal(r2)")});
  EXPECT_EQ(s.doc.tree().rules, (std::vector<Rule>{{"region_type", "kitchen"}}));
  EXPECT_EQ(s.picked_parse(), static_cast<int>(s.parses().size()) - 1);
  // Undo: parse 1 again, and the list says so.
  s.doc.undo();
  EXPECT_EQ(s.picked_parse(), 0);
  // Edited by hand: no parse is the tree; other words: the list is another sentence's and is not offered.
  ASSERT_EQ(s.edit_tree([](const Phrase& t) { return relabel_phrase(t, {0}, "ADVP"); }, "relabel"), "");
  EXPECT_EQ(s.picked_parse(), -1);
  ASSERT_EQ(s.edit_tree([](const Phrase& t) { return tree_from_ptb(t, "(VP (VB go) (PP (TO to) (NP (DT the) (NN office))))"); }, "ptb"), "");
  EXPECT_EQ(s.doc.example().instruction, "go to the office");
  EXPECT_TRUE(s.parses().empty());
}

TEST_F(SessionTest, InspectingRunsBothEnginesInTheBackgroundAndKeepsItsModelWhenTheSessionsChanges) {
  Session s;
  s.open_example_file(corpus + "/paper_fig6.json");
  s.wait_for_jobs();
  s.inspect();
  s.wait_for_jobs();
  EXPECT_EQ(s.inspection(), nullptr) << "no model: nothing ran";
  std::vector<const Example*> ex;
  for (const auto& e : s.corpus()->entries) ex.push_back(&e.example);
  auto model = std::make_shared<Model>(train(ex, *s.doc.schema(), TrainOptions{}, nullptr));
  std::weak_ptr<const Model> watch = model;
  s.set_model(model, "first");
  model.reset();
  s.inspect();
  s.set_model(std::make_shared<Model>(*s.model()), "second");  // swapped while the task runs
  s.wait_for_jobs();
  auto in = s.inspection();
  ASSERT_NE(in, nullptr);
  ASSERT_TRUE(in->dcg.result && in->hdcg.result) << in->hdcg.error;
  EXPECT_FALSE(watch.expired()) << "the inspection holds the model it ran with";
  EXPECT_EQ(in->dcg.steps.size(), in->tree.phrase_count());
  EXPECT_EQ(in->hdcg.steps.size(), in->tree.phrase_count() * (1 + in->hdcg.result->reduced.size()));
  EXPECT_EQ(in->hdcg.result->groundings, s.doc.tree().groundings);
  EXPECT_EQ(in->index_of({0, 0, 0}), 0);  // post-order, as the engines number phrases: "the kitchen" first
  EXPECT_TRUE(in->differences().empty());
  // Step k: the beams recorded so far; before the first step, nothing.
  EXPECT_EQ(in->dcg.beam_after(0, 0, 0), nullptr);
  EXPECT_NE(in->dcg.beam_after(1, in->dcg.steps[0].phrase, 0), nullptr);
  // With fewer factor events recorded than the engines evaluate (a large world's), every step is still there.
  s.inspect_options.trace_factor_limit = 3;
  s.inspect();
  s.wait_for_jobs();
  auto few = s.inspection();
  ASSERT_NE(few, nullptr);
  ASSERT_TRUE(few->dcg.result && few->hdcg.result);
  EXPECT_EQ(few->dcg.factors.size(), 3u);
  EXPECT_EQ(few->dcg.steps.size(), in->dcg.steps.size()) << "every phrase to the root";
  EXPECT_EQ(few->hdcg.steps.size(), in->hdcg.steps.size());
  EXPECT_NE(few->dcg.result->trace.message().find("factor evaluations"), std::string::npos);
  EXPECT_EQ(in->dcg.result->trace.message(), "") << "a small world's trace is whole";
  // A new document drops it.
  s.new_example();
  EXPECT_EQ(s.inspection(), nullptr);
}
