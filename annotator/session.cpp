#include "annotator/session.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "annotator/annotation.h"
#include "core/parser.h"
#include "core/raw_text.h"
#include <filesystem>

namespace hdcg {

namespace fs = std::filesystem;

CorpusSnapshot load_corpus_snapshot(const std::string& dir, JobControl& control) {
  CorpusSnapshot snap;
  snap.dir = dir;
  std::vector<std::string> files = expand_paths({dir});
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  for (size_t i = 0; i < files.size(); ++i) {
    if (control.cancelled()) {
      snap.cancelled = true;
      break;
    }
    control.report(static_cast<float>(i) / static_cast<float>(files.size()), fs::path(files[i]).filename().string());
    Corpus c = load_corpus({files[i]}, lib);
    for (auto& ex : c.examples) {
      CorpusEntry e;
      if (const Schema* s = lib.find(ex.schema)) e.problems = validate_example(ex, *s);
      ex.tree.visit_postorder([&](const Phrase& p) { e.annotated |= !p.groundings.empty(), e.unreviewed |= !p.reviewed; });
      e.example = std::move(ex);
      snap.entries.push_back(std::move(e));
    }
    for (auto& issue : c.issues) snap.issues.push_back(std::move(issue));
  }
  control.report(1, "done");
  return snap;
}

// [SECTION] Status log
void StatusLog::add(StatusLevel level, std::string text) {
  log_.push_back({next_++, level, std::move(text), false});
  if (log_.size() > 200) log_.pop_front();
}

const StatusEntry* StatusLog::current() const {
  for (auto it = log_.rbegin(); it != log_.rend(); ++it)
    if (it->level == StatusLevel::Error && !it->dismissed) return &*it;
  return log_.empty() ? nullptr : &log_.back();
}

int StatusLog::open_errors() const {
  return static_cast<int>(std::count_if(log_.begin(), log_.end(), [](const StatusEntry& e) {
    return e.level == StatusLevel::Error && !e.dismissed;
  }));
}

void StatusLog::dismiss(long id) {
  for (auto& e : log_)
    if (e.id == id) e.dismissed = true;
}

void StatusLog::dismiss_errors() {
  for (auto& e : log_) e.dismissed = true;
}

// [SECTION] Selection
bool Selection::has(const std::string& id) const { return std::find(entities.begin(), entities.end(), id) != entities.end(); }

void Selection::toggle(const std::string& id) {
  auto it = std::find(entities.begin(), entities.end(), id);
  if (it != entities.end()) entities.erase(it);
  else entities.push_back(id);
}

// [SECTION] Session
Session::Session() : corpus_(std::make_shared<CorpusSnapshot>()) {}
Session::~Session() = default;

static bool same_file(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code ec;
  bool eq = fs::equivalent(a, b, ec);
  return !ec && eq;
}

// The schema a world opened alone is edited with: navigation for maps of
// regions, H2SL's for worlds of objects.
static const Schema* schema_for(const World& w) {
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  bool regions = std::any_of(w.entities.begin(), w.entities.end(), [](const Entity& e) { return e.cls == EntityClass::Region; });
  bool objects = std::any_of(w.entities.begin(), w.entities.end(),
                             [](const Entity& e) { return e.cls == EntityClass::Object && e.type != "robot"; });
  return lib.find(!regions && objects ? "h2sl" : "navigation");
}

std::string Session::open(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return open_corpus(path);
  if (!fs::exists(path, ec)) {
    std::string e = path + ": no such file or folder";
    status.error(e);
    return e;
  }
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::exception& x) {
    status.error(x.what());
    return x.what();
  }
  FileKind k = classify(path, text);
  if (k == FileKind::World) return open_world(path);
  if (k == FileKind::Example) return open_example_file(path);  // an example that does not load is an error, not a world
  if (k == FileKind::Queue) return queue.open(*this, path);
  std::string e = path + ": not a corpus folder, world or example (expected hdcg JSON or H2SL XML)";
  status.error(e);
  return e;
}

std::string Session::open_corpus(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    std::string e = dir + ": not a folder";
    status.error(e);
    return e;
  }
  corpus_job_.reset();  // cancels and joins a running load
  corpus_dir_ = dir;
  open_first_ = true;
  want_example_.clear();
  revision_at_open_ = doc.revision();
  corpus_job_ = std::make_unique<Job<CorpusSnapshot>>("load " + dir, [dir](JobControl& c) { return load_corpus_snapshot(dir, c); });
  status.info("loading " + dir);
  return "";
}

