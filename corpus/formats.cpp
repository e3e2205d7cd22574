#include "corpus/formats.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>

#include "corpus/native_json_detail.h"

namespace hdcg {

namespace fs = std::filesystem;

// ---- Schema library --------------------------------------------------------

std::string assets_dir() {
  for (const char* name : {"HDCG_DATA_DIR", "HDCG_ASSETS"})
    if (const char* env = std::getenv(name); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const fs::path& at : {exe.parent_path() / ".." / "share" / "hdcg", exe.parent_path() / ".." / ".." / "assets"})
      if (fs::is_directory(at / "schemas", ec)) return at.lexically_normal().string();
  return "assets";
}

std::string docs_dir() {
  const fs::path a = assets_dir();
  std::error_code ec;
  for (const fs::path& at : {a / ".." / "doc" / "hdcg", a / ".." / "docs"})
    if (fs::is_regular_file(at / "annotation-guide.md", ec)) return at.lexically_normal().string();
  return "";
}

std::string shared_h2sl_corpus(const std::string& name) {
  const fs::path p = fs::path(assets_dir()) / ".." / ".." / "shared" / "h2sl-corpus" / name;
  std::error_code ec;
  return fs::is_directory(p, ec) ? p.lexically_normal().string() : "";
}

std::string SchemaLibrary::default_dir() { return assets_dir() + "/schemas"; }

const SchemaLibrary& SchemaLibrary::builtin() {
  static SchemaLibrary lib;
  static std::once_flag once;
  std::call_once(once, [] { lib.load_dir(default_dir()); });
  return lib;
}

void SchemaLibrary::load_dir(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ReadError("schema folder '" + dir + "' does not exist (name the data folder with --data-dir or HDCG_DATA_DIR)");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) add(read_schema(f));
}

void SchemaLibrary::add(Schema s) {
  for (auto& old : schemas_)
    if (old.name == s.name) {
      old = std::move(s);
      return;
    }
  schemas_.push_back(std::move(s));
}

const Schema* SchemaLibrary::find(const std::string& name) const {
  for (const auto& s : schemas_)
    if (s.name == name) return &s;
  return nullptr;
}

const Schema& SchemaLibrary::get(const std::string& name) const {
  if (const Schema* s = find(name)) return *s;
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown schema '" + name + "' (known: " + known + ")");
}

const Schema& SchemaLibrary::get(const Example& ex) const {
  if (const Schema* s = find(ex.schema)) return *s;
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError(ex.source_path, 0, "unknown schema '" + ex.schema + "' (known: " + known + ")");
}

std::vector<std::string> SchemaLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& s : schemas_) out.push_back(s.name);
  return out;
}

// ---- Registry --------------------------------------------------------------

const std::vector<Format>& formats() {
  static const std::vector<Format> f = {
      {"json", ".json", "the project's versioned JSON (hdcg-example v1)",
       [](const std::string& t) { return t.find("\"hdcg-example\"") != std::string::npos; },
       detail::example_from_json, detail::example_to_json},
      {"h2sl", ".xml", "H2SL XML, adcg dialect (2016-2019): groundings reference objects by id",
       [](const std::string& t) { return detail::looks_like_h2sl(t) && !detail::looks_like_h2sl_master(t); },
       detail::example_from_h2sl,
       [](const Example& ex, const SchemaLibrary& lib) {
         return detail::example_to_h2sl(ex, lib, detail::H2slDialect::Adcg);
       }},
      {"h2sl-master", ".xml", "H2SL XML, master dialect (2014-2017, the paper's corpus): objects repeated in full",
       detail::looks_like_h2sl_master, detail::example_from_h2sl,
       [](const Example& ex, const SchemaLibrary& lib) {
         return detail::example_to_h2sl(ex, lib, detail::H2slDialect::Master);
       }},
  };
  return f;
}

const Format* find_format(const std::string& name) {
  for (const auto& f : formats())
    if (f.name == name) return &f;
  return nullptr;
}

