// annotation_queue.h — working through an annotation queue (corpus/queue.h) in
// a Session: ranking it in the background, opening the next sentence with the
// model's suggestions applied, following its save, skipping, retraining.
//
// [SECTION] Ranking (also the CLI's `hdcg queue rank`)
// [SECTION] AnnotationQueue (the session's open queue)
//
// Contract
// - rank_pending() scores every pending entry (new or suggested) with assess_uncertainty
//   (core/uncertainty.h): the model, a grammar, the entry's world (each world file read once). An entry
//   whose world cannot be read or does not fit the model is scored 1 with the reason as its problem
//   (never dropped silently). Deterministic for a model and a grammar; polls `keep_going` between
//   sentences (false: stop; the entries scored so far are kept).
// - The queue file is written (atomically, corpus/formats.h) after every change of an entry's state and
//   of the scores; so a crash loses nothing of the queue, and the document being annotated
//   is the crash journal's (annotator/autosave.h), which names the queue and the entry to restore both.
// - open_next() opens the first pending entry in `order` as a new example on its world (the document
//   is replaced: the caller asks about unsaved changes first), types its sentence (Session::parse_instruction)
//   and, when the session has a model, applies its suggestions to the tree as unreviewed (purple): the
//   steps run as the session's tasks and poll() moves from one to the next. The entry is then
//   "suggested".
// - A save of that document (Session::last_save) marks the entry annotated, or reviewed when no phrase
//   is left unreviewed, with the saved file; with `advance_on_save` the next pending entry opens. Saves
//   are taken before anything replaces the active entry (a save from the unsaved-changes prompt, then
//   another entry opened, still marks the first). A saved example whose instruction is no longer the
//   entry's sentence (other words) marks nothing and says so.
// - Opening a queue while an unsaved new example is open whose instruction and world are a pending
//   entry's follows that entry again (the queue was closed and reopened).
// - poll() once a frame also re-ranks the pending entries when the session's model changed since the
//   last ranking, and, with `retrain_every` N > 0, starts a training task after every N entries saved
//   (never while one runs; annotation goes on meanwhile).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/engine.h"
#include "core/model.h"
#include "core/parser.h"
#include "corpus/queue.h"

namespace hdcg {

class Session;

// [SECTION] Ranking
struct QueueRanking {
  std::vector<std::pair<int, Uncertainty>> scores;  // (entry id, its uncertainty), in queue order
  int unreadable = 0;                               // entries whose world could not be used
  double seconds = 0;
  bool stopped = false;                             // keep_going said stop
};
QueueRanking rank_pending(const Queue& q, const Model& m, const Pcfg& grammar, Engine e, const EngineOptions& opt,
                          const std::function<bool(int done, int total)>& keep_going = {});
// Scores into the queue (entries that are no longer pending keep theirs); `scored_with` names the model.
void apply_ranking(Queue& q, const QueueRanking& r, const std::string& scored_with);

// [SECTION] AnnotationQueue
class AnnotationQueue {
 public:
  // Opening and closing. Each returns "" or the error (also logged); a failed open keeps what was open.
  std::string open(Session& s, const std::string& path);
  std::string create(Session& s, const std::string& text_file, const std::string& world, const std::string& path);
  void close();
  bool is_open() const { return open_; }
  const Queue& queue() const { return q_; }
  const std::string& path() const { return path_; }
  QueueProgress progress() const { return queue_progress(q_); }

  // Working through it.
  QueueOrder order = QueueOrder::Score;  // what the list and "next" follow (the session's choice, not in the file)
  std::string open_next(Session& s);                 // "" or why not ("every sentence is done", ...)
  std::string open_entry(Session& s, int id);        // that entry, as open_next does
  std::string skip(Session& s, int id, const std::string& reason);  // a pending entry; the active one opens the next
  std::string restore(Session& s, int id);           // a skipped entry is new again
  int active() const { return active_; }             // the entry whose document is open (0: none)
  bool follows(const Session& s) const;              // the open document is the active entry's
  // The active entry's document as the queue made it (parsed, suggestions applied), untouched since:
  // replacing it loses nothing the queue cannot make again (the shell does not ask about it).
  bool untouched_draft(const Session& s) const;
  bool preparing() const { return step_ != Step::Idle; }  // parsing or suggesting for the active entry
  // After a crash: the restored document is entry `id`'s (the journal said so).
  void resume(Session& s, int id);

  // Ranking (the "ranking" task, with the session's model and the corpus's grammar).
  void rank(Session& s);
  bool advance_on_save = true;
  int retrain_every = 0;                 // 0: never by itself
  int saved_since_training() const { return saved_since_training_; }

  void poll(Session& s);  // once a frame (Session::poll calls it)

 private:
  enum class Step { Idle, Parsing, Suggesting };
  std::string write(Session& s);  // "" or the error (logged)
  void note_saves(Session& s);    // saves since the last look: the active entry's marks it
  void mark_saved(Session& s);
  bool open_ = false;
  Queue q_;
  std::string path_;
  int active_ = 0;
  long active_opened_ = -1;       // the document (ExampleDocument::opened) of the active entry
  long prepared_revision_ = -1;   // its revision once the queue had prepared it
  long suggest_revision_ = -1;    // its revision when the suggestions were asked for (applied only to that tree)
  Step step_ = Step::Idle;
  long seen_saves_ = 0;
  long ranked_generation_ = -1;   // the model generation the scores are from (-1: not ranked here)
  long ranking_generation_ = -1;  // the one a running ranking task uses
  int saved_since_training_ = 0;
};

}  // namespace hdcg
