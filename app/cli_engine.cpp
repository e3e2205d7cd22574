// train, infer, eval: thin wrappers over core/train.h and core/engine.h.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <map>
#include <set>
#include <sstream>

#include "app/cli_commands.h"
#include "app/cli_util.h"
#include "core/train_options.h"
#include "core/engine.h"
#include "core/wordnet.h"
#include "core/evaluation.h"
#include "core/raw_text.h"
#include "core/train.h"
#include "corpus/formats.h"
#include "corpus/json.h"
#include "core/factor_graph.h"
#include "corpus/graph_dot.h"
#include "corpus/kinds.h"

namespace hdcg::cli {

namespace {

std::vector<const Example*> select(const Corpus& c, int every, bool keep_multiples) {
  std::vector<const Example*> out;
  for (size_t i = 0; i < c.examples.size(); ++i) {
    bool multiple = every > 0 && (i + 1) % static_cast<size_t>(every) == 0;
    if (every <= 0 || multiple == keep_multiples) out.push_back(&c.examples[i]);
  }
  return out;
}

Corpus load_or_report(const std::vector<std::string>& paths, std::ostream& err, int& failed) {
  Corpus c = load_corpus(paths);
  failed = 0;
  for (const auto& i : c.issues) {
    err << to_string(i) << "\n";
    if (!i.skipped) ++failed;
  }
  return c;
}

}  // namespace

int train(const TrainArgs& a, std::ostream& out, std::ostream& err) {
  int failed = 0;
  Corpus c = load_or_report(a.corpus, err, failed);
  if (failed) {
    err << "error: " << failed << " file(s) could not be read; fix them or leave them out\n";
    return load_failure(c);
  }
  {
    std::vector<std::string> inputs = expand_paths(a.corpus);
    for (const auto& ex : c.examples)
      for (auto& in : example_inputs(ex)) inputs.push_back(in);
    std::string why = overwrite_problem(a.out, inputs, a.force);
    std::error_code ec;
    if (why.empty() && !a.force && std::filesystem::is_regular_file(a.out, ec)) {
      // An existing file is replaced only when it is a model (retraining), not an example or a world.
      std::string text;
      try {
        text = read_file(a.out);
      } catch (const std::exception&) {
      }
      if (text.find("\"hdcg-model\"") == std::string::npos)
        why = "refusing to write the model over " + a.out + ": it exists and is not a model (give --force to replace it)";
    }
    if (!why.empty()) {
      err << "error: " << why << "\n";
      return kBadInput;
    }
  }
  auto train_set = select(c, a.exclude_every, false);
  if (train_set.empty()) {
    err << "error: no examples to train on\n";
    return 1;
  }
  std::string schema = train_set[0]->schema;
  for (const Example* ex : train_set)
    if (ex->schema != schema) {
      err << "error: " << ex->source_path << " uses schema '" << ex->schema << "', the others '" << schema
          << "': train one schema at a time\n";
      return 1;
    }
  const Schema& s = SchemaLibrary::builtin().get(*train_set[0]);
  TrainOptions opt = a.options;
  opt.train_rules = a.engine != "dcg";
  if (std::string why = options_problem(opt); !why.empty()) {
    err << "error: " << why << "\n";
    return 1;
  }
  bool tty = isatty(STDERR_FILENO);
  ProgressFn progress = [&](const TrainProgress& p) {
    if (tty) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "\r[%s] iteration %4d  objective %14.6f  |g| %.3e   ", p.model, p.iteration,
                    p.objective, p.gradient_norm);
      err << buf << std::flush;
    }
    return true;
  };
  TrainReport sr, rr;
  Model m;
  try {
    m = train(train_set, s, opt, progress, &sr, &rr);
  } catch (const std::invalid_argument& e) {
    if (tty) err << "\n";
    err << "error: " << e.what() << "\n";
    return 1;
  }
  if (tty) err << "\n";
  for (auto [name, r] : {std::pair<const char*, TrainReport*>{"symbols", &sr}, {"rules", &rr}}) {
    if (name[0] == 'r' && !opt.train_rules) continue;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s model: %zu pairs (%zu distinct), %zu weights, %d iterations (%d evaluations), objective %.6f, %.3f s", name,
                  r->pairs, r->entries, r->weights, r->iterations, r->evaluations, r->objective, r->seconds);
    out << buf << "\n";
    if (!r->failure.empty()) err << "warning: " << name << " model: the optimiser stopped early: " << r->failure << "\n";
    if (r->at_cap)
      err << "warning: " << name << " model: stopped at --max-iter " << opt.max_iterations
          << " before converging; its figures depend on where it stopped (raise --max-iter)\n";
  }
  try {
    write_model(a.out, m);
  } catch (const IoError& e) {
    err << "error: " << e.what() << "\n";
    return dynamic_cast<const WriteError*>(&e) ? kUnwritable : kUnreadable;
  }
  out << "trained on " << train_set.size() << " example(s); model written to " << a.out << "\n";
  return 0;
}

static json::Value ints(const std::vector<int>& v) {
  json::Value a = json::Value::array();
  for (int x : v) a.push(x);
  return a;
}

// The trace, one object per event; items by name (constituents, or rules in the rule pass). Streamed:
// each event is built and written alone (a JSON tree of 2 M events held ~1.8 KB of memory each).
static json::Value trace_event_json(const TraceEvent& e, const Grounder& g) {
  auto item = [&](int pass, int id) { return pass == 1 ? g.space().rules()[id].str() : g.space()[id].str(); };
  auto names = [&](int pass, const std::vector<int>& ids) {
    json::Value a = json::Value::array();
    for (int id : ids) a.push(item(pass, id));
    return a;
  };
  {
    json::Value o = json::Value::object();
    if (const auto* x = std::get_if<TracePhrase>(&e)) o.set("type", "phrase"), o.set("pass", x->pass), o.set("phrase", x->phrase);
    else if (const auto* c = std::get_if<TraceContext>(&e))
      o.set("type", "context"), o.set("pass", c->pass), o.set("phrase", c->phrase), o.set("child_entries", ints(c->child_entries));
    else if (const auto* f = std::get_if<TraceFactor>(&e))
      o.set("type", "factor"), o.set("pass", f->pass), o.set("phrase", f->phrase), o.set("item", item(f->pass, f->item)), o.set("p_true", f->p_true);
    else if (const auto* b = std::get_if<TraceBeam>(&e)) {
      o.set("type", "beam"), o.set("pass", b->pass), o.set("phrase", b->phrase);
      json::Value es = json::Value::array();
      for (const auto& be : b->entries) {
        json::Value x2 = json::Value::object();
        x2.set("log_prob", be.log_prob);
        x2.set("on", names(b->pass, be.on));
        x2.set("child_entries", ints(be.child));
        es.push(x2);
      }
      o.set("entries", es);
      o.set("factor_evaluations", static_cast<double>(b->factor_evaluations));
    } else if (const auto* rs = std::get_if<TraceRuleSet>(&e)) {
      o.set("type", "rule_set"), o.set("rules", names(1, rs->rules)), o.set("log_p", rs->log_p), o.set("kept", rs->kept);
      if (rs->kept) o.set("pass", rs->pass), o.set("space", names(0, rs->space));
    } else if (const auto* so = std::get_if<TraceSolution>(&e)) {
      o.set("type", "solution"), o.set("log_prob", so->log_prob);
    }
    return o;
  }
}