std::string Session::open_world(const std::string& path) {
  World w;
  std::string err = ExampleDocument::load_world(path, w);
  if (!err.empty()) {
    status.error(err);
    return err;
  }
  const Schema* s = schema_for(w);
  doc.reset_world(std::move(w), s, path);
  selection.clear();
  shown_ = -1;
  status.info("opened world " + path);
  return "";
}

std::string Session::open_example_file(const std::string& path) {
  Example ex;
  try {
    ex = read_example(path);
  } catch (const std::exception& e) {
    status.error(e.what());
    return e.what();
  }
  const Schema* s = SchemaLibrary::builtin().find(ex.schema);
  std::string wp = ex.world_ref.empty() ? "" : (fs::path(path).parent_path() / ex.world_ref).lexically_normal().string();
  doc.reset(std::move(ex), s, path, wp);
  selection.clear();
  shown_ = -1;
  status.info("opened example " + path);
  // Its folder becomes the corpus, with this example marked as shown.
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  if (!same_file(dir, corpus_dir_) || corpus_->entries.empty()) {
    open_corpus(dir);
    open_first_ = false;
    want_example_ = path;
  } else {
    for (size_t i = 0; i < corpus_->entries.size(); ++i)
      if (same_file(corpus_->entries[i].example.source_path, path)) shown_ = static_cast<int>(i);
  }
  return "";
}

std::string Session::open_example(int index) {
  if (index < 0 || static_cast<size_t>(index) >= corpus_->entries.size()) {
    std::string e = "no example " + std::to_string(index) + " in the corpus";
    status.error(e);
    return e;
  }
  const Example& ex = corpus_->entries[static_cast<size_t>(index)].example;
  const Schema* s = SchemaLibrary::builtin().find(ex.schema);
  std::string wp = ex.world_ref.empty() ? "" : (fs::path(ex.source_path).parent_path() / ex.world_ref).lexically_normal().string();
  doc.reset(ex, s, ex.source_path, wp);
  selection.clear();
  shown_ = index;
  status.info(ex.source_path + "  (outlined: what the instruction grounds to)");
  return "";
}

void Session::new_world() {
  World w;
  w.name = "untitled";
  const Schema* s = doc.schema() ? doc.schema() : SchemaLibrary::builtin().find("navigation");
  if (s && s->name == "navigation") {
    Entity robot;
    robot.id = "robot";
    robot.cls = EntityClass::Object;
    robot.type = "robot";
    w.entities.push_back(robot);
  }
  doc.reset_world(std::move(w), s, "");
  selection.clear();
  shown_ = -1;
  status.info("new world");
}

void Session::new_example() {
  Example ex;
  ex.schema = doc.schema() ? doc.schema()->name : "navigation";
  ex.world = doc.world();
  ex.id = "untitled";
  std::string wp = doc.world_path();
  if (!wp.empty()) ex.world_ref = fs::path(wp).filename().string();
  doc.reset(std::move(ex), doc.schema(), "", wp);
  selection.clear();
  shown_ = -1;
  status.info("new example on " + doc.title() + ": type its instruction");
}

namespace {

struct ParseResult {
  std::vector<ParseChoice> choices;
  int grammar_trees = 0;
  int preselect = 0;         // the model's choice when there is a model, else the grammar's first
  std::string model_note;    // why the model could not choose ("" when it did, or there is no model)
};

}  // namespace

