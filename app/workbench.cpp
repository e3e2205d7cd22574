#include "app/workbench.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>

#include "annotator/training.h"
#include "core/train_options.h"
#include "corpus/formats.h"
#include "viz/guide_panel.h"

namespace hdcg::app {

namespace fs = std::filesystem;

static double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Workbench::journal_path() {
  if (const char* d = std::getenv("HDCG_CONFIG_DIR")) return (fs::path(d) / "journal.json").string();
  return Autosave::default_path();
}

Workbench::~Workbench() = default;

Workbench::Workbench(const std::string& open_path, bool journal) {
  settings_.load();
  if (journal) {
    std::string err;
    restorable_ = Autosave::read(journal_path(), &err);
    if (restorable_) ask_restore_ = true;
    else if (!err.empty()) session_.status.warn("the crash journal " + journal_path() + " could not be read: " + err);
    autosave_ = std::make_unique<Autosave>(journal_path(), 1.0);
  }
  for (const auto& spec : viz::panel_table()) panels_.push_back(spec.make());
  // The training options as last set; the window also reopens the last model (once the corpus is loaded,
  // and only when it fits the schema). Tests and screenshots start from the defaults' model: none.
  for (const auto& [name, v] : settings_.training)
    if (const TrainOptionSpec* spec = find_train_option(name)) spec->set(session_.train_options, v);
  session_.training_selection.exclude_every = settings_.hold_out_every;
  if (journal) reopen_model_ = settings_.last_model;
  if (!open_path.empty()) {
    initial_error_ = session_.open(open_path);
    if (initial_error_.empty()) {
      settings_.add_recent(open_path);
      std::error_code ec;
      if (fs::is_directory(open_path, ec)) settings_.last_corpus = open_path;
    }
  }
}

viz::Panel* Workbench::panel(const std::string& id) {
  const auto& t = viz::panel_table();
  for (size_t i = 0; i < t.size(); ++i)
    if (id == t[i].id) return panels_[i].get();
  return nullptr;
}

bool Workbench::animating() const {
  bool panels = std::any_of(panels_.begin(), panels_.end(), [](const auto& p) { return p->animating(); });
  return panels || session_.busy() || ask_unsaved_ || ask_shared_ || ask_quit_ || show_help_ || ask_restore_ || dialog_for_ != DialogFor::None;
}

double Workbench::wake_in() const {
  if (!autosave_ || !autosave_->pending()) return -1;
  return std::max(0.0, autosave_->due() - now_seconds());
}

void Workbench::focus_lost() { flush_journal_ = true; }

std::string Workbench::window_title() const {
  const ExampleDocument& doc = session_.doc;
  std::string name = !doc.path().empty() ? fs::path(doc.path()).filename().string()
                     : !doc.world_path().empty() ? fs::path(doc.world_path()).filename().string()
                                                  : doc.title();
  return (doc.dirty() ? "*" : "") + name + " - HDCG Workbench";
}

void Workbench::guard(std::function<void()> action) {
  // A queue's sentence as the queue made it (untouched) is not asked about: the queue makes it again.
  if (session_.doc.dirty() && !session_.queue.untouched_draft(session_)) {
    pending_ = std::move(action);
    ask_unsaved_ = true;
  } else {
    action();
  }
}

bool Workbench::request_quit() {
  // A model trained here and not saved, or a training still running, is asked about too.
  auto quit_or_ask = [this] {
    if (session_.model_unsaved() || session_.task_running("training")) ask_quit_ = true;
    else quit_ = true;
    if (quit_ && autosave_) autosave_->discard();  // a chosen quit: nothing to restore next time
  };
  if (session_.doc.dirty() && !session_.queue.untouched_draft(session_)) guard(quit_or_ask);
  else quit_or_ask();
  return quit_;
}

static std::string start_dir(const Settings& st, const ExampleDocument& doc) {
  for (const std::string& p : {doc.world_path(), doc.path()})
    if (!p.empty()) return fs::path(p).parent_path().string();
  if (!st.last_dir.empty()) return st.last_dir;
  if (!st.last_corpus.empty()) return st.last_corpus;
  return fs::current_path().string();
}

void Workbench::open_dialog() {
  dialog_.open(viz::FileDialog::Mode::Open, "Open corpus folder, world or example", start_dir(settings_, session_.doc),
               {".json", ".xml"}, true);
  dialog_for_ = DialogFor::Open;
}

static std::string default_name(const ExampleDocument& doc, bool example) {
  const std::string& p = example ? doc.path() : doc.world_path();
  if (!p.empty()) return fs::path(p).filename().string();
  std::string n = example ? doc.example().id : doc.world().name;
  return (n.empty() || n == "untitled" ? (example ? "example" : "world") : n) + ".json";
}

void Workbench::next_in_queue() {
  if (!session_.queue.is_open()) return;
  guard([this] {
    if (session_.queue.open_next(session_).empty()) raise("tree");
  });
}

void Workbench::save_world_as() {
  // A world not yet saved starts in the corpus's worlds/ folder (where its examples refer to worlds),
  // named from the world.
  std::string dir = start_dir(settings_, session_.doc);
  if (session_.doc.world_path().empty() && !session_.corpus_dir().empty()) {
    std::error_code ec;
    fs::path worlds = fs::path(session_.corpus_dir()) / "worlds";
    dir = fs::is_directory(worlds, ec) ? worlds.string() : session_.corpus_dir();
  }
  dialog_.open(viz::FileDialog::Mode::Save, "Save world as", dir, {".json", ".xml"}, false, default_name(session_.doc, false));
  dialog_for_ = DialogFor::SaveWorldAs;
}

void Workbench::save(bool as) {
  const ExampleDocument& doc = session_.doc;
  bool example = doc.has_tree() || !doc.path().empty();
  if (as || (example ? doc.path().empty() : doc.world_path().empty())) {
    if (!example) {
      save_world_as();
      return;
    }
    // An example's folder (not its world's); a new example goes into the corpus folder, named from its instruction.
    // A queue's sentence goes straight to the proposed file (no dialog): Ctrl+S, then the next one opens.
    if (!as && example && doc.path().empty() && doc.has_tree() && session_.queue.follows(session_)) {
      const std::string to = session_.proposed_example_path();
      saved_or_failed(save_to(to));
      return;
    }
    std::string dir = !doc.path().empty() ? fs::path(doc.path()).parent_path().string() : start_dir(settings_, doc);
    std::string name = default_name(doc, true);
    if (doc.path().empty() && doc.has_tree()) {
      fs::path proposed = session_.proposed_example_path();
      dir = proposed.parent_path().string(), name = proposed.filename().string();
    }
    dialog_.open(viz::FileDialog::Mode::Save, "Save example as", dir, {".json", ".xml"}, false, name);
    dialog_for_ = DialogFor::SaveExampleAs;
    return;
  }
  if (!doc.dirty()) {
    session_.status.info("no changes to save");
    saved_or_failed(true);
    return;
  }
  // Saving over a world file other examples refer to changes them too: say so first.
  if (shared_world_question()) {
    shared_save_to_.clear();
    ask_shared_ = true;
    return;
  }
  do_save();
}

bool Workbench::shared_world_question() const {
  const ExampleDocument& doc = session_.doc;
  if (doc.world_path().empty() || !doc.world_changed()) return false;
  if (!doc.has_tree() && doc.path().empty()) return false;  // a world alone: its own file is the one being edited
  return session_.world_sharers() > 0 || session_.corpus_loading();
}

bool Workbench::save_to(const std::string& path) {
  ExampleDocument& doc = session_.doc;
  const auto eps = doc.example_problems();
  bool draft = doc.problems().empty() && has_errors(eps);
  bool ok = (path.empty() ? session_.save(draft) : session_.save_example(path, draft)).empty();
  if (ok && draft) {
    size_t n = 0;
    for (const auto& p : eps) n += !p.warning;
    session_.status.warn("saved as a draft: " + std::to_string(n) + (n == 1 ? " problem" : " problems") +
                         " (Annotation > Problems); the corpus browser marks it");
  }
  return ok;
}

void Workbench::do_save() {
  bool ok = save_to("");
  if (ok) settings_.add_recent(session_.doc.path().empty() ? session_.doc.world_path() : session_.doc.path());
  saved_or_failed(ok);
}

void Workbench::saved_or_failed(bool ok) {
  if (!pending_after_save_) return;
  pending_after_save_ = false;
  auto action = std::move(pending_);
  pending_ = nullptr;
  if (ok && !session_.doc.dirty() && action) action();
}

void Workbench::new_world() {
  guard([this] { session_.new_world(); });
}

void Workbench::new_example() {
  // On Discard the world's unsaved edits go too (the new example starts from the world as saved).
  guard([this] {
    ExampleDocument& doc = session_.doc;
    while (doc.dirty() && doc.undo()) {
    }
    while (doc.dirty() && doc.redo()) {
    }
    session_.new_example();
    raise_ = "tree";  // its field takes the instruction (a front Training tab lost what was typed next)
  });
}

void Workbench::menu() {
  if (!ImGui::BeginMenuBar()) return;
  ExampleDocument& doc = session_.doc;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New world", "Ctrl+Shift+N")) new_world();
    if (ImGui::MenuItem("New example", "Ctrl+N")) new_example();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("An example on the open world with an empty instruction and tree");
    ImGui::Separator();
    if (ImGui::MenuItem("Open...", "Ctrl+O")) open_dialog();
    if (ImGui::BeginMenu("Open recent", !settings_.recent.empty())) {
      for (const auto& r : settings_.recent)
        if (ImGui::MenuItem(r.c_str())) {
          std::string path = r;
          guard([this, path] {
            if (session_.open(path).empty()) settings_.add_recent(path);
          });
        }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Open queue...")) {
      // The open queue's folder, else the corpus folder (queues live beside their sentences, not in worlds/).
      std::string from = session_.queue.is_open() ? fs::path(session_.queue.path()).parent_path().string()
                         : !session_.corpus_dir().empty() ? session_.corpus_dir() : start_dir(settings_, session_.doc);
      dialog_.open(viz::FileDialog::Mode::Open, "Open annotation queue", from, {".json"}, false);
      dialog_for_ = DialogFor::OpenQueue;
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("A queue made by hdcg queue new (or New queue from sentences): its sentences in the Queue tab");
    if (ImGui::MenuItem("New queue from sentences...")) {
      dialog_.open(viz::FileDialog::Mode::Open, "Sentences for a new queue (one a line, or world<TAB>sentence)",
                   !session_.corpus_dir().empty() ? session_.corpus_dir() : start_dir(settings_, session_.doc), {".txt"}, false);
      dialog_for_ = DialogFor::NewQueue;
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Makes NAME.queue.json beside the text file; lines without a world take the open world (%s)",
                        doc.world_path().empty() ? "none saved yet" : doc.world_path().c_str());
    if (ImGui::MenuItem("Next queue sentence", "Ctrl+Enter", false, session_.queue.is_open())) next_in_queue();
    if (ImGui::MenuItem("Close queue", nullptr, false, session_.queue.is_open())) session_.queue.close();
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) save(false);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The example (when it has a file or a tree) and its world file");
    if (ImGui::MenuItem("Save example as...", "Ctrl+Shift+S", false, doc.has_tree() || !doc.path().empty())) save(true);
    if (ImGui::MenuItem("Save world as...")) save_world_as();
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    std::string u = "Undo " + doc.history().undo_name(), r = "Redo " + doc.history().redo_name();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, doc.history().can_undo())) session_.undo(), session_.status.info("undid " + doc.history().redo_name());
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Y", false, doc.history().can_redo())) session_.redo(), session_.status.info("redid " + doc.history().undo_name());
    ImGui::Separator();
    if (ImGui::MenuItem("Delete selection", "Delete", false, !session_.selection.entities.empty())) {
      auto cmd = remove_entities(session_.selection.entities);
      session_.status.info(cmd->name());
      doc.execute(std::move(cmd));
      session_.selection.clear_entities();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    const auto& t = viz::panel_table();
    for (const auto& spec : t) {
      bool on = settings_.shown(spec);
      if (ImGui::MenuItem(spec.title, nullptr, &on)) settings_.visible[spec.id] = on;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", spec.help);
    }
    ImGui::Separator();
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
    ImGui::SliderFloat("text size", &settings_.font_scale, 0.6f, 3.0f, "%.1fx");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Scale all text (for high-DPI screens); the font is rebuilt at this size");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Keyboard shortcuts", "F1")) show_help_ = true;
    if (ImGui::MenuItem("Annotation guide")) open_guide("");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The conventions the corpora follow, and what each checker message means");
    ImGui::EndMenu();
  }
  ImGui::EndMenuBar();
}

