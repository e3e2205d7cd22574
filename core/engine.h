// engine.h — the three inference engines over one factor model.
//
// [SECTION] Options and results
// [SECTION] Trace
// [SECTION] Grounder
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
//   Addition to the paper's method: EngineOptions::rule_threshold (default
//   0.01) skips a rule set whose p(P) is below that fraction of the best
//   one's. 0 is the paper's HDCG (every set the rule beam keeps is searched);
//   docs/engines.md and docs/experiments report both. The second addition,
//   to every engine: a model none of whose training roots grounds to nothing
//   answers something when its search kept something (below;
//   EngineOptions::allow_empty_root gives the paper's answer).
// - G3 (Tellex et al. 2011): per phrase one variable over the power set of the
//   candidate constituents, one set factor per (set, child context), searched
//   exhaustively. A phrase with more than max_g3_sets sets, or needing more
//   than max_g3_evaluations set factors (contexts x sets), is refused with an
//   EngineError naming the phrase, the count and the limit: it never hangs. The set factor
//   is the product of the same constituent factors, so on spaces G3 can
//   enumerate it returns what an exact DCG returns: the engines differ in
//   search, which is what the paper measures.
// - A phrase is searched in every combination of its children's beam entries
//   when there are at most max_contexts of them (and contexts x K <=
//   max_candidates); otherwise in the most probable ones up to that limit,
//   and InferenceResult::warnings says so. Exact below the limit.
// - A root that grounds to nothing while the tree has phrases under it is an
//   answer, but a doubtful one: InferenceResult::warnings says so. When no
//   training root of the model grounds to nothing, the engines return the best
//   solution they kept whose root grounds to something (the root's beam for
//   DCG and G3, the marginalised solutions for HDCG); when a more probable
//   empty one was passed over, InferenceResult::empty_root_passed_over holds
//   its probability and warnings say so (the confidence, over every solution
//   kept, is then low). Only when every solution kept is empty is the answer
//   nothing. EngineOptions::allow_empty_root turns it off.
// - Options are checked (options_problem): a beam over kMaxBeam is refused
//   with an EngineError naming the limit, never a run out of memory.
// - Every engine counts factor evaluations exactly and times each phrase.
// - A Grounder is built once per (model, schema, world) and is const: call
//   infer() from any number of threads, each with its own Workspace.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

#include "core/budget.h"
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
  long long max_g3_evaluations = 1LL << 26;  // G3 refuses a phrase needing more set factors (contexts x sets)
  long long max_contexts = 4096;    // per phrase: at most this many combinations of the children's beam entries
  long long max_candidates = 1 << 20;  // per phrase: contexts x K at most this (bounds memory for wide beams)
  // Over the whole inference (every pass, every phrase): at most this many candidate assignments are made,
  // then the search is refused naming the beams (a rule beam of 1,000 with a beam of 1,000: 10^10, hours).
  long long max_total_candidates = 1LL << 25;
  // false: when the model's training roots all ground to something (Model::roots_never_empty), the answer is
  // the best solution kept whose root grounds to something, if any was kept; true: the best, empty or not.
  bool allow_empty_root = false;
  bool trace = false;           // record every step (see Trace)
  size_t trace_limit = 2000000; // at most this many trace events: then it stops, saying so
  // At most this many factor events (0: no limit of their own): past it the factors are not recorded but the
  // phrases, contexts, beams and rule sets still are, so every step to the root stays in the trace.
  size_t trace_factor_limit = 0;
  // Bytes the search may hold (core/budget.h): beams, contexts, candidates, HDCG's passes and solutions;
  // the trace gets half of it besides. Over it the search stops with BudgetExceeded naming the sizes.
  size_t memory_budget = kDefaultMemoryBudget;
  // When set, the engines consider only these constituent ids (sorted): the
  // paper's G3 spaces are the individual groundings a corpus subset holds.
  const std::vector<int>* candidates = nullptr;
  static constexpr int kMaxBeam = 10000;  // beam and rule_beam: 1 to this
};
// Why these options cannot run ("" when they can): beams out of 1..kMaxBeam, a threshold outside [0, 1], limits < 1,
// a memory budget under kMinMemoryBudget.
std::string options_problem(const EngineOptions& o);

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