// Writes `v` (an object) with a member "trace" whose events are written one by one.
static void write_with_trace(std::ostream& out, json::Value v, const Trace& t, const Grounder& g) {
  const std::string mark = "@@trace-events@@";
  json::Value tv = json::Value::object();
  tv.set("truncated", t.truncated);
  tv.set("factors_truncated", t.factors_truncated);  // only the factors past EngineOptions::trace_factor_limit left out
  if (t.truncated || t.factors_truncated) tv.set("message", t.message());
  tv.set("events", mark);
  v.set("trace", tv);
  std::string text = json::write_json(v);
  size_t at = text.find("\"" + mark + "\"");
  out << text.substr(0, at) << "[";
  bool first = true;
  for (const auto& e : t.events) {
    std::string one = json::write_json(trace_event_json(e, g));
    one.pop_back();  // its '\n'
    std::string indented;
    for (char c : one) indented += c == '\n' ? std::string("\n      ") : std::string(1, c);
    out << (first ? "\n      " : ",\n      ") << indented;
    first = false;
  }
  out << (first ? "]" : "\n    ]") << text.substr(at + mark.size() + 2);
}

static json::Value result_json(const InferenceResult& r, const Grounder& g, const Phrase& tree) {
  json::Value v = json::Value::object();
  v.set("engine", to_string(r.engine));
  json::Value gs = json::Value::array();
  for (const auto& c : r.groundings) gs.push(c.str());
  v.set("groundings", gs);
  v.set("log_prob", r.log_prob);
  v.set("space_size", r.space_size);
  v.set("factor_evaluations", static_cast<double>(r.factor_evaluations));
  v.set("cpu_seconds", r.cpu_seconds);
  json::Value ps = json::Value::array();
  std::vector<std::vector<int>> kids = postorder_children(tree);
  for (size_t j = 0; j < r.phrases.size(); ++j) {
    const PhraseResult& p = r.phrases[j];
    json::Value pv = json::Value::object();
    pv.set("label", p.label);
    pv.set("text", p.text);
    pv.set("depth", p.depth);
    if (j < kids.size()) pv.set("children", ints(kids[j]));  // indices into "phrases" (post-order, the root last)
    json::Value ch = json::Value::array();
    for (int id : p.chosen) ch.push(g.space()[id].str());
    pv.set("chosen", ch);
    if (r.engine == Engine::HDCG) {
      json::Value rs = json::Value::array();
      for (const auto& x : p.rules) rs.push(x.str());
      pv.set("rules", rs);
    }
    json::Value beam = json::Value::array();
    for (const auto& e : p.beam) {
      json::Value ev = json::Value::object();
      ev.set("prob", std::exp(e.log_prob));
      json::Value on = json::Value::array();
      for (int id : e.on) on.push(g.space()[id].str());
      ev.set("on", on);
      beam.push(ev);
    }
    pv.set("beam", beam);
    pv.set("factor_evaluations", static_cast<double>(p.factor_evaluations));
    pv.set("cpu_seconds", p.cpu_seconds);
    ps.push(pv);
  }
  v.set("phrases", ps);
  v.set("root", static_cast<int>(r.phrases.size()) - 1);
  if (r.engine == Engine::HDCG) {
    json::Value red = json::Value::array();
    for (const auto& x : r.reduced) {
      json::Value xv = json::Value::object();
      json::Value rs = json::Value::array();
      for (const auto& rule : x.rules) rs.push(rule.str());
      xv.set("rules", rs);
      xv.set("p_rules", std::exp(x.log_p_rules));
      xv.set("size", x.size);
      xv.set("factor_evaluations", static_cast<double>(x.factor_evaluations));
      red.push(xv);
    }
    v.set("reduced_spaces", red);
  }
  v.set("confidence", answer_confidence(r));
  if (r.empty_root_passed_over) v.set("empty_root_passed_over_p", std::exp(*r.empty_root_passed_over));
  json::Value ws = json::Value::array();
  for (const auto& w : r.warnings) ws.push(w);
  v.set("warnings", ws);
  return v;
}

int load_model(const std::string& path, const std::string& engine_name, Model& m, Engine& engine, std::ostream& err) {
  return reporting(err, [&]() -> int {
    engine = engine_from(engine_name);
    m = read_model(path);
    if (engine == Engine::HDCG && !m.has_rule_model()) {
      err << "error: " << path << ": this model has no rule model (trained with --engine dcg): HDCG needs one; use --engine dcg, "
          << "or retrain with --engine hdcg\n";
      return 1;
    }
    return 0;
  });
}

