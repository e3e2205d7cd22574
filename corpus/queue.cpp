#include "corpus/queue.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/language.h"
#include "core/numerics.h"
#include "corpus/formats.h"
#include "corpus/json.h"

namespace hdcg {

namespace fs = std::filesystem;

namespace {

const char* kStates[] = {"new", "suggested", "annotated", "reviewed", "skipped"};

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \r\n"), e = s.find_last_not_of(" \r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string absolute_from(const std::string& base, const std::string& p) {
  if (p.empty()) return p;
  fs::path x(p);
  if (x.is_relative()) x = fs::path(base.empty() ? "." : base) / x;
  std::error_code ec;
  fs::path a = fs::absolute(x, ec);
  return (ec ? x : a).lexically_normal().string();
}

std::string relative_to(const std::string& dir, const std::string& p) {
  if (p.empty()) return p;
  std::error_code ec;
  fs::path d = fs::absolute(dir.empty() ? "." : dir, ec).lexically_normal();
  fs::path r = fs::path(p).lexically_relative(d);
  return r.empty() ? p : r.string();
}

[[noreturn]] void refuse(const std::string& file, int line, const std::string& what) { throw InputError(file, line, what); }

// "" when `path` is a world (an hdcg world, H2SL XML, or an example whose world to use), else why not.
std::string world_problem(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return "does not exist";
  try {
    const FileKind k = classify(path, read_file(path));
    if (k == FileKind::World || k == FileKind::Example) return "";
  } catch (const std::exception& e) {
    return std::string("cannot be read: ") + e.what();
  }
  return "is not a world (an hdcg world file, H2SL XML, or an example whose world to use)";
}

const json::Value& member(const std::string& file, const json::Value& o, const char* key, json::Value::Type t,
                          const char* type_name) {
  const json::Value* v = o.get(key);
  if (!v) refuse(file, o.line(), std::string("missing \"") + key + "\"");
  if (v->type() != t) refuse(file, v->line(), std::string("\"") + key + "\" must be " + type_name + ", not " + v->type_name());
  return *v;
}

const json::Value* optional_member(const std::string& file, const json::Value& o, const char* key, json::Value::Type t,
                                   const char* type_name) {
  const json::Value* v = o.get(key);
  if (v && v->type() != t) refuse(file, v->line(), std::string("\"") + key + "\" must be " + type_name + ", not " + v->type_name());
  return v;
}

}  // namespace

const char* to_string(QueueState s) { return kStates[static_cast<int>(s)]; }

std::string sentence_key(const std::string& sentence) {
  std::string k;
  for (const auto& w : tokenize(sentence)) k += w + " ";
  return k;
}

std::optional<QueueState> parse_queue_state(const std::string& s) {
  for (int i = 0; i < 5; ++i)
    if (s == kStates[i]) return static_cast<QueueState>(i);
  return std::nullopt;
}

QueueEntry* Queue::find(int id) {
  for (auto& e : entries)
    if (e.id == id) return &e;
  return nullptr;
}
const QueueEntry* Queue::find(int id) const { return const_cast<Queue*>(this)->find(id); }

Queue queue_from_text(const std::string& file, const std::string& text, const std::string& base_dir,
                      const std::string& default_world, std::vector<std::string>* warnings) {
  Queue q;
  q.source = file;
  const std::string fallback = default_world.empty() ? "" : absolute_from("", default_world);
  if (std::string why = fallback.empty() ? "" : world_problem(fallback); !why.empty())
    refuse(file, 0, "the world " + default_world + " " + why);
  std::map<std::string, int> seen;  // world + words -> line
  std::set<std::string> worlds_checked;
  int n = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string raw = text.substr(start, end - start);
    start = end + 1;
    ++n;
    if (size_t at = utf8_error_offset(raw); at != std::string::npos)
      refuse(file, n, "not valid UTF-8 at byte " + std::to_string(at + 1) + " of the line (a text file of sentences, one a line)");
    std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    for (unsigned char c : line)
      if (c < 0x20 && c != '\t') refuse(file, n, "a control character (0x" + std::string(1, "0123456789abcdef"[c >> 4]) +
                                                    "0123456789abcdef"[c & 15] + ") in the line");
    std::string world = fallback, sentence = line;
    if (size_t tab = line.find('\t'); tab != std::string::npos) {
      if (line.find('\t', tab + 1) != std::string::npos)
        refuse(file, n, "more than one tab: a line is `sentence` or `world<TAB>sentence`");
      std::string w = trim(line.substr(0, tab));
      sentence = trim(line.substr(tab + 1));
      if (w.empty()) refuse(file, n, "no world before the tab");
      world = absolute_from(base_dir, w);
      if (!worlds_checked.count(world)) {
        if (std::string why = world_problem(world); !why.empty()) refuse(file, n, "the world " + w + " " + why + " (looked for " + world + ")");
        worlds_checked.insert(world);
      }
    }
    if (world.empty()) refuse(file, n, "no world for this sentence: give --world, or write the line as world<TAB>sentence");
    const size_t words = tokenize(sentence).size();
    if (words == 0) refuse(file, n, "no words in \"" + sentence + "\"");
    if (words > kMaxQueueWords)
      refuse(file, n, "the sentence has " + std::to_string(words) + " words; the limit is " + std::to_string(kMaxQueueWords) +
                          " (split it: one instruction a line)");
    auto [it, fresh] = seen.emplace(world + "\t" + sentence_key(sentence), n);
    if (!fresh) {
      if (warnings)
        warnings->push_back(location(file, n) + ": the same sentence as line " + std::to_string(it->second) +
                            " on the same world: queued once");
      continue;
    }
    if (q.entries.size() >= kMaxQueueEntries)
      refuse(file, n, "more than " + std::to_string(kMaxQueueEntries) + " sentences in one queue (split the file)");
    QueueEntry e;
    e.id = static_cast<int>(q.entries.size()) + 1;
    e.line = n;
    e.world = world;
    e.sentence = sentence;
    q.entries.push_back(std::move(e));
  }
  if (q.entries.empty()) refuse(file, 0, "no sentences (one a line; blank lines and lines starting with # are skipped)");
  return q;
}

