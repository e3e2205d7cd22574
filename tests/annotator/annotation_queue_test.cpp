// Working through an annotation queue in a headless session (annotator/annotation_queue.h): ranking in
// the background, next with the model's suggestions applied, save → annotated → next, skip, crash restore.
#include "annotator/annotation_queue.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../test_util.h"
#include "annotator/autosave.h"
#include "annotator/session.h"
#include "core/train.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

namespace {

struct QueueWork : ::testing::Test {
  fs::path dir;
  std::string corpus, text, queue_file;
  Session s;
  static inline std::shared_ptr<const Model> model;  // trained once on the bundled corpus (the sanitizer passes run these)
  static void SetUpTestSuite() {
    Corpus c = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
    std::vector<const Example*> ex;
    for (const auto& e : c.examples) ex.push_back(&e);
    TrainOptions quick;  // 40 iterations a model: these tests need a model that grounds the bundled phrasing, not the best one
    quick.max_iterations = 40;
    model = std::make_shared<const Model>(train(ex, SchemaLibrary::builtin().get("navigation"), quick));
  }
  void SetUp() override {
    dir = fs::temp_directory_path() / ("hdcg_queue_work_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    corpus = (dir / "corpus").string();
    fs::copy(test::source_dir() + "/assets/corpus/navigation", corpus, fs::copy_options::recursive);
    text = (dir / "sentences.txt").string();
    std::ofstream(text) << "corpus/worlds/fig2.json\tgo to the office\n"
                           "corpus/worlds/fig2.json\tgo down the hall to the kitchen that is beyond the lobby\n"
                           "corpus/worlds/fig2.json\twalk to the lobby\n"
                           "corpus/worlds/fig2.json\tthe weather is nice today\n";
    queue_file = (dir / "queue.json").string();
    ASSERT_EQ(s.open(corpus), "");
    s.wait_for_jobs();
    ASSERT_GT(s.corpus()->entries.size(), 50u);
    s.set_model(model, "test");
  }
  void TearDown() override { fs::remove_all(dir); }
  Queue on_disk() const { return read_queue(queue_file, read_file(queue_file)); }
  // The queue made from the sentences, ranked, in order of arrival, its first sentence open and prepared.
  void open_first() {
    ASSERT_EQ(s.queue.create(s, text, "", queue_file), "");
    s.wait_for_jobs();
    s.queue.order = QueueOrder::Arrival;
    ASSERT_EQ(s.queue.open_next(s), "");
    s.wait_for_jobs();
  }
  bool any_unreviewed() const {
    bool u = false;
    s.doc.tree().visit_postorder([&](const Phrase& p) { u |= !p.reviewed && !p.groundings.empty(); });
    return u;
  }
};

}  // namespace

TEST_F(QueueWork, OpeningRanksThePendingSentencesInTheBackgroundWithTheSessionsModel) {
  ASSERT_EQ(s.queue.create(s, text, "", queue_file), "");
  EXPECT_EQ(s.queue.queue().entries.size(), 4u);
  s.poll();
  EXPECT_TRUE(s.task_running("ranking"));  // a task: the window goes on drawing
  s.wait_for_jobs();
  for (const auto& e : s.queue.queue().entries) ASSERT_TRUE(e.score) << e.sentence;
  // The same scores as ranking it here, with the same model and the corpus's grammar: deterministic.
  std::vector<const Phrase*> trees;
  for (const auto& e : s.corpus()->entries) trees.push_back(&e.example.tree);
  Pcfg g = Pcfg::estimate(trees);
  QueueRanking r = rank_pending(s.queue.queue(), *s.model(), g, Engine::HDCG, EngineOptions{});
  ASSERT_EQ(r.scores.size(), 4u);
  for (const auto& [id, u] : r.scores) EXPECT_EQ(u.score, s.queue.queue().find(id)->score->score) << id;
  QueueRanking again = rank_pending(s.queue.queue(), *s.model(), g, Engine::HDCG, EngineOptions{});
  for (size_t i = 0; i < r.scores.size(); ++i) EXPECT_EQ(again.scores[i].second.score, r.scores[i].second.score);
  // The training sentence is surer than the long one with a relative clause and the non-instruction.
  const Queue& q = s.queue.queue();
  EXPECT_LT(q.find(1)->score->score, q.find(2)->score->score);
  EXPECT_LT(q.find(1)->score->score, q.find(4)->score->score);
  // Written at once: the file has the scores.
  Queue d = on_disk();
  for (const auto& e : d.entries) EXPECT_TRUE(e.score);
  EXPECT_EQ(d.scored_with, "a model trained in this session (not saved)");
  // A new model: the pending ones are scored again.
  s.set_model(std::make_shared<const Model>(*s.model()), "again");
  s.poll();
  EXPECT_TRUE(s.task_running("ranking"));
  s.wait_for_jobs();
}

TEST_F(QueueWork, NextSaveNextSkipWorksThroughTheQueue) {
  ASSERT_EQ(s.queue.create(s, text, "", queue_file), "");
  s.wait_for_jobs();  // ranked
  s.queue.order = QueueOrder::Arrival;
  ASSERT_EQ(s.queue.open_next(s), "");
  EXPECT_EQ(s.queue.active(), 1);
  s.wait_for_jobs();  // parsed, then suggested
  EXPECT_FALSE(s.queue.preparing());
  EXPECT_EQ(s.doc.example().instruction, "go to the office");
  ASSERT_TRUE(s.doc.has_tree());
  EXPECT_FALSE(s.doc.tree().groundings.empty()) << "the model's suggestions are applied";
  EXPECT_TRUE(any_unreviewed()) << "as unreviewed proposals";
  EXPECT_EQ(s.queue.queue().find(1)->state, QueueState::Suggested);
  EXPECT_EQ(on_disk().find(1)->state, QueueState::Suggested);
  // Saving marks it annotated (proposals left unreviewed) and opens the next.
  const std::string first = s.proposed_example_path();
  EXPECT_EQ(fs::path(first).parent_path(), fs::path(corpus)) << "the example joins the open corpus";
  ASSERT_EQ(s.save_example(first), "");
  s.poll();
  EXPECT_EQ(s.queue.queue().find(1)->state, QueueState::Annotated);
  EXPECT_EQ(s.queue.queue().find(1)->example, first);
  EXPECT_EQ(s.queue.active(), 2);
  s.wait_for_jobs();
  EXPECT_EQ(s.doc.example().instruction, "go down the hall to the kitchen that is beyond the lobby");
  // Every phrase reviewed before the save: reviewed.
  s.edit_tree(
      [](const Phrase& t) {
        Phrase c = t;
        c.visit_postorder_mut([](Phrase& p) { p.reviewed = true; });
        return c;
      },
      "review");
  ASSERT_EQ(s.save_example(s.proposed_example_path()), "");
  s.poll();
  EXPECT_EQ(s.queue.queue().find(2)->state, QueueState::Reviewed);
  EXPECT_EQ(s.queue.active(), 3);
  s.wait_for_jobs();
  // Skip with a reason: the next opens.
  ASSERT_EQ(s.queue.skip(s, 3, "ambiguous"), "");
  EXPECT_EQ(s.queue.queue().find(3)->state, QueueState::Skipped);
  EXPECT_EQ(s.queue.queue().find(3)->skip_reason, "ambiguous");
  EXPECT_EQ(s.queue.active(), 4);
  s.wait_for_jobs();
  EXPECT_EQ(progress_text(s.queue.progress()), "2 of 4 annotated (1 reviewed), 1 skipped");
  Queue d = on_disk();
  EXPECT_EQ(progress_text(queue_progress(d)), "2 of 4 annotated (1 reviewed), 1 skipped");
  EXPECT_TRUE(fs::exists(d.find(1)->example));
  // The last one skipped too: nothing left, and "next" says so.
  ASSERT_EQ(s.queue.skip(s, 4, "not an instruction"), "");
  EXPECT_EQ(s.queue.active(), 0);
  EXPECT_EQ(s.queue.open_next(s), "every sentence of the queue is done: 2 of 4 annotated (1 reviewed), 2 skipped");
  // A skipped one restored is pending again.
  ASSERT_EQ(s.queue.restore(s, 3), "");
  EXPECT_EQ(s.queue.queue().find(3)->state, QueueState::New);
  EXPECT_EQ(next_pending(s.queue.queue(), QueueOrder::Arrival), 2);
}

TEST_F(QueueWork, AnotherDocumentOpenedStopsFollowingTheEntry) {
  ASSERT_NO_FATAL_FAILURE(open_first());
  ASSERT_EQ(s.open_example(0), "");
  s.poll();
  EXPECT_EQ(s.queue.active(), 0);
  ASSERT_EQ(s.save(), "");  // saving that example marks nothing
  s.poll();
  EXPECT_EQ(s.queue.queue().find(1)->state, QueueState::Suggested);
  EXPECT_EQ(s.queue.progress().done(), 0);
}

TEST_F(QueueWork, ACrashLosesNeitherTheQueueNorTheEntryBeingAnnotated) {
  const std::string journal = (dir / "journal.json").string();
  {
    Session a;
    ASSERT_EQ(a.open(corpus), "");
    a.wait_for_jobs();
    a.set_model(s.model(), "test");
    ASSERT_EQ(a.queue.create(a, text, "", queue_file), "");
    a.wait_for_jobs();
    a.queue.order = QueueOrder::Arrival;
    ASSERT_EQ(a.queue.open_next(a), "");
    a.wait_for_jobs();
    ASSERT_EQ(a.save_example(a.proposed_example_path()), "");
    a.poll();  // entry 1 annotated; entry 2 opens
    a.wait_for_jobs();
    ASSERT_EQ(a.queue.active(), 2);
    ASSERT_EQ(Autosave::write(journal, a.doc, a.corpus_dir(), a.queue.path(), a.queue.active()), "");
    // The session ends without saving entry 2 (the process dies here).
  }
  std::string err;
  std::optional<Journal> j = Autosave::read(journal, &err);
  ASSERT_TRUE(j) << err;
  EXPECT_EQ(j->queue_path, queue_file);
  EXPECT_EQ(j->queue_entry, 2);
  EXPECT_EQ(j->example.instruction, "go down the hall to the kitchen that is beyond the lobby");
  // The next start restores both (as the workbench's Restore does).
  Session b;
  b.open_corpus(j->corpus_dir);
  b.wait_for_jobs();
  b.doc.restore(j->example, SchemaLibrary::builtin().find(j->example.schema), j->path, j->world_path);
  ASSERT_EQ(b.queue.open(b, j->queue_path), "");
  b.queue.resume(b, j->queue_entry);
  EXPECT_EQ(b.queue.queue().find(1)->state, QueueState::Annotated);
  EXPECT_EQ(b.queue.queue().find(2)->state, QueueState::Suggested);
  EXPECT_EQ(b.queue.active(), 2);
  ASSERT_EQ(b.save_example(b.proposed_example_path()), "");
  b.poll();
  EXPECT_EQ(b.queue.queue().find(2)->state, QueueState::Annotated);
  EXPECT_EQ(on_disk().find(2)->state, QueueState::Annotated);
}

TEST_F(QueueWork, RetrainsEveryNSavedSentencesInTheBackground) {
  ASSERT_EQ(s.queue.create(s, text, "", queue_file), "");
  s.wait_for_jobs();
  s.queue.order = QueueOrder::Arrival;
  s.queue.retrain_every = 2;
  s.train_options.max_iterations = 5;
  const long generation = s.model_generation();
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(s.queue.open_next(s), "");
    s.wait_for_jobs();
    ASSERT_EQ(s.save_example(s.proposed_example_path()), "");
    s.poll();
    if (i == 0) {
      EXPECT_FALSE(s.task_running("training"));
    }
  }
  EXPECT_TRUE(s.task_running("training")) << "after the second save";
  s.wait_for_jobs();  // trained, then ranked again with the new model
  EXPECT_GT(s.model_generation(), generation);
  EXPECT_EQ(s.model()->training_examples, static_cast<int>(s.corpus()->entries.size())) << "the saved examples train too";
  EXPECT_EQ(s.queue.saved_since_training(), 0);
}