namespace {

// --explain's arguments checked before anything is inferred or printed: each constituent read and in the
// world's symbol space, the gold context with an example, the phrase within the tree when it is known
// (raw text's tree is known after parsing: explain_factors checks it there). "" when they are fine.
std::string explain_problem(const InferArgs& a, const Grounder& g, const Phrase* tree) {
  if (a.explain_context == "gold" && a.example.empty()) return "--explain-context gold needs --example (the annotation of the children)";
  for (const std::string& text : a.explain) {
    try {
      if (g.space().find(parse_constituent(text)) < 0)
        return "--explain '" + text + "': not a constituent of this world's symbol space (hdcg space lists them)";
    } catch (const std::invalid_argument& e) {
      return "--explain '" + text + "': " + e.what();
    }
  }
  if (tree && a.explain_phrase >= 0 && static_cast<size_t>(a.explain_phrase) >= tree->phrase_count())
    return "--explain-phrase " + std::to_string(a.explain_phrase) + ": the tree has " + std::to_string(tree->phrase_count()) +
           " phrases (0 to " + std::to_string(tree->phrase_count() - 1) + ", post-order)";
  return "";
}

// --explain: the symbol model's factor for each constituent asked, at one phrase, in the context of its
// children's sets (the engine's choice, or the annotation's), its terms largest first (Grounder::explain).
// The arguments passed explain_problem; only raw text's phrase index is checked here (its tree is new).
int explain_factors(const InferArgs& a, const Example& ex, const Grounder& g, const InferenceResult& r, std::ostream& out,
                    std::ostream& err) {
  std::vector<const Phrase*> post;
  ex.tree.visit_postorder([&](const Phrase& p) { post.push_back(&p); });
  const int n = static_cast<int>(post.size());
  const int phrase = a.explain_phrase < 0 ? n - 1 : a.explain_phrase;
  if (phrase >= n) {
    err << "error: --explain-phrase " << a.explain_phrase << ": the tree has " << n << " phrases (0 to " << n - 1 << ", post-order)\n";
    return kBadInput;
  }
  const bool gold = a.explain_context == "gold";  // with --example: explain_problem said so before inference
  std::vector<std::vector<int>> child_sets;
  std::string missing;
  for (const Phrase& c : post[static_cast<size_t>(phrase)]->children) {
    const int ci = static_cast<int>(std::find(post.begin(), post.end(), &c) - post.begin());
    std::vector<int> set;
    if (gold) {
      for (const auto& k : c.groundings)
        if (int id = g.space().find(k); id >= 0) set.push_back(id);
        else missing += (missing.empty() ? "" : ", ") + k.str();
      std::sort(set.begin(), set.end());
      set.erase(std::unique(set.begin(), set.end()), set.end());
    } else {
      set = r.phrases[static_cast<size_t>(ci)].chosen;
    }
    child_sets.push_back(std::move(set));
  }
  if (!missing.empty()) err << "warning: not in the symbol space, left out of the children's sets: " << missing << "\n";
  const auto& chosen = r.phrases[static_cast<size_t>(phrase)].chosen;
  out << "explain phrase " << phrase << " " << post[static_cast<size_t>(phrase)]->label << " \"" << post[static_cast<size_t>(phrase)]->text()
      << "\" (children's sets: " << (gold ? "the annotation's" : "the engine's") << ")\n";
  Workspace ws;
  for (const std::string& text : a.explain) {
    const Constituent c = parse_constituent(text);  // read and found in the space by explain_problem
    const int id = g.space().find(c);
    Grounder::Explanation x = g.explain(ex.tree, phrase, child_sets, id, false, ws);
    const bool expressed = std::binary_search(chosen.begin(), chosen.end(), id);
    char head[96];
    std::snprintf(head, sizeof head, ": p(true) = %.3f, logit %+.3f", x.p_true, x.logit);
    out << "  " << c.str() << head << (expressed ? "   (expressed in the answer)" : "") << "\n";
    // By grounding feature (what the constituent is, in this context), each the sum of its terms over the
    // phrase's language features: which facts about the constituent decided, and how much.
    std::vector<std::pair<std::string, std::pair<double, int>>> by_ground;
    for (const auto& t : x.terms) {
      auto it = std::find_if(by_ground.begin(), by_ground.end(), [&](const auto& b) { return b.first == t.grounding; });
      if (it == by_ground.end()) by_ground.push_back({t.grounding, {t.weight, 1}});
      else it->second.first += t.weight, ++it->second.second;
    }
    std::stable_sort(by_ground.begin(), by_ground.end(),
                     [](const auto& l, const auto& m) { return std::fabs(l.second.first) > std::fabs(m.second.first); });
    const size_t shown = std::min<size_t>(by_ground.size(), 14);
    for (size_t t = 0; t < shown; ++t) {
      char w[64];
      std::snprintf(w, sizeof w, "%+8.3f  (%d term%s)  ", by_ground[t].second.first, by_ground[t].second.second,
                    by_ground[t].second.second == 1 ? "" : "s");
      out << "    " << w << by_ground[t].first << "\n";
    }
    if (by_ground.size() > shown) out << "    ... " << by_ground.size() - shown << " more grounding features\n";
  }
  return 0;
}

}  // namespace