void Session::parse_instruction(const std::string& text) {
  std::vector<std::string> words = tokenize(text);
  if (words.empty()) {
    status.warn("type an instruction first");
    return;
  }
  if (words.size() > 60) {
    status.error("not parsed: " + std::to_string(words.size()) + " words (the limit is 60)");
    return;
  }
  auto corpus = corpus_;
  long revision = doc.revision();
  // With a model that fits the document, the trees are grounded too and the one it grounds best is
  // preselected (as `hdcg infer` keeps it): the grammar alone may prefer an attachment no model grounds.
  std::shared_ptr<const Model> model = model_;
  const Schema* schema = doc.schema();
  if (model && (!schema || model->check_schema(*schema))) model = nullptr;
  auto world = model ? std::make_shared<const World>(doc.world()) : nullptr;
  run<ParseResult>(
      "parsing", [corpus, words, model, schema, world](JobControl& c) {
        std::vector<const Phrase*> trees;
        for (const auto& e : corpus->entries)
          if (!e.example.tree.children.empty() || !e.example.tree.words.empty()) trees.push_back(&e.example.tree);
        ParseResult r;
        r.grammar_trees = static_cast<int>(trees.size());
        ParseChoice flat;
        flat.fallback = true;
        flat.tree.label = "VP";
        if (!trees.empty()) {
          c.report(0.3f, "estimating the grammar");
          Pcfg g = Pcfg::estimate(trees);
          c.report(0.6f, "parsing");
          std::vector<Pcfg::Parse> parses = g.parse_robust(words, kRawTextTrees);
          if (model && !parses.empty() && !c.cancelled()) {
            c.report(0.8f, "grounding the trees");
            try {
              Grounder grounder(model, *schema, *world);
              Workspace ws;
              Engine e = model->has_rule_model() ? Engine::HDCG : Engine::DCG;
              RawGrounding best = choose_tree(grounder, parses, e, EngineOptions{}, ws);
              if (best.found) {
                r.preselect = best.chosen;
                for (const auto& gr : best.result.groundings) r.model_note += (r.model_note.empty() ? "" : " ") + gr.str();
              }
            } catch (const std::exception& ex) {
              r.preselect = -1;
              r.model_note = ex.what();
            }
          }
          for (auto& p : parses) r.choices.push_back({std::move(p.tree), p.log_prob, false, p.fallback});
          if (model && r.preselect >= 0 && static_cast<size_t>(r.preselect) < r.choices.size()) {
            r.choices[static_cast<size_t>(r.preselect)].model_choice = true;
            r.choices[static_cast<size_t>(r.preselect)].answer = r.model_note;
            r.model_note.clear();
          }
          flat.tree = g.flat_tree(words);
        } else {
          for (const auto& w : words) flat.tree.words.push_back({w, "NN", 0});
        }
        r.choices.push_back(std::move(flat));  // always offered last: a tree to build by hand
        return r;
      },
      [text, revision](Session& s, std::shared_ptr<const ParseResult> r) {
        if (s.doc.revision() != revision) {
          s.status.warn("parse dropped: the document changed while it ran");
          return;
        }
        s.parses_ = r->choices;
        s.parses_opened_ = s.doc.opened();
        s.parses_words_ = tokenize(text);
        const size_t pick = r->preselect > 0 && static_cast<size_t>(r->preselect) < r->choices.size() ? static_cast<size_t>(r->preselect) : 0;
        Phrase t = r->choices[pick].tree;
        transfer_annotation(s.doc.tree(), t);
        if (s.doc.schema()) rederive(*s.doc.schema(), s.doc.world(), t, {});
        s.doc.execute(set_tree(std::move(t), text, "parse \"" + text + "\""));
        s.selection.select_phrase({});
        size_t n = r->choices.size() - 1;
        if (!r->model_note.empty()) {
          s.status.warn("the model could not rank the parses: " + r->model_note);
          return;
        }
        if (pick > 0) {
          const std::string& answer = r->choices[pick].answer;
          s.status.info("parse " + std::to_string(pick + 1) + " of " + std::to_string(n) + " preselected: the model grounds it best (" +
                        (answer.empty() ? std::string("to nothing") : answer) + "); the grammar preferred parse 1");
          return;
        }
        if (n > 0 && !r->choices[0].backoff.empty())
          s.status.warn("the corpus grammar has no exact parse for this sentence: " + std::to_string(n) + (n == 1 ? " tree" : " trees") +
                        " by its backoff (" + r->choices[0].backoff + "); check the tree");
        else if (n > 0)
          s.status.info("parsed with the grammar of the corpus's " + std::to_string(r->grammar_trees) + " trees: " + std::to_string(n) +
                        (n == 1 ? " parse" : " parses") + " (Parse tree > Parses to choose another)");
        else if (r->grammar_trees == 0) s.status.warn("no corpus open to learn a grammar from: a flat tree to correct");
        else s.status.warn("the corpus grammar has no parse for this sentence: a flat tree to correct");
      });
}

