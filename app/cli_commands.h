// cli_commands.h — the headless commands, as plain functions of parsed options.
// cli_main.cpp owns the argument parsing (CLI11); these own the work. Each
// returns the process exit code and writes results to `out`, messages to `err`.
#pragma once

#include "core/budget.h"

#include <iosfwd>
#include <string>
#include <vector>

#include "core/engine.h"
#include "core/model.h"
#include "core/parser.h"

namespace hdcg::cli {

// validate: 0 clean, 1 problems found, 2 a file could not be read.
int validate(const std::vector<std::string>& paths, std::ostream& out, std::ostream& err);
// convert: writes one file per example into out_dir; 0 when all converted.
// Never over one of its inputs unless force.
int convert(const std::vector<std::string>& paths, const std::string& to, const std::string& out_dir,
            std::ostream& out, std::ostream& err, bool force = false);
// info: per example phrases, words, constituents, rules; --json for machines.
int info(const std::vector<std::string>& paths, bool as_json, std::ostream& out, std::ostream& err);
// space: the symbol space of a world under a schema, optionally reduced by rules.
int space(const std::string& world_path, const std::string& schema, const std::vector<std::string>& rules,
          bool list, std::ostream& out, std::ostream& err);
// rules-compare: derived rules vs H2SL's rule_examples/.
int rules_compare(const std::vector<std::string>& dirs, bool root_union, bool show_differences, std::ostream& out,
                  std::ostream& err);

}  // namespace hdcg::cli

namespace hdcg::cli {

struct TrainArgs {
  std::vector<std::string> corpus;
  std::string out;
  std::string engine = "hdcg";  // dcg: the symbol model only
  TrainOptions options;          // the flags of core/train_options.h's table
  int exclude_every = 0;        // leave out the examples numbered N, 2N, ... (1-based, sorted)
  bool force = false;           // --force: --out may replace one of the corpus's files
};
int train(const TrainArgs& a, std::ostream& out, std::ostream& err);

struct InferArgs {
  long long memory_mib = static_cast<long long>(kDefaultMemoryBudget >> 20);  // --memory: the search budget (core/budget.h)
  std::string model, example, world, tree, schema;
  std::string sentence, grammar;  // raw text, parsed with the PCFG
  std::string engine = "hdcg";
  int beam = 4, rule_beam = 4;
  double rule_threshold = 1e-2;
  bool allow_empty_root = false;  // --allow-empty-root (EngineOptions::allow_empty_root)
  bool json = false;
  bool trace = false;        // --trace: the engine's trace in the JSON
  long long trace_limit = 2000000;
  long long trace_factor_limit = 0;  // 0: the factors bounded by trace_limit only
  std::string dot, graph;    // --dot FILE, --graph dcg|hdcg-rules|hdcg-symbols
  bool active_only = false;  // --active-only: the graph's active part
  // --explain C (repeatable): why the symbol model scored constituent C as it did at one phrase (--explain-phrase,
  // 0-based in the order infer prints the phrases, post-order; default the root), its children having expressed what the engine chose for
  // them, or (--explain-context gold, with --example) what the annotation says they express.
  std::vector<std::string> explain;
  int explain_phrase = -1;
  std::string explain_context = "inferred";
};
int infer(const InferArgs& a, std::ostream& out, std::ostream& err);
// Reads the model and the engine name (HDCG needs a rule model); 0, or the exit code after a message.
int load_model(const std::string& path, const std::string& engine_name, Model& m, Engine& engine, std::ostream& err);

struct EvalArgs {
  long long memory_mib = static_cast<long long>(kDefaultMemoryBudget >> 20);  // --memory: the search budget (core/budget.h)
  std::vector<std::string> corpus;
  std::string model;
  std::string engine = "hdcg";
  int beam = 4, rule_beam = 4;
  double rule_threshold = 1e-2;
  bool allow_empty_root = false;  // --allow-empty-root (EngineOptions::allow_empty_root)
  int only_every = 0;           // evaluate only the examples numbered N, 2N, ...
  int folds = 0;                // K-fold cross-validation: train per fold, no --model
  // With --folds: λ chosen per fold among these by inner cross-validation on its training part (one value: fixed).
  std::vector<double> lambdas = {0.005, 0.02, 0.1, 0.5, 2};
  bool json = false;
  std::string csv;              // also write one row per example (and engine) to this file
  std::vector<std::string> train_also;  // with --folds: in every fold's training part, never tested
  bool raw = false;             // with --folds: held-out examples parsed from their instruction (end to end)
  std::string kinds;            // a table of `kind<TAB>file` lines (corpus/kinds.h): root accuracy by kind too
};
int eval(const EvalArgs& a, std::ostream& out, std::ostream& err);
// eval --folds K: trains on K-1 folds, tests on the K-th, for every fold.
int crossval(const EvalArgs& a, std::ostream& out, std::ostream& err);

}  // namespace hdcg::cli

