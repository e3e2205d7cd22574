// engine.h — the three inference engines over one factor model.
//
// [SECTION] Options and results
// [SECTION] Grounder
// [SECTION] Trace
//
// Contract
// - DCG (Howard et al. 2014): phrases bottom-up; per phrase, for each
//   combination of the children's beam entries, every constituent's factor is
//   evaluated once (both values of φ from one score); the K best assignments
//   are kept (exactly: the K best of independent binary choices).
// - HDCG (Eqs. 4-5): the DCG over the rule space with the rule model; the
//   K_ρ best root rule assignments, grouped by the rule set P they express
//   (p(P) summed over them); the DCG over each Γ(P) with the symbol model;
//   each solution scored p(Φ|P)·p(P), identical solutions from different P
//   summed; the best returned.
// - G3 (Tellex et al. 2011): per phrase one variable over the power set of the
//   candidate constituents, one set factor per (set, child context), searched
//   exhaustively. A phrase with more than max_g3_sets sets is refused with an
//   EngineError naming the phrase and the count: it never hangs. The set factor
//   is the product of the same constituent factors, so on spaces G3 can
//   enumerate it returns what an exact DCG returns: the engines differ in
//   search, which is what the paper measures.
// - Every engine counts factor evaluations exactly and times each phrase.
// - A Grounder is built once per (model, schema, world) and is const: call
//   infer() from any number of threads, each with its own Workspace.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/example.h"
#include "core/features.h"
#include "core/model.h"
#include "core/symbols.h"

namespace hdcg {

// [SECTION] Options and results
enum class Engine { DCG, HDCG, G3 };
const char* to_string(Engine e);
Engine engine_from(const std::string& s);  // "dcg" | "hdcg" | "g3"; throws std::invalid_argument

struct EngineOptions {
  int beam = 4;                 // K: assignments kept per phrase
  int rule_beam = 4;            // K_ρ: root rule assignments HDCG expands
  double rule_threshold = 1e-2; // HDCG skips a rule set P with p(P) below this fraction of the best one's (0: none)
  long long max_g3_sets = 1 << 16;  // G3 refuses a phrase with more candidate sets
  bool trace = false;           // record every step (see Trace)
  // When set, the engines consider only these constituent ids (sorted): the
  // paper's G3 spaces are the individual groundings a corpus subset holds.
  const std::vector<int>* candidates = nullptr;
};

struct EngineError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BeamEntry {
  double log_prob = 0;      // log of the product of factor probabilities, children included
  std::vector<int> on;      // constituent ids (in the grounder's space) with φ = true, sorted
  std::vector<int> child;   // which entry of each child's beam this extends
};

struct PhraseResult {
  std::string label, text;
  int depth = 0;
  std::vector<BeamEntry> beam;          // best first (for HDCG: the winning Γ(P)'s pass)
  std::vector<int> chosen;              // ids expressed in the returned solution
  std::vector<Rule> rules;              // HDCG: rules this phrase expressed in the rule pass
  long long factor_evaluations = 0;     // all passes
  long long rule_evaluations = 0;       // HDCG: of which the rule pass
  double cpu_seconds = 0;
};

struct ReducedSpace {                   // HDCG: one rule set P and what it gave
  std::vector<Rule> rules;
  double log_p_rules = 0;               // log p(P)
  int size = 0;                         // |Γ(P)|
  double best_log_prob = 0;             // log p(Φ*|P) of its best solution
  std::vector<int> root;                // that solution's root set
  long long factor_evaluations = 0;
};

struct TraceEvent {
  enum class Type { Phrase, Context, Factor, Beam, RulePass, Reduced } type;
  int phrase = -1;                      // index into InferenceResult::phrases (post-order)
  int pass = 0;                         // 0 symbol pass (DCG), 1 rule pass, 2+k HDCG's k-th Γ(P)
  int item = -1;                        // constituent or rule id (Factor)
  double value = 0;                     // p(φ = true) (Factor), log p (Beam), log p(P) (Reduced)
  std::vector<int> ids;                 // child combination (Context), beam sets (Beam), Γ(P) (Reduced)
};
using Trace = std::vector<TraceEvent>;

struct InferenceResult {
  Engine engine = Engine::DCG;
  std::vector<PhraseResult> phrases;    // post-order, the root last
  std::vector<Constituent> groundings;  // Γ*: the root's chosen constituents
  double log_prob = 0;                  // of the returned solution (HDCG: log Σ p(Φ|P)p(P))
  long long factor_evaluations = 0;
  double cpu_seconds = 0;
  int space_size = 0;                   // |Γ(Υ)|
  std::vector<ReducedSpace> reduced;    // HDCG only
  Trace trace;                          // when EngineOptions::trace
  const PhraseResult& root() const { return phrases.back(); }
};

// H2SL's two accuracies for one inference against an annotated tree: the
// root's set equals the annotated one; every phrase's set does. Compared as
// constituent ids of the grounder's space (an annotation outside it is wrong).
struct Correctness {
  bool root = false;
  bool complete = false;
};
Correctness score(const InferenceResult& r, const SymbolSpace& space, const Phrase& gold);

// [SECTION] Grounder
class Grounder {
 public:
  // Builds Γ(Υ), the rule space and their compiled forms. The model must
  // match the schema (Model::check_schema); throws EngineError otherwise.
  Grounder(const Model& m, const Schema& s, const World& w);

  const SymbolSpace& space() const { return space_; }
  const CompiledSpace& compiled_symbols() const { return symbols_; }
  const CompiledSpace& compiled_rules() const { return rules_; }

  InferenceResult infer(const Phrase& tree, Engine e, const EngineOptions& opt, Workspace& ws) const;

 private:
  const Model& model_;
  const Schema& schema_;
  SymbolSpace space_;
  CompiledSpace symbols_, rules_;
};

}  // namespace hdcg