TEST_F(QueueWork, AQueueThatDoesNotReadIsRefusedAndTheOpenOneStays) {
  ASSERT_EQ(s.queue.create(s, text, "", queue_file), "");
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << "{\"hdcg_queue\": 1,\n \"entries\": 3}\n";
  std::string err = s.queue.open(s, bad);
  EXPECT_EQ(err, bad + ":2: \"entries\" must be an array, not a number");
  EXPECT_EQ(s.queue.path(), queue_file);
  EXPECT_EQ(s.status.current()->level, StatusLevel::Error);
}

// The trial's P2: a save from the unsaved-changes prompt, then another entry opened at once (before a
// frame polled): the saved entry is marked all the same, and not offered again.
TEST_F(QueueWork, ASaveFollowedAtOnceByAnotherEntryStillMarksTheSavedOne) {
  ASSERT_NO_FATAL_FAILURE(open_first());
  ASSERT_EQ(s.save_example(s.proposed_example_path()), "");
  ASSERT_EQ(s.queue.open_entry(s, 3), "");  // the prompt's action, in the same frame
  EXPECT_EQ(s.queue.queue().find(1)->state, QueueState::Annotated);
  s.wait_for_jobs();
  EXPECT_EQ(s.queue.active(), 3);
  EXPECT_EQ(next_pending(s.queue.queue(), QueueOrder::Arrival, 3), 1) << "entry 2 is next, not entry 1 again";
}