void Session::saved(const std::string& what) {
  status.info("saved " + what);
  ++last_save_.count;
  last_save_.opened = doc.opened();
  last_save_.path = doc.has_tree() ? doc.path() : "";
  last_save_.unreviewed = false;
  last_save_.instruction = doc.example().instruction;
  doc.tree().visit_postorder([&](const Phrase& p) { last_save_.unreviewed |= !p.reviewed; });
  // The corpus snapshot is immutable: a new one takes the saved world (for every example that shares its
  // file) and the saved example, so opening another example shows what is on disk now.
  auto next = std::make_shared<CorpusSnapshot>(*corpus_);
  bool changed = false;
  const Schema* schema = nullptr;
  for (auto& e : next->entries) {
    bool same_example = same_file(e.example.source_path, doc.path());
    bool same_world = !e.example.world_ref.empty() && !doc.world_path().empty() &&
                      same_file((fs::path(e.example.source_path).parent_path() / e.example.world_ref).string(), doc.world_path());
    if (!same_example && !same_world) continue;
    if (same_example) {
      std::string source = e.example.source_path, format = e.example.source_format;
      e.example = doc.example();
      e.example.source_path = source, e.example.source_format = format;
    } else {
      e.example.world = doc.world();
    }
    schema = SchemaLibrary::builtin().find(e.example.schema);
    e.problems = schema ? validate_example(e.example, *schema) : std::vector<Problem>{};
    e.annotated = e.unreviewed = false;
    e.example.tree.visit_postorder([&](const Phrase& p) { e.annotated |= !p.groundings.empty(), e.unreviewed |= !p.reviewed; });
    changed = true;
  }
  // A new example saved into the corpus folder joins the corpus at once.
  bool listed = std::any_of(next->entries.begin(), next->entries.end(), [&](const CorpusEntry& e) { return same_file(e.example.source_path, doc.path()); });
  std::error_code ec;
  if (!listed && !doc.path().empty() && !next->dir.empty() && doc.has_tree() &&
      fs::absolute(doc.path()).lexically_normal().string().rfind(fs::absolute(next->dir).lexically_normal().string(), 0) == 0) {
    CorpusEntry e;
    e.example = doc.example();
    e.example.id = file_stem(doc.path());
    e.example.source_path = doc.path();
    e.example.source_format = fs::path(doc.path()).extension() == ".xml" ? "h2sl-adcg" : "json";
    if (const Schema* sc = SchemaLibrary::builtin().find(e.example.schema)) e.problems = validate_example(e.example, *sc);
    e.example.tree.visit_postorder([&](const Phrase& p) { e.annotated |= !p.groundings.empty(), e.unreviewed |= !p.reviewed; });
    // Appended (indices of the other entries stay valid: a trained model records them).
    next->entries.push_back(std::move(e));
    shown_ = static_cast<int>(next->entries.size()) - 1;
    changed = true;
  }
  if (changed) {
    corpus_ = next;
    ++corpus_generation_;
  }
}

std::string Session::save(bool draft) {
  bool world_too = !doc.world_path().empty() && (doc.world_changed() || doc.path().empty());
  std::string err = doc.save(draft);
  if (!err.empty()) {
    status.error(err);
    return err;
  }
  std::string what = doc.path();
  if (world_too) what += (what.empty() ? "" : " and ") + doc.world_path();
  saved(what);
  return "";
}

std::string Session::save_world(const std::string& to) {
  std::string target = to.empty() ? doc.world_path() : to;
  if (target.empty()) {
    std::string e = "not saved: choose a file (File > Save world as)";
    status.error(e);
    return e;
  }
  std::string err = doc.save_world(target);
  if (!err.empty()) {
    status.error(err);
    return err;
  }
  saved(target);
  return "";
}

std::string Session::save_example(const std::string& to, bool draft) {
  bool world_too = !doc.world_path().empty() && doc.world_changed();
  std::string err = doc.save_example(to, draft);
  if (!err.empty()) {
    status.error(err);
    return err;
  }
  saved(to + (world_too ? " and " + doc.world_path() : ""));
  return "";
}

int Session::world_sharers() const {
  if (doc.world_path().empty()) return 0;
  int n = 0;
  for (const auto& e : corpus_->entries) {
    if (e.example.world_ref.empty() || same_file(e.example.source_path, doc.path())) continue;
    fs::path w = fs::path(e.example.source_path).parent_path() / e.example.world_ref;
    if (same_file(w.string(), doc.world_path())) ++n;
  }
  return n;
}