void Workbench::shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  ExampleDocument& doc = session_.doc;
  if (dialog_.is_open()) return;
  auto key = [](char c) { return ImGui::IsKeyPressed(c, false); };  // GLFW letter keys are their upper-case ASCII
  // While a text field is being edited it owns the keys, except the document's Ctrl chords (its own undo is Ctrl+Z).
  if (io.WantTextInput) {
    if (io.KeyCtrl && key('S')) save(io.KeyShift);
    if (io.KeyCtrl && key('O')) open_dialog();
    if (io.KeyCtrl && key('N')) io.KeyShift ? new_world() : new_example();
    if (io.KeyCtrl && key('Q')) request_quit();
    return;
  }
  // Ctrl+Enter: the queue's next sentence (not while a text field has the keys: there it is a new line).
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) && session_.queue.is_open()) next_in_queue();
  if (io.KeyCtrl && key('Z') && !io.KeyShift) {
    std::string what = doc.history().undo_name();
    if (session_.undo()) session_.status.info("undid " + what);
    else session_.status.info("nothing to undo");
  }
  if (io.KeyCtrl && (key('Y') || (io.KeyShift && key('Z')))) {
    std::string what = doc.history().redo_name();
    if (session_.redo()) session_.status.info("redid " + what);
    else session_.status.info("nothing to redo");
  }
  if (io.KeyCtrl && key('S')) save(io.KeyShift);
  if (io.KeyCtrl && key('O')) open_dialog();
  if (io.KeyCtrl && key('N')) io.KeyShift ? new_world() : new_example();
  if (io.KeyCtrl && key('Q')) request_quit();
  constexpr int kF1 = 290;  // GLFW_KEY_F1: the GLFW backend of ImGui 1.86 reports keys by their GLFW code
  if (ImGui::IsKeyPressed(kF1, false)) show_help_ = true;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)) && !session_.selection.entities.empty() && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId))
    session_.selection.clear_entities();
}