int infer(const InferArgs& a, std::ostream& out, std::ostream& err) {
  Model m;
  Engine engine;
  if (int code = load_model(a.model, a.engine, m, engine, err)) return code;
  Example ex;
  std::vector<std::string> warnings;  // before the engine's: how the sentence was parsed
  Pcfg grammar;                       // raw text: the grammar, and the sentence's words
  std::vector<std::string> raw_words;
  if (!a.explain.empty() && a.json) {
    err << "error: --explain prints text: not with --json\n";
    return kBadInput;
  }
  return reporting(err, [&]() -> int {
    if (!a.example.empty()) {
      ex = read_example(a.example);
    } else {
      if (a.world.empty() || (a.tree.empty() && a.sentence.empty())) {
        err << "error: give --example FILE, or --world W with --tree \"(PTB ...)\" or a sentence\n";
        return kBadInput;
      }
      for (auto [what, text] : {std::pair<const char*, const std::string*>{"the sentence", &a.sentence}, {"--tree", &a.tree}})
        if (std::string why = text_problem(what, *text); !why.empty()) {
          err << "error: " << why << "\n";
          return kBadInput;
        }
      std::string text = read_file(a.world);
      if (classify(a.world, text) == FileKind::World) {
        ex.world = world_from_json_text(a.world, text);
        ex.schema = a.schema.empty() ? m.schema : a.schema;
        if (!SchemaLibrary::builtin().find(ex.schema)) {
          std::string known;
          for (const auto& n : SchemaLibrary::builtin().names()) known += (known.empty() ? "" : ", ") + n;
          err << "error: " << (a.schema.empty() ? a.model + ": the model's schema '" : "--schema '") << ex.schema
              << "' is unknown (known: " << known << ")\n";
          return kBadInput;
        }
      } else {
        Example wx = detect_format(a.world, text).read(a.world, text, SchemaLibrary::builtin());
        ex.world = wx.world;
        ex.schema = wx.schema;
      }
      if (!a.tree.empty()) {
        try {
          ex.tree = parse_ptb(a.tree);
        } catch (const PtbError& e) {
          err << "error: --tree: " << e.what() << "\n";
          return kBadInput;
        }
      } else {
        // Raw text: parsed with the PCFG below, once the world and the model are known (the grammar's
        // best trees are each grounded; ground_raw_text keeps the one the model can ground best).
        grammar = load_grammar(a.grammar, {});
        raw_words = tokenize(a.sentence);
        if (raw_words.empty()) {
          err << "error: the sentence has no words\n";
          return kBadInput;
        }
        if (std::string why = Pcfg::length_problem(raw_words.size()); !why.empty()) {
          err << "error: " << why << "\n";
          return kBadInput;
        }
        ex.instruction = a.sentence;
      }
    }
    const Schema& s = SchemaLibrary::builtin().get(ex);
    require_wordnet(s);  // before check_schema: a missing database exits 2
    if (auto why = m.check_schema(s)) {
      err << "error: " << a.model << ": " << *why << " (the schema of " << (ex.source_path.empty() ? "--world" : ex.source_path)
          << ")\n";
      return kBadInput;
    }
    if (std::string why = world_fit_problem(s, ex.world); !why.empty()) {
      std::string fits;
      for (const auto& n : SchemaLibrary::builtin().names())
        if (n != s.name && world_fit_problem(SchemaLibrary::builtin().get(n), ex.world).empty()) fits += (fits.empty() ? "" : ", ") + n;
      err << "error: " << (a.example.empty() ? a.world : a.example) << ": " << why << " (the model " << a.model << " is of schema '"
          << s.name << "'" << (fits.empty() ? "" : "; the world fits schema " + fits + ": use a model of it") << ")\n";
      return kBadInput;
    }
    Grounder g(m, s, ex.world);
    if (!a.explain.empty())
      if (std::string why = explain_problem(a, g, raw_words.empty() ? &ex.tree : nullptr); !why.empty()) {
        err << "error: " << why << "\n";
        return kBadInput;
      }
    Workspace ws;
    EngineOptions opt;
    opt.beam = a.beam;
    opt.rule_beam = a.rule_beam;
    opt.rule_threshold = a.rule_threshold;
    opt.allow_empty_root = a.allow_empty_root;
    opt.memory_budget = static_cast<size_t>(a.memory_mib) << 20;
    opt.trace = a.trace;
    opt.trace_limit = static_cast<size_t>(a.trace_limit);
    opt.trace_factor_limit = static_cast<size_t>(a.trace_factor_limit);
    InferenceResult r;
    double agreement = -1;  // raw text: the parses' agreement on the answer (core/raw_text.h)
    if (!raw_words.empty()) {
      RawGrounding rg = ground_raw_text(g, grammar, raw_words, engine, opt, ws);
      if (!rg.found) {
        err << "error: no parse for \"" << a.sentence << "\"\n";
        return 1;
      }
      if (!rg.parse.fallback.empty())
        warnings.push_back("the grammar has no exact parse for \"" + a.sentence + "\": grounded over a tree by its backoff (" +
                           rg.parse.fallback + ")");
      ex.tree = rg.parse.tree;
      r = std::move(rg.result);
      agreement = rg.agreement;
      if (agreement < 0.5)
        warnings.push_back("the parses disagree: " + std::to_string(static_cast<int>(std::lround(100 * agreement))) +
                           "% of their probability gives this answer (check the parse)");
      if (!a.json) {
        out << "parse: " << to_ptb(ex.tree);
        if (rg.chosen > 0)
          out << "   (the grammar's tree " << rg.chosen + 1 << " of " << rg.trees << ": the better grounded one)";
        out << "\n";
      }
    } else {
      r = g.infer(ex.tree, engine, opt, ws);
    }
    r.warnings.insert(r.warnings.begin(), warnings.begin(), warnings.end());
    if (!a.dot.empty()) {
      // The graph: DCG's, or HDCG's winning Γ(P) (symbols) or its rule pass (rules).
      std::string which = a.graph.empty() ? (engine == Engine::HDCG ? "hdcg-symbols" : "dcg") : a.graph;
      bool want_hdcg = which != "dcg";
      if (want_hdcg != (engine == Engine::HDCG)) {
        err << "error: --graph " << which << " needs --engine " << (want_hdcg ? "hdcg" : "dcg") << "\n";
        return kBadInput;
      }
      FactorGraph fg = factor_graph(ex.tree, g, r, which == "hdcg-rules" ? GraphKind::Rules : GraphKind::Symbols, a.active_only);
      std::string title = which + ": \"" + ex.tree.text() + "\" (" + std::to_string(fg.items.size()) + " items)";
      std::vector<std::string> inputs = {a.model, a.example, a.world, a.grammar};
      if (std::string why = overwrite_problem(a.dot, inputs, false); !why.empty()) {
        err << "error: --dot: " << why.substr(0, why.find(" (give --force")) << "\n";
        return kBadInput;
      }
      write_file_atomic(a.dot, factor_graph_to_dot(fg, title));
      if (!a.json)
        out << "graph " << which << ": " << fg.count(GraphNode::Kind::Phrase) << " phrases, " << fg.count(GraphNode::Kind::Constituent)
            << " constituents, " << fg.count(GraphNode::Kind::Variable) << " variables, " << fg.count(GraphNode::Kind::Factor)
            << " factors -> " << a.dot << "\n";
    }
    if (r.trace.truncated || r.trace.factors_truncated) err << "warning: " << r.trace.message() << "\n";
    for (const auto& w : r.warnings) err << "warning: " << w << "\n";
    if (a.json) {
      json::Value v = result_json(r, g, ex.tree);
      if (!ex.instruction.empty() && !a.sentence.empty()) v.set("parse", to_ptb(ex.tree));
      v.set("tree", to_ptb(ex.tree));
      if (agreement >= 0) v.set("parse_agreement", agreement);
      if (a.trace) write_with_trace(out, std::move(v), r.trace, g);
      else out << json::write_json(v);
    } else {
      for (const auto& p : r.phrases) {
        out << std::string(static_cast<size_t>(2 * p.depth), ' ') << p.label << " \"" << p.text << "\":";
        for (int id : p.chosen) out << " " << g.space()[id].str();
        if (engine == Engine::HDCG && !p.rules.empty()) {
          out << "   [rules";
          for (const auto& x : p.rules) out << " " << x.str();
          out << "]";
        }
        out << "\n";
      }
      out << "Γ* =";
      for (const auto& c : r.groundings) out << " " << c.str();
      if (r.groundings.empty()) out << " ∅";
      char conf[160];
      if (agreement >= 0)
        std::snprintf(conf, sizeof conf, "   (confidence %.0f%% of the kept solutions; the parses agree %.0f%%)",
                      100 * answer_confidence(r), 100 * agreement);
      else
        std::snprintf(conf, sizeof conf, "   (confidence %.0f%% of the kept solutions)", 100 * answer_confidence(r));
      out << conf << "\n" << r.factor_evaluations << " factor evaluations, " << r.cpu_seconds * 1e3 << " ms, space "
          << r.space_size << " constituents";
      if (r.best_reduced >= 0) out << " (Γ(P) of the answer: " << r.reduced[static_cast<size_t>(r.best_reduced)].size << ")";
      out << "\n";
    }
    if (!a.explain.empty()) return explain_factors(a, ex, g, r, out, err);
    return 0;
  }, 1);
}

