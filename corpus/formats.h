// formats.h — every reader and writer of the project, behind one registry.
//
// [SECTION] Errors
// [SECTION] Schema library
// [SECTION] Format registry
// [SECTION] Files and corpora
//
// Contract
// - Domain types (core/) never parse files; everything that reads or writes
//   bytes is here. A format is a row of the registry: a name, how to recognise
//   it, and its reader and writer.
// - Bad input throws InputError naming file, line and what is wrong. A
//   construct the project does not model (H2SL containers) throws
//   UnsupportedError, which loaders report as "skipped", never silently.
// - Writers never leave a half-written file: write_file_atomic writes a
//   temporary file beside the target and renames it over the target.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/example.h"
#include "core/model.h"
#include "core/parser.h"
#include "core/schema.h"

namespace hdcg {

// [SECTION] Errors
// "file:line" (just "file" when the line is unknown, 0).
inline std::string location(const std::string& file, int line) { return line > 0 ? file + ":" + std::to_string(line) : file; }
struct InputError : std::runtime_error {
  std::string file;
  int line;
  std::string message;
  InputError(std::string f, int l, std::string m)
      : std::runtime_error(location(f, l) + ": " + m), file(std::move(f)), line(l), message(std::move(m)) {}
};
struct UnsupportedError : InputError {
  using InputError::InputError;
};
struct IoError : std::runtime_error {  // the file cannot be read or written at all
  using std::runtime_error::runtime_error;
};
struct ReadError : IoError {   // an input is missing, unreadable or not a regular file (the CLI exits 2)
  using IoError::IoError;
};
struct WriteError : IoError {  // an output cannot be written (the CLI exits 3)
  using IoError::IoError;
};

// [SECTION] Where the data is
// The bundled data (schemas, corpus, worlds) and the documentation are found at run time, never through a
// path compiled in, in this order: $HDCG_DATA_DIR (which the --data-dir flag of both binaries sets;
// $HDCG_ASSETS, its old name, still works); beside the executable, <prefix>/share/hdcg when installed
// (<prefix>/bin/hdcg); the source tree's assets/ when run from a build folder inside it (build*/bin/);
// else "assets", relative to the working directory.
std::string assets_dir();
std::string docs_dir();                                // <prefix>/share/doc/hdcg or <source>/docs; "" when neither
std::string shared_h2sl_corpus(const std::string& name);  // ../shared/h2sl-corpus/NAME beside the source tree; "" when absent

// [SECTION] Schema library
// Schemas by name, loaded from a folder of *.json (assets_dir()/schemas by default).
class SchemaLibrary {
 public:
  static std::string default_dir();                 // assets_dir()/schemas
  static const SchemaLibrary& builtin();            // default_dir(), loaded once
  void load_dir(const std::string& dir);            // throws InputError/IoError
  void add(Schema s);
  const Schema* find(const std::string& name) const;  // nullptr when absent
  const Schema& get(const std::string& name) const;   // throws std::runtime_error naming the known schemas
  const Schema& get(const Example& ex) const;         // the example's schema; throws InputError naming its file
  std::vector<std::string> names() const;

 private:
  std::vector<Schema> schemas_;
};

// [SECTION] Format registry
struct Format {
  std::string name;         // "json", "h2sl-adcg", "h2sl-master"
  std::string extension;    // ".json" | ".xml"
  std::string description;
  // True when the text is in this format (called on the whole file).
  std::function<bool(const std::string& text)> sniff;
  // Parses one example; `path` is for messages and relative world references.
  std::function<Example(const std::string& path, const std::string& text, const SchemaLibrary& lib)> read;
  // Serialises one example; throws InputError when the format cannot express it.
  std::function<std::string(const Example& ex, const SchemaLibrary& lib)> write;
};

const std::vector<Format>& formats();
const Format* find_format(const std::string& name);                                // nullptr when absent
const Format& detect_format(const std::string& path, const std::string& text);    // throws InputError

// [SECTION] Files and corpora
constexpr size_t kMaxFileBytes = 64u << 20;  // larger inputs are refused

std::string read_file(const std::string& path);                             // throws IoError / InputError (size, NUL)
void write_file_atomic(const std::string& path, const std::string& bytes);  // throws IoError
std::string file_stem(const std::string& path);                             // "a/b/example_0002.xml" -> "example_0002"

// What a file holds, from its content.
enum class FileKind { Example, World, Schema, Grammar, Queue, Unknown };  // Queue: an annotation queue (corpus/queue.h), not corpus data
FileKind classify(const std::string& path, const std::string& text);

Example read_example(const std::string& path, const SchemaLibrary& lib = SchemaLibrary::builtin());
World read_world(const std::string& path);
Schema read_schema(const std::string& path);
std::string example_to(const Example& ex, const std::string& format, const SchemaLibrary& lib = SchemaLibrary::builtin());

// Native JSON pieces, shared by the registry, the worlds and the models.
World world_from_json_text(const std::string& path, const std::string& text);
std::string world_to_json_text(const World& w);
Schema schema_from_json_text(const std::string& path, const std::string& text);
std::string schema_to_json_text(const Schema& s);

// Models: versioned JSON ("hdcg-model") with the schema, templates and options they were trained with.
std::string model_to_json_text(const Model& m);
Model model_from_json_text(const std::string& path, const std::string& text);
Model read_model(const std::string& path);                       // throws InputError / IoError
void write_model(const std::string& path, const Model& m);       // atomic

// Grammars: versioned JSON ("hdcg-grammar").
std::string grammar_to_json_text(const Pcfg& g);
Pcfg grammar_from_json_text(const std::string& path, const std::string& text);

// Worlds in H2SL XML: a bare <world> of objects (regions cannot be written).
std::string world_to_h2sl_xml(const World& w);                  // throws InputError for a world with regions
World read_world_any(const std::string& path);                  // world JSON, H2SL XML (<world> or an example), or an example's world

// Expands folders (recursively, sorted) into the example/world/schema files they hold; throws ReadError
// naming a folder that cannot be listed (subfolders without permission are skipped).
std::vector<std::string> expand_paths(const std::vector<std::string>& paths);

// How an example at `example_file` refers to `world_file`: the path relative to the example's folder
// when the world lies inside it, else "" (write the world inline: readers follow no reference out of it).
std::string world_reference(const std::string& world_file, const std::string& example_file);

struct LoadIssue {
  std::string file;
  int line = 0;
  std::string message;
  bool skipped = false;     // an unsupported construct, not an error
  bool unreadable = false;  // the file could not be read at all (missing, a folder, no permission)
};
std::string to_string(const LoadIssue& i);  // "file:line: message" ("note: " before a skip's message)
struct Corpus {
  std::vector<Example> examples;
  std::vector<LoadIssue> issues;
};
// Loads every example under `paths`; files that fail are listed in issues.
Corpus load_corpus(const std::vector<std::string>& paths, const SchemaLibrary& lib = SchemaLibrary::builtin());

}  // namespace hdcg
