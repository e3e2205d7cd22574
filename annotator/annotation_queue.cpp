#include "annotator/annotation_queue.h"

#include <chrono>
#include <filesystem>
#include <map>

#include "annotator/session.h"
#include "annotator/suggestions.h"
#include "annotator/training.h"
#include "corpus/formats.h"

namespace hdcg {

namespace fs = std::filesystem;

// [SECTION] Ranking
QueueRanking rank_pending(const Queue& q, const Model& m, const Pcfg& grammar, Engine e, const EngineOptions& opt,
                          const std::function<bool(int done, int total)>& keep_going) {
  QueueRanking r;
  auto t0 = std::chrono::steady_clock::now();
  int total = 0;
  for (const auto& x : q.entries) total += is_pending(x.state);
  if (e == Engine::HDCG && !m.has_rule_model()) e = Engine::DCG;
  struct WorldGrounder {
    std::unique_ptr<World> world;
    std::unique_ptr<Grounder> grounder;
    std::string problem;
  };
  std::map<std::string, WorldGrounder> grounders;  // by world file, built once each
  const Schema* schema = SchemaLibrary::builtin().find(m.schema);
  Workspace ws;
  int done = 0;
  for (const auto& x : q.entries) {
    if (!is_pending(x.state)) continue;
    if (keep_going && !keep_going(done, total)) {
      r.stopped = true;
      break;
    }
    ++done;
    auto it = grounders.find(x.world);
    if (it == grounders.end()) {
      WorldGrounder wg;
      try {
        if (!schema) throw std::runtime_error("the model's schema '" + m.schema + "' is not known here");
        wg.world = std::make_unique<World>(read_world_any(x.world));
        wg.grounder = std::make_unique<Grounder>(m, *schema, *wg.world);
      } catch (const std::exception& ex) {
        wg.problem = "the world " + x.world + " cannot be used: " + ex.what();
        wg.grounder.reset();
      }
      it = grounders.emplace(x.world, std::move(wg)).first;
    }
    Uncertainty u;
    if (!it->second.grounder) {
      u.problem = it->second.problem;
      ++r.unreadable;
    } else {
      try {
        u = assess_uncertainty(*it->second.grounder, grammar, tokenize(x.sentence), e, opt, ws);
      } catch (const std::exception& ex) {  // a search over its limits: as doubtful as can be, and why
        u = Uncertainty{};
        u.problem = ex.what();
      }
    }
    r.scores.emplace_back(x.id, u);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void apply_ranking(Queue& q, const QueueRanking& r, const std::string& scored_with) {
  for (const auto& [id, u] : r.scores)
    if (QueueEntry* e = q.find(id); e && is_pending(e->state)) e->score = u;
  q.scored_with = scored_with;
}

// [SECTION] AnnotationQueue
std::string AnnotationQueue::write(Session& s) {
  try {
    write_file_atomic(path_, write_queue(q_, path_));
  } catch (const std::exception& e) {
    std::string why = std::string("the queue was not saved: ") + e.what();
    s.status.error(why);
    return why;
  }
  return "";
}

std::string AnnotationQueue::open(Session& s, const std::string& path) {
  Queue q;
  try {
    q = read_queue(path, read_file(path));
  } catch (const std::exception& e) {
    std::string why = e.what();
    s.status.error("queue not opened: " + why);
    return why;
  }
  q_ = std::move(q);
  path_ = path;
  open_ = true;
  active_ = 0, active_opened_ = -1, step_ = Step::Idle, prepared_revision_ = -1;
  seen_saves_ = s.last_save().count;
  ranked_generation_ = ranking_generation_ = -1;
  saved_since_training_ = 0;
  // An unsaved new example that is one of its pending sentences (the queue was closed with it open).
  if (s.doc.path().empty() && s.doc.has_tree() && !s.doc.world_path().empty()) {
    const std::string words = sentence_key(s.doc.example().instruction);
    const std::string world = fs::absolute(s.doc.world_path()).lexically_normal().string();
    for (const auto& e : q_.entries)
      if (is_pending(e.state) && e.world == world && sentence_key(e.sentence) == words) {
        active_ = e.id, active_opened_ = s.doc.opened();
        s.status.info("queue: the open example is sentence " + std::to_string(e.id) + " of " + path + ": saving it marks it");
        break;
      }
  }
  s.status.info("queue " + path + ": " + progress_text(progress()));
  return "";
}

std::string AnnotationQueue::create(Session& s, const std::string& text_file, const std::string& world, const std::string& path) {
  std::vector<std::string> warnings;
  Queue q;
  try {
    q = queue_from_text(text_file, read_file(text_file), fs::path(text_file).parent_path().string(), world, &warnings);
    q.seed = 1;
    write_file_atomic(path, write_queue(q, path));
  } catch (const std::exception& e) {
    std::string why = e.what();
    s.status.error("queue not made: " + why);
    return why;
  }
  std::string err = open(s, path);
  if (err.empty() && !warnings.empty())
    s.status.warn(std::to_string(warnings.size()) + " duplicate sentence(s) queued once; the first: " + warnings[0]);
  return err;
}

void AnnotationQueue::close() {
  prepared_revision_ = -1;
  open_ = false;
  q_ = Queue{};
  path_.clear();
  active_ = 0, active_opened_ = -1, step_ = Step::Idle;
}

std::string AnnotationQueue::open_next(Session& s) {
  if (!open_) return "no queue is open";
  int i = next_pending(q_, order, active_);
  if (i < 0) {
    std::string why = "every sentence of the queue is done: " + progress_text(progress());
    s.status.info(why);
    return why;
  }
  return open_entry(s, q_.entries[static_cast<size_t>(i)].id);
}

std::string AnnotationQueue::open_entry(Session& s, int id) {
  note_saves(s);  // a save just made (the unsaved-changes prompt's) belongs to the entry open until now
  QueueEntry* e = open_ ? q_.find(id) : nullptr;
  if (!e) return "no entry " + std::to_string(id) + " in the queue";
  if (is_done(e->state)) {  // its example is on disk: open that
    std::string err = s.open_example_file(e->example);
    if (err.empty()) active_ = id, active_opened_ = s.doc.opened(), step_ = Step::Idle;
    return err;
  }
  if (e->state == QueueState::Skipped) return "entry " + std::to_string(id) + " was skipped (restore it first)";
  if (std::string err = s.open_world(e->world); !err.empty()) return err;
  s.new_example();
  s.parse_instruction(e->sentence);
  active_ = id;
  active_opened_ = s.doc.opened();
  step_ = Step::Parsing;
  s.status.info("queue: sentence " + std::to_string(id) + " of " + std::to_string(q_.entries.size()) + ", \"" + e->sentence + "\"");
  return "";
}

std::string AnnotationQueue::skip(Session& s, int id, const std::string& reason) {
  note_saves(s);
  QueueEntry* e = open_ ? q_.find(id) : nullptr;
  if (!e) return "no entry " + std::to_string(id) + " in the queue";
  if (!is_pending(e->state)) return "entry " + std::to_string(id) + " is " + to_string(e->state) + ", not pending";
  e->state = QueueState::Skipped;
  e->skip_reason = reason.empty() ? "skipped" : reason;
  if (std::string err = write(s); !err.empty()) return err;
  s.status.info("skipped sentence " + std::to_string(id) + " (" + e->skip_reason + ")");
  if (id == active_) {
    active_ = 0, step_ = Step::Idle;
    if (advance_on_save) open_next(s);
  }
  return "";
}

std::string AnnotationQueue::restore(Session& s, int id) {
  QueueEntry* e = open_ ? q_.find(id) : nullptr;
  if (!e || e->state != QueueState::Skipped) return "entry " + std::to_string(id) + " is not skipped";
  e->state = QueueState::New;
  e->skip_reason.clear();
  return write(s);
}

bool AnnotationQueue::follows(const Session& s) const { return open_ && active_ && s.doc.opened() == active_opened_; }

bool AnnotationQueue::untouched_draft(const Session& s) const {
  return follows(s) && step_ == Step::Idle && s.doc.path().empty() && s.doc.revision() == prepared_revision_;
}

void AnnotationQueue::resume(Session& s, int id) {
  if (!open_ || !q_.find(id)) return;
  active_ = id;
  active_opened_ = s.doc.opened();
  step_ = Step::Idle;
  prepared_revision_ = -1;  // restored work: not the queue's draft
  seen_saves_ = s.last_save().count;
}

void AnnotationQueue::rank(Session& s) {
  if (!open_) return;
  ranking_generation_ = s.model_generation();
  auto model = s.model();
  if (!model) {
    s.status.warn("queue: no model to rank with (train one, or open a model file)");
    return;
  }
  auto corpus = s.corpus();
  int trees = 0;
  for (const auto& e : corpus->entries) trees += (!e.example.tree.children.empty() || !e.example.tree.words.empty());
  if (trees == 0) {
    s.status.warn("queue: not ranked: no corpus trees to estimate the grammar from (open the corpus the model was trained on)");
    return;
  }
  if (s.task_running("ranking")) s.cancel_task("ranking");
  Queue snapshot = q_;
  const std::string path = path_;
  const long generation = s.model_generation();
  const std::string with = s.model_file().empty() ? "a model trained in this session (not saved)" : s.model_file();
  s.run<QueueRanking>(
      "ranking",
      [snapshot, corpus, model](JobControl& c) {
        std::vector<const Phrase*> t;
        for (const auto& e : corpus->entries)
          if ((!e.example.tree.children.empty() || !e.example.tree.words.empty())) t.push_back(&e.example.tree);
        c.report(0.02f, "estimating the grammar");
        Pcfg grammar = Pcfg::estimate(t);
        return rank_pending(snapshot, *model, grammar, Engine::HDCG, EngineOptions{}, [&c](int done, int total) {
          c.report(total ? static_cast<float>(done) / static_cast<float>(total) : 1.0f,
                   "ranking sentence " + std::to_string(done + 1) + " of " + std::to_string(total));
          return !c.cancelled();
        });
      },
      [path, generation, with](Session& ss, std::shared_ptr<const QueueRanking> r) {
        AnnotationQueue& q = ss.queue;
        if (!q.open_ || q.path_ != path) return;  // another queue is open now
        apply_ranking(q.q_, *r, with);
        q.ranked_generation_ = generation;
        q.write(ss);
        char secs[32];
        std::snprintf(secs, sizeof secs, "%.1f", r->seconds);
        std::string msg = "queue ranked: " + std::to_string(r->scores.size()) + " pending sentence(s) scored in " + secs + " s";
        if (r->unreadable) msg += "; " + std::to_string(r->unreadable) + " on a world that cannot be used (score 1, see the entry)";
        if (r->unreadable) ss.status.warn(msg);
        else ss.status.info(msg);
      });
}

void AnnotationQueue::mark_saved(Session& s) {
  const Session::SaveRecord& rec = s.last_save();
  QueueEntry* e = q_.find(active_);
  if (!e || rec.path.empty()) return;
  if (sentence_key(rec.instruction) != sentence_key(e->sentence)) {
    s.status.warn("queue: " + rec.path + " was saved with the instruction \"" + rec.instruction + "\", not sentence " +
                  std::to_string(e->id) + "'s (\"" + e->sentence + "\"): the entry is not marked (retype it, or skip the entry)");
    return;
  }
  const bool was_done = is_done(e->state);
  e->state = rec.unreviewed ? QueueState::Annotated : QueueState::Reviewed;
  e->example = fs::absolute(rec.path).lexically_normal().string();
  e->skip_reason.clear();
  if (!write(s).empty()) return;
  if (!was_done) ++saved_since_training_;
  s.status.info("queue: sentence " + std::to_string(e->id) + " " + to_string(e->state) + "; " + progress_text(progress()));
}

void AnnotationQueue::note_saves(Session& s) {
  if (!open_ || s.last_save().count == seen_saves_) return;
  seen_saves_ = s.last_save().count;
  if (active_ && s.last_save().opened == active_opened_) mark_saved(s);
}

void AnnotationQueue::poll(Session& s) {
  if (!open_) return;
  // A save of the active entry's document: marked; then the next opens (when that document is still the one open).
  if (s.last_save().count != seen_saves_) {
    const long before = seen_saves_;
    note_saves(s);
    const QueueEntry* e = q_.find(active_);
    if (before != seen_saves_ && advance_on_save && e && is_done(e->state) && follows(s) && !s.doc.dirty() && step_ == Step::Idle)
      open_next(s);
  }
  if (active_ && s.doc.opened() != active_opened_) active_ = 0, step_ = Step::Idle;  // another document is open
  // The active entry's preparation: parsed, then the model's suggestions applied unreviewed.
  if (step_ == Step::Parsing && !s.task_running("parsing")) {
    step_ = Step::Idle;
    auto model = s.model();
    const Schema* schema = s.doc.schema();
    if (s.doc.has_tree() && model && schema && !model->check_schema(*schema)) {
      s.suggest();
      if (s.task_running("suggesting")) step_ = Step::Suggesting, suggest_revision_ = s.doc.revision();
    }
    if (step_ == Step::Idle && follows(s)) prepared_revision_ = s.doc.revision();
  } else if (step_ == Step::Suggesting && !s.task_running("suggesting")) {
    step_ = Step::Idle;
    const Suggestions* sg = s.suggestions();
    if (sg && s.doc.revision() != suggest_revision_) {
      s.status.info("queue: the tree changed while the model suggested: its suggestions are not applied (the Annotation panel shows them)");
    } else if (sg && s.doc.schema()) {
      const Schema& schema = *s.doc.schema();
      const World world = s.doc.world();
      const Suggestions copy = *sg;
      s.edit_tree([&](const Phrase& t) { return annotate_with(schema, world, t, copy); }, "the model's suggestions (unreviewed)");
      if (follows(s)) prepared_revision_ = s.doc.revision();
      if (QueueEntry* e = q_.find(active_); e && e->state == QueueState::New) {
        e->state = QueueState::Suggested;
        write(s);
      }
    }
  }
  // Scores follow the model.
  if (s.model() && s.model_generation() != ranked_generation_ && s.model_generation() != ranking_generation_ &&
      !s.corpus_loading() && progress().fresh + progress().suggested > 0)
    rank(s);
  // Retraining every N saved entries, in the background.
  if (retrain_every > 0 && saved_since_training_ >= retrain_every && !s.task_running("training") && !s.corpus_loading()) {
    saved_since_training_ = 0;
    s.status.info("queue: retraining after " + std::to_string(retrain_every) + " annotated sentence(s)");
    start_training(s, s.train_options, s.training_selection, nullptr);
  }
}

}  // namespace hdcg
