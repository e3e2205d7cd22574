// session.h — the workbench's application state, without any UI: the open
// document, the selection, the current model, the corpus, background jobs
// and the status log. The GUI's panels and the tests drive the same object.
//
// [SECTION] Corpus snapshots
// [SECTION] Status log
// [SECTION] Selection
// [SECTION] Session
//
// Contract
// - One document is open at a time (ExampleDocument); the session's open_*
//   and new_* functions replace it. None of them asks about unsaved changes:
//   the shell asks first (Session::doc.dirty()).
// - A failed open leaves everything as it was (document, history, dirty
//   marker) and logs the error; it also returns it.
// - The corpus is loaded by a Job; the snapshot is immutable and shared
//   (shared_ptr<const CorpusSnapshot>), replaced whole when a load ends.
// - The model is shared_ptr<const Model> with a generation number that grows
//   with every set_model(); a job keeps the model it started with.
// - poll() once a frame publishes finished jobs (and their errors) to the
//   status log; busy() tells the window to keep drawing while jobs run.
// - Errors stay in the status log's current() until dismissed; infos and
//   warnings are replaced by the next message.
#pragma once

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "annotator/annotation_queue.h"
#include "annotator/example_document.h"
#include "annotator/inspection.h"
#include "annotator/job.h"
#include "annotator/suggestions.h"
#include "core/model.h"
#include "corpus/formats.h"

namespace hdcg {

// Which corpus entries train: all but every K-th (1-based, in corpus order) and, when a filter is
// given, only those whose instruction contains it. The held-out part is the every-K-th ones.
struct TrainingSelection {
  int exclude_every = 0;
  std::string filter;
};

// [SECTION] Corpus snapshots
struct CorpusEntry {
  Example example;
  std::vector<Problem> problems;  // validate_example against its schema
  bool annotated = false;         // some phrase has groundings
  bool unreviewed = false;        // some phrase is a model's proposal nobody reviewed (hdcg annotate)
};

struct CorpusSnapshot {
  std::string dir;
  std::vector<CorpusEntry> entries;  // in file order
  std::vector<LoadIssue> issues;     // files that did not load, with the reason
  bool cancelled = false;
};

// Reads every example under `dir` (the corpus-loading job's work): reports
// progress per file, stops early when cancelled.
CorpusSnapshot load_corpus_snapshot(const std::string& dir, JobControl& control);

// [SECTION] Status log
enum class StatusLevel { Info, Warning, Error };

struct StatusEntry {
  long id = 0;
  StatusLevel level = StatusLevel::Info;
  std::string text;
  bool dismissed = false;
};

class StatusLog {
 public:
  void info(std::string text) { add(StatusLevel::Info, std::move(text)); }
  void warn(std::string text) { add(StatusLevel::Warning, std::move(text)); }
  void error(std::string text) { add(StatusLevel::Error, std::move(text)); }
  // The newest undismissed error, else the newest message; null when empty.
  const StatusEntry* current() const;
  int open_errors() const;                          // errors not yet dismissed
  void dismiss(long id);
  void dismiss_errors();
  const std::deque<StatusEntry>& entries() const { return log_; }  // oldest first, the last 200

 private:
  void add(StatusLevel level, std::string text);
  std::deque<StatusEntry> log_;
  long next_ = 1;
};

// [SECTION] Selection
struct Selection {
  std::vector<std::string> entities;  // in the order selected, no duplicates
  bool phrase_selected = false;
  PhrasePath phrase;                  // valid when phrase_selected
  std::vector<std::string> hovered;   // entities named by the constituent under the pointer (outlined on the map)

  bool has(const std::string& id) const;
  void set(const std::string& id) { entities = {id}; }
  void toggle(const std::string& id);  // shift+click: add when absent, remove when present
  void clear_entities() { entities.clear(); }
  void select_phrase(PhrasePath p) { phrase = std::move(p), phrase_selected = true; }
  void clear() { entities.clear(), phrase.clear(), phrase_selected = false; }
};


// [SECTION] Annotating
struct ParseChoice {
  Phrase tree;
  double log_prob = 0;    // log P(tree) under the corpus grammar
  bool fallback = false;  // the grammar had no parse: a flat tree to correct
  std::string backoff;    // "" for an exact parse, else how Pcfg::parse_robust() found it ("smoothed grammar", ...)
  // The tree the current model grounds best (core/raw_text.h's choice, over these trees), preselected; its
  // answer, e.g. "goal(r12)", or "" when it grounds to nothing.
  bool model_choice = false;
  std::string answer;
};

// [SECTION] Session
class Session {
 public:
  Session();
  ~Session();

