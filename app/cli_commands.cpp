#include "app/cli_commands.h"
#include "app/cli_util.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <ostream>

#include "core/symbols.h"
#include "corpus/formats.h"
#include "corpus/queue.h"
#include "corpus/json.h"
#include "corpus/rules_compare.h"

namespace hdcg::cli {

namespace fs = std::filesystem;

int validate(const std::vector<std::string>& paths, std::ostream& out, std::ostream& err) {
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  int files = 0, problems = 0, skipped = 0, grammars = 0, warnings = 0;
  bool unreadable = false;
  for (const auto& f : expand_paths(paths)) {
    ++files;
    try {
      std::string text = read_file(f);
      switch (classify(f, text)) {
        case FileKind::Example: {
          Example ex = detect_format(f, text).read(f, text, lib);
          const Schema* s = lib.find(ex.schema);
          if (!s) {
            out << f << ":1: unknown schema '" << ex.schema << "'\n";
            ++problems;
            break;
          }
          // A problem of a referenced world file is reported at that file's line.
          std::string world_file = ex.world_ref.empty() ? "" : (fs::path(f).parent_path() / ex.world_ref).lexically_normal().string();
          for (const auto& p : validate_example(ex, *s)) {
            const char* tag = p.warning ? "warning: " : "";
            if (p.in_world && !world_file.empty())
              out << location(world_file, p.line) << ": " << tag << p.message << " (the world of " << f << ")\n";
            else
              out << location(f, p.line) << ": " << tag << p.message << "\n";
            ++(p.warning ? warnings : problems);
          }
          break;
        }
        case FileKind::World:
          for (const auto& p : validate_world(read_world_any(f))) {
            out << location(f, p.line) << ": " << p.message << "\n";
            ++problems;
          }
          break;
        case FileKind::Schema: read_schema(f); break;
        case FileKind::Queue:  // an annotation queue: read whole (its problems are InputErrors with the line)
          read_queue(f, text);
          break;
        case FileKind::Grammar:  // H2SL grammar files are not corpus data
          out << f << ": note: an H2SL grammar file, not corpus data: not validated\n";
          --files;
          ++grammars;
          break;
        case FileKind::Unknown:
          out << f << ":1: not a corpus file (expected an hdcg JSON file or H2SL XML)\n";
          ++problems;
          break;
      }
    } catch (const UnsupportedError& e) {
      out << location(e.file, e.line) << ": note: " << e.message << "\n";
      ++skipped;
    } catch (const InputError& e) {
      out << e.what() << "\n";
      ++problems;
    } catch (const IoError& e) {
      out << e.what() << "\n";
      unreadable = true;
    }
  }
  err << files << " file(s), " << problems << " problem(s)";
  if (warnings) err << ", " << warnings << " warning(s) (the data's own doubtful points: they load as they are)";
  if (skipped) err << ", " << skipped << " skipped (unsupported constructs)";
  if (grammars) err << ", " << grammars << " grammar file(s) not validated";
  err << "\n";
  if (unreadable) return kUnreadable;
  // Nothing checked at all is not a clean result.
  if (files - skipped <= 0) {
    err << "error: nothing was validated (" << (files + grammars == 0 ? "no corpus files under the paths given" : "every file was skipped or is not corpus data")
        << ")\n";
    return kBadInput;
  }
  return problems ? 1 : 0;
}

int convert(const std::vector<std::string>& paths, const std::string& to, const std::string& out_dir,
            std::ostream& out, std::ostream& err, bool force) {
  const Format* f = find_format(to);
  if (!f) {
    err << "error: unknown format '" << to << "' (known: json, h2sl, h2sl-master)\n";
    return kBadInput;
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir)) {
    err << "error: cannot create output folder '" << out_dir << "'\n";
    return kUnwritable;
  }
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  Corpus c = load_corpus(paths, lib);
  int failed = 0;
  for (const auto& i : c.issues) {
    err << to_string(i) << "\n";
    if (!i.skipped) ++failed;
  }
  int written = 0, renamed = 0;
  bool unwritable = false;
  std::set<std::string> taken;  // names written by this run: two sources of one name never overwrite each other
  std::vector<std::string> inputs = expand_paths(paths);
  for (const auto& ex : c.examples)
    for (auto& in : example_inputs(ex)) inputs.push_back(in);
  for (auto& ex : c.examples) {
    try {
      ex.world_ref.clear();  // converted examples carry their world inline
      std::string bytes = f->write(ex, lib);
      std::string name = ex.id;
      if (taken.count(name)) {
        // Disambiguate by the source's folder, then by a number.
        std::string folder = fs::path(ex.source_path).parent_path().filename().string();
        name = (folder.empty() ? std::string("example") : folder) + "_" + ex.id;
        for (int k = 2; taken.count(name); ++k) name = folder + "_" + ex.id + "_" + std::to_string(k);
        err << ex.source_path << ": note: written as " << name << f->extension << " (another input of this run is named "
            << ex.id << f->extension << ")\n";
        ++renamed;
      }
      std::string target = (fs::path(out_dir) / (name + f->extension)).string();
      if (std::string why = overwrite_problem(target, inputs, force); !why.empty()) {
        err << "error: " << ex.source_path << ": not converted: " << why << "\n";
        ++failed;
        continue;
      }
      write_file_atomic(target, bytes);
      taken.insert(name);
      ++written;
    } catch (const InputError& e) {
      err << location(ex.source_path, e.line) << ": cannot convert: " << e.message << "\n";
      ++failed;
    } catch (const IoError& e) {
      err << "error: " << e.what() << "\n";
      ++failed;
      unwritable = true;
    }
  }
  out << "wrote " << written << " example(s) to " << out_dir << " as " << to;
  if (renamed) out << " (" << renamed << " renamed: their names were taken by other inputs)";
  if (!c.issues.empty()) out << "; " << c.issues.size() << " file(s) not converted";
  out << "\n";
  if (unwritable) return kUnwritable;
  if (failed) return c.issues.empty() ? kBadInput : load_failure(c);
  return 0;
}