const Format& detect_format(const std::string& path, const std::string& text) {
  for (const auto& f : formats())
    if (f.sniff(text)) return f;
  std::string ext = fs::path(path).extension().string();
  if (ext == ".json") return *find_format("json");
  if (ext == ".xml") return *find_format("h2sl");
  throw InputError(path, 1, "not an example in any known format (expected hdcg JSON or H2SL XML)");
}

// ---- Files -----------------------------------------------------------------

std::string to_string(const LoadIssue& i) { return location(i.file, i.line) + ": " + (i.skipped ? "note: " : "") + i.message; }

std::string world_reference(const std::string& world_file, const std::string& example_file) {
  fs::path rel = fs::absolute(world_file).lexically_normal().lexically_relative(fs::absolute(example_file).parent_path().lexically_normal());
  if (rel.empty() || rel.is_absolute()) return "";
  for (const auto& part : rel)
    if (part == "..") return "";
  return rel.generic_string();
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw ReadError(path + ": cannot open: " + (ec ? ec.message() : std::string("no such file")));
  if (fs::is_directory(st)) throw ReadError(path + ": is a folder, not a file");
  // FIFOs, devices and sockets could block or never end: only regular files are read.
  if (!fs::is_regular_file(st)) throw ReadError(path + ": not a regular file (a pipe, device or socket)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError(path + ": cannot open: " + std::strerror(errno));
  // Read to the end rather than trusting the size (procfs files report 0), at most the limit.
  std::string s;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    s.append(buf, static_cast<size_t>(in.gcount()));
    if (s.size() > kMaxFileBytes)
      throw InputError(path, 1, "file is larger than the " + std::to_string(kMaxFileBytes >> 20) + " MiB limit");
  }
  if (in.bad()) throw ReadError(path + ": read failed");
  if (s.empty()) throw InputError(path, 1, "empty file (0 bytes): expected an example, world or schema");
  auto nul = s.find('\0');
  if (nul != std::string::npos) {
    int line = 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(nul), '\n'));
    throw InputError(path, line, "binary data (NUL byte at offset " + std::to_string(nul) + "): not a text file");
  }
  return s;
}

void write_file_atomic(const std::string& path, const std::string& bytes) {
  fs::path target(path);
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::random_device rd;
  fs::path tmp = dir / ("." + target.filename().string() + ".tmp" + std::to_string(rd() % 1000000));
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw WriteError(path + ": cannot write: " + std::strerror(errno));
    bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    ok &= std::fflush(f) == 0;
    ok &= fsync(fileno(f)) == 0;
    ok &= std::fclose(f) == 0;
    if (!ok) {
      std::string why = std::strerror(errno);
      std::error_code ec;
      fs::remove(tmp, ec);
      throw WriteError(path + ": write failed: " + why);
    }
  }
  std::error_code ec;
  // Overwriting keeps the file's permissions.
  fs::file_status old = fs::status(target, ec);
  if (!ec && fs::is_regular_file(old)) fs::permissions(tmp, old.permissions(), ec);
  ec.clear();
  fs::rename(tmp, target, ec);
  if (ec) {
    std::string why = ec.message();  // before remove() reuses ec
    fs::remove(tmp, ec);
    throw WriteError(path + ": cannot replace: " + why);
  }
}

std::string file_stem(const std::string& path) { return fs::path(path).stem().string(); }

// An XML document whose top element is <world> (H2SL's world files, and worlds the workbench saves as .xml).
static bool bare_xml_world(const std::string& text) {
  size_t i = 0;
  for (;;) {
    i = text.find('<', i);
    if (i == std::string::npos) return false;
    if (text.compare(i, 2, "<?") == 0) i = text.find("?>", i);
    else if (text.compare(i, 4, "<!--") == 0) i = text.find("-->", i);
    else return text.compare(i, 6, "<world") == 0 && (i + 6 >= text.size() || !std::isalnum(static_cast<unsigned char>(text[i + 6])));
    if (i == std::string::npos) return false;
  }
}