namespace hdcg::cli {

struct BenchArgs {
  std::vector<std::string> corpora;  // default: the shared H2SL corpora present, and the bundled corpus
  int repeats = 5;
  int beam = 4;
  bool json = false;
  bool per_example = false;
  bool generated = true;             // also generated worlds of 1,000 / 10,000 / 100,000 constituents
  bool together = false;             // the corpora are one workload, trained together (H2SL's two navigation corpora)
};
int bench(const BenchArgs& a, std::ostream& out, std::ostream& err);

}  // namespace hdcg::cli

namespace hdcg::cli {
// generate: worlds of N regions and annotated instructions over them.
int generate(int regions, unsigned long long seed, int examples, int worlds, const std::string& prefix,
             const std::vector<std::string>& world_files, const std::string& out_dir, std::ostream& out,
             std::ostream& err);
}  // namespace hdcg::cli

namespace hdcg::cli {
struct ParseArgs {
  long long memory_mib = static_cast<long long>(kDefaultMemoryBudget >> 20);  // --memory: the search budget (core/budget.h)
  std::string sentence, grammar, save;
  std::vector<std::string> corpora;  // trees to estimate from, besides the bundled corpus
  int n = 1;
};
int parse(const ParseArgs& a, std::ostream& out, std::ostream& err);
// Leave-one-out labelled bracket F1 over corpora.
// parse-eval: leave-one-out bracket F1 per corpus; with `sentences` (a file, one a line, # comments) instead
// how the grammar of all the corpora parses those raw sentences (exact, by which backoff step, none).
// `with`: corpora whose trees join every leave-one-out grammar, never scored.
int parse_eval(const std::vector<std::string>& corpora, const std::string& sentences, bool list, const std::vector<std::string>& with,
               std::ostream& out, std::ostream& err);
// The grammar for raw sentences: --grammar, or estimated from the bundled corpus (+ corpora).
Pcfg load_grammar(const std::string& grammar, const std::vector<std::string>& corpora);
}  // namespace hdcg::cli

namespace hdcg::cli {
struct ExperimentArgs {
  std::string which;     // "scaling" | "learning-curve"
  std::string corpus;    // default: ../shared/h2sl-corpus/paper-32, else the bundled corpus
  std::string out_dir = "experiment-out";
  bool quick = false;
  int repeats = 0;       // 0: the experiment's default
  unsigned long long seed = 1;
  double rule_threshold = 1e-2;  // scaling: HDCG's rule-set threshold (0: the paper's method)
  bool allow_empty_root = false; // scaling: an empty root when it is the most probable (the paper's engines)
};
int experiment(const ExperimentArgs& a, std::ostream& out, std::ostream& err);
}  // namespace hdcg::cli

namespace hdcg::cli {
// annotate: a model's proposals for raw sentences, written as unreviewed examples.
struct AnnotateArgs {
  std::string model, world, schema, grammar;
  std::string sentence;  // one sentence, --out a file; or
  std::string from;      // one sentence per line, --out a folder
  std::string out;
  std::string engine = "hdcg";
  bool force = false;  // --force: --out may replace an existing file or an input (the world)
};
int annotate(const AnnotateArgs& a, std::ostream& out, std::ostream& err);
// agree: inter-annotator agreement between two annotations (files or folders) of the same examples.
int agree(const std::string& a, const std::string& b, bool as_json, std::ostream& out, std::ostream& err);
}  // namespace hdcg::cli

namespace hdcg::cli {
// queue new|rank|status|simulate: the annotation queue (corpus/queue.h, annotator/annotation_queue.h).
struct QueueArgs {
  std::string which;                 // "new" | "rank" | "status" | "simulate"
  std::string queue;                 // Q.json (rank, status)
  std::string from, world, out;      // new: the sentences, the default world, the queue to write
  unsigned long long seed = 1;       // new: the random order's; simulate: the first seed
  bool force = false;                // new: --out may replace a file
  std::string model, grammar;        // rank
  std::vector<std::string> corpora;  // rank: the grammar's corpora (with the bundled one); simulate: the corpus
  std::string engine = "hdcg";
  bool json = false;
  bool save = false;                 // rank: write the scores into the queue
  int seeds = 3, batch = 10, start = 5;  // simulate
  double test_share = 0.2;
  std::string out_dir = "queue-simulation";
};
int queue(const QueueArgs& a, std::ostream& out, std::ostream& err);
}  // namespace hdcg::cli
