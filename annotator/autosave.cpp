#include "annotator/autosave.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "corpus/formats.h"
#include "corpus/json.h"

namespace hdcg {

namespace fs = std::filesystem;

namespace {
constexpr double kLastTime = 253402300800.0;  // 10000-01-01T00:00:00Z: strftime's %Y stays four digits
}

Autosave::Autosave(std::string journal_path, double delay) : path_(std::move(journal_path)), delay_(delay) {}

std::string Autosave::default_path() {
  const char* state = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  fs::path base = state && *state ? fs::path(state) : fs::path(home && *home ? home : ".") / ".local" / "state";
  return (base / "hdcg-workbench" / "journal.json").string();
}

std::string Autosave::write(const std::string& journal_path, const ExampleDocument& doc, const std::string& corpus_dir,
                            const std::string& queue_path, int queue_entry) {
  Example ex = doc.example();
  std::string world_ref = ex.world_ref;
  ex.world_ref.clear();  // the world inline: its unsaved edits are journalled too
  json::Value v = json::Value::object();
  v.set("format", "hdcg-journal");
  v.set("version", 1);
  v.set("path", doc.path());
  v.set("world_path", doc.world_path());
  v.set("world_ref", world_ref);
  v.set("corpus", corpus_dir);
  if (!queue_path.empty() && queue_entry > 0) {
    v.set("queue", queue_path);
    v.set("queue_entry", queue_entry);
  }
  v.set("schema", doc.schema() ? doc.schema()->name : ex.schema);
  v.set("written_at", static_cast<double>(std::chrono::duration_cast<std::chrono::seconds>(
                          std::chrono::system_clock::now().time_since_epoch()).count()));
  try {
    v.set("example", example_to(ex, "json"));
    std::error_code ec;
    fs::create_directories(fs::path(journal_path).parent_path(), ec);
    write_file_atomic(journal_path, json::write_json(v));
  } catch (const std::exception& e) {
    return std::string("autosave: ") + e.what();
  }
  return "";
}

std::string Autosave::tick(const ExampleDocument& doc, const std::string& corpus_dir, double now, bool flush) {
  if (doc.revision() != seen_revision_) {
    seen_revision_ = doc.revision();
    if (!doc.dirty()) {  // saved, opened, or undone back to the file: nothing to restore
      pending_ = false;
      if (on_disk_) discard();
      return "";
    }
    if (!pending_) changed_at_ = now;  // the oldest change not yet journalled sets the deadline
    pending_ = true;
  }
  if (!pending_ || (!flush && now < due())) return "";
  pending_ = false;
  std::string err = write(path_, doc, corpus_dir, queue_path_, queue_entry_);
  on_disk_ = err.empty();
  return err;
}

void Autosave::discard() {
  std::error_code ec;
  fs::remove(path_, ec);
  on_disk_ = false;
}

std::string journal_time(long t) {
  if (t <= 0 || t >= kLastTime) return "at an unknown time";
  std::time_t tt = static_cast<std::time_t>(t);
  std::tm tm{};
  if (!localtime_r(&tt, &tm)) return "at an unknown time";
  char when[64] = "";
  if (std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", &tm) == 0) return "at an unknown time";
  return when;
}

std::optional<Journal> Autosave::read(const std::string& journal_path, std::string* error) {
  std::error_code ec;
  if (!fs::exists(journal_path, ec)) return std::nullopt;
  try {
    std::string text = read_file(journal_path);
    json::Value v = json::parse_json(text);
    auto str = [&](const char* k) -> std::string {
      const json::Value* x = v.get(k);
      if (!x || !x->is_string()) throw InputError(journal_path, 1, std::string("the journal has no \"") + k + "\"");
      return x->as_string();
    };
    if (str("format") != "hdcg-journal") throw InputError(journal_path, 1, "not a workbench journal");
    Journal j;
    j.path = str("path"), j.world_path = str("world_path"), j.corpus_dir = str("corpus");
    std::string world_ref = str("world_ref");
    if (const json::Value* q = v.get("queue"); q && q->is_string()) {
      const json::Value* e = v.get("queue_entry");
      if (e && e->is_number() && e->as_number() >= 1 && e->as_number() <= 1e9)
        j.queue_path = q->as_string(), j.queue_entry = static_cast<int>(e->as_number());
    }
    // Any number is valid JSON (1e300, -1e17): only a time of years 1970-9999 is kept, else "unknown".
    if (const json::Value* t = v.get("written_at"); t && t->is_number()) {
      double s = t->as_number();
      if (std::isfinite(s) && s > 0 && s < kLastTime) j.written_at = static_cast<long>(s);
    }
    std::string ex_text = str("example");
    const Format* f = find_format("json");
    j.example = f->read(journal_path, ex_text, SchemaLibrary::builtin());
    j.example.world_ref = world_ref;
    j.example.source_path = j.path;
    return j;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return std::nullopt;
  }
}

}  // namespace hdcg