FileKind classify(const std::string& path, const std::string& text) {
  if (text.find("\"hdcg-example\"") != std::string::npos) return FileKind::Example;
  if (text.find("\"hdcg-world\"") != std::string::npos) return FileKind::World;
  if (text.find("\"hdcg-schema\"") != std::string::npos) return FileKind::Schema;
  if (text.find("\"hdcg_queue\"") != std::string::npos) return FileKind::Queue;
  if (text.find("<grammar>") != std::string::npos && text.find("<instruction") == std::string::npos)
    return FileKind::Grammar;
  if (detail::looks_like_h2sl(text)) return FileKind::Example;
  if (bare_xml_world(text)) return FileKind::World;
  std::string ext = fs::path(path).extension().string();
  if (ext == ".json" || ext == ".xml") return FileKind::Example;  // let the reader explain what is wrong
  return FileKind::Unknown;
}

Example read_example(const std::string& path, const SchemaLibrary& lib) {
  std::string text = read_file(path);
  const Format& f = detect_format(path, text);
  return f.read(path, text, lib);
}

World read_world(const std::string& path) { return world_from_json_text(path, read_file(path)); }

std::string world_to_h2sl_xml(const World& w) { return detail::world_xml(w); }

World read_world_any(const std::string& path) {
  std::string text = read_file(path);
  World w;
  if (classify(path, text) == FileKind::World && !bare_xml_world(text)) w = world_from_json_text(path, text);
  else if (fs::path(path).extension() == ".xml" || detail::looks_like_h2sl(text) || text.find("<world") != std::string::npos)
    w = detail::world_from_h2sl_xml(path, text);
  else
    w = read_example(path).world;
  if (w.name.empty()) w.name = file_stem(path);
  return w;
}

Schema read_schema(const std::string& path) { return schema_from_json_text(path, read_file(path)); }

std::string example_to(const Example& ex, const std::string& format, const SchemaLibrary& lib) {
  const Format* f = find_format(format);
  if (!f) throw std::runtime_error("unknown format '" + format + "' (known: json, h2sl, h2sl-master)");
  if (ex.tree.depth() > static_cast<size_t>(kMaxTreeDepth))
    throw InputError(ex.source_path, ex.tree.line,
                     "the parse tree is " + std::to_string(ex.tree.depth()) + " phrases deep; no reader takes more than " +
                         std::to_string(kMaxTreeDepth) + ", so it is not written");
  return f->write(ex, lib);
}

std::vector<std::string> expand_paths(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      // A folder given that cannot be listed is an input that cannot be read (exit 2), not an empty corpus.
      fs::directory_iterator probe(p, ec);
      if (ec) throw ReadError(p + ": the folder cannot be listed (" + ec.message() + ")");
      std::vector<std::string> found;
      for (auto it = fs::recursive_directory_iterator(p, fs::directory_options::skip_permission_denied, ec);
           it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (ec) throw ReadError(p + ": the folder cannot be listed to the end (" + ec.message() + ")");
        if (!it->is_regular_file()) continue;
        auto ext = it->path().extension().string();
        auto name = it->path().filename().string();
        if ((ext == ".json" || ext == ".xml") && name[0] != '.') found.push_back(it->path().string());
      }
      std::sort(found.begin(), found.end());
      out.insert(out.end(), found.begin(), found.end());
    } else {
      out.push_back(p);
    }
  }
  return out;
}

Corpus load_corpus(const std::vector<std::string>& paths, const SchemaLibrary& lib) {
  Corpus c;
  for (const auto& f : expand_paths(paths)) {
    try {
      std::string text = read_file(f);
      FileKind k = classify(f, text);
      if (k != FileKind::Example) continue;
      // H2SL keeps rule annotations in rule_example_*.xml beside the examples: not examples themselves.
      if (fs::path(f).filename().string().rfind("rule_example", 0) == 0) continue;
      c.examples.push_back(detect_format(f, text).read(f, text, lib));
    } catch (const UnsupportedError& e) {
      c.issues.push_back({e.file, e.line, e.message, true});
    } catch (const InputError& e) {
      c.issues.push_back({e.file, e.line, e.message, false});
    } catch (const IoError& e) {
      std::string m = e.what();
      if (m.rfind(f + ": ", 0) == 0) m.erase(0, f.size() + 2);  // to_string() names the file
      c.issues.push_back({f, 0, m, false, true});
    }
  }
  return c;
}

}  // namespace hdcg
