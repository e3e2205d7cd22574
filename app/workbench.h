// workbench.h — the workbench shell: menu bar, panels with splitters, status
// bar, shortcuts, settings, and the unsaved-changes prompt. The window
// (workbench_main.cpp) and the offscreen screenshots draw through draw().
#pragma once

#include <imgui.h>

#include <functional>
#include <string>
#include <vector>

#include "annotator/world_document.h"
#include "viz/corpus_browser.h"
#include "viz/map_canvas.h"

namespace hdcg::app {

// Persisted between runs in $XDG_CONFIG_HOME/hdcg-workbench/settings.json
// (~/.config/... when unset; $HDCG_CONFIG_DIR overrides, for tests).
struct Settings {
  int width = 1400, height = 860;
  float left = 470, right = 330, tree = 270;  // splitter positions, pixels
  float font_scale = 1.0f;
  bool show_corpus = true, show_inspector = true, show_tree = true;
  std::vector<std::string> recent;            // most recent first, at most 10
  std::string last_corpus;
  static std::string path();
  void load();
  void save() const;  // atomic; errors ignored (settings are a convenience)
  void add_recent(const std::string& p);
};

class Workbench {
 public:
  explicit Workbench(const std::string& open_path);
  // Draws one frame filling `size`. `only` names a single panel ("map",
  // "corpus", "tree", "inspector") to fill the whole area, or "" for all.
  void draw(ImVec2 size, const std::string& only = "");
  // The window asks to close: true when it may (nothing unsaved), else a prompt opens.
  bool request_quit();
  bool quit_now() const { return quit_; }
  Settings settings;
  viz::CorpusLoader loader;
  WorldDocument doc;
  viz::MapCanvas canvas;
  viz::WorldInspector inspector;
  viz::CorpusBrowser browser;
  std::string status;

  void open(const std::string& path);  // a corpus folder, a world file or an example
  static const std::vector<std::string>& panels();

 private:
  void menu();
  void shortcuts();
  void prompts();
  void status_bar(float height);
  void panel(const std::string& name, ImVec2 size);
  void guard(std::function<void()> action);  // runs now, or after the unsaved-changes prompt
  void show_example(int index);
  void save(bool as);
  std::function<void()> pending_;
  bool ask_unsaved_ = false, ask_path_ = false, ask_save_as_ = false, show_help_ = false, quit_ = false;
  char path_buf_[512] = "";
  const Example* example_ = nullptr;  // the example shown (owned by the loader's entries)
  std::string want_example_;          // an example opened by path, shown once its folder has loaded
  std::shared_ptr<const std::vector<viz::CorpusLoader::Entry>> shown_;
};

}  // namespace hdcg::app