  ExampleDocument doc;
  Selection selection;
  StatusLog status;
  AnnotationQueue queue;  // the open annotation queue, if any (annotator/annotation_queue.h)

  // Opening and creating. Each returns "" or the error (also logged).
  std::string open(const std::string& path);       // a corpus folder, a world file or an example file
  std::string open_corpus(const std::string& dir);  // starts the loading job; the first example opens when it ends
  std::string open_world(const std::string& path);
  std::string open_example_file(const std::string& path);  // and loads its folder as the corpus
  std::string open_example(int index);                     // an entry of the corpus snapshot
  void new_world();    // empty, with a robot where the schema has a viewpoint (navigation)
  void new_example();  // the open world with an empty tree (the annotator fills it)
  // Types an instruction: parses it in the background with a PCFG estimated from the corpus's trees; the
  // n best parses go to parses(), the best becomes the tree (one undoable command; the annotation of phrases
  // with an unchanged label and span is kept). A sentence the grammar cannot parse gets a flat VP over its
  // tagged words, to correct, with a warning: never a dead end.
  void parse_instruction(const std::string& text);
  // Every successful save of an example, counted (the annotation queue follows its entry through it).
  struct SaveRecord {
    long count = 0;          // saves so far
    long opened = -1;        // the document saved (ExampleDocument::opened)
    std::string path;        // the example file written ("" for a world alone)
    bool unreviewed = false; // some phrase of the saved tree is a model's proposal nobody reviewed
    std::string instruction; // the saved example's
  };
  const SaveRecord& last_save() const { return last_save_; }
  std::string save(bool draft = false);             // doc.save(); the corpus snapshot takes the saved world and example
  std::string save_world(const std::string& to);    // "" saves to doc.world_path()
  std::string save_example(const std::string& to, bool draft = false);  // Save example as (a new file joins the corpus)
  int world_sharers() const;  // corpus examples (other than the open one) whose world file is doc.world_path()

  // Annotating. Each edit is one undoable command on the document's tree; a refused edit (TreeEditError,
  // PtbError) changes nothing, logs the reason and returns it.
  // select_after (read once the edit ran, e.g. the path group_items made) becomes the selected phrase.
  std::string edit_tree(const std::function<Phrase(const Phrase&)>& edit, const std::string& what,
                        const PhrasePath* select_after = nullptr);
  // Undo and redo of the document, with the selection: undoing an edit made through edit_tree selects the
  // phrase selected when it was made, redoing it the phrase selected after it (its select_after), so the
  // next key acts on the phrase the command touched. False when there was nothing to undo or redo.
  bool undo();
  bool redo();
  const std::vector<ParseChoice>& parses() const;  // of the open document's typed instruction, while its words are unchanged
  int picked_parse() const;                        // the parse the tree's structure is now; -1 when edited since
  std::string pick_parse(int i);                   // that parse becomes the tree (annotation transferred)
  // Suggestions: the current model, run by `suggest_engine` as the "suggesting" task on the tree.
  Engine suggest_engine = Engine::HDCG;
  void suggest();
  const Suggestions* suggestions() const;  // for the open document; null before suggest() ends
  std::string accept(const PhrasePath& p, const Constituent& c);  // one suggested constituent
  std::string accept_phrase(const PhrasePath& p);
  std::string accept_all();                // every phrase without groundings takes its suggestion
  void reject(const PhrasePath& p);        // marks the phrase's suggestion rejected, or restores it (the annotation is untouched)
  // The inference inspector: DCG and HDCG with traces on the tree, as the "inspecting" task (the model the
  // task started with stays alive in the result).
  EngineOptions inspect_options;
  void inspect();
  std::shared_ptr<const Inspection> inspection() const;  // of the open document (null before inspect() ends)
  long inspected_revision() const { return inspected_revision_; }  // the document revision it ran on
  // Where Save puts a new example: the corpus folder (else the world's), named from the instruction.
  std::string proposed_example_path() const;

  // The corpus.
  std::shared_ptr<const CorpusSnapshot> corpus() const { return corpus_; }  // never null
  long corpus_generation() const { return corpus_generation_; }
  bool corpus_loading() const { return corpus_job_ && corpus_job_->running(); }
  JobProgress corpus_progress() const;
  std::string corpus_dir() const { return corpus_dir_; }
  int shown_example() const { return shown_; }  // index into corpus()->entries of the open example, -1
  void wait_for_jobs();                           // blocks until every job ended and poll() started no other (tests, screenshots)