namespace {

// A file's canonical path when it has one (so that "a/../b/x.json" and "b/x.json" are the same file).
std::string canonical_or_same(const std::string& path) {
  std::error_code ec;
  auto c = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : c.string();
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : " ") + x;
  return out;
}

json::Value strings(const std::vector<std::string>& v) {
  json::Value a = json::Value::array();
  for (const auto& x : v) a.push(x);
  return a;
}

json::Value row_json(const ExampleResult& r) {
  json::Value e = json::Value::object();
  e.set("file", r.file);
  e.set("instruction", r.instruction);
  e.set("engine", to_string(r.engine));
  if (r.fold >= 0) e.set("fold", r.fold + 1);
  if (!r.error.empty()) {
    e.set("error", r.error);
    return e;
  }
  e.set("root_correct", r.root_correct);
  if (!r.note.empty()) e.set("note", r.note);
  if (r.parse.empty()) e.set("complete_correct", r.complete_correct);
  else e.set("parse", r.parse);  // raw text: complete accuracy is not defined
  e.set("phrases", r.phrases);
  e.set("space_size", r.space_size);
  e.set("factor_evaluations", static_cast<double>(r.factor_evaluations));
  e.set("cpu_seconds", r.cpu_seconds);
  e.set("confidence", r.confidence);
  e.set("expected", strings(r.expected));
  e.set("inferred", strings(r.inferred));
  return e;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// One row per example and engine; written atomically. Returns "" or the error.
std::string write_csv(const std::string& path, const std::vector<ExampleResult>& rows) {
  std::string t = "file,instruction,engine,fold,root_correct,complete_correct,expected,inferred,phrases,space_size,factor_evaluations,cpu_seconds,confidence,error,parse\n";
  for (const auto& r : rows) {
    char num[96];
    std::snprintf(num, sizeof num, "%d,%d,%lld,%.6f,%.6f", r.phrases, r.space_size, r.factor_evaluations, r.cpu_seconds, r.confidence);
    t += csv_field(r.file) + "," + csv_field(r.instruction) + "," + to_string(r.engine) + "," + (r.fold >= 0 ? std::to_string(r.fold + 1) : "") +
         "," + (r.root_correct ? "1" : "0") + "," + (r.parse.empty() ? (r.complete_correct ? "1" : "0") : "") + "," +
         csv_field(join(r.expected)) + "," + csv_field(join(r.inferred)) + "," + num + "," + csv_field(r.error) + "," + csv_field(r.parse) + "\n";
  }
  try {
    write_file_atomic(path, t);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// Raw text: how each row's tree was found ("exact", a backoff step, "no parse"), a refused row as "refused".
std::map<std::string, int> parse_tally(const std::vector<ExampleResult>& rows, Engine e) {
  std::map<std::string, int> how;
  for (const auto& r : rows)
    if (r.engine == e) ++how[r.error.empty() ? r.parse : "refused"];
  return how;
}

// complete: false on raw text, where complete accuracy is not defined (the trees are the parser's).
json::Value totals_json(const EvaluationTotals& t, bool complete = true) {
  json::Value v = json::Value::object();
  int n = t.examples;
  v.set("examples", n);
  v.set("root_correct", t.root_correct);
  v.set("root_accuracy", n ? static_cast<double>(t.root_correct) / n : 0.0);
  if (complete) {
    v.set("complete_correct", t.complete_correct);
    v.set("complete_accuracy", n ? static_cast<double>(t.complete_correct) / n : 0.0);
  }
  v.set("refused", t.refused);
  v.set("phrases", static_cast<double>(t.phrases));
  v.set("factor_evaluations", static_cast<double>(t.factor_evaluations));
  v.set("factor_evaluations_per_phrase", t.phrases ? static_cast<double>(t.factor_evaluations) / static_cast<double>(t.phrases) : 0.0);
  v.set("cpu_seconds", t.cpu_seconds);
  v.set("cpu_seconds_per_phrase", t.phrases ? t.cpu_seconds / static_cast<double>(t.phrases) : 0.0);
  return v;
}

// Text: a line per example; the wrong ones also show what was expected and what was inferred.
// A reason shared by many examples (a model of another schema) is said once, with the count.
void print_rows(const std::vector<ExampleResult>& rows, std::ostream& out, std::ostream& err) {
  std::vector<std::pair<std::string, int>> repeated;  // reason, examples after the first
  for (const auto& r : rows) {
    if (!r.error.empty()) {
      auto it = std::find_if(repeated.begin(), repeated.end(), [&](const auto& x) { return x.first == r.error; });
      if (it == repeated.end()) {
        err << r.file << ": " << r.error << "\n";
        repeated.push_back({r.error, 0});
      } else {
        ++it->second;
      }
      continue;
    }
    out << (r.root_correct ? "  ok    " : "  WRONG ") << r.file << "  \"" << r.instruction << "\"  " << r.factor_evaluations
        << " evaluations\n";
    if (!r.root_correct && !r.parse.empty()) out << "          parse: " << r.parse << "\n";
    if (!r.note.empty()) out << "          note: " << r.note << "\n";
    if (!r.root_correct)
      out << "          expected: " << (r.expected.empty() ? "(nothing)" : join(r.expected)) << "\n"
          << "          inferred: " << (r.inferred.empty() ? "(nothing)" : join(r.inferred)) << "\n";
  }
  for (const auto& [why, more] : repeated)
    if (more) err << "... and " << more << " more example(s): " << why << "\n";
}

json::Value calibration_json(const Calibration& c) {
  json::Value v = json::Value::object();
  v.set("examples", c.examples);
  v.set("expected_calibration_error", c.ece);
  json::Value bins = json::Value::array();
  for (const auto& b : c.bins) {
    json::Value bv = json::Value::object();
    bv.set("low", b.low);
    bv.set("high", b.high);
    bv.set("examples", b.examples);
    bv.set("correct", b.correct);
    bv.set("mean_confidence", b.mean_confidence);
    bins.push(bv);
  }
  v.set("bins", bins);
  return v;
}

// "calibration dcg: ECE 0.12 over 34; confidence 90-100%: 20 examples, 75% correct (mean 97%); ..."
std::string calibration_line(Engine e, const Calibration& c) {
  std::string s = std::string("calibration ") + to_string(e) + ": expected calibration error " + json::format_number(std::round(c.ece * 1000) / 1000) +
                  " over " + std::to_string(c.examples) + " examples;";
  for (const auto& b : c.bins) {
    char buf[160];
    std::snprintf(buf, sizeof buf, " confidence %.0f-%.0f%%: %d, %.0f%% correct (mean %.0f%%);", 100 * b.low, 100 * b.high, b.examples,
                  100.0 * b.correct / b.examples, 100 * b.mean_confidence);
    s += buf;
  }
  if (!s.empty() && s.back() == ';') s.pop_back();
  return s;
}

std::string summary_line(const char* what, Engine e, const EvaluationTotals& t) {
  char buf[320];
  int n = t.examples;
  std::snprintf(buf, sizeof buf, "%s%s: root %d/%d (%.1f%%), complete %d/%d (%.1f%%); %lld factor evaluations (%.0f per phrase), %.3f ms CPU%s",
                what, to_string(e), t.root_correct, n, n ? 100.0 * t.root_correct / n : 0.0, t.complete_correct, n,
                n ? 100.0 * t.complete_correct / n : 0.0, t.factor_evaluations,
                t.phrases ? static_cast<double>(t.factor_evaluations) / static_cast<double>(t.phrases) : 0.0, t.cpu_seconds * 1e3,
                t.refused ? (", " + std::to_string(t.refused) + " refused").c_str() : "");
  return buf;
}

// Root accuracy by kind (--kinds): per engine, in the table's order, then the examples it does not list.
struct KindCount {
  std::string kind;
  int examples = 0, correct = 0;
};
std::vector<KindCount> by_kind(const std::vector<ExampleResult>& rows, Engine e, const KindTable& t) {
  std::vector<KindCount> out;
  for (const auto& k : t.kinds()) out.push_back({k});
  out.push_back({"(unlisted)"});
  for (const auto& r : rows) {  // a refused example counts as a wrong one, as in the totals
    if (r.engine != e) continue;
    const std::string& k = t.kind_of(r.file);
    auto it = k.empty() ? out.end() - 1 : std::find_if(out.begin(), out.end(), [&](const KindCount& c) { return c.kind == k; });
    ++it->examples, it->correct += r.error.empty() && r.root_correct;
  }
  if (out.back().examples == 0) out.pop_back();
  return out;
}
std::string by_kind_line(const std::vector<ExampleResult>& rows, Engine e, const KindTable& t) {
  std::string s = std::string("by kind, ") + to_string(e) + ":";
  for (const auto& c : by_kind(rows, e, t)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, " %s %d/%d (%.1f%%);", c.kind.c_str(), c.correct, c.examples, c.examples ? 100.0 * c.correct / c.examples : 0.0);
    s += buf;
  }
  s.pop_back();
  return s;
}
json::Value by_kind_json(const std::vector<ExampleResult>& rows, Engine e, const KindTable& t) {
  json::Value v = json::Value::object();
  for (const auto& c : by_kind(rows, e, t)) {
    json::Value kv = json::Value::object();
    kv.set("examples", c.examples);
    kv.set("root_correct", c.correct);
    v.set(c.kind, kv);
  }
  return v;
}
// An entry of --kinds that names no example evaluated (a typo, a file not in the corpus) is said, not dropped.
void warn_unmatched_kinds(const KindTable& t, const std::string& path, const std::vector<ExampleResult>& rows, std::ostream& err) {
  std::vector<std::string> files;
  for (const auto& r : rows) files.push_back(r.file);
  const std::vector<std::string> none = t.unmatched(files);
  if (!none.empty())
    err << "warning: " << path << ": " << none.size() << " of " << t.size() << " entries name no example evaluated (the first: '" << none.front()
        << "')\n";
}
// Reads --kinds before any work, so that a bad table costs nothing: the exit code (2: unreadable, 1: refused).
int load_kinds(const std::string& path, KindTable& t, std::ostream& err) {
  if (path.empty()) return 0;
  try {
    t = read_kind_table(path);
    return 0;
  } catch (const ReadError& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int eval(const EvalArgs& a, std::ostream& out, std::ostream& err) {
  KindTable kinds;
  if (int code = load_kinds(a.kinds, kinds, err)) return code;
  Model m;
  Engine engine;
  if (int code = load_model(a.model, a.engine, m, engine, err)) return code;
  int failed = 0;
  Corpus c = load_or_report(a.corpus, err, failed);
  if (failed) return load_failure(c);
  auto test_set = select(c, a.only_every, true);
  if (test_set.empty()) {
    err << "error: no examples to evaluate\n";
    return 1;
  }
  const Schema* s = SchemaLibrary::builtin().find(m.schema);
  if (!s) {
    err << "error: " << a.model << ": unknown schema '" << m.schema << "'\n";
    return 1;
  }
  EngineOptions opt;
  opt.beam = a.beam;
  opt.rule_beam = a.rule_beam;
  opt.rule_threshold = a.rule_threshold;
  opt.allow_empty_root = a.allow_empty_root;
  opt.memory_budget = static_cast<size_t>(a.memory_mib) << 20;
  std::vector<ExampleResult> rows = evaluate(m, *s, test_set, {engine}, opt);
  EvaluationTotals t = totals(rows, engine);
  if (!a.kinds.empty()) warn_unmatched_kinds(kinds, a.kinds, rows, err);
  if (!a.csv.empty())
    if (std::string why = write_csv(a.csv, rows); !why.empty()) {
      err << "error: " << why << "\n";
      return 1;
    }
  if (a.json) {
    json::Value v = totals_json(t);
    v.set("engine", to_string(engine));
    v.set("calibration", calibration_json(calibration(rows, engine)));
    v.set("beam", a.beam);
    if (!a.kinds.empty()) v.set("by_kind", by_kind_json(rows, engine, kinds));
    json::Value list = json::Value::array();
    for (const auto& r : rows) list.push(row_json(r));
    v.set("per_example", list);
    out << json::write_json(v);
  } else {
    print_rows(rows, out, err);
    out << summary_line("", engine, t) << "\n";
    if (!a.kinds.empty()) out << by_kind_line(rows, engine, kinds) << "\n";
    out << calibration_line(engine, calibration(rows, engine)) << "\n";
  }
  return t.refused ? 1 : 0;
}

int crossval(const EvalArgs& a, std::ostream& out, std::ostream& err) {
  KindTable kinds;
  if (int code = load_kinds(a.kinds, kinds, err)) return code;
  int failed = 0;
  Corpus c = load_or_report(a.corpus, err, failed);
  if (failed) return load_failure(c);
  std::vector<const Example*> all;
  for (const auto& e : c.examples) all.push_back(&e);
  if (all.empty()) {
    err << "error: no examples to cross-validate\n";
    return 1;
  }
  for (const Example* ex : all)
    if (ex->schema != all[0]->schema) {
      err << "error: " << ex->source_path << " uses schema '" << ex->schema << "', the others '" << all[0]->schema
          << "': cross-validate one schema at a time\n";
      return 1;
    }
  std::vector<Engine> engines;
  if (a.engine.empty()) engines = {Engine::DCG, Engine::HDCG};
  else engines = {engine_from(a.engine)};
  EngineOptions opt;
  opt.beam = a.beam;
  opt.rule_beam = a.rule_beam;
  opt.rule_threshold = a.rule_threshold;
  opt.allow_empty_root = a.allow_empty_root;
  opt.memory_budget = static_cast<size_t>(a.memory_mib) << 20;
  const Schema& s = SchemaLibrary::builtin().get(*all[0]);
  Corpus also;
  if (!a.train_also.empty()) {
    also = load_or_report(a.train_also, err, failed);
    if (failed) return load_failure(also);
  }
  CrossValidation cv;
  cv.raw_text = a.raw;
  std::set<std::string> tested;
  for (const Example* ex : all) tested.insert(canonical_or_same(ex->source_path));
  for (const auto& e : also.examples) {
    if (tested.count(canonical_or_same(e.source_path))) {
      err << "error: " << e.source_path << " is both cross-validated and in --train-also: it would be trained on in its own test fold\n";
      return 1;
    }
    if (e.schema != all[0]->schema) {
      err << "error: " << e.source_path << " (--train-also) uses schema '" << e.schema << "', the examples '" << all[0]->schema << "'\n";
      return 1;
    }
    cv.train_also.push_back(&e);
  }
  std::vector<ExampleResult> rows;
  // Progress on a terminal; Ctrl+C cancels between trainings and reports the examples tested so far.
  InterruptFlag interrupted;
  const bool tty = isatty(STDERR_FILENO);
  long last_done = 0, last_total = 0;
  ExperimentProgress progress = [&](long done, long total, const std::string& what) {
    last_done = done, last_total = total;
    if (tty) err << "\r[cross-validation] " << done << "/" << total << " " << what.substr(0, 60) << "\033[K" << std::flush;
    return !interrupted.raised();
  };
  try {
    TrainOptions t;
    if (a.lambdas.size() == 1) t.lambda = a.lambdas[0];
    else cv.select.grid = a.lambdas;
    rows = cross_validate(all, s, t, a.folds, engines, opt, cv, progress);
  } catch (const std::invalid_argument& e) {
    if (tty) err << "\n";
    err << "error: " << e.what() << "\n";
    return 1;
  }
  if (tty) err << "\r\033[K";
  if (interrupted.raised())
    err << "warning: interrupted after " << last_done << " of " << last_total
        << " steps: the figures are of the examples tested so far, not the corpus\n";
  if (!a.kinds.empty()) warn_unmatched_kinds(kinds, a.kinds, rows, err);
  if (!a.csv.empty())
    if (std::string why = write_csv(a.csv, rows); !why.empty()) {
      err << "error: " << why << "\n";
      return 1;
    }
  int n = static_cast<int>(all.size());
  const int done_code = interrupted.raised() ? kInterrupted : 0;
  if (a.json) {
    json::Value v = json::Value::object();
    v.set("folds", a.folds);
    if (interrupted.raised()) v.set("interrupted", true);
    v.set("examples", n);
    for (Engine e : engines) {
      json::Value tv = totals_json(totals(rows, e), !a.raw);
      if (a.raw) {
        json::Value how = json::Value::object();
        for (const auto& [k, count] : parse_tally(rows, e)) how.set(k, count);
        tv.set("parses", how);
      }
      tv.set("calibration", calibration_json(calibration(rows, e)));
      if (!a.kinds.empty()) tv.set("by_kind", by_kind_json(rows, e, kinds));
      v.set(to_string(e), tv);
    }
    json::Value folds = json::Value::array();
    for (int f = 0; f < a.folds; ++f) {
      json::Value fv = json::Value::object();
      fv.set("fold", f + 1);
      std::vector<ExampleResult> in;
      for (const auto& r : rows)
        if (r.fold == f) in.push_back(r);
      fv.set("test_examples", static_cast<int>(in.size() / engines.size()));
      if (!in.empty()) fv.set("lambda", in.front().lambda);
      for (Engine e : engines) fv.set(std::string(to_string(e)) + "_root_correct", totals(in, e).root_correct);
      folds.push(fv);
    }
    v.set("per_fold", folds);
    json::Value list = json::Value::array();
    for (const auto& r : rows) list.push(row_json(r));
    v.set("per_example", list);
    out << json::write_json(v);
  } else {
    for (Engine e : engines) {
      std::vector<ExampleResult> mine;
      for (const auto& r : rows)
        if (r.engine == e && !r.root_correct) mine.push_back(r);
      print_rows(mine, out, err);
      if (a.raw) {
        std::map<std::string, int> how = parse_tally(rows, e);
        int n_e = 0, correct = 0;
        for (const auto& r : rows)
          if (r.engine == e) ++n_e, correct += r.root_correct;
        char buf[160];
        std::snprintf(buf, sizeof buf, "%d-fold cross-validation from raw text, %s: root %d/%d (%.1f%%); parses:", a.folds, to_string(e),
                      correct, n_e, n_e ? 100.0 * correct / n_e : 0.0);
        out << buf;
        for (const auto& [k, v] : how) out << " " << v << " " << k << ";";
        out << " complete accuracy is not defined on the parser's trees\n";
      } else {
        out << summary_line((std::to_string(a.folds) + "-fold cross-validation, ").c_str(), e, totals(rows, e)) << "\n";
      }
      if (!a.kinds.empty()) out << by_kind_line(rows, e, kinds) << "\n";
      out << calibration_line(e, calibration(rows, e)) << " (held out)\n";
    }
    out << "lambda per fold" << (a.lambdas.size() == 1 ? " (fixed):" : " (chosen inside each fold's training examples):");
    for (int f = 0; f < a.folds; ++f)
      for (const auto& r : rows)
        if (r.fold == f) {
          out << " " << json::format_number(r.lambda);
          break;
        }
    out << "\n";
  }
  return done_code;
}

Pcfg load_grammar(const std::string& grammar, const std::vector<std::string>& corpora) {
  if (!grammar.empty()) return grammar_from_json_text(grammar, read_file(grammar));
  std::vector<std::string> paths = {SchemaLibrary::default_dir() + "/../corpus"};
  paths.insert(paths.end(), corpora.begin(), corpora.end());
  Corpus c = load_corpus(paths);
  std::vector<const Phrase*> trees;
  for (const auto& e : c.examples) trees.push_back(&e.tree);
  return Pcfg::estimate(trees);
}

int parse(const ParseArgs& a, std::ostream& out, std::ostream& err) {
  return reporting(err, [&]() -> int {
    if (std::string why = text_problem("the sentence", a.sentence); !why.empty()) {
      err << "error: " << why << "\n";
      return kBadInput;
    }
    Pcfg g = load_grammar(a.grammar, a.corpora);
    if (!a.save.empty()) {
      std::vector<std::string> inputs = a.corpora;
      inputs.push_back(a.grammar);
      if (std::string why = overwrite_problem(a.save, inputs, false); !why.empty()) {
        err << "error: --save: " << why.substr(0, why.find(" (give --force")) << "\n";
        return kBadInput;
      }
      write_file_atomic(a.save, grammar_to_json_text(g));
    }
    auto words = tokenize(a.sentence);
    if (words.empty()) {
      err << "error: the sentence has no words\n";
      return kBadInput;
    }
    auto parses = g.parse_robust(words, a.n, static_cast<size_t>(a.memory_mib) << 20);
    if (parses.empty()) {
      err << "error: no parse for \"" << a.sentence << "\" (the grammar has no rule for this tag sequence)\n";
      return 1;
    }
    if (!parses[0].fallback.empty())
      err << "warning: the grammar has no exact parse for this sentence; these are its backoff's (" << parses[0].fallback << ")\n";
    for (const auto& p : parses) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%10.4f  ", p.log_prob);
      out << buf << to_ptb(p.tree) << "\n";
    }
    return 0;
  });
}

int parse_eval(const std::vector<std::string>& corpora, const std::string& sentences, bool list, const std::vector<std::string>& with,
               std::ostream& out, std::ostream& err) {
  if (!sentences.empty())
    return reporting(err, [&]() -> int {
      std::string text = read_file(sentences);
      Corpus c;
      for (const auto& dir : with) {  // --with: more trees for the grammar
        int failed = 0;
        Corpus one = load_or_report({dir}, err, failed);
        if (failed) return load_failure(one);
        for (auto& e : one.examples) c.examples.push_back(std::move(e));
      }
      for (const auto& dir : corpora) {
        int failed = 0;
        Corpus one = load_or_report({dir}, err, failed);
        if (failed) return load_failure(one);
        for (auto& e : one.examples) c.examples.push_back(std::move(e));
      }
      std::vector<const Phrase*> trees;
      for (const auto& e : c.examples) trees.push_back(&e.tree);
      if (trees.empty()) {
        err << "error: no trees to estimate a grammar from\n";
        return kBadInput;
      }
      Pcfg g = Pcfg::estimate(trees);
      std::map<std::string, int> how;
      int n = 0, none = 0;
      std::istringstream in(text);
      std::string line;
      for (int lineno = 1; std::getline(in, line); ++lineno) {
        auto words = tokenize(line);
        if (words.empty() || line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
        if (std::string why = Pcfg::length_problem(words.size()); !why.empty()) {
          err << sentences << ":" << lineno << ": " << why << "\n";
          ++none, ++n;
          continue;
        }
        auto parses = g.parse_robust(words, 1);
        ++n;
        if (parses.empty()) {
          ++none;
          if (list) out << sentences << ":" << lineno << ": no parse\n";
          continue;
        }
        ++how[parses[0].fallback.empty() ? "exact" : parses[0].fallback];
        if (list) out << sentences << ":" << lineno << ": [" << (parses[0].fallback.empty() ? "exact" : parses[0].fallback) << "] "
                      << to_ptb(parses[0].tree) << "\n";
      }
      out << sentences << ": " << n << " sentence(s), grammar of " << trees.size() << " trees; " << none << " without a parse";
      for (const auto& [k, v] : how) out << "; " << v << " " << k;
      out << "\n";
      return n == 0 ? kBadInput : 0;
    });
  Corpus extra;
  if (!with.empty()) {
    int failed = 0;
    extra = load_or_report(with, err, failed);
    if (failed) return load_failure(extra);
  }
  std::set<std::string> with_files;
  for (const auto& e : extra.examples) with_files.insert(canonical_or_same(e.source_path));
  for (const auto& dir : corpora) {
    int failed = 0;
    Corpus c = load_or_report({dir}, err, failed);
    if (c.examples.empty()) continue;
    for (const auto& e : c.examples)
      if (with_files.count(canonical_or_same(e.source_path))) {
        err << "error: " << e.source_path << " is both scored and in --with: its own tree would be in its grammar\n";
        return 1;
      }
    BracketScore total;
    int exact = 0, none = 0, backoff = 0;
    for (size_t i = 0; i < c.examples.size(); ++i) {
      std::vector<const Phrase*> trees;
      for (const auto& e : extra.examples) trees.push_back(&e.tree);
      for (size_t j = 0; j < c.examples.size(); ++j)
        if (j != i) trees.push_back(&c.examples[j].tree);
      Pcfg g = Pcfg::estimate(trees);
      std::vector<std::string> words;
      for (const Word* w : c.examples[i].tree.yield()) words.push_back(w->text);
      auto parses = g.parse_robust(words, 1);
      BracketScore s;
      if (!parses.empty() && !parses[0].fallback.empty()) ++backoff;
      if (parses.empty()) {
        ++none;
        s.gold = score_brackets(c.examples[i].tree, c.examples[i].tree).gold;
      } else {
        s = score_brackets(parses[0].tree, c.examples[i].tree);
        exact += s.matched == s.gold && s.matched == s.predicted;
      }
      total.add(s);
    }
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s: leave-one-out over %zu trees%s: labelled bracket P %.3f R %.3f F1 %.3f; %d exact, %d by the backoff, %d without a parse",
                  dir.c_str(), c.examples.size(), extra.examples.empty() ? "" : (" (with " + std::to_string(extra.examples.size()) + " more in every grammar)").c_str(), total.precision(), total.recall(), total.f1(), exact, backoff, none);
    out << buf << "\n";
  }
  return 0;
}

}  // namespace hdcg::cli
