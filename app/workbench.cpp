#include "app/workbench.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "corpus/json.h"
#include "viz/tree_view.h"

namespace hdcg::app {

namespace fs = std::filesystem;

std::string Settings::path() {
  if (const char* d = std::getenv("HDCG_CONFIG_DIR")) return (fs::path(d) / "settings.json").string();
  fs::path base;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) base = x;
  else if (const char* h = std::getenv("HOME")) base = fs::path(h) / ".config";
  else base = ".";
  return (base / "hdcg-workbench" / "settings.json").string();
}

void Settings::load() {
  try {
    json::Value v = json::parse_json(read_file(path()));
    auto num = [&](const char* k, auto& dst) {
      if (const json::Value* x = v.get(k); x && x->is_number()) dst = static_cast<std::remove_reference_t<decltype(dst)>>(x->as_number());
    };
    num("width", width), num("height", height), num("left", left), num("right", right), num("tree", tree);
    num("font_scale", font_scale);
    auto flag = [&](const char* k, bool& dst) {
      if (const json::Value* x = v.get(k); x && x->is_bool()) dst = x->as_bool();
    };
    flag("show_corpus", show_corpus), flag("show_inspector", show_inspector), flag("show_tree", show_tree);
    if (const json::Value* r = v.get("recent"); r && r->is_array())
      for (const auto& x : r->items())
        if (x.is_string()) recent.push_back(x.as_string());
    if (const json::Value* c = v.get("last_corpus"); c && c->is_string()) last_corpus = c->as_string();
  } catch (...) {
    // No settings yet, or unreadable: the defaults stand.
  }
  font_scale = std::clamp(font_scale, 0.6f, 3.0f);
  width = std::clamp(width, 640, 8000), height = std::clamp(height, 400, 8000);
}

void Settings::save() const {
  json::Value v = json::Value::object();
  v.set("width", width), v.set("height", height), v.set("left", left), v.set("right", right), v.set("tree", tree);
  v.set("font_scale", font_scale);
  v.set("show_corpus", show_corpus), v.set("show_inspector", show_inspector), v.set("show_tree", show_tree);
  json::Value r = json::Value::array();
  for (const auto& x : recent) r.push(x);
  v.set("recent", r);
  v.set("last_corpus", last_corpus);
  try {
    fs::create_directories(fs::path(path()).parent_path());
    write_file_atomic(path(), json::write_json(v));
  } catch (...) {
  }
}

void Settings::add_recent(const std::string& p) {
  recent.erase(std::remove(recent.begin(), recent.end(), p), recent.end());
  recent.insert(recent.begin(), p);
  if (recent.size() > 10) recent.resize(10);
}

const std::vector<std::string>& Workbench::panels() {
  static const std::vector<std::string> p = {"corpus", "map", "inspector", "tree"};
  return p;
}

Workbench::Workbench(const std::string& open_path) {
  settings.load();
  doc.schema = SchemaLibrary::builtin().find("navigation");
  open(open_path);
}

void Workbench::open(const std::string& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    loader.start(p);
    browser.selected = -1;
    example_ = nullptr;
    shown_.reset();
    settings.last_corpus = p;
    settings.add_recent(p);
    status = "loading " + p;
    return;
  }
  std::string text;
  try {
    text = read_file(p);
  } catch (const std::exception& e) {
    status = e.what();
    return;
  }
  if (classify(p, text) == FileKind::Example && text.find("\"hdcg-world\"") == std::string::npos &&
      text.find("<world time") != 0) {
    try {
      Example ex = read_example(p);
      doc.world = ex.world;
      doc.path.clear();
      doc.history.clear();
      doc.saved_state = doc.history.state();
      doc.schema = SchemaLibrary::builtin().find(ex.schema);
      canvas.fit_pending = true;
      loader.start(fs::path(p).parent_path().string());
      want_example_ = ex.source_path;
      example_ = nullptr;
      browser.selected = -1;
      status = "opened example " + p;
      settings.add_recent(p);
      return;
    } catch (const std::exception&) {
      // Not an example after all: try it as a world below.
    }
  }
  std::string err = doc.load(p);
  if (!err.empty()) {
    status = err;
    return;
  }
  canvas.selection.clear();
  canvas.fit_pending = true;
  settings.add_recent(p);
  status = "opened world " + p;
}