int info(const std::vector<std::string>& paths, bool as_json, std::ostream& out, std::ostream& err) {
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  Corpus c = load_corpus(paths, lib);
  json::Value list = json::Value::array();
  long total_phrases = 0, total_words = 0;
  for (const auto& ex : c.examples) {
    const Schema* s = lib.find(ex.schema);
    json::Value e = json::Value::object();
    e.set("file", ex.source_path);
    e.set("format", ex.source_format);
    e.set("schema", ex.schema);
    e.set("instruction", ex.instruction);
    e.set("entities", static_cast<int>(ex.world.entities.size()));
    e.set("phrases", static_cast<int>(ex.tree.phrase_count()));
    e.set("words", static_cast<int>(ex.tree.word_count()));
    int annotated = 0;
    ex.tree.visit_postorder([&](const Phrase& p) { annotated += static_cast<int>(p.groundings.size()); });
    e.set("annotated_groundings", annotated);
    e.set("root_rules", static_cast<int>(ex.tree.rules.size()));
    std::optional<SymbolSpace> built;
    if (s) {
      try {
        built = SymbolSpace::build(with_open_values_of(*s, ex.tree), ex.world);
      } catch (const SpaceError& why) {
        c.issues.push_back({ex.source_path, ex.world.line, why.what(), false});
      }
    }
    if (built) {
      const SymbolSpace& sp = *built;
      e.set("constituents", sp.size());
      e.set("rules", sp.rules().size());
      json::Value per = json::Value::object();
      for (size_t k = 0; k < s->kinds.size(); ++k) per.set(s->kinds[k].name, sp.count_per_kind()[k]);
      e.set("constituents_per_kind", per);
      std::vector<int> root_rule_ids;
      for (const auto& r : ex.tree.rules) root_rule_ids.push_back(sp.rules().find(r));
      e.set("reduced_by_root_rules", static_cast<int>(sp.admitted(root_rule_ids).size()));
    }
    total_phrases += static_cast<long>(ex.tree.phrase_count());
    total_words += static_cast<long>(ex.tree.word_count());
    list.push(e);
  }
  int skipped = 0, failed = 0;
  json::Value issues = json::Value::array();
  for (const auto& i : c.issues) {
    (i.skipped ? skipped : failed)++;
    json::Value v = json::Value::object();
    v.set("file", i.file);
    v.set("line", i.line);
    v.set("message", i.message);
    v.set("skipped", i.skipped);
    issues.push(v);
  }
  if (as_json) {
    json::Value root = json::Value::object();
    root.set("loaded", static_cast<int>(c.examples.size()));
    root.set("skipped", skipped);
    root.set("failed", failed);
    root.set("phrases", static_cast<double>(total_phrases));
    root.set("words", static_cast<double>(total_words));
    root.set("examples", list);
    root.set("issues", issues);
    out << json::write_json(root);
  } else {
    for (const auto& e : list.items()) {
      out << e.get("file")->as_string() << ": \"" << e.get("instruction")->as_string() << "\"\n    "
          << e.get("phrases")->as_number() << " phrases, " << e.get("words")->as_number() << " words, "
          << e.get("entities")->as_number() << " entities";
      if (const auto* k = e.get("constituents"))
        out << ", " << k->as_number() << " constituents, " << e.get("rules")->as_number() << " rules; root rules admit "
            << e.get("reduced_by_root_rules")->as_number();
      out << "\n";
    }
    for (const auto& i : c.issues) err << to_string(i) << "\n";
    out << c.examples.size() << " example(s) loaded, " << skipped << " skipped, " << failed << " failed; " << total_phrases
        << " phrases, " << total_words << " words\n";
  }
  return failed ? load_failure(c) : 0;
}