  // The model.
  std::shared_ptr<const Model> model() const { return model_; }
  long model_generation() const { return model_generation_; }
  // saved: the model is in a file (opened or written); false for one trained in this session.
  void set_model(std::shared_ptr<const Model> m, const std::string& source, bool saved = true);
  bool model_unsaved() const { return model_ && !model_saved_; }
  void model_written(const std::string& file) { model_saved_ = true, model_file_ = file; }
  void model_read(const std::string& file) { model_file_ = file; }  // after set_model of a model read from it
  const std::string& model_file() const { return model_file_; }   // the model's file; "" when it has none (yet)
  // Which corpus entries trained the model, when it was trained here (for held-out checks); null otherwise.
  const std::vector<int>* model_trained_on() const { return model_trained_on_ ? &*model_trained_on_ : nullptr; }
  void set_model_trained_on(std::vector<int> entries) { model_trained_on_ = std::move(entries); }

  // The training settings shared by the Training and Evaluation panels (what cross-validation trains with,
  // which part is held out).
  TrainOptions train_options;
  TrainingSelection training_selection;

  // Background tasks (training, evaluation, suggestions, ...): `work` runs on a Job's worker; `done` runs
  // on the UI thread in poll() with the result. A task that throws logs "NAME failed: what" as an error;
  // a cancelled one logs that it was cancelled. Destroying the session cancels and joins them.
  template <class T>
  void run(std::string name, std::function<T(JobControl&)> work, std::function<void(Session&, std::shared_ptr<const T>)> done);
  struct TaskInfo {
    std::string name;
    JobProgress progress;
  };
  std::vector<TaskInfo> tasks() const;  // running tasks (the corpus load included)
  bool task_running(const std::string& name) const;  // started and not yet published by poll() (its worker may have returned)
  void cancel_task(const std::string& name);  // asks the running tasks of that name to stop
  void cancel_tasks();

  void poll();        // once a frame: publishes finished jobs; drops selected entities that no longer exist
  bool busy() const;  // a job is running

 private:
  void corpus_finished();
  void saved(const std::string& what);  // logs it; examples of the corpus that share the saved files follow
  SaveRecord last_save_;
  std::unique_ptr<Job<CorpusSnapshot>> corpus_job_;
  std::shared_ptr<const CorpusSnapshot> corpus_;
  long corpus_generation_ = 0;
  std::string corpus_dir_;
  std::string want_example_;     // the example file to mark as shown once its folder loaded
  bool open_first_ = false;      // open the first example when the load ends (a folder was opened)
  long revision_at_open_ = -1;   // the document's revision when the folder was opened
  int shown_ = -1;
  std::shared_ptr<const Model> model_;
  long model_generation_ = 0;
  bool model_saved_ = true;
  std::string model_file_;
  std::optional<std::vector<int>> model_trained_on_;
  long pruned_revision_ = -1;
  struct EditSelection {
    PhrasePath before, after;
    bool before_set = false, after_set = false;
  };
  std::map<long, EditSelection> edit_selection_;  // by the History::state() an edit made (of document opened_)
  long edit_selection_opened_ = -1;
  struct Task {
    virtual ~Task() = default;
    virtual bool running() const = 0;
    virtual void finish(Session& s) = 0;
    virtual void cancel() = 0;
    virtual TaskInfo info() const = 0;
  };
  template <class T>
  struct TaskOf : Task {
    Job<T> job;
    std::function<void(Session&, std::shared_ptr<const T>)> done;
    TaskOf(std::string n, std::function<T(JobControl&)> w, std::function<void(Session&, std::shared_ptr<const T>)> d)
        : job(std::move(n), std::move(w)), done(std::move(d)) {}
    bool running() const override { return job.running(); }
    void cancel() override { job.cancel(); }
    TaskInfo info() const override { return {job.name(), job.progress()}; }
    void finish(Session& s) override {
      if (job.state() == JobState::Failed) s.status.error(job.name() + " failed: " + job.error_message());
      else if (job.state() == JobState::Cancelled) s.status.warn(job.name() + ": cancelled");
      else if (done) done(s, job.result());
    }
  };
  std::vector<std::unique_ptr<Task>> tasks_;
  std::vector<ParseChoice> parses_;
  long parses_opened_ = -1;
  std::vector<std::string> parses_words_;
  std::optional<Suggestions> suggestions_;
  long suggestions_opened_ = -1;
  std::shared_ptr<const Inspection> inspection_;
  long inspection_opened_ = -1, inspected_revision_ = -1;
};

template <class T>
void Session::run(std::string name, std::function<T(JobControl&)> work, std::function<void(Session&, std::shared_ptr<const T>)> done) {
  tasks_.push_back(std::make_unique<TaskOf<T>>(std::move(name), std::move(work), std::move(done)));
}

}  // namespace hdcg
