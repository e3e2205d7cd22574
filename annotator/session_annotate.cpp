// session_annotate.cpp — the Session's annotating functions: tree edits,
// parse choices, the model's suggestions, where a new example is saved.
#include <filesystem>

#include "annotator/annotation.h"
#include "annotator/session.h"

namespace hdcg {

namespace fs = std::filesystem;

std::string Session::edit_tree(const std::function<Phrase(const Phrase&)>& edit, const std::string& what,
                               const PhrasePath* select_after) {
  try {
    EditSelection sel;
    sel.before = selection.phrase, sel.before_set = selection.phrase_selected;
    Phrase after = edit(doc.tree());
    if (select_after) selection.select_phrase(*select_after);
    // The root's rules are the union over the tree (Fig. 8): whatever the edit removed or brought in, they
    // follow it (unless set by hand). Other phrases' rules move with their groundings.
    if (doc.schema() && (after.label.size() || after.words.size())) rederive(*doc.schema(), doc.world(), after, {});
    if (after == doc.tree()) return "";
    std::string instruction = doc.example().instruction;
    // Words typed into the tree (PTB text) change the instruction: it always reads as the tree does.
    std::string yield = after.text();
    if (to_lower(yield) != to_lower(instruction) && tokenize(yield) != tokenize(instruction)) instruction = yield;
    doc.execute(set_tree(std::move(after), std::move(instruction), what));
    sel.after = selection.phrase, sel.after_set = selection.phrase_selected;
    if (edit_selection_opened_ != doc.opened()) edit_selection_.clear(), edit_selection_opened_ = doc.opened();
    edit_selection_[doc.history().state()] = sel;
    return "";
  } catch (const std::exception& e) {  // TreeEditError, PtbError, std::invalid_argument: a refusal, not a failure
    std::string msg = what + ": " + e.what();
    status.warn(msg);
    return msg;
  }
}

bool Session::undo() {
  long id = doc.history().state();
  auto it = edit_selection_opened_ == doc.opened() ? edit_selection_.find(id) : edit_selection_.end();
  if (!doc.undo()) return false;
  if (it != edit_selection_.end()) {
    if (it->second.before_set && phrase_at(doc.tree(), it->second.before)) selection.select_phrase(it->second.before);
    else selection.phrase_selected = false, selection.phrase.clear();
  }
  return true;
}

bool Session::redo() {
  if (!doc.redo()) return false;
  auto it = edit_selection_opened_ == doc.opened() ? edit_selection_.find(doc.history().state()) : edit_selection_.end();
  if (it != edit_selection_.end() && it->second.after_set && phrase_at(doc.tree(), it->second.after))
    selection.select_phrase(it->second.after);
  return true;
}

const std::vector<ParseChoice>& Session::parses() const {
  static const std::vector<ParseChoice> none;
  // The parses of the instruction as it reads now: edited words (PTB text) make them another sentence's.
  bool same = parses_opened_ == doc.opened() && !parses_.empty() && tokenize(doc.example().instruction) == parses_words_;
  return same ? parses_ : none;
}

int Session::picked_parse() const {
  const auto& ps = parses();
  std::string now = to_ptb(doc.tree());  // the structure only: to_ptb writes no annotation
  for (size_t i = 0; i < ps.size(); ++i)
    if (to_ptb(ps[i].tree) == now) return static_cast<int>(i);
  return -1;
}

std::string Session::pick_parse(int i) {
  const auto& ps = parses();
  if (i < 0 || static_cast<size_t>(i) >= ps.size()) return "no parse " + std::to_string(i + 1);
  Phrase t = ps[static_cast<size_t>(i)].tree;
  transfer_annotation(doc.tree(), t);
  std::string what = ps[static_cast<size_t>(i)].fallback ? "flat tree" : "parse " + std::to_string(i + 1);
  return edit_tree([&](const Phrase&) { return t; }, what);
}

void Session::suggest() {
  if (!model_) {
    status.warn("no model: train one (Training) or open a model file first");
    return;
  }
  if (!doc.has_tree()) {
    status.warn("no tree to suggest for: type the instruction first");
    return;
  }
  const Schema* schema = doc.schema();
  if (!schema) {
    status.error("suggestions: the document has no schema");
    return;
  }
  if (auto why = model_->check_schema(*schema)) {
    status.error("the model does not fit this example's schema: " + *why);
    return;
  }
  if (task_running("suggesting")) cancel_task("suggesting");
  auto model = model_;
  World world = doc.world();
  Phrase tree = doc.tree();
  Engine engine = suggest_engine;
  if (engine == Engine::HDCG && !model->has_rule_model()) {
    engine = Engine::DCG;  // a DCG-only model: suggest with what it can run (the panel names the engine)
  }
  long opened = doc.opened();
  run<Suggestions>(
      "suggesting",
      [model, schema, world, tree, engine](JobControl& c) {
        c.report(0.1f, std::string("running ") + to_string(engine));
        return hdcg::suggest(*model, *schema, world, tree, engine, EngineOptions{});
      },
      [opened](Session& s, std::shared_ptr<const Suggestions> r) {
        if (s.doc.opened() != opened) return;  // another document is open now
        s.suggestions_ = *r;
        s.suggestions_opened_ = opened;
        int n = 0;
        for (const auto& p : r->phrases) n += !p.on.empty();
        s.status.info(std::string(to_string(r->engine)) + " suggests groundings for " + std::to_string(n) + " of " +
                      std::to_string(r->phrases.size()) + " phrases (A accepts a phrase's, Shift+A the rest of the tree)");
      });
}

const Suggestions* Session::suggestions() const {
  return suggestions_ && suggestions_opened_ == doc.opened() ? &*suggestions_ : nullptr;
}

std::string Session::accept(const PhrasePath& p, const Constituent& c) {
  const Schema* s = doc.schema();
  if (!s) return "no schema";
  return edit_tree([&](const Phrase& t) { return set_grounding(*s, doc.world(), t, p, c, true); }, "accept " + c.str());
}

std::string Session::accept_phrase(const PhrasePath& p) {
  const Suggestions* sg = suggestions();
  const PhraseSuggestion* ps = sg ? suggestion_for(*sg, doc.tree(), p) : nullptr;
  if (!ps) {
    status.warn("no suggestion for this phrase" + std::string(sg ? " (it changed since the model ran: suggest again)" : ""));
    return "no suggestion";
  }
  if (ps->rejected) {
    status.warn("the suggestion for this phrase was rejected: R restores it");
    return "rejected";
  }
  const Schema* s = doc.schema();
  return edit_tree([&](const Phrase& t) { return hdcg::accept_phrase(*s, doc.world(), t, *ps); },
                   "accept the suggestion for " + ps->label + " \"" + ps->text + "\"");
}

std::string Session::accept_all() {
  const Suggestions* sg = suggestions();
  if (!sg) {
    status.warn("no suggestions yet: press S (or Annotation > Suggest) with a model loaded");
    return "no suggestions";
  }
  const Schema* s = doc.schema();
  int filled = 0, kept = 0, rejected = 0;
  std::string err = edit_tree([&](const Phrase& t) { return hdcg::accept_all(*s, doc.world(), t, *sg, &filled, &kept, &rejected); },
                              "accept the suggestions");
  if (err.empty())
    status.info("accepted the suggestions of " + std::to_string(filled) + " phrase" + (filled == 1 ? "" : "s") +
                (kept ? "; kept your own groundings in " + std::to_string(kept) : "") +
                (rejected ? "; left the " + std::to_string(rejected) + " rejected" : ""));
  return err;
}

void Session::reject(const PhrasePath& p) {
  if (!suggestions_ || suggestions_opened_ != doc.opened()) return;
  auto& v = suggestions_->phrases;
  for (auto it = v.begin(); it != v.end(); ++it)
    if (it->path == p) {
      if (it->on.empty()) return;
      it->rejected = !it->rejected;
      status.info(std::string(it->rejected ? "suggestion rejected for " : "suggestion restored for ") + it->label + " \"" + it->text +
                  "\"" + (it->rejected ? " (R again restores it)" : ""));
      return;
    }
}

void Session::inspect() {
  if (!model_) {
    status.warn("no model to inspect: train one (Training) or open a model file first");
    return;
  }
  if (!doc.has_tree() || !doc.schema()) {
    status.warn("nothing to inspect: the example has no tree yet");
    return;
  }
  if (auto why = model_->check_schema(*doc.schema())) {
    status.error("the model does not fit this example's schema: " + *why);
    return;
  }
  if (task_running("inspecting")) cancel_task("inspecting");
  auto model = model_;
  const Schema* schema = doc.schema();
  World world = doc.world();
  Phrase tree = doc.tree();
  EngineOptions opt = inspect_options;
  long opened = doc.opened(), revision = doc.revision();
  run<Inspection>(
      "inspecting", [model, schema, world, tree, opt](JobControl& c) {
        c.report(0.1f, "DCG and HDCG");
        return hdcg::inspect(model, *schema, world, tree, opt);
      },
      [opened, revision](Session& s, std::shared_ptr<const Inspection> r) {
        if (s.doc.opened() != opened) return;
        s.inspection_ = std::move(r);
        s.inspection_opened_ = opened;
        s.inspected_revision_ = revision;
        const Inspection& in = *s.inspection_;
        std::string msg = "inspected: DCG " + std::to_string(in.dcg.steps.size()) + " steps";
        msg += in.hdcg.result ? ", HDCG " + std::to_string(in.hdcg.steps.size()) + " steps" : ", HDCG: " + in.hdcg.error;
        size_t d = in.differences().size();
        if (in.hdcg.result) msg += d ? "; they differ on " + std::to_string(d) + (d == 1 ? " phrase" : " phrases") : "; they agree on every phrase";
        s.status.info(msg);
      });
}

std::shared_ptr<const Inspection> Session::inspection() const { return inspection_opened_ == doc.opened() ? inspection_ : nullptr; }

std::string Session::proposed_example_path() const {
  std::string dir = !corpus_dir_.empty() ? corpus_dir_
                    : !doc.world_path().empty() ? fs::path(doc.world_path()).parent_path().string()
                                                : std::string(".");
  // A corpus's worlds live in a worlds/ folder: the example goes beside it.
  if (fs::path(dir).filename() == "worlds") dir = fs::path(dir).parent_path().string();
  std::string slug = file_slug(tokenize(doc.example().instruction), 60);
  if (slug.empty()) slug = "example";
  fs::path base = fs::path(dir) / slug;
  std::string candidate = base.string() + ".json";
  std::error_code ec;
  for (int i = 2; fs::exists(candidate, ec) && i < 10000; ++i) candidate = base.string() + "_" + std::to_string(i) + ".json";
  return candidate;
}

}  // namespace hdcg