void Workbench::prompts() {
  ExampleDocument& doc = session_.doc;
  if (ask_unsaved_) ImGui::OpenPopup("Unsaved changes"), ask_unsaved_ = false;
  if (ask_shared_) ImGui::OpenPopup("Shared world"), ask_shared_ = false;
  if (show_help_) ImGui::OpenPopup("Keyboard shortcuts"), show_help_ = false;
  if (ask_quit_) ImGui::OpenPopup("Quit"), ask_quit_ = false;
  restore_prompt();
  if (ImGui::BeginPopupModal("Quit", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    if (session_.task_running("training")) ImGui::TextUnformatted("Training is running: quitting cancels it.");
    if (session_.model_unsaved()) ImGui::TextUnformatted("The model trained in this session is not saved (Training > Save model).");
    if (ImGui::Button("Quit")) {
      quit_ = true;
      if (autosave_) autosave_->discard();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const std::string what = doc.unsaved_what();
    ImGui::Text("%s%s unsaved changes.", what.empty() ? doc.title().c_str() : what.c_str(),
                what.find(" and ") != std::string::npos ? " have" : " has");
    ImGui::TextDisabled("Save them, discard them, or cancel and go on editing.");
    if (ImGui::Button("Save")) {
      pending_after_save_ = true;  // the action runs once the save (perhaps after another question) succeeds
      ImGui::CloseCurrentPopup();
      save(false);
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      // The pending action replaces the document; if it fails, the edits stay (and stay unsaved).
      if (pending_) pending_(), pending_ = nullptr;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      pending_ = nullptr;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopupModal("Shared world", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    int n = session_.world_sharers();
    if (n > 0)
      ImGui::Text("%s is the world of %d other example%s of the corpus.", doc.world_path().c_str(), n, n == 1 ? "" : "s");
    else
      ImGui::Text("%s may be the world of other examples (the corpus is still loading).", doc.world_path().c_str());
    ImGui::TextDisabled("Saving over it changes their world too.");
    if (ImGui::Button("Save anyway")) {
      ImGui::CloseCurrentPopup();
      if (shared_save_to_.empty()) {
        do_save();
      } else {
        std::string to = std::move(shared_save_to_);
        shared_save_to_.clear();
        bool ok = save_to(to);
        if (ok) settings_.add_recent(to), settings_.last_dir = fs::path(to).parent_path().string();
        saved_or_failed(ok);
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Save world as...")) {
      ImGui::CloseCurrentPopup();
      shared_save_to_.clear();
      save_world_as();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      ImGui::CloseCurrentPopup();
      shared_save_to_.clear();
      saved_or_failed(false);
    }
    ImGui::EndPopup();
  }
  if (dialog_.draw()) {
    std::string chosen = dialog_.chosen();
    DialogFor what = dialog_for_;
    dialog_for_ = DialogFor::None;
    if (what == DialogFor::Open) {
      guard([this, chosen] {
        if (session_.open(chosen).empty()) {
          settings_.add_recent(chosen);
          std::error_code ec;
          if (fs::is_directory(chosen, ec)) settings_.last_corpus = chosen;
          settings_.last_dir = fs::path(chosen).parent_path().string();
        }
      });
    } else if (what == DialogFor::OpenQueue) {
      if (session_.queue.open(session_, chosen).empty()) raise("queue"), settings_.last_dir = fs::path(chosen).parent_path().string();
    } else if (what == DialogFor::NewQueue) {
      fs::path target = fs::path(chosen).parent_path() / (fs::path(chosen).stem().string() + ".queue.json");
      std::error_code ec;
      if (fs::exists(target, ec)) {
        session_.status.error("not made: " + target.string() + " exists (File > Open queue opens it)");
      } else if (session_.queue.create(session_, chosen, session_.doc.world_path(), target.string()).empty()) {
        raise("queue");
      }
    } else if (what == DialogFor::SaveExampleAs && shared_world_question()) {
      shared_save_to_ = chosen;  // the example goes to a new file, but its changed world to the shared one
      ask_shared_ = true;
    } else {
      bool ok = what == DialogFor::SaveWorldAs ? session_.save_world(chosen).empty() : save_to(chosen);
      if (ok) settings_.add_recent(chosen), settings_.last_dir = fs::path(chosen).parent_path().string();
      saved_or_failed(ok);
    }
  } else if (dialog_for_ != DialogFor::None && !dialog_.is_open()) {
    dialog_for_ = DialogFor::None;  // cancelled
    saved_or_failed(false);
  }
  if (ImGui::BeginPopupModal("Keyboard shortcuts", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const char* rows[][2] = {{"Ctrl+N", "new example on the open world (then type its instruction, Enter parses)"},
                             {"Ctrl+Shift+N", "new world"},
                             {"Ctrl+O", "open a corpus folder, a world or an example"},
                             {"Ctrl+S, Ctrl+Shift+S", "save (a new example: into the corpus folder), save as"},
                             {"Ctrl+Enter", "the annotation queue's next sentence, the model's suggestions applied (Queue tab)"},
                             {"Annotation keys", "(the selected phrase, whichever panel has the focus)"},
                             {"Up, Down", "parent phrase, first child phrase"},
                             {"Left, Right, Home", "previous, next sibling phrase; the root"},
                             {"J, K (Ctrl+Down, Ctrl+Up)", "move the cursor in the constituent list"},
                             {"Space", "tick / untick the cursor's constituent (accepts it when suggested)"},
                             {"A, Shift+A", "accept the phrase's suggestion; the whole tree's (phrases without groundings)"},
                             {"R", "reject the phrase's suggestion (R again restores it)"},
                             {"N", "the next phrase with a pending suggestion (a purple dot in the tree)"},
                             {"S", "run the model's suggestions again"},
                             {"/", "search the constituents"},
                             {"Mark reviewed (button)", "a model's unreviewed phrase (purple) becomes yours"},
                             {"Parse tree panel", ""},
                             {"Enter (instruction)", "parse it: n best parses, the first applied"},
                             {"G", "group the chosen items of the phrase into a new phrase"},
                             {"Delete (tree)", "dissolve the phrase into its parent"},
                             {"Alt+Left, Alt+Right", "grow the phrase's left, right edge by one item"},
                             {"Alt+Shift+Left, Alt+Shift+Right", "shrink it"},
                             {"Enter (PTB text)", "apply the bracket text (Ctrl+Enter: new line)"},
                             {"Inference panel", ""},
                             {", and .", "step back, step forward (both engines in lockstep, else HDCG)"},
                             {"Home, End (inference)", "the first step, the end"},
                             {"P", "play / pause the steps"},
                             {"Ctrl+wheel (inference)", "zoom the graphs (below 50%: counts per phrase)"},
                             {"Everywhere", ""},
                             {"Ctrl+Z", "undo"},
                             {"Ctrl+Y, Ctrl+Shift+Z", "redo"},
                             {"Ctrl+F", "filter the corpus"},
                             {"Delete", "delete the selection"},
                             {"Escape", "clear the selection, cancel a drag or a dialog"},
                             {"Shift+click", "add to the selection (again: remove)"},
                             {"Middle drag, Space+drag", "pan the map"},
                             {"Wheel", "zoom the map about the cursor"},
                             {"Ctrl+wheel", "zoom the drawn tree"},
                             {"+, -, f, 1 (tree)", "zoom the drawn tree in, out, fit it, 100%"},
                             {"Tab, Enter", "commit a field"},
                             {"F1", "this sheet"},
                             {"Ctrl+Q", "quit (asks first when there are unsaved changes)"}};
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      for (auto& r : rows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        if (!*r[1]) {  // a heading
          ImGui::TextDisabled("%s", r[0]);
          continue;
        }
        ImGui::TextUnformatted(r[0]);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(r[1]);
      }
      ImGui::EndTable();
    }
    if (ImGui::Button("Close") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void Workbench::restore_prompt() {
  if (ask_restore_) ImGui::OpenPopup("Restore unsaved work"), ask_restore_ = false;
  if (!ImGui::BeginPopupModal("Restore unsaved work", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (!restorable_) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const Journal& j = *restorable_;
  const std::string when = journal_time(j.written_at);
  ImGui::TextUnformatted("The workbench did not close normally. Its journal holds unsaved work:");
  ImGui::BulletText("%s", j.path.empty() ? (j.world_path.empty() ? "an untitled document" : j.world_path.c_str()) : j.path.c_str());
  if (!j.example.instruction.empty()) ImGui::BulletText("\"%s\"", j.example.instruction.c_str());
  if (!j.queue_path.empty()) ImGui::BulletText("sentence %d of the queue %s", j.queue_entry, j.queue_path.c_str());
  ImGui::BulletText("journalled %s", when.c_str());
  if (ImGui::Button("Restore")) {
    if (!j.corpus_dir.empty()) session_.open_corpus(j.corpus_dir);
    const Schema* schema = SchemaLibrary::builtin().find(j.example.schema);
    session_.doc.restore(j.example, schema, j.path, j.world_path);
    session_.selection.clear();
    if (!j.queue_path.empty() && session_.queue.open(session_, j.queue_path).empty()) {
      session_.queue.resume(session_, j.queue_entry);
      raise("queue");
    }
    session_.status.info("restored the unsaved work journalled " + when + " (not yet saved)");
    restorable_.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    if (autosave_) autosave_->discard();
    restorable_.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void Workbench::status_bar(float h) {
  const ExampleDocument& doc = session_.doc;
  ImGui::BeginChild("status", ImVec2(0, h), false, ImGuiWindowFlags_NoScrollbar);
  ImGui::Separator();
  // Errors first, with their dismiss buttons at a fixed place on the left; then the document; then the message.
  const StatusEntry* e = session_.status.current();
  int errors = session_.status.open_errors();
  if (e && e->level == StatusLevel::Error && !e->dismissed) {
    if (ImGui::SmallButton("dismiss")) session_.status.dismiss(e->id);
    if (errors > 1) {
      ImGui::SameLine();
      std::string all = "dismiss all " + std::to_string(errors);
      if (ImGui::SmallButton(all.c_str())) session_.status.dismiss_errors();
    }
    ImGui::SameLine();
  }
  ImGui::TextDisabled("%s%s", doc.title().c_str(), doc.dirty() ? "  [unsaved changes]" : "");
  if (e) {
    ImGui::SameLine();
    ImVec4 col = e->level == StatusLevel::Error     ? ImVec4(1, 0.45f, 0.4f, 1)
                 : e->level == StatusLevel::Warning ? ImVec4(0.95f, 0.8f, 0.4f, 1)
                                                    : ImGui::GetStyleColorVec4(ImGuiCol_Text);
    ImGui::TextColored(col, "   %s", e->text.c_str());
    bool hovered = ImGui::IsItemHovered();
    // An error holds its place until dismissed; what happened since is shown after it.
    const auto& all = session_.status.entries();
    if (e->level == StatusLevel::Error && !all.empty() && all.back().id != e->id) {
      ImGui::SameLine();
      ImGui::TextDisabled("   latest: %s", all.back().text.c_str());
      hovered |= ImGui::IsItemHovered();
    }
    if (hovered) {
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 50);
      const auto& log = session_.status.entries();
      size_t from = log.size() > 12 ? log.size() - 12 : 0;
      for (size_t i = from; i < log.size(); ++i)
        ImGui::TextColored(log[i].level == StatusLevel::Error ? ImVec4(1, 0.45f, 0.4f, 1) : ImVec4(0.8f, 0.8f, 0.8f, 1), "%s",
                           log[i].text.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
  }
  for (const auto& t : session_.tasks()) {
    ImGui::SameLine();
    std::string label = t.name + (t.progress.message.empty() ? "" : ": " + t.progress.message);
    ImGui::ProgressBar(std::max(0.0f, t.progress.fraction), ImVec2(ImGui::CalcTextSize(label.c_str()).x + ImGui::GetFontSize() * 2, 0),
                       label.c_str());
  }
  ImGui::EndChild();
}

void Workbench::draw_panel(size_t i) {
  const auto& spec = viz::panel_table()[i];
  ImGui::PushID(spec.id);
  panels_[i]->draw(session_, *this);
  if (ImGui::IsWindowFocused(ImGuiFocusedFlags_ChildWindows)) focused_next_ = spec.id;
  ImGui::PopID();
}

void Workbench::area(viz::Area a, ImVec2 size) {
  const auto& t = viz::panel_table();
  std::vector<size_t> in;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i].area == a && settings_.shown(t[i])) in.push_back(i);
  std::string id = "area" + std::to_string(static_cast<int>(a));
  ImGui::BeginChild(id.c_str(), size, true);
  if (in.size() == 1) {
    ImGui::TextUnformatted(t[in[0]].title);
    draw_panel(in[0]);
  } else if (ImGui::BeginTabBar("tabs")) {
    for (size_t i : in)
      if (ImGui::BeginTabItem(t[i].title, nullptr, raise_ == t[i].id ? ImGuiTabItemFlags_SetSelected : 0)) {
        draw_panel(i);
        ImGui::EndTabItem();
      }
    ImGui::EndTabBar();
  }
  ImGui::EndChild();
}

void Workbench::open_guide(const std::string& section) {
  settings_.visible["guide"] = true;
  raise("guide");
  if (auto* g = panel_as<viz::GuidePanel>("guide")) g->go_to(section);
}

void Workbench::save_settings() {
  if (!session_.model_file().empty()) settings_.last_model = session_.model_file();
  for (const auto& spec : train_option_table()) settings_.training[spec.name] = spec.get(session_.train_options);
  settings_.hold_out_every = session_.training_selection.exclude_every;
  settings_.save();
}

void Workbench::reopen_model() {
  std::string path = std::move(reopen_model_);
  reopen_model_.clear();
  std::error_code ec;
  if (session_.model() || !fs::is_regular_file(path, ec)) return;  // one given at start wins; a file since removed is forgotten
  try {
    Model m = read_model(path);
    const Schema* schema = session_.doc.schema();
    if (auto why = schema ? m.check_schema(*schema) : std::optional<std::string>("no schema")) {
      session_.status.info("the last model, " + path + ", does not fit this corpus (" + *why + "): not reopened");
      return;
    }
    session_.set_model(std::make_shared<const Model>(std::move(m)), path + " (the last model, reopened)");
    session_.model_read(path);
  } catch (const std::exception& e) {
    session_.status.warn("the last model could not be reopened: " + std::string(e.what()));
  }
}

void Workbench::draw(ImVec2 size, const std::string& only) {
  session_.poll();
  if (!reopen_model_.empty() && !session_.corpus_loading() && !restorable_) reopen_model();
  if (autosave_ && !restorable_) {  // journalling waits until the restore question is answered
    autosave_->set_queue(session_.queue.follows(session_) ? session_.queue.path() : "", session_.queue.active());
    std::string err = autosave_->tick(session_.doc, session_.corpus_dir(), now_seconds(), flush_journal_);
    flush_journal_ = false;
    if (!err.empty() && err != journal_error_) session_.status.warn(err);
    journal_error_ = err;
  }
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("HDCG Workbench", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_MenuBar |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground |  // the clear colour is its background
                   ImGuiWindowFlags_NoScrollWithMouse);  // a wheel the map or a panel leaves never scrolls the whole window
  menu();
  shortcuts();
  const float status_h = ImGui::GetFrameHeightWithSpacing() + 4;
  ImVec2 avail = ImGui::GetContentRegionAvail();
  avail.y -= status_h;
  const auto& t = viz::panel_table();
  const std::string raising = raise_;  // a tab brought forward this frame (set later: the next)
  if (!only.empty()) {
    for (size_t i = 0; i < t.size(); ++i)
      if (only == t[i].id) {
        ImGui::BeginChild("only", avail, true);
        ImGui::TextUnformatted(t[i].title);
        draw_panel(i);
        ImGui::EndChild();
      }
  } else {
    auto any = [&](viz::Area a) {
      for (const auto& spec : t)
        if (spec.area == a && settings_.shown(spec)) return true;
      return false;
    };
    // Sizes scale with the text; the side areas give way so the centre keeps at least 40% of the width.
    // On a laptop screen (under 1280 px) the corpus list gives way most: the tree beside its edit
    // column and the checklist get the room (the annotate layout; a drag still sets any size).
    const float split = 6, fs = settings_.font_scale, min_side = 150 * fs;
    const float left_cap = avail.x * (avail.x < 1280 * fs ? 0.2f : 0.3f);
    float left = any(viz::Area::Left) ? std::clamp(settings_.left * fs, min_side, std::max(min_side, left_cap)) : 0;
    float right = any(viz::Area::Right) ? std::clamp(settings_.right * fs, min_side, std::max(min_side, avail.x * 0.25f)) : 0;
    if (left + right > avail.x * 0.55f && left + right > 0) {
      float k = avail.x * 0.55f / (left + right);
      left *= k, right *= k;
    }
    // The bottom area (the tree) may take up to 82 % of the height: at 768 px the map keeps ~130 px (a trial
    // found the 70 % floor left the bracket editor 3 lines at 1366x768).
    float bottom = any(viz::Area::Bottom) ? std::clamp(settings_.bottom * fs, 80.0f, std::max(80.0f, avail.y * 0.82f)) : 0;
    float mid = avail.x - left - right - (left > 0 ? split : 0) - (right > 0 ? split : 0);
    // A drag moves the drawn size; the saved value is the drawn one (it never runs past the limits, so a
    // drag back moves it at once).
    // A splitter shows a grip (five dots across its middle) so that it can be found, says what it does
    // on hover, and goes back to the default size on a double click.
    auto splitter = [&](const char* name, ImVec2 sz, float& value, float drawn, float sign, bool vertical, float default_value) {
      ImGui::InvisibleButton(name, sz);
      const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
      if (ImGui::IsItemActive()) value = (drawn + sign * (vertical ? ImGui::GetIO().MouseDelta.x : ImGui::GetIO().MouseDelta.y)) / fs;
      if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) value = default_value;
      if (hot) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
      if (ImGui::IsItemHovered() && !ImGui::IsItemActive())
        ImGui::SetTooltip("drag to resize (kept between runs); double-click: the default size");
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax(), c((a.x + b.x) / 2, (a.y + b.y) / 2);
      const ImU32 col = ImGui::GetColorU32(hot ? ImGuiCol_SeparatorActive : ImGuiCol_Separator);
      for (int k = -2; k <= 2; ++k)
        ImGui::GetWindowDrawList()->AddCircleFilled(vertical ? ImVec2(c.x, c.y + k * 6.0f) : ImVec2(c.x + k * 6.0f, c.y), 1.5f, col);
    };
    if (left > 0) {
      area(viz::Area::Left, ImVec2(left, avail.y));
      ImGui::SameLine(0, 0);
      splitter("##split_left", ImVec2(split, avail.y), settings_.left, left, 1, true, Settings{}.left);
      ImGui::SameLine(0, 0);
    }
    ImGui::BeginGroup();
    area(viz::Area::Centre, ImVec2(mid, avail.y - (bottom > 0 ? bottom + split : 0)));
    if (bottom > 0) {
      splitter("##split_bottom", ImVec2(mid, split), settings_.bottom, bottom, -1, false, Settings{}.bottom);
      area(viz::Area::Bottom, ImVec2(mid, bottom));
    }
    ImGui::EndGroup();
    if (right > 0) {
      ImGui::SameLine(0, 0);
      splitter("##split_right", ImVec2(split, avail.y), settings_.right, right, -1, true, Settings{}.right);
      ImGui::SameLine(0, 0);
      area(viz::Area::Right, ImVec2(right, avail.y));
    }
  }
  if (raise_ == raising) raise_.clear();
  status_bar(status_h);
  // The keys panels take wherever the focus is (the annotation keys on the selected phrase).
  focused_ = focused_next_, focused_next_.clear();
  if (!ImGui::GetIO().WantTextInput && !dialog_.is_open() && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId))
    for (auto& p : panels_) p->keys(session_, *this);
  prompts();
  ImGui::End();
}

}  // namespace hdcg::app