int space(const std::string& world_path, const std::string& schema, const std::vector<std::string>& rules,
          bool list, std::ostream& out, std::ostream& err) {
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  return reporting(err, [&]() -> int {
    std::string text = read_file(world_path);
    World w;
    std::string schema_name = schema;
    if (classify(world_path, text) == FileKind::World) {
      w = world_from_json_text(world_path, text);
    } else {
      Example ex = detect_format(world_path, text).read(world_path, text, lib);
      w = ex.world;
      if (schema_name.empty()) schema_name = ex.schema;
    }
    if (schema_name.empty()) schema_name = "navigation";
    const Schema& s = lib.get(schema_name);
    SymbolSpace sp = SymbolSpace::build(s, w);
    out << "schema " << s.name << ", world " << (w.name.empty() ? world_path : w.name) << ": " << sp.size()
        << " constituents (";
    for (size_t k = 0; k < s.kinds.size(); ++k) out << (k ? ", " : "") << s.kinds[k].name << " " << sp.count_per_kind()[k];
    out << "), " << sp.rules().size() << " rules\n";
    std::vector<int> ids;
    if (!rules.empty()) {
      std::vector<int> rule_ids;
      for (const auto& r : rules) {
        Rule rule = parse_rule(r);
        int id = sp.rules().find(rule);
        if (id < 0) err << "warning: rule " << r << " is not in this world's rule space\n";
        rule_ids.push_back(id);
      }
      ids = sp.admitted(rule_ids);
      out << "rules {";
      for (size_t i = 0; i < rules.size(); ++i) out << (i ? ", " : "") << rules[i];
      out << "} admit " << ids.size() << " constituents\n";
    } else {
      for (int i = 0; i < sp.size(); ++i) ids.push_back(i);
    }
    if (list)
      for (int id : ids) out << "  γ" << id + 1 << "  " << sp[id].str() << "\n";
    if (list && rules.empty())
      for (int r = 0; r < sp.rules().size(); ++r) out << "  ρ" << r + 1 << "  " << sp.rules()[r].str() << "\n";
    return 0;
  });
}

int rules_compare(const std::vector<std::string>& dirs, bool root_union, bool show_differences, std::ostream& out,
                  std::ostream& err) {
  int code = 0;
  for (const auto& d : dirs) {
    if (!fs::is_directory(fs::path(d) / "rule_examples")) {
      err << d << ": no rule_examples/ folder\n";
      code = fs::is_directory(d) ? kBadInput : kUnreadable;
      continue;
    }
    RuleAgreement a = compare_rule_examples(d, DeriveOptions{root_union});
    for (const auto& e : a.errors) err << e << "\n";
    if (a.failed) code = kBadInput;
    if (a.phrases == 0) {
      out << d << ": no loadable example to compare (" << a.skipped << " skipped, " << a.failed << " corrupt)\n";
      code = kBadInput;  // nothing compared
      continue;
    }
    out << d << ": " << a.examples << " example(s) compared, " << a.skipped << " skipped, " << a.failed << " corrupt; " << a.agree << "/"
        << a.phrases << " phrases agree (" << json::format_number(std::round(a.rate() * 1000) / 10) << "%)\n";
    if (show_differences)
      for (const auto& s : a.differences) out << "  " << s << "\n";
  }
  return code;
}

}  // namespace hdcg::cli

#include "corpus/generator.h"

namespace hdcg::cli {

int generate(int regions, unsigned long long seed, int examples, int worlds, const std::string& prefix,
             const std::vector<std::string>& world_files, const std::string& out_dir, std::ostream& out,
             std::ostream& err) {
  return reporting(err, [&]() -> int {
    std::vector<World> given;
    for (const auto& f : world_files) {
      given.push_back(read_world(f));
      given.back().name = file_stem(f);
    }
    GeneratorOptions opt;
    opt.regions = regions;
    opt.seed = seed;
    opt.examples = examples;
    opt.worlds = worlds;
    opt.prefix = prefix;
    opt.given_worlds = given;
    if (!given.empty()) regions = 0;
    const Schema& nav = SchemaLibrary::builtin().get("navigation");
    GeneratedCorpus c = generate_corpus(opt, nav);
    write_generated(c, out_dir);
    out << "wrote " << c.examples.size() << " example(s) over " << c.worlds.size() << " world(s)";
    if (regions) out << " of " << regions << " regions (" << 10LL * regions << " constituents each)";
    out << " to " << out_dir << "\n";
    if (static_cast<int>(c.examples.size()) < examples)
      err << "note: " << examples - static_cast<int>(c.examples.size())
          << " example(s) could not be made unambiguous in these worlds and were left out\n";
    return 0;
  });
}

}  // namespace hdcg::cli