// The trial's P1: the instruction retyped (by mistake) before the save: the entry is not marked.
TEST_F(QueueWork, AnExampleSavedWithAnotherInstructionDoesNotMarkTheEntry) {
  ASSERT_NO_FATAL_FAILURE(open_first());
  s.parse_instruction("a");
  s.wait_for_jobs();
  ASSERT_EQ(s.doc.example().instruction, "a");
  ASSERT_EQ(s.save_example((dir / "corpus" / "a.json").string()), "");
  s.poll();
  EXPECT_EQ(s.queue.queue().find(1)->state, QueueState::Suggested);
  EXPECT_EQ(s.queue.active(), 1) << "no next: the entry is not done";
  bool said = false;
  for (const auto& e : s.status.entries()) said |= e.text.find("not sentence 1's (\"go to the office\")") != std::string::npos;
  EXPECT_TRUE(said);
}

// The trial's P4 and P15: a queue closed and reopened with its sentence's draft open follows it again; the
// queue's own draft, untouched, is not "unsaved work" to ask about.
TEST_F(QueueWork, ReopeningTheQueueFollowsTheOpenDraftAndAnUntouchedDraftIsTheQueues) {
  ASSERT_NO_FATAL_FAILURE(open_first());
  EXPECT_TRUE(s.doc.dirty());
  EXPECT_TRUE(s.queue.untouched_draft(s));
  s.edit_tree([](const Phrase& t) { Phrase c = t; c.groundings.clear(); return c; }, "an edit");
  EXPECT_FALSE(s.queue.untouched_draft(s)) << "edited: the person's work";
  s.queue.close();
  ASSERT_EQ(s.queue.open(s, queue_file), "");
  EXPECT_EQ(s.queue.active(), 1);
  EXPECT_TRUE(s.queue.follows(s));
  ASSERT_EQ(s.save_example(s.proposed_example_path()), "");
  s.poll();
  EXPECT_TRUE(is_done(s.queue.queue().find(1)->state));
}

// The ranking's answer is what opening the sentence suggests at the root (the same grammar, model, engine and
// tree choice), while the corpus has not changed in between.
TEST_F(QueueWork, TheRankedAnswerIsWhatOpeningTheSentenceSuggests) {
  ASSERT_EQ(s.queue.create(s, text, "", queue_file), "");
  s.wait_for_jobs();
  for (int id = 1; id <= 4; ++id) {
    ASSERT_EQ(s.queue.open_entry(s, id), "");
    s.wait_for_jobs();
    std::string root;
    for (const auto& g : s.doc.tree().groundings) root += (root.empty() ? "" : " ") + g.str();
    std::vector<std::string> a, b;
    for (const auto& g : s.doc.tree().groundings) a.push_back(g.str());
    std::string answer = s.queue.queue().find(id)->score->answer;
    for (size_t at = 0; !answer.empty();) {
      size_t sp = answer.find(' ', at);
      b.push_back(answer.substr(at, sp == std::string::npos ? std::string::npos : sp - at));
      if (sp == std::string::npos) break;
      at = sp + 1;
    }
    std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "sentence " << id << ": suggested \"" << root << "\"";
  }
}