void Workbench::guard(std::function<void()> action) {
  if (doc.dirty()) {
    pending_ = std::move(action);
    ask_unsaved_ = true;
  } else {
    action();
  }
}

bool Workbench::request_quit() {
  if (!doc.dirty()) {
    quit_ = true;
    return true;
  }
  guard([this] { quit_ = true; });
  return false;
}

void Workbench::show_example(int index) {
  shown_ = loader.entries();
  if (index < 0 || index >= static_cast<int>(shown_->size())) return;
  example_ = &(*shown_)[static_cast<size_t>(index)].example;
  doc.world = example_->world;
  doc.schema = SchemaLibrary::builtin().find(example_->schema);
  doc.path = example_->world_ref.empty() ? "" : (fs::path(example_->source_path).parent_path() / example_->world_ref).string();
  doc.history.clear();
  doc.saved_state = doc.history.state();
  canvas.selection.clear();
  canvas.highlight.clear();
  for (const auto& g : example_->tree.groundings)
    for (const auto& a : g.args)
      if (doc.world.find(a)) canvas.highlight.push_back(a);
  canvas.fit_pending = true;
  status = example_->source_path + "  (outlined: what the instruction grounds to)";
}

void Workbench::save(bool as) {
  if (as || doc.path.empty()) {
    std::snprintf(path_buf_, sizeof path_buf_, "%s", doc.path.empty() ? "world.json" : doc.path.c_str());
    ask_save_as_ = true;
    return;
  }
  std::string err = doc.save(doc.path);
  status = err.empty() ? "saved " + doc.path : err;
}

void Workbench::menu() {
  if (!ImGui::BeginMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open corpus folder...", "Ctrl+O")) {
      std::snprintf(path_buf_, sizeof path_buf_, "%s", settings.last_corpus.c_str());
      ask_path_ = true;
    }
    if (ImGui::MenuItem("Open world...")) {
      path_buf_[0] = 0;
      ask_path_ = true;
    }
    if (ImGui::MenuItem("Save world", "Ctrl+S")) save(false);
    if (ImGui::MenuItem("Save world as...")) save(true);
    if (ImGui::BeginMenu("Recent", !settings.recent.empty())) {
      for (const auto& r : settings.recent)
        if (ImGui::MenuItem(r.c_str())) {
          std::string path = r;
          guard([this, path] { open(path); });
        }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    std::string u = "Undo " + doc.history.undo_name(), r = "Redo " + doc.history.redo_name();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, doc.history.can_undo())) doc.undo();
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Y", false, doc.history.can_redo())) doc.redo();
    ImGui::Separator();
    if (ImGui::MenuItem("Delete selection", "Delete", false, !canvas.selection.empty())) {
      doc.execute(remove_entities(canvas.selection));
      canvas.selection.clear();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Corpus browser", nullptr, &settings.show_corpus);
    ImGui::MenuItem("Inspector", nullptr, &settings.show_inspector);
    ImGui::MenuItem("Parse tree", nullptr, &settings.show_tree);
    ImGui::Separator();
    if (ImGui::MenuItem("Fit map")) canvas.fit_pending = true;
    ImGui::SliderFloat("font size", &settings.font_scale, 0.6f, 3.0f, "%.1fx");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Scale all text (for high-DPI screens)");
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Keyboard shortcuts", "F1")) show_help_ = true;
    ImGui::EndMenu();
  }
  ImGui::EndMenuBar();
}