JobProgress Session::corpus_progress() const { return corpus_job_ ? corpus_job_->progress() : JobProgress{1, ""}; }

void Session::set_model(std::shared_ptr<const Model> m, const std::string& source, bool saved) {
  model_ = std::move(m);
  ++model_generation_;
  model_saved_ = saved;
  model_file_.clear();
  model_trained_on_.reset();
  status.info("model: " + source);
}

void Session::corpus_finished() {
  auto job = std::move(corpus_job_);
  if (job->state() == JobState::Failed) {
    status.error("could not load " + corpus_dir_ + ": " + job->error_message());
    return;
  }
  auto snap = job->result();
  if (!snap || snap->cancelled) return;
  corpus_ = snap;
  ++corpus_generation_;
  shown_ = -1;
  std::string issues = snap->issues.empty() ? ""
                       : snap->issues.size() == 1 ? ", 1 file not loaded"
                                                  : ", " + std::to_string(snap->issues.size()) + " files not loaded";
  if (!want_example_.empty()) {
    for (size_t i = 0; i < snap->entries.size(); ++i)
      if (same_file(snap->entries[i].example.source_path, want_example_)) shown_ = static_cast<int>(i);
    want_example_.clear();
  }
  if (snap->entries.empty()) {
    status.warn(snap->dir + ": no examples found" + issues);
    // The folder holds nothing to show: the previous example does not stay on screen as if it belonged to it.
    if (open_first_ && doc.revision() == revision_at_open_) {
      doc.reset_world(World{}, doc.schema(), "");
      selection.clear();
    }
    open_first_ = false;
    return;
  }
  status.info("loaded " + std::to_string(snap->entries.size()) + (snap->entries.size() == 1 ? " example" : " examples") +
              " from " + snap->dir + issues);
  // The first example opens unless the user started editing meanwhile.
  if (open_first_ && doc.revision() == revision_at_open_) open_example(0);
  open_first_ = false;
}

std::vector<Session::TaskInfo> Session::tasks() const {
  std::vector<TaskInfo> out;
  if (corpus_loading()) out.push_back({corpus_job_->name(), corpus_job_->progress()});
  for (const auto& t : tasks_)
    if (t->running()) out.push_back(t->info());
  return out;
}

bool Session::task_running(const std::string& name) const {
  // Until poll() has published it: a task whose worker returned but whose result is not applied yet still
  // counts (a parse that ended between two frames has not given the document its tree yet).
  return std::any_of(tasks_.begin(), tasks_.end(), [&](const auto& t) { return t->info().name == name; });
}

void Session::cancel_task(const std::string& name) {
  for (auto& t : tasks_)
    if (t->info().name == name) t->cancel();
}

void Session::cancel_tasks() {
  if (corpus_job_) corpus_job_->cancel();
  for (auto& t : tasks_) t->cancel();
}

void Session::poll() {
  if (corpus_job_ && !corpus_job_->running()) corpus_finished();
  for (size_t i = 0; i < tasks_.size();) {
    if (tasks_[i]->running()) {
      ++i;
      continue;
    }
    std::unique_ptr<Task> t = std::move(tasks_[i]);
    tasks_.erase(tasks_.begin() + static_cast<long>(i));
    t->finish(*this);
  }
  if (pruned_revision_ != doc.revision()) {
    auto& es = selection.entities;
    es.erase(std::remove_if(es.begin(), es.end(), [&](const std::string& id) { return !doc.world().find(id); }), es.end());
    if (selection.phrase_selected && !phrase_at(doc.tree(), selection.phrase)) selection.phrase_selected = false;
    pruned_revision_ = doc.revision();
  }
  queue.poll(*this);
}

// Busy until a finished job has also been published by poll(): a window that stopped drawing between the
// job's end and the next poll() would show a stale "running" state until the next event.
bool Session::busy() const { return corpus_job_ != nullptr || !tasks_.empty(); }

void Session::wait_for_jobs() {
  // poll() may start the next step of a chain (the queue's parse, then its suggestions): until none is left.
  for (int round = 0; round < 100; ++round) {
    if (corpus_job_) corpus_job_->wait();
    while (std::any_of(tasks_.begin(), tasks_.end(), [](const auto& t) { return t->running(); }))
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    poll();
    if (tasks_.empty() && !(corpus_job_ && corpus_job_->running())) break;
  }
}

}  // namespace hdcg
