// hdcg — the headless command-line client. Argument parsing only: the work
// is in cli_commands.cpp and the libraries. Links no GL and no ImGui.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <unistd.h>
#include <iostream>

#include "app/cli_commands.h"
#include "app/cli_util.h"
#include "core/engine.h"
#include "core/train_options.h"
#include "core/version.h"
#include "corpus/formats.h"

namespace {
// A number option's range, checked with short messages ("%g", never 300 digits) and refusing NaN/inf.
CLI::Validator finite_range(double lo, double hi) {
  char desc[96];
  std::snprintf(desc, sizeof desc, "NUMBER in [%g, %g]", lo, hi);
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        char* end = nullptr;
        double v = std::strtod(s.c_str(), &end);
        char b[160];
        if (s.empty() || !end || *end) return "'" + s + "' is not a number";
        if (!std::isfinite(v) || v < lo || v > hi) {
          std::snprintf(b, sizeof b, "%s is not a finite number from %g to %g", s.c_str(), lo, hi);
          return b;
        }
        return "";
      },
      desc);
}
// infer and eval: EngineOptions::allow_empty_root.
constexpr const char* kAllowEmptyRootHelp =
    "An answer of nothing even when no training root of the model grounds to nothing (default: then the best solution kept that grounds to something)";
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hdcg: ground natural-language instructions with G3, DCG and the Hierarchical DCG"};
  app.require_subcommand(1);
  std::string data_dir;
  app.set_version_flag(
      "--version",
      [] {
        return hdcg::version_line("hdcg") + "\ndata: " + hdcg::assets_dir();
      },
      "Print the version, the git revision it was built from and the data folder it reads, and exit");
  app.add_option("--data-dir", data_dir,
                 "The data folder (schemas/, corpus/; default: $HDCG_DATA_DIR, else <prefix>/share/hdcg beside the "
                 "executable, else the source tree's assets/ from a build folder in it)")
      ->check(CLI::ExistingDirectory)
      ->each([](const std::string& d) { setenv("HDCG_DATA_DIR", d.c_str(), 1); })  // corpus/formats.h assets_dir()
      ->trigger_on_parse();  // before --version reads it
  app.fallthrough();  // --data-dir also after the command's name

  std::vector<std::string> paths;
  auto* validate = app.add_subcommand("validate", "Check examples, worlds and schemas; prints file:line: message");
  validate->add_option("paths", paths, "Files or folders")->required();

  std::string to, out_dir;
  auto* convert = app.add_subcommand("convert", "Convert examples between formats");
  convert->add_option("inputs", paths, "Files or folders")->required();
  convert->add_option("--to", to, "Target format: json, h2sl (adcg dialect) or h2sl-master")
      ->required()
      ->check(CLI::IsMember({"json", "h2sl", "h2sl-master"}));
  convert->add_option("--out", out_dir, "Output folder")->required();
  bool convert_force = false;
  convert->add_flag("--force", convert_force, "Write over input files (the folder converted in place)");

  bool as_json = false;
  auto* info = app.add_subcommand("info", "Per example: phrases, words, constituents in the space, rules");
  info->add_option("paths", paths, "Files or folders")->required();
  info->add_flag("--json", as_json, "Print one JSON object");

  std::string world, schema;
  std::vector<std::string> rules;
  bool list = false;
  auto* space = app.add_subcommand("space", "The symbol space Γ(Υ) of a world, and Γ(P) for a rule set P");
  space->add_option("world", world, "A world JSON file, or an example whose world to use")->required();
  space->add_option("--schema", schema, "Schema name (default: the example's, or navigation)");
  space->add_option("--rules", rules, "Rules category:value (comma-separated)")->delimiter(',');
  space->add_flag("--list", list, "List the constituents (and rules)");

  bool root_union = false, diffs = false;
  auto* rc = app.add_subcommand("rules-compare", "Compare derived rules with H2SL's rule_examples/ files");
  rc->add_option("dirs", paths, "H2SL corpus folders holding rule_examples/")->required();
  rc->add_flag("--root-union", root_union, "Give the root the union of the tree's rules (the paper's Fig. 8)");
  rc->add_flag("--differences", diffs, "List every phrase that differs");

  hdcg::cli::TrainArgs ta;
  auto* tr = app.add_subcommand("train", "Train the symbol and rule models (L-BFGS) on annotated corpora");
  tr->add_option("corpus", ta.corpus, "Files or folders")->required();
  tr->add_option("--out", ta.out, "Model file to write (JSON)")->required();
  tr->add_option("--engine", ta.engine, "hdcg trains both models; dcg the symbol model only")
      ->check(CLI::IsMember({"dcg", "hdcg", "g3"}));
  for (const auto& spec : hdcg::train_option_table()) {
    if (!*spec.flag) continue;  // set by --engine
    CLI::Option* o = spec.type == hdcg::TrainOptionSpec::Type::Real ? tr->add_option(spec.flag, ta.options.*spec.real, spec.help)
                                                                       : tr->add_option(spec.flag, ta.options.*spec.integer, spec.help);
    o->check(finite_range(spec.min, spec.max))->capture_default_str();
  }
  tr->add_option("--exclude-every", ta.exclude_every, "Leave out examples N, 2N, ... (1-based, sorted by path)");
  tr->add_flag("--force", ta.force, "Let --out replace a file of the corpus or a file that is not a model");

  hdcg::cli::InferArgs ia;
  auto* inf = app.add_subcommand("infer", "Ground one utterance");
  inf->add_option("--model", ia.model, "Trained model")->required();
  inf->add_option("--example", ia.example, "An example file: its world and parse tree");
  inf->add_option("--world", ia.world, "A world file (or an example whose world to use)");
  inf->add_option("--tree", ia.tree, "A parse tree in Penn Treebank brackets");
  inf->add_option("--schema", ia.schema, "Schema of a bare world (default: the model's)");
  inf->add_option("--engine", ia.engine, "dcg, hdcg or g3")->check(CLI::IsMember({"dcg", "hdcg", "g3"}));
  inf->add_option("--beam", ia.beam, "Beam width K")->check(CLI::Range(1, hdcg::EngineOptions::kMaxBeam));
  inf->add_option("--memory", ia.memory_mib, "Memory budget of the search in MiB (beams, contexts, trace, chart): over it, refused naming the sizes")
      ->check(CLI::Range(1LL, 1LL << 30))->capture_default_str();
  inf->add_option("--rule-beam", ia.rule_beam, "HDCG: root rule assignments expanded (K_rho)")->check(CLI::Range(1, hdcg::EngineOptions::kMaxBeam));
  inf->add_option("--rule-threshold", ia.rule_threshold, "HDCG: skip rule sets below this fraction of the best one's p(P) (0: none)")
      ->check(finite_range(0.0, 1.0));
  inf->add_flag("--allow-empty-root", ia.allow_empty_root, kAllowEmptyRootHelp);
  inf->add_flag("--json", ia.json, "Print JSON (with the tree's structure: each phrase's children)");
  inf->add_flag("--trace", ia.trace, "With --json: every step of the engine (phrases, contexts, factors, beams, rule sets)");
  inf->add_option("--trace-limit", ia.trace_limit, "At most this many trace events (then the trace stops, saying so)")
      ->check(CLI::Range(1LL, 100000000LL));
  inf->add_option("--trace-factor-limit", ia.trace_factor_limit,
                  "At most this many factor events; the phrases, contexts and beams are still recorded to the root (0: no limit of their own)")
      ->check(CLI::Range(0LL, 100000000LL));
  inf->add_option("--dot", ia.dot, "Write the factor graph as Graphviz DOT to this file");
  inf->add_option("--graph", ia.graph, "Which graph for --dot: dcg, hdcg-symbols (the winning Γ(P)), hdcg-rules")
      ->check(CLI::IsMember({"dcg", "hdcg-symbols", "hdcg-rules"}));
  inf->add_flag("--active-only", ia.active_only, "With --dot: only the active part (φ = true in the solution)");
  inf->add_option("--explain", ia.explain,
                  "Why the symbol model scored this constituent as it did (repeatable; e.g. 'object(cube4)'): its factor's "
                  "terms at one phrase, largest first");
  inf->add_option("--explain-phrase", ia.explain_phrase, "With --explain: the phrase, counted from 0 in the order the phrases are printed (post-order; default: the root, the last)")
      ->check(CLI::Range(0, 100000));
  inf->add_option("--explain-context", ia.explain_context,
                  "With --explain: the children's sets the engine chose (inferred) or the annotation's (gold, with --example)")
      ->check(CLI::IsMember({"inferred", "gold"}))
      ->capture_default_str();
  // A sentence given unquoted arrives as several arguments: they are joined in their order.
  std::vector<std::string> inf_words, ann_words, parse_words;
  inf->add_option("sentence", inf_words, "Raw text to parse (PCFG) and ground, with --world (quoted, or the rest of the line)");
  inf->add_option("--grammar", ia.grammar, "Grammar for raw text (default: estimated from the bundled corpus)");

  hdcg::cli::AnnotateArgs an;
  auto* ann = app.add_subcommand("annotate", "Propose an annotation for raw sentences with a model: examples marked not reviewed");
  ann->add_option("--model", an.model, "Trained model")->required();
  ann->add_option("--world", an.world, "A world file (referred to by the example) or an example whose world to copy")->required();
  ann->add_option("sentence", ann_words, "The sentence (--out is then the example file)");
  ann->add_option("--from", an.from, "A text file, one sentence a line (# comments); --out is then a folder");
  ann->add_option("--out", an.out, "Example file to write, or the folder with --from")->required();
  ann->add_option("--engine", an.engine, "hdcg or dcg")->check(CLI::IsMember({"dcg", "hdcg"}));
  ann->add_option("--grammar", an.grammar, "Grammar for the sentences (default: estimated from the bundled corpus)");
  ann->add_option("--schema", an.schema, "Schema of a bare world (default: the model's)");
  ann->add_flag("--force", an.force, "Let --out replace an existing file, or an input (the world)");

  std::string agree_a, agree_b;
  bool agree_json = false;
  auto* agr = app.add_subcommand("agree", "Inter-annotator agreement: Cohen's kappa and exact match of groundings and rules, bracket F1");
  agr->add_option("a", agree_a, "Annotation A: a file or folder")->required();
  agr->add_option("b", agree_b, "Annotation B of the same examples: a file or folder")->required();
  agr->add_flag("--json", agree_json, "Print one JSON object");

  hdcg::cli::ParseArgs pa;
  auto* ps = app.add_subcommand("parse", "Parse a sentence with the PCFG: n best trees with log-probabilities");
  ps->add_option("sentence", parse_words, "The sentence (quoted, or the rest of the line)")->required();
  ps->add_option("--grammar", pa.grammar, "A saved grammar (default: estimated from the bundled corpus)");
  ps->add_option("--corpus", pa.corpora, "More corpora whose trees to estimate from");
  ps->add_option("--n", pa.n, "Parses to print")->check(CLI::Range(1, 100));
  ps->add_option("--memory", pa.memory_mib, "Memory budget of the chart in MiB: over it, refused naming the sizes")
      ->check(CLI::Range(1LL, 1LL << 30))->capture_default_str();
  ps->add_option("--save", pa.save, "Write the grammar to this file");

  std::vector<std::string> pe_paths;
  auto* pe = app.add_subcommand("parse-eval", "Leave-one-out labelled bracket F1 of the PCFG over corpora");
  pe->add_option("corpora", pe_paths, "Corpus folders")->required();
  std::string pe_sentences;
  bool pe_list = false;
  pe->add_option("--sentences", pe_sentences, "Raw held-out sentences (one a line, # comments): how the corpora's grammar parses them");
  pe->add_flag("--list", pe_list, "With --sentences: print each sentence's tree and how it was found");
  std::vector<std::string> pe_with;
  pe->add_option("--with", pe_with, "Leave-one-out: these corpora's trees join every grammar (never scored)");

  hdcg::cli::EvalArgs ea;
  auto* ev = app.add_subcommand("eval", "Root and complete accuracy, factor evaluations and CPU time over a corpus");
  ev->add_option("corpus", ea.corpus, "Files or folders")->required();
  ev->add_option("--model", ea.model, "Trained model (not with --folds)");
  ev->add_option("--engine", ea.engine, "dcg, hdcg or g3 (with --folds: default both dcg and hdcg)")
      ->check(CLI::IsMember({"dcg", "hdcg", "g3"}));
  ev->add_option("--folds", ea.folds, "K-fold cross-validation: example i is tested in fold i mod K, trained on the rest")
      ->check(CLI::Range(2, 1000));
  ev->add_option("--beam", ea.beam, "Beam width K")->check(CLI::Range(1, hdcg::EngineOptions::kMaxBeam));
  ev->add_option("--memory", ea.memory_mib, "Memory budget of the search in MiB (beams, contexts, trace, chart): over it, refused naming the sizes")
      ->check(CLI::Range(1LL, 1LL << 30))->capture_default_str();
  ev->add_option("--rule-beam", ea.rule_beam, "HDCG: K_rho")->check(CLI::Range(1, hdcg::EngineOptions::kMaxBeam));
  ev->add_option("--rule-threshold", ea.rule_threshold, "HDCG: skip rule sets below this fraction of the best one's p(P) (0: none)")
      ->check(finite_range(0.0, 1.0));
  ev->add_flag("--allow-empty-root", ea.allow_empty_root, kAllowEmptyRootHelp);
  ev->add_option("--lambdas", ea.lambdas,
                 "With --folds: lambda chosen per fold among these by 4-fold cross-validation inside its training examples "
                 "(one value: fixed)")
      ->delimiter(',')
      ->check(finite_range(0, 1e6))
      ->capture_default_str();
  ev->add_option("--csv", ea.csv, "Also write one row per example: expected and inferred root groundings, correctness, cost");
  ev->add_option("--train-also", ea.train_also,
                 "With --folds: these corpora join every fold's training examples and are never tested (the inner folds that "
                 "choose lambda use them as training examples do)");
  ev->add_flag("--raw", ea.raw,
               "With --folds: parse each held-out instruction with the robust PCFG of its fold's training trees, then ground it "
               "(end to end; root accuracy only)");
  ev->add_option("--kinds", ea.kinds,
                 "A table of 'kind<TAB>file' lines (# comments): root accuracy by kind as well (examples not listed: '(unlisted)')");
  ev->add_option("--only-every", ea.only_every, "Evaluate only examples N, 2N, ... (the complement of --exclude-every)");
  ev->add_flag("--json", ea.json, "Print one JSON object");

  hdcg::cli::BenchArgs ba;
  auto* be = app.add_subcommand("bench", "Fixed workloads: training time, time and factor evaluations per example");
  be->add_option("corpora", ba.corpora, "Corpus folders (default: H2SL's example-34, paper-32 and manipulation from ../shared beside the source tree when run from a build folder there, and the bundled corpus)");
  be->add_option("--repeats", ba.repeats, "Runs per example (the median is kept)")->check(CLI::Range(1, hdcg::EngineOptions::kMaxBeam));
  be->add_option("--beam", ba.beam, "Beam width K")->check(CLI::Range(1, hdcg::EngineOptions::kMaxBeam));
  be->add_flag("--per-example", ba.per_example, "Print every example's figures");
  bool no_generated = false;
  be->add_flag("--no-generated", no_generated, "Skip the generated worlds of 1,000-100,000 constituents");
  be->add_flag("--json", ba.json, "Print one JSON object");
  be->add_flag("--together", ba.together,
               "The corpora are one workload, trained together (H2SL's navigation-groups and navigation-objects-in-groups); "
               "with set-valued kinds, also one example's world grown to 10^4 and 10^5 container constituents");

  int g_regions = 12, g_examples = 10, g_worlds = 1;
  unsigned long long g_seed = 1;
  std::string g_out, g_prefix = "gen";
  auto* gen = app.add_subcommand("generate", "Worlds of N regions and annotated instructions over them (deterministic)");
  gen->add_option("--regions", g_regions, "Regions per world")->check(CLI::Range(1, 1000000));
  gen->add_option("--seed", g_seed, "Random seed");
  gen->add_option("--examples", g_examples, "Examples in all")->check(CLI::Range(0, 1000000));
  gen->add_option("--worlds", g_worlds, "Worlds the examples are spread over")->check(CLI::Range(1, 10000));
  gen->add_option("--prefix", g_prefix, "File-name prefix");
  gen->add_option("--out", g_out, "Output folder")->required();
  std::vector<std::string> g_world_files;
  gen->add_option("--world", g_world_files, "Make examples over these world files instead of new worlds");

  hdcg::cli::ExperimentArgs xa;
  auto* xp = app.add_subcommand("experiment", "The paper's experiments: scaling (Figs. 9-10) and learning-curve (Fig. 11)");
  xp->add_option("which", xa.which, "scaling or learning-curve")->required()->check(CLI::IsMember({"scaling", "learning-curve"}));
  xp->add_option("corpus", xa.corpus, "Corpus folder (default: ../shared/h2sl-corpus/paper-32 beside the source tree when run from a build folder there, else the bundled corpus)");
  xp->add_option("--out", xa.out_dir, "Folder for the CSV, the plots and the summary");
  xp->add_flag("--quick", xa.quick, "A small version (the test suite runs it)");
  xp->add_option("--repeats", xa.repeats, "Repeats per point")->check(CLI::Range(1, hdcg::EngineOptions::kMaxBeam));
  xp->add_option("--seed", xa.seed, "Random seed");
  xp->add_flag("--allow-empty-root", xa.allow_empty_root, "scaling: an empty root when it is the most probable, as the paper's engines answer");
  xp->add_option("--rule-threshold", xa.rule_threshold,
                 "scaling: HDCG skips rule sets below this fraction of the best one's p(P); 0 is the paper's method")
      ->check(finite_range(0.0, 1.0))
      ->capture_default_str();

  hdcg::cli::QueueArgs qa;
  auto* qu = app.add_subcommand("queue", "The annotation queue: raw sentences ranked by what the model does not know");
  qu->require_subcommand(1);
  auto* qnew = qu->add_subcommand("new", "Make a queue from a text file: one sentence a line, or world<TAB>sentence");
  qnew->add_option("--from", qa.from, "The sentences (UTF-8 text; blank lines and # comments skipped)")->required();
  qnew->add_option("--world", qa.world, "The world of the lines without one");
  qnew->add_option("--out", qa.out, "The queue file to write (JSON)")->required();
  qnew->add_option("--seed", qa.seed, "Seed of the queue's random order");
  qnew->add_flag("--force", qa.force, "Replace --out when it exists");
  auto* qrank = qu->add_subcommand("rank", "Score the pending sentences by uncertainty with a model; print them in that order");
  qrank->add_option("queue", qa.queue, "The queue file")->required();
  qrank->add_option("--model", qa.model, "Trained model")->required();
  qrank->add_option("--engine", qa.engine, "hdcg (with DCG's second opinion) or dcg")->check(CLI::IsMember({"dcg", "hdcg"}));
  qrank->add_option("--grammar", qa.grammar, "Grammar for the sentences (default: estimated from the bundled corpus and --corpus)");
  qrank->add_option("--corpus", qa.corpora, "Corpus folders whose trees the grammar is also estimated from");
  qrank->add_flag("--save", qa.save, "Write the scores into the queue file");
  qrank->add_flag("--json", qa.json, "Print one JSON object");
  auto* qstat = qu->add_subcommand("status", "How far a queue has got: entries per state, the next by score");
  qstat->add_option("queue", qa.queue, "The queue file")->required();
  qstat->add_flag("--json", qa.json, "Print one JSON object");
  auto* qsim = qu->add_subcommand("simulate", "Learning curves of annotating by uncertainty, at random and in order (gold revealed)");
  qsim->add_option("corpus", qa.corpora, "Corpus folders (trained on together)")->required();
  qsim->add_option("--seed", qa.seed, "The first seed");
  qsim->add_option("--seeds", qa.seeds, "Seeds (splits) to average over")->check(CLI::Range(1, 100));
  qsim->add_option("--batch", qa.batch, "Examples annotated between retrainings")->check(CLI::Range(1, 100000));
  qsim->add_option("--start", qa.start, "Examples annotated at the start (random)")->check(CLI::Range(1, 100000));
  qsim->add_option("--test-share", qa.test_share, "Share of the corpus held out per seed")->check(finite_range(0.05, 0.8));
  qsim->add_option("--out", qa.out_dir, "Folder for the CSV, the plot and the summary");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // usage: bad input (README "Exit codes")
  }
  auto join = [](const std::vector<std::string>& words) {
    std::string s;
    for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
    return s;
  };
  ia.sentence = join(inf_words);
  an.sentence = join(ann_words);
  pa.sentence = join(parse_words);
  int code = hdcg::cli::reporting(std::cerr, [&]() -> int {
    if (*validate) return hdcg::cli::validate(paths, std::cout, std::cerr);
    if (*convert) return hdcg::cli::convert(paths, to, out_dir, std::cout, std::cerr, convert_force);
    if (*info) return hdcg::cli::info(paths, as_json, std::cout, std::cerr);
    if (*space) return hdcg::cli::space(world, schema, rules, list, std::cout, std::cerr);
    if (*rc) return hdcg::cli::rules_compare(paths, root_union, diffs, std::cout, std::cerr);
    if (*tr) return hdcg::cli::train(ta, std::cout, std::cerr);
    if (*inf) return hdcg::cli::infer(ia, std::cout, std::cerr);
    if (*ann) return hdcg::cli::annotate(an, std::cout, std::cerr);
    if (*agr) return hdcg::cli::agree(agree_a, agree_b, agree_json, std::cout, std::cerr);
    if (*ev) {
      if (ea.folds == 0 && (ea.raw || !ea.train_also.empty())) {
        std::cerr << "eval: --raw and --train-also go with --folds K\n";
        return 1;
      }
      if (ea.folds == 0 && (ea.model.empty() || ev->count("--engine") == 0)) {
        std::cerr << "eval: --model and --engine are required (or --folds K to cross-validate)\n";
        return 1;
      }
      if (ea.folds > 0 && ev->count("--engine") == 0) ea.engine = "";
      return ea.folds > 0 ? hdcg::cli::crossval(ea, std::cout, std::cerr) : hdcg::cli::eval(ea, std::cout, std::cerr);
    }
    if (*gen) return hdcg::cli::generate(g_regions, g_seed, g_examples, g_worlds, g_prefix, g_world_files, g_out, std::cout, std::cerr);
    if (*ps) return hdcg::cli::parse(pa, std::cout, std::cerr);
    if (*pe) return hdcg::cli::parse_eval(pe_paths, pe_sentences, pe_list, pe_with, std::cout, std::cerr);
    if (*xp) return hdcg::cli::experiment(xa, std::cout, std::cerr);
    if (*qu) {
      qa.which = *qnew ? "new" : *qrank ? "rank" : *qstat ? "status" : "simulate";
      return hdcg::cli::queue(qa, std::cout, std::cerr);
    }
    if (*be) {
      ba.generated = !no_generated;
      return hdcg::cli::bench(ba, std::cout, std::cerr);
    }
    return 4;  // no subcommand ran: cannot happen (require_subcommand)
  });
  // Every write to standard output is checked here, once: a full disk or a closed pipe is exit 3, never 0
  // with a truncated result.
  errno = 0;
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    int e = errno;
    // The write that failed may lie far back (errno has moved on since): one byte more says why.
    if (e == 0 && ::write(STDOUT_FILENO, "\n", 1) < 0) e = errno;
    std::cerr << "error: the standard output could not be written" << (e ? std::string(" (") + std::strerror(e) + ")" : "")
              << ": the result is incomplete\n";
    return hdcg::cli::kUnwritable;
  }
  return code;
}