std::string write_queue(const Queue& q, const std::string& file) {
  const std::string dir = fs::path(file).parent_path().string();
  json::Value root = json::Value::object();
  root.set("hdcg_queue", kQueueVersion);
  root.set("source", q.source);
  root.set("seed", static_cast<double>(q.seed));
  root.set("scored_with", q.scored_with);
  json::Value entries = json::Value::array();
  for (const auto& e : q.entries) {
    json::Value v = json::Value::object();
    v.set("id", e.id);
    v.set("line", e.line);
    v.set("state", to_string(e.state));
    v.set("world", relative_to(dir, e.world));
    v.set("sentence", e.sentence);
    if (!e.example.empty()) v.set("example", relative_to(dir, e.example));
    if (!e.skip_reason.empty()) v.set("skip_reason", e.skip_reason);
    if (e.score) {
      json::Value s = json::Value::object();
      auto r4 = [](double x) { return std::round(x * 1e6) / 1e6; };
      s.set("score", r4(e.score->score));
      s.set("parse_doubt", r4(e.score->parse_doubt));
      s.set("margin_doubt", r4(e.score->margin_doubt));
      s.set("disagreement", r4(e.score->disagreement));
      s.set("empty_root", r4(e.score->empty_root));
      s.set("answer", e.score->answer);
      if (!e.score->found) s.set("problem", e.score->problem);
      v.set("uncertainty", std::move(s));
    }
    entries.push(std::move(v));
  }
  root.set("entries", std::move(entries));
  return json::write_json(root);
}

