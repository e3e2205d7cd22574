// workbench.h — the workbench shell: menu bar, the panels of viz/panel.h in
// four areas with splitters, the status bar, shortcuts, settings, the file
// dialog and the unsaved-changes prompt. The window (workbench_main.cpp),
// the offscreen screenshots and the headless tests draw through draw().
//
// [SECTION] Settings
// [SECTION] Workbench
//
// Contract
// - The shell owns no application state: the Session does (document,
//   selection, corpus, model, status log). The shell adds only what is about
//   the window: layout, prompts, the file dialog.
// - Panels come from viz::panel_table(); the View menu, the layout and the
//   settings iterate it.
// - Anything that would replace an unsaved document goes through guard().
#pragma once

#include <imgui.h>

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "annotator/autosave.h"
#include "annotator/session.h"
#include "viz/file_dialog.h"
#include "viz/panel.h"

namespace hdcg::app {

// [SECTION] Settings
// Persisted between runs in $XDG_CONFIG_HOME/hdcg-workbench/settings.json
// (~/.config/... when unset; $HDCG_CONFIG_DIR overrides, for tests).
struct Settings {
  int width = 1400, height = 860;
  float left = 430, right = 400, bottom = 330;  // splitter positions, pixels (at font scale 1)
  float font_scale = 1.0f;                      // text size; the font is rebuilt at this size (no blur)
  std::map<std::string, bool> visible;          // panel id -> shown; absent: the panel table's default
  std::vector<std::string> recent;              // most recent first, at most 10
  std::string last_corpus, last_dir;
  std::string last_model;                       // the model file last open (reopened at start when it fits the schema)
  std::map<std::string, double> training;       // train_option_table() name -> value (the Training panel's options)
  int hold_out_every = 0;                       // TrainingSelection::exclude_every
  static std::string path();
  void load();
  void save() const;  // atomic; errors ignored (settings are a convenience)
  void add_recent(const std::string& p);
  bool shown(const viz::PanelSpec& p) const;
};

// [SECTION] Workbench
class Workbench : public viz::PanelHost {
 public:
  // journal: keep a crash journal of the open document (Autosave) and offer to restore one a previous run
  // left; the window does, screenshots and most tests do not. The journal lives beside the settings
  // ($HDCG_CONFIG_DIR/journal.json when set, else Autosave::default_path()).
  explicit Workbench(const std::string& open_path, bool journal = false);
  ~Workbench();
  // Draws one frame filling `size`. `only` names a single panel (a panel id)
  // to fill the whole area, or "" for the full layout.
  void draw(ImVec2 size, const std::string& only = "");
  void save_settings();  // the session's model file and training options into settings(), then written
  bool request_quit();  // true when the window may close now; else a prompt asks (unsaved document, unsaved model, training)
  bool quit_now() const { return quit_; }
  void guard(std::function<void()> action) override;  // runs now, or after the unsaved-changes prompt
  std::string focused_panel() const override { return focused_; }
  void open_guide(const std::string& section) override;  // shows the guide panel, brings it forward, at that section
  bool animating() const;  // a job runs or a prompt is about to open: keep drawing frames (else the window waits for events)
  double wake_in() const;  // seconds until a frame is needed even without events (the journal is due); < 0: none
  void focus_lost();       // the window lost focus: the journal is written at the next frame
  static std::string journal_path();
  std::string window_title() const;  // "fig2_0001.json - HDCG Workbench", with a * when unsaved

  Session& session() { return session_; }
  Settings& settings() { return settings_; }
  const std::string& initial_error() const { return initial_error_; }  // why the path given at start did not open
  viz::Panel* panel(const std::string& id);
  template <class T> T* panel_as(const std::string& id) { return dynamic_cast<T*>(panel(id)); }
  viz::FileDialog& dialog() { return dialog_; }

  // Menu actions (also bound to shortcuts).
  void open_dialog();
  void save(bool as);          // Save (Ctrl+S): the example and its world file; as: Save example/world as
  void save_world_as();
  void new_world();
  void new_example();          // and its Parse tree tab comes forward, the instruction field taking the keys
  void next_in_queue();        // Ctrl+Enter: the queue's next sentence (after the unsaved-changes prompt)
  void raise(const std::string& panel_id) { raise_ = panel_id; }  // its tab comes to the front at the next frame

 private:
  void menu();
  void shortcuts();
  void prompts();
  void status_bar(float height);
  void area(viz::Area a, ImVec2 size);
  void draw_panel(size_t index);
  void do_save();
  void saved_or_failed(bool ok);  // runs the action waiting on the save (unsaved prompt), or drops it
  bool save_to(const std::string& path);  // the example (a draft when only its annotation has problems)
  // Whether saving now would write a world file other examples may share: asked on every save path that
  // writes the world (Save, Save example as, the unsaved prompt's Save, after a restore), and while the
  // corpus is still loading (its examples not yet counted) too.
  bool shared_world_question() const;
  void restore_prompt();
  void reopen_model();

  Session session_;
  Settings settings_;
  std::vector<std::unique_ptr<viz::Panel>> panels_;  // one per panel_table() row, same order
  viz::FileDialog dialog_;
  enum class DialogFor { None, Open, SaveWorldAs, SaveExampleAs, OpenQueue, NewQueue } dialog_for_ = DialogFor::None;
  std::function<void()> pending_;
  bool pending_after_save_ = false;  // pending_ runs once the save that the unsaved prompt started succeeds
  bool ask_unsaved_ = false, ask_shared_ = false, ask_quit_ = false, show_help_ = false, quit_ = false;
  std::string shared_save_to_;  // the Save-example-as path waiting on the shared-world question ("" for Save)
  std::unique_ptr<Autosave> autosave_;
  std::optional<Journal> restorable_;  // what a previous run journalled, offered at start
  bool ask_restore_ = false, flush_journal_ = false;
  std::string journal_error_;          // the last journal failure, logged once
  std::string initial_error_;
  std::string focused_, focused_next_;  // the panel with the keyboard focus (this frame's, found while drawing)
  std::string reopen_model_;            // the last model file, reopened once the corpus has loaded (the window)
  std::string raise_;                   // a panel whose tab comes to the front at the next frame (Ctrl+N: the Parse tree)
};

}  // namespace hdcg::app