// [SECTION] Trace
// One record per event kind, in the order the engine runs (EngineOptions::trace). `pass`: 0 the symbol pass
// (DCG, G3), 1 HDCG's rule pass, 2+k HDCG's symbol pass over the k-th kept rule set's Γ(P). `phrase`: an index
// into InferenceResult::phrases (post-order). `item`: a constituent id of the grounder's space (passes 0, 2+)
// or a rule id of its rule space (pass 1).
struct TracePhrase {       // a phrase's factors begin (in this pass)
  int pass = 0, phrase = 0;
};
struct TraceContext {      // one combination of the children's beam entries
  int pass = 0, phrase = 0;
  std::vector<int> child_entries;  // which entry of each child's beam (children in order)
};
struct TraceFactor {       // one factor evaluated in the current context
  int pass = 0, phrase = 0, item = 0;
  double p_true = 0;       // p(φ = true)
};
struct TraceBeam {         // what the phrase kept: its K best assignments, best first
  int pass = 0, phrase = 0;
  std::vector<BeamEntry> entries;
  long long factor_evaluations = 0;  // the phrase's in this pass, recorded or not (G3: its 2^n set factors, not the n factor events)
};
struct TraceRuleSet {      // HDCG: a rule set P from the rule pass's root beam, kept or skipped
  std::vector<int> rules;  // rule ids
  double log_p = 0;        // log p(P) among every set considered
  bool kept = false;       // false: under rule_threshold × the best set's p(P)
  int pass = -1;           // kept: the pass (2+k) that ran over its Γ(P)
  std::vector<int> space;  // kept: Γ(P), constituent ids
};
struct TraceSolution {     // the returned solution's score
  double log_prob = 0;
};
using TraceEvent = std::variant<TracePhrase, TraceContext, TraceFactor, TraceBeam, TraceRuleSet, TraceSolution>;

// Bounded: recording stops at `limit` events or `byte_limit` bytes (inference itself runs to the end)
// and says so. Bytes are the events' payload (core/budget.h's estimate). Past `factor_limit` factor
// events only the factors are left out (factors_truncated); the other events go on being recorded.
struct Trace {
  std::vector<TraceEvent> events;
  size_t limit = 0;          // 0: unbounded
  size_t byte_limit = 0;     // 0: unbounded
  size_t factor_limit = 0;   // 0: factors bounded by the two limits above only
  size_t bytes = 0;          // held by `events`
  size_t factors = 0;        // TraceFactor events held
  bool truncated = false;
  bool factors_truncated = false;
  bool add(TraceEvent e);    // false once a limit is reached (truncated), or for a factor past factor_limit
  // Whether a factor event would be kept (false: factors_truncated), before making one: the engines' loop
  // over 10^7 factors pays one test past the limit.
  bool takes_factor() {
    if (factor_limit && factors >= factor_limit) factors_truncated = true;
    return !truncated && !factors_truncated;
  }
  bool empty() const { return events.empty(); }
  size_t size() const { return events.size(); }
  std::string message() const;  // "" or why the trace is incomplete, naming the limit
};

