// annotate, agree: a model's proposals for raw sentences written as unreviewed
// examples (annotator/suggestions.h), and inter-annotator agreement
// (corpus/agreement.h). Printing only: the work is in the libraries.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <set>

#include "annotator/suggestions.h"
#include "app/cli_commands.h"
#include "core/raw_text.h"
#include "app/cli_util.h"
#include "corpus/agreement.h"
#include "corpus/formats.h"
#include "corpus/json.h"

namespace hdcg::cli {

namespace fs = std::filesystem;

namespace {

// The world to annotate over: a world file is referred to, an example's world is copied inline.
struct WorldSource {
  World world;
  std::string schema;      // the example's; "" for a world file
  std::string world_file;  // the hdcg-world JSON file to refer to; "" when the world goes inline
};

WorldSource load_world_source(const std::string& path) {
  WorldSource ws;
  std::string text = read_file(path);
  if (classify(path, text) == FileKind::World) {
    ws.world = read_world_any(path);
    if (text.find("\"hdcg-world\"") != std::string::npos)
      ws.world_file = path;  // not a bare H2SL <world>
  } else {
    Example ex = detect_format(path, text).read(path, text, SchemaLibrary::builtin());
    ws.world = ex.world;
    ws.schema = ex.schema;
  }
  return ws;
}

struct Annotation {
  const Model& model;
  Engine engine;
  const Pcfg& grammar;
  const WorldSource& world;
  const Schema& schema;
};

// Annotates one sentence and writes it to `path`: 0, or 1 after saying why it was not written.
// `where` prefixes the messages ("sentences.txt:3: ", or "").
int annotate_one(const Annotation& c, const std::string& sentence, const std::string& where,
                 const std::string& path, std::ostream& out, std::ostream& err) {
  std::vector<std::string> words = tokenize(sentence);
  Phrase tree;
  // The grammar's best trees, each grounded; the one the model grounds best (core/raw_text.h).
  Grounder grounder(c.model, c.schema, c.world.world);
  Workspace ws;
  RawGrounding rg = ground_raw_text(grounder, c.grammar, words, c.engine, EngineOptions{}, ws);
  if (rg.found) {
    if (!rg.parse.fallback.empty())
      err << "warning: " << where << "the grammar has no exact parse for \"" << sentence << "\": a tree by its backoff ("
          << rg.parse.fallback << "), to review\n";
    tree = std::move(rg.parse.tree);
  } else {
    tree = c.grammar.flat_tree(words);
    std::string why = Pcfg::length_problem(words.size());
    err << "warning: " << where << (why.empty() ? "the grammar has no parse for \"" + sentence + "\"" : why)
        << ": annotated over a flat VP of its words\n";
  }
  Suggestions sg = suggest(c.model, c.schema, c.world.world, tree, c.engine, EngineOptions{});
  Example ex;
  ex.id = file_stem(path);
  ex.schema = c.schema.name;
  ex.instruction = sentence;
  ex.world = c.world.world;
  if (!c.world.world_file.empty()) ex.world_ref = world_reference(c.world.world_file, path);  // "": inline
  ex.tree = annotate_with(c.schema, ex.world, tree, sg);
  if (auto problems = validate_example(ex, c.schema); has_errors(problems)) {
    err << "error: " << where << path << ": not written: the proposed annotation of \"" << sentence
        << "\" is not valid:\n";
    for (const auto& p : problems)
      if (!p.warning) err << "  " << p.message << "\n";
    return 1;
  }
  if (ex.tree.groundings.empty())
    err << "warning: " << where << "\"" << sentence
        << "\" grounds to nothing (Γ* is empty at the root); written for review\n";
  // What is written reads back: the readers' checks (text, sizes, depth) are the last word.
  std::string bytes = example_to(ex, "json");
  try {
    detect_format(path, bytes).read(path, bytes, SchemaLibrary::builtin());
  } catch (const InputError& e) {
    err << "error: " << where << path << ": not written: it would not read back (line " << e.line << ": " << e.message << ")\n";
    return 1;
  }
  write_file_atomic(path, bytes);
  out << "wrote " << path << ": Γ* =";
  for (const auto& g : ex.tree.groundings) out << " " << g.str();
  if (ex.tree.groundings.empty()) out << " (nothing)";
  out << " (" << ex.tree.phrase_count() << " phrase(s) proposed by " << to_string(c.engine)
      << ", not reviewed)\n";
  return 0;
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

int annotate(const AnnotateArgs& a, std::ostream& out, std::ostream& err) {
  if (a.sentence.empty() == a.from.empty()) {
    err << (a.sentence.empty() ? "error: give a sentence (--out FILE.json) or --from FILE.txt (--out DIR); the sentence is empty\n"
                               : "error: give one sentence (--out FILE.json) or --from FILE.txt (--out DIR), not both\n");
    return kBadInput;
  }
  if (std::string why = text_problem("the sentence", a.sentence); !why.empty()) {
    err << "error: " << why << "\n";
    return kBadInput;
  }
  if (!a.sentence.empty() && tokenize(a.sentence).empty()) {
    err << "error: the sentence has no words\n";
    return kBadInput;
  }
  if (!a.sentence.empty() && fs::is_directory(a.out)) {
    err << "error: --out " << a.out
        << " is a folder: one sentence is written to a file (--from FILE writes into a folder)\n";
    return kBadInput;
  }
  Model m;
  Engine engine;
  if (int code = load_model(a.model, a.engine, m, engine, err)) return code;
  return reporting(
      err,
      [&]() -> int {
        WorldSource ws = load_world_source(a.world);
        std::string schema_name = !ws.schema.empty()  ? ws.schema
                                  : !a.schema.empty() ? a.schema
                                                      : m.schema;
        const Schema& s = SchemaLibrary::builtin().get(schema_name);
        Pcfg g = load_grammar(a.grammar, {});
        Annotation c{m, engine, g, ws, s};
        std::vector<std::string> inputs = {a.model, a.world, ws.world_file, a.grammar, a.from};
        if (!a.sentence.empty()) {
          if (std::string why = overwrite_problem(a.out, inputs, a.force); !why.empty()) {
            err << "error: " << why << "\n";
            return kBadInput;
          }
          std::error_code exists;
          if (!a.force && fs::exists(a.out, exists)) {
            err << "error: refusing to write " << a.out << ": the file exists (give --force to replace it)\n";
            return kBadInput;
          }
          std::error_code ec;
          if (fs::path parent = fs::path(a.out).parent_path(); !parent.empty())
            fs::create_directories(parent, ec);
          return annotate_one(c, a.sentence, "", a.out, out, err);
        }

        std::string text = read_file(a.from);
        if (size_t at = utf8_error_offset(text); at != std::string::npos) {
          int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
          err << a.from << ":" << line << ": not valid UTF-8 at byte " << at
              << " of the file (a text file of sentences, one a line, is expected): nothing written\n";
          return kBadInput;
        }
        std::vector<std::pair<int, std::string>> lines;  // line number, sentence
        int n = 0;
        for (size_t start = 0; start <= text.size();) {
          size_t end = text.find('\n', start);
          if (end == std::string::npos) end = text.size();
          std::string line = trim(text.substr(start, end - start));
          ++n;
          if (!line.empty() && line[0] != '#') lines.push_back({n, line});
          start = end + 1;
        }
        if (lines.empty()) {
          err << "error: " << a.from
              << ": no sentences (one a line; blank lines and lines starting with # are skipped)\n";
          return 1;
        }
        std::error_code ec;
        fs::create_directories(a.out, ec);
        if (!fs::is_directory(a.out)) {
          err << "error: cannot create output folder '" << a.out << "'\n";
          return kUnwritable;
        }
        std::set<std::string> used;
        int written = 0, failed = 0;
        for (const auto& [line, sentence] : lines) {
          std::string where = a.from + ":" + std::to_string(line) + ": ";
          if (std::string why = text_problem("the sentence", sentence); !why.empty()) {
            err << "error: " << where << why << "\n";
            ++failed;
            continue;
          }
          std::vector<std::string> words = tokenize(sentence);
          if (words.empty()) {
            err << "error: " << where << "no words in \"" << sentence << "\"\n";
            ++failed;
            continue;
          }
          // Never over an existing file, nor a name given earlier in this run.
          std::string stem = file_slug(words), name = stem;
          if (stem.empty()) stem = name = "sentence";
          for (int k = 2; used.count(name) || fs::exists(fs::path(a.out) / (name + ".json")); ++k)
            name = stem + "_" + std::to_string(k);
          used.insert(name);
          std::string path = (fs::path(a.out) / (name + ".json")).string();
          try {
            if (annotate_one(c, sentence, where, path, out, err))
              ++failed;
            else
              ++written;
          } catch (const InputError& e) {
            err << where << e.what() << "\n";
            ++failed;
          } catch (const std::exception& e) {
            err << "error: " << where << e.what() << "\n";
            ++failed;
          }
        }
        out << "wrote " << written << " example(s) to " << a.out << " for review";
        if (failed) out << "; " << failed << " sentence(s) not written";
        out << "\n";
        return failed ? 1 : 0;
      },
      1);
}

namespace {

// "0.8986"; "n/a" for NaN.
std::string fmt(double x) {
  return std::isnan(x) ? "n/a" : json::format_number(std::round(x * 10000) / 10000);
}

json::Value number_or_null(double x) { return std::isnan(x) ? json::Value() : json::Value(x); }

json::Value table_json(const AgreementTable& t, int exact, int phrases) {
  json::Value v = json::Value::object();
  v.set("exact_match", phrases ? json::Value(static_cast<double>(exact) / phrases) : json::Value());
  v.set("exact_phrases", exact);
  v.set("kappa", number_or_null(t.kappa()));
  v.set("observed", number_or_null(t.observed()));
  v.set("expected", number_or_null(t.expected()));
  v.set("variables", static_cast<double>(t.total()));
  v.set("n11", static_cast<double>(t.n11));
  v.set("n10", static_cast<double>(t.n10));
  v.set("n01", static_cast<double>(t.n01));
  v.set("n00", static_cast<double>(t.n00));
  return v;
}

std::string table_line(const char* what, const AgreementTable& t, int exact, int phrases) {
  return std::string(what) + ": exact match " +
         fmt(phrases ? static_cast<double>(exact) / phrases : 0.0) + " (" + std::to_string(exact) +
         "/" + std::to_string(phrases) + " phrases), κ = " + fmt(t.kappa()) + " (" +
         std::to_string(t.total()) + " variables: n11 " + std::to_string(t.n11) + ", n10 " +
         std::to_string(t.n10) + ", n01 " + std::to_string(t.n01) + ", n00 " +
         std::to_string(t.n00) + ")";
}

// Loads one side; files that fail are reported. Returns false when some did.
bool load_side(const std::string& path, Corpus& c, std::ostream& err) {
  c = load_corpus({path});
  bool ok = true;
  for (const auto& i : c.issues) {
    err << to_string(i) << "\n";
    if (!i.skipped) ok = false;
  }
  return ok;
}

}  // namespace

int agree(const std::string& a, const std::string& b, bool as_json, std::ostream& out,
          std::ostream& err) {
  return reporting(
      err,
      [&]() -> int {
        Corpus ca, cb;
        bool ok_a = load_side(a, ca, err), ok_b = load_side(b, cb, err);
        if (!ok_a || !ok_b) {
          err << "error: some files could not be read; fix them or leave them out\n";
          return std::max(ok_a ? 0 : load_failure(ca), ok_b ? 0 : load_failure(cb));
        }
        for (const auto& [path, c] : {std::pair<const std::string&, const Corpus&>{a, ca}, {b, cb}})
          if (c.examples.empty()) {
            err << "error: " << path << ": no examples\n";
            return 1;
          }
        Agreement r = agreement(ca.examples, cb.examples);
        if (r.pairs.empty()) {
          err << "error: no example of " << a << " has a partner in " << b
              << " (the same instruction over the same world); " << r.unmatched_a.size() << " and "
              << r.unmatched_b.size() << " unmatched\n";
          return 1;
        }
        if (as_json) {
          json::Value v = json::Value::object();
          v.set("a", a);
          v.set("b", b);
          v.set("matched", static_cast<int>(r.pairs.size()));
          v.set("compared", r.compared);
          v.set("refused", r.refused);
          v.set("phrases", r.phrases);
          v.set("groundings", table_json(r.groundings, r.grounding_exact, r.phrases));
          v.set("rules", table_json(r.rules, r.rule_exact, r.phrases));
          v.set("bracket_f1", r.compared ? json::Value(r.mean_bracket_f1) : json::Value());
          json::Value pairs = json::Value::array();
          for (const auto& p : r.pairs) {
            json::Value pv = json::Value::object();
            pv.set("a", p.file_a);
            pv.set("b", p.file_b);
            pv.set("instruction", p.instruction);
            if (!p.refused.empty()) {
              pv.set("refused", p.refused);
            } else {
              pv.set("same_tree", p.same_tree);
              pv.set("bracket_f1", p.brackets.f1());
              pv.set("phrases", p.phrases);
              pv.set("groundings_exact", p.grounding_exact);
              pv.set("rules_exact", p.rule_exact);
              pv.set("groundings_kappa", number_or_null(p.groundings.kappa()));
              pv.set("rules_kappa", number_or_null(p.rules.kappa()));
            }
            pairs.push(pv);
          }
          v.set("pairs", pairs);
          for (const auto& [key, list] :
               {std::pair<const char*, const std::vector<UnmatchedExample>&>{"unmatched_a",
                                                                             r.unmatched_a},
                {"unmatched_b", r.unmatched_b}}) {
            json::Value u = json::Value::array();
            for (const auto& x : list) {
              json::Value xv = json::Value::object();
              xv.set("file", x.file);
              xv.set("instruction", x.instruction);
              u.push(xv);
            }
            v.set(key, u);
          }
          out << json::write_json(v);
        } else {
          for (const auto& p : r.pairs) {
            if (!p.refused.empty()) {
              out << "  refused      " << p.file_a << " vs " << p.file_b << ": " << p.refused
                  << "\n";
              continue;
            }
            if (!p.same_tree)
              out << "  trees differ " << p.file_a << " vs " << p.file_b << ": bracket F1 "
                  << fmt(p.brackets.f1()) << ", " << p.phrases << " of " << p.phrases_a << " | "
                  << p.phrases_b << " phrases compared (same label and words)\n";
            if (p.grounding_exact < p.phrases || p.rule_exact < p.phrases)
              out << "  disagree     " << p.file_a << " vs " << p.file_b << ": groundings equal in "
                  << p.grounding_exact << "/" << p.phrases << " phrases, rules in " << p.rule_exact
                  << "/" << p.phrases << "\n";
          }
          for (const auto& x : r.unmatched_a)
            out << "  unmatched in A " << x.file << " \"" << x.instruction << "\"\n";
          for (const auto& x : r.unmatched_b)
            out << "  unmatched in B " << x.file << " \"" << x.instruction << "\"\n";
          out << r.pairs.size() << " pair(s) matched: " << r.compared << " compared, " << r.refused
              << " refused; unmatched: " << r.unmatched_a.size() << " in A, "
              << r.unmatched_b.size() << " in B\n";
          if (r.compared) {
            out << "phrases compared: " << r.phrases << "\n";
            out << table_line("groundings", r.groundings, r.grounding_exact, r.phrases) << "\n";
            out << table_line("rules", r.rules, r.rule_exact, r.phrases) << "\n";
            out << "bracket F1: " << fmt(r.mean_bracket_f1) << " (mean over " << r.compared
                << " compared pair(s))\n";
          }
        }
        if (r.compared == 0) {
          err << "error: every matched pair was refused: nothing to compare\n";
          return 1;
        }
        return 0;
      },
      1);
}

}  // namespace hdcg::cli
