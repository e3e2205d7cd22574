#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "app/workbench.h"
#include "core/train_options.h"
#include "corpus/json.h"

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
    num("width", width), num("height", height), num("left", left), num("right", right), num("bottom", bottom);
    num("font_scale", font_scale);
    if (const json::Value* p = v.get("panels"); p && p->is_object())
      for (const auto& spec : viz::panel_table())
        if (const json::Value* x = p->get(spec.id); x && x->is_bool()) visible[spec.id] = x->as_bool();
    if (const json::Value* r = v.get("recent"); r && r->is_array())
      for (const auto& x : r->items())
        if (x.is_string()) recent.push_back(x.as_string());
    if (const json::Value* c = v.get("last_corpus"); c && c->is_string()) last_corpus = c->as_string();
    if (const json::Value* c = v.get("last_dir"); c && c->is_string()) last_dir = c->as_string();
    if (const json::Value* c = v.get("last_model"); c && c->is_string()) last_model = c->as_string();
    if (const json::Value* t = v.get("training"); t && t->is_object())
      for (const auto& spec : train_option_table())
        if (const json::Value* x = t->get(spec.name); x && x->is_number() && option_problem(spec, x->as_number()).empty())
          training[spec.name] = x->as_number();
    num("hold_out_every", hold_out_every);
  } catch (...) {
    // No settings yet, or unreadable: the defaults stand.
  }
  font_scale = std::clamp(font_scale, 0.6f, 3.0f);
  width = std::clamp(width, 640, 8000), height = std::clamp(height, 400, 8000);
  hold_out_every = std::clamp(hold_out_every, 0, 1000);
  left = std::clamp(left, 120.0f, 4000.0f), right = std::clamp(right, 120.0f, 4000.0f), bottom = std::clamp(bottom, 60.0f, 4000.0f);
}

void Settings::save() const {
  json::Value v = json::Value::object();
  v.set("width", width), v.set("height", height), v.set("left", left), v.set("right", right), v.set("bottom", bottom);
  v.set("font_scale", font_scale);
  json::Value p = json::Value::object();
  for (const auto& spec : viz::panel_table()) p.set(spec.id, shown(spec));
  v.set("panels", p);
  json::Value r = json::Value::array();
  for (const auto& x : recent) r.push(x);
  v.set("recent", r);
  v.set("last_corpus", last_corpus);
  v.set("last_dir", last_dir);
  v.set("last_model", last_model);
  json::Value t = json::Value::object();
  for (const auto& [k, x] : training) t.set(k, x);
  v.set("training", t);
  v.set("hold_out_every", hold_out_every);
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

bool Settings::shown(const viz::PanelSpec& p) const {
  auto it = visible.find(p.id);
  return it == visible.end() ? p.visible : it->second;
}

}  // namespace hdcg::app