struct InferenceResult {
  Engine engine = Engine::DCG;
  std::vector<PhraseResult> phrases;    // post-order, the root last
  std::vector<Constituent> groundings;  // Γ*: the root's chosen constituents
  double log_prob = 0;                  // of the returned solution (HDCG: log Σ p(Φ|P)p(P))
  long long factor_evaluations = 0;
  double cpu_seconds = 0;
  int space_size = 0;                   // |Γ(Υ)|
  std::vector<ReducedSpace> reduced;    // HDCG only
  int best_reduced = -1;                // HDCG: the rule set whose pass gave the returned solution (index into reduced)
  struct Solution {                     // HDCG: a distinct solution Φ and its marginalised score (Eq. 4)
    std::vector<int> root;              // the root's constituents
    double log_prob = 0;                // log Σ_P p(Φ|P) p(P)
    std::vector<int> from;              // the rule sets (indices into reduced) whose passes found it
  };
  std::vector<Solution> solutions;      // HDCG: best first; DCG/G3: the root's beam
  // When a more probable solution whose root grounds to nothing was passed over (EngineOptions::allow_empty_root):
  // its log probability (HDCG: marginalised); nullopt when none was.
  std::optional<double> empty_root_passed_over;
  Trace trace;                          // when EngineOptions::trace
  std::vector<std::string> warnings;    // a search cut short by a limit (each once, naming it), an empty root, a whole type: doubtful answers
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
// The answer's confidence: the share of the kept solutions' probability whose root is the returned root
// (over the root's beam for DCG/G3, over the marginalised solutions for HDCG); 0 when nothing was kept.
// Only the kept solutions are normalised over, so it is an upper bound: calibration is measured, not assumed.
double answer_confidence(const InferenceResult& r);

// [SECTION] Doubtful answers
// The root names every entity of one type (two or more: "goal(r2) goal(r3)", both kitchens) although the
// tree narrows the phrase (an NP with a PP or a relative clause after its head, or a superlative word):
// the relation or the superlative contributed nothing, and InferenceResult::warnings says so, naming the
// phrase. Only roots whose constituents each take one entity and nothing else (goal, region, object) are
// judged. The index is the world's entities by id and how many of each (class, type) there are.
struct EntityTypeIndex {
  std::unordered_map<std::string, std::string> type_of;  // id -> "region kitchen" (class and type)
  std::unordered_map<std::string, int> count;            // "region kitchen" -> 2
  static EntityTypeIndex of(const World& w);
};
std::string whole_type_doubt(const Phrase& tree, const std::vector<Constituent>& root, const EntityTypeIndex& types,
                             const Schema& s);  // the warning, "" when the answer is not of that shape
// The root's entities are all of types other than the one the destination's head noun names: the first PP
// under the root led by to/into/towards/onto ("go to the kitchen adjacent to the office"), its NP's head
// (the last noun of its innermost first NP), a noun naming (through `words`: domain words, WordNet) the
// type of some entity of the world. The answer then is likely the reference ("the office"), not the
// destination: the warning names both; "" when the answer is not of that shape.
std::string destination_type_doubt(const Phrase& tree, const std::vector<Constituent>& root, const EntityTypeIndex& types,
                                   const Schema& s, const std::function<std::vector<std::string>(const Word&)>& words);

// [SECTION] Grounder
// Throws WordNetMissing (core/wordnet.h) when `s` has "wordnet" domains and WordNet's database cannot be opened.
void require_wordnet(const Schema& s);

class Grounder {
 public:
  // Builds Γ(Υ), the rule space and their compiled forms. The model must
  // match the schema (Model::check_schema); throws EngineError otherwise. A
  // schema with "wordnet" domains needs WordNet's database: WordNetMissing.
  // The shared_ptr form holds the model (a model swapped in by training never dangles under a running
  // job); the reference form borrows it: the model must outlive the grounder.
  // `lexicon`: the schema whose word classes the phrases' features use, when `s` is a cut-down copy of it
  // (CompiledSpace::symbols); default `s`.
  Grounder(std::shared_ptr<const Model> m, const Schema& s, const World& w, const Schema* lexicon = nullptr);
  Grounder(const Model& m, const Schema& s, const World& w, const Schema* lexicon = nullptr);
  const Model& model() const { return *model_; }
  const Schema& schema() const { return schema_; }  // the schema the spaces were built from (open domains extended)

  const SymbolSpace& space() const { return space_; }
  const CompiledSpace& compiled_symbols() const { return symbols_; }
  const CompiledSpace& compiled_rules() const { return rules_; }

  InferenceResult infer(const Phrase& tree, Engine e, const EngineOptions& opt, Workspace& ws) const;

  // Why one factor scored as it did: phrase `phrase` (post-order index, as InferenceResult::phrases) of
  // `tree`, its children having expressed `child_sets` (per child, item ids), item `item` of the symbol
  // space (rules = false) or of the rule space (rules = true, HDCG's rule pass). The terms sum to the logit.
  struct Attribution {
    std::string language, grounding;  // the two features' names
    double weight = 0;                // w[l, g]: its share of the logit
  };
  struct Explanation {
    double logit = 0, p_true = 0;
    std::vector<Attribution> terms;   // largest |weight| first
  };
  Explanation explain(const Phrase& tree, int phrase, const std::vector<std::vector<int>>& child_sets, int item, bool rules,
                      Workspace& ws) const;

 private:
  std::shared_ptr<const Model> model_;
  Schema schema_;   // the schema given, its open domains extended by the model's values (Model::schema_for)
  std::optional<Schema> lexicon_;  // the same for the lexicon, when one was given (then schema_ is the cut given)
  SymbolSpace space_;
  CompiledSpace symbols_, rules_;
  EntityTypeIndex types_;  // for whole_type_doubt
};

}  // namespace hdcg