Queue read_queue(const std::string& file, const std::string& text) {
  json::Value root;
  try {
    root = json::parse_json(text, 16);
  } catch (const json::ParseError& e) {
    refuse(file, e.line, e.what());
  }
  if (!root.is_object() || !root.get("hdcg_queue"))
    refuse(file, root.line(), "not an annotation queue (no \"hdcg_queue\": make one with hdcg queue new)");
  const json::Value& version = member(file, root, "hdcg_queue", json::Value::Type::Number, "a number");
  if (version.as_number() != kQueueVersion)
    refuse(file, version.line(), "queue version " + json::format_number(version.as_number()) + "; this program reads version " +
                                     std::to_string(kQueueVersion));
  const std::string dir = fs::path(file).parent_path().string();
  Queue q;
  if (auto* s = optional_member(file, root, "source", json::Value::Type::String, "a string")) q.source = s->as_string();
  if (auto* s = optional_member(file, root, "scored_with", json::Value::Type::String, "a string")) q.scored_with = s->as_string();
  if (auto* s = optional_member(file, root, "seed", json::Value::Type::Number, "a number")) {
    if (s->as_number() < 0 || s->as_number() > 9007199254740992.0 || s->as_number() != std::floor(s->as_number()))
      refuse(file, s->line(), "\"seed\" must be a whole number from 0 to 2^53");
    q.seed = static_cast<uint64_t>(s->as_number());
  }
  const json::Value& entries = member(file, root, "entries", json::Value::Type::Array, "an array");
  if (entries.size() > kMaxQueueEntries)
    refuse(file, entries.line(), "more than " + std::to_string(kMaxQueueEntries) + " entries");
  std::set<int> ids;
  for (const auto& v : entries.items()) {
    if (!v.is_object()) refuse(file, v.line(), std::string("an entry must be an object, not ") + v.type_name());
    QueueEntry e;
    const json::Value& id = member(file, v, "id", json::Value::Type::Number, "a number");
    if (id.as_number() < 1 || id.as_number() > 1e9 || id.as_number() != std::floor(id.as_number()))
      refuse(file, id.line(), "\"id\" must be a whole number from 1");
    e.id = static_cast<int>(id.as_number());
    if (!ids.insert(e.id).second) refuse(file, id.line(), "entry id " + std::to_string(e.id) + " is used twice");
    if (auto* l = optional_member(file, v, "line", json::Value::Type::Number, "a number"))
      e.line = l->as_number() >= 0 && l->as_number() < 1e9 ? static_cast<int>(l->as_number()) : 0;
    const json::Value& state = member(file, v, "state", json::Value::Type::String, "a string");
    auto st = parse_queue_state(state.as_string());
    if (!st) refuse(file, state.line(), "unknown state \"" + state.as_string() + "\" (new, suggested, annotated, reviewed or skipped)");
    e.state = *st;
    e.world = absolute_from(dir, member(file, v, "world", json::Value::Type::String, "a string").as_string());
    const json::Value& sentence = member(file, v, "sentence", json::Value::Type::String, "a string");
    e.sentence = sentence.as_string();
    const size_t words = tokenize(e.sentence).size();
    if (words == 0 || words > kMaxQueueWords)
      refuse(file, sentence.line(), "the sentence has " + std::to_string(words) + " words (1 to " + std::to_string(kMaxQueueWords) + ")");
    if (e.world.empty()) refuse(file, v.line(), "entry " + std::to_string(e.id) + " has no world");
    if (auto* x = optional_member(file, v, "example", json::Value::Type::String, "a string")) e.example = absolute_from(dir, x->as_string());
    if (is_done(e.state) && e.example.empty())
      refuse(file, state.line(), "entry " + std::to_string(e.id) + " is " + to_string(e.state) + " but names no example file");
    if (auto* x = optional_member(file, v, "skip_reason", json::Value::Type::String, "a string")) e.skip_reason = x->as_string();
    if (auto* u = optional_member(file, v, "uncertainty", json::Value::Type::Object, "an object")) {
      Uncertainty s;
      auto num = [&](const char* key) {
        const json::Value& x = member(file, *u, key, json::Value::Type::Number, "a number");
        if (x.as_number() < 0 || x.as_number() > 1) refuse(file, x.line(), std::string("\"") + key + "\" must be from 0 to 1");
        return x.as_number();
      };
      s.score = num("score"), s.parse_doubt = num("parse_doubt"), s.margin_doubt = num("margin_doubt");
      s.disagreement = num("disagreement"), s.empty_root = num("empty_root");
      if (auto* a = optional_member(file, *u, "answer", json::Value::Type::String, "a string")) s.answer = a->as_string();
      auto* p = optional_member(file, *u, "problem", json::Value::Type::String, "a string");
      s.found = !p;
      if (p) s.problem = p->as_string();
      e.score = s;
    }
    q.entries.push_back(std::move(e));
  }
  return q;
}

const char* to_string(QueueOrder o) {
  return o == QueueOrder::Score ? "score" : o == QueueOrder::Arrival ? "arrival" : "random";
}

std::vector<int> queue_order(const Queue& q, QueueOrder o) {
  std::vector<int> idx(q.entries.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  auto arrival = [&](int a, int b) { return q.entries[static_cast<size_t>(a)].id < q.entries[static_cast<size_t>(b)].id; };
  std::stable_sort(idx.begin(), idx.end(), arrival);
  if (o == QueueOrder::Arrival) return idx;
  Rng rng{q.seed};
  for (size_t i = idx.size(); i > 1; --i) std::swap(idx[i - 1], idx[rng.next() % i]);
  if (o == QueueOrder::Random) return idx;
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {  // by score; ties keep the random order
    const auto& x = q.entries[static_cast<size_t>(a)].score;
    const auto& y = q.entries[static_cast<size_t>(b)].score;
    if (x.has_value() != y.has_value()) return x.has_value();
    return x && y && x->score > y->score;
  });
  return idx;
}

int next_pending(const Queue& q, QueueOrder o, int skip_id) {
  for (int i : queue_order(q, o)) {
    const QueueEntry& e = q.entries[static_cast<size_t>(i)];
    if (is_pending(e.state) && e.id != skip_id) return i;
  }
  return -1;
}

QueueProgress queue_progress(const Queue& q) {
  QueueProgress p;
  p.total = static_cast<int>(q.entries.size());
  for (const auto& e : q.entries) {
    switch (e.state) {
      case QueueState::New: ++p.fresh; break;
      case QueueState::Suggested: ++p.suggested; break;
      case QueueState::Annotated: ++p.annotated; break;
      case QueueState::Reviewed: ++p.reviewed; break;
      case QueueState::Skipped: ++p.skipped; break;
    }
    if (e.score) ++p.scored;
  }
  return p;
}

std::string progress_text(const QueueProgress& p) {
  std::string s = std::to_string(p.done()) + " of " + std::to_string(p.total) + " annotated";
  if (p.reviewed) s += " (" + std::to_string(p.reviewed) + " reviewed)";
  if (p.skipped) s += ", " + std::to_string(p.skipped) + " skipped";
  return s;
}

}  // namespace hdcg