void Workbench::shortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  auto pressed = [](ImGuiKey k) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(k)); };
  auto key = [](char c) { return ImGui::IsKeyPressed(c); };  // GLFW letter keys are their upper-case ASCII
  if (io.KeyCtrl && key('Z') && !io.KeyShift) doc.undo(), status = "undo";
  if (io.KeyCtrl && (key('Y') || (io.KeyShift && key('Z')))) doc.redo(), status = "redo";
  if (io.KeyCtrl && key('S')) save(false);
  if (io.KeyCtrl && key('O')) std::snprintf(path_buf_, sizeof path_buf_, "%s", settings.last_corpus.c_str()), ask_path_ = true;
  if (io.KeyCtrl && key('Q')) request_quit();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)) && show_help_) show_help_ = false;
  if (pressed(ImGuiKey_Escape) && !canvas.selection.empty()) canvas.selection.clear();
  (void)pressed;
}

void Workbench::prompts() {
  if (ask_unsaved_) ImGui::OpenPopup("Unsaved changes"), ask_unsaved_ = false;
  if (ask_path_) ImGui::OpenPopup("Open"), ask_path_ = false;
  if (ask_save_as_) ImGui::OpenPopup("Save world as"), ask_save_as_ = false;
  if (show_help_) ImGui::OpenPopup("Keyboard shortcuts"), show_help_ = false;
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The world has unsaved changes%s.", doc.path.empty() ? "" : (" (" + doc.path + ")").c_str());
    if (ImGui::Button("Save")) {
      save(false);
      if (!doc.dirty() && pending_) pending_(), pending_ = nullptr;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) {
      doc.history.clear();
      doc.saved_state = doc.history.state();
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
  if (ImGui::BeginPopupModal("Open", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("A corpus folder, a world file (.json, .xml) or an example:");
    ImGui::SetNextItemWidth(520);
    bool go = ImGui::InputText("##path", path_buf_, sizeof path_buf_, ImGuiInputTextFlags_EnterReturnsTrue);
    for (const auto& r : settings.recent)
      if (ImGui::Selectable(r.c_str())) std::snprintf(path_buf_, sizeof path_buf_, "%s", r.c_str());
    if (ImGui::Button("Open") || go) {
      std::string p = path_buf_;
      guard([this, p] { open(p); });
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopupModal("Save world as", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("File (.json, or .xml for H2SL worlds of objects):");
    ImGui::SetNextItemWidth(520);
    bool go = ImGui::InputText("##save", path_buf_, sizeof path_buf_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("Save") || go) {
      std::string err = doc.save(path_buf_);
      status = err.empty() ? std::string("saved ") + path_buf_ : err;
      if (err.empty()) settings.add_recent(path_buf_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (ImGui::BeginPopupModal("Keyboard shortcuts", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    const char* rows[][2] = {{"Ctrl+O", "open a corpus folder, a world or an example"},
                             {"Ctrl+S", "save the world"},
                             {"Ctrl+Z", "undo"},
                             {"Ctrl+Y, Ctrl+Shift+Z", "redo"},
                             {"Delete", "delete the selection"},
                             {"Escape", "clear the selection, cancel a drag or a dialog"},
                             {"Shift+click", "add to the selection"},
                             {"Middle drag, Space+drag", "pan the map"},
                             {"Wheel", "zoom about the cursor"},
                             {"Ctrl+Q", "quit (asks first when there are unsaved changes)"}};
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
      for (auto& r : rows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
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

void Workbench::status_bar(float h) {
  ImGui::BeginChild("status", ImVec2(0, h), false);
  ImGui::Separator();
  std::string file = doc.path.empty() ? (doc.world.name.empty() ? "untitled world" : doc.world.name) : doc.path;
  ImGui::TextDisabled("%s%s", file.c_str(), doc.dirty() ? "  [unsaved changes]" : "");
  ImGui::SameLine();
  ImGui::TextUnformatted(("   " + (canvas.status.empty() ? status : canvas.status)).c_str());
  ImGui::EndChild();
}

void Workbench::panel(const std::string& name, ImVec2 size) {
  ImGui::BeginChild(name.c_str(), size, true);
  if (name == "corpus") {
    ImGui::TextUnformatted("Corpus");
    ImGui::SameLine();
    ImGui::TextDisabled("%s", loader.dir().c_str());
    if (browser.draw(loader, ImGui::GetContentRegionAvail())) guard([this] { show_example(browser.selected); });
  } else if (name == "map") {
    canvas.toolbar();
    canvas.draw(doc, ImGui::GetContentRegionAvail());
  } else if (name == "inspector") {
    ImGui::TextUnformatted("World");
    inspector.draw(doc, canvas);
  } else if (name == "tree") {
    if (example_) {
      ImGui::TextWrapped("\"%s\"", example_->instruction.c_str());
      if (ImGui::BeginTabBar("tree tabs")) {
        if (ImGui::BeginTabItem("Drawn")) {
          ImVec2 avail = ImGui::GetContentRegionAvail();
          viz::tree_drawing(example_->tree, ImVec2(avail.x, std::max(avail.y, 120.0f)));
          ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Outline")) {
          viz::tree_outline(example_->tree);
          ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
      }
    } else {
      ImGui::TextDisabled("Select an example to see its parse tree.");
    }
  }
  ImGui::EndChild();
}

void Workbench::draw(ImVec2 size, const std::string& only) {
  ImGui::GetIO().FontGlobalScale = settings.font_scale;
  // The first example is shown once the corpus has loaded.
  if (loader.done() && !example_ && browser.selected < 0 && loader.count() > 0 && !doc.dirty()) {
    int pick = 0;
    auto entries = loader.entries();
    for (size_t i = 0; i < entries->size(); ++i)
      if (!want_example_.empty() && fs::equivalent((*entries)[i].example.source_path, want_example_)) pick = static_cast<int>(i);
    want_example_.clear();
    browser.selected = pick;
    show_example(pick);
  }
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("HDCG Workbench", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_MenuBar |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  menu();
  shortcuts();
  const float status_h = ImGui::GetFrameHeightWithSpacing() + 4;
  ImVec2 avail = ImGui::GetContentRegionAvail();
  avail.y -= status_h;
  if (!only.empty()) {
    panel(only, avail);
  } else {
    const float split = 6;
    float left = settings.show_corpus ? std::clamp(settings.left, 150.0f, avail.x - 350) : 0;
    float right = settings.show_inspector ? std::clamp(settings.right, 150.0f, std::max(150.0f, avail.x - left - 200)) : 0;
    float tree = settings.show_tree ? std::clamp(settings.tree, 80.0f, std::max(80.0f, avail.y - 120)) : 0;
    if (settings.show_corpus) settings.left = left;
    if (settings.show_inspector) settings.right = right;
    if (settings.show_tree) settings.tree = tree;
    float mid = avail.x - left - right - (left > 0 ? split : 0) - (right > 0 ? split : 0);
    if (left > 0) {
      panel("corpus", ImVec2(left, avail.y));
      ImGui::SameLine(0, 0);
      ImGui::InvisibleButton("##split1", ImVec2(split, avail.y));
      if (ImGui::IsItemActive()) settings.left += ImGui::GetIO().MouseDelta.x;
      if (ImGui::IsItemHovered()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
      ImGui::SameLine(0, 0);
    }
    ImGui::BeginGroup();
    panel("map", ImVec2(mid, avail.y - (tree > 0 ? tree + split : 0)));
    if (tree > 0) {
      ImGui::InvisibleButton("##split3", ImVec2(mid, split));
      if (ImGui::IsItemActive()) settings.tree -= ImGui::GetIO().MouseDelta.y;
      if (ImGui::IsItemHovered()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeNS);
      panel("tree", ImVec2(mid, tree));
    }
    ImGui::EndGroup();
    if (right > 0) {
      ImGui::SameLine(0, 0);
      ImGui::InvisibleButton("##split2", ImVec2(split, avail.y));
      if (ImGui::IsItemActive()) settings.right -= ImGui::GetIO().MouseDelta.x;
      if (ImGui::IsItemHovered()) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
      ImGui::SameLine(0, 0);
      panel("inspector", ImVec2(right, avail.y));
    }
  }
  status_bar(status_h);
  prompts();
  ImGui::End();
}

}  // namespace hdcg::app
