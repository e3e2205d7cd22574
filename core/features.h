// features.h — the log-linear factor's features, compiled for speed.
//
// [SECTION] Templates
// [SECTION] Vocabularies and weights
// [SECTION] Compiled spaces
// [SECTION] Phrase and child context
// [SECTION] Attribution
//
// Contract
// - A factor p(φ | γ, λ, Φc, Γc, Υ) is a logistic function of a score
//   s = Σ_{l ∈ L(λ)} Σ_{g ∈ G(γ, ctx)} w[l, g]: every language feature l of the
//   phrase conjoined with every grounding feature g of the constituent in its
//   child context. p(φ = true) = σ(s), p(φ = false) = σ(−s). (This is the
//   two-valued form w·f(φ, x) with the φ = false weights tied to zero; with L2
//   the two are the same model.)
// - Feature templates are declared once (name, help); the strings they produce
//   are interned into a Vocab. Weights are one dense |L| × |G| array, so a
//   phrase precomputes u[g] = Σ_l w[l, g] and a factor evaluation is a handful
//   of array reads: s = Σ_{g ∈ G(γ, ctx)} u[g].
// - A CompiledSpace turns a symbol space (or a rule space) into flat arrays of
//   static feature ids plus what the context features need. It is immutable;
//   many threads may evaluate against it, each with its own Workspace.
// - The features come in families (core/features/families.h: the children's context, word identity,
//   word classes, geometry, counts, ranks and superlatives, sets and containers); each family's
//   header says what it computes per world, per phrase, per context and per factor.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/features/families.h"
#include "core/language.h"
#include "core/symbols.h"

namespace hdcg {

// [SECTION] Templates
const std::vector<FeatureTemplate>& language_templates();   // bias, word, word_pos, pos, label, ..., by family
const std::vector<FeatureTemplate>& grounding_templates();  // kind, arg values, child_expressed, ..., by family

// [SECTION] Vocabularies and weights
class Vocab {
 public:
  int intern(const std::string& s);          // id, adding s when new
  int find(const std::string& s) const;      // -1 when absent
  int size() const { return static_cast<int>(strings_.size()); }
  const std::string& operator[](int id) const { return strings_[id]; }
  const std::vector<std::string>& strings() const { return strings_; }

 private:
  std::vector<std::string> strings_;
  std::unordered_map<std::string, int> index_;
};

FeatureIdFn growing(Vocab& v);          // interns
FeatureIdFn lookup(const Vocab& v);     // -1 for unknown strings: the feature is dropped

// One log-linear model: the symbol model or the rule model.
struct FactorModel {
  Vocab lang;                 // language feature strings
  Vocab ground;               // grounding feature strings
  std::vector<double> w;      // lang.size() × ground.size(), row-major by language feature
  void resize_weights() { w.assign(static_cast<size_t>(lang.size()) * ground.size(), 0.0); }
  size_t weight_count() const { return w.size(); }
};

// [SECTION] Compiled spaces
// Context-feature ids (in the ground vocab, -1 when unknown) of one kind (or rule category), by family.
struct KindFeatures {
  family::Children::Ids children;
  family::Words::Ids words;
  family::Geometry::Ids geometry;
  family::Counts::Ids counts;
  family::Ranks::Ids ranks;
  family::Sets::Ids sets;
  unsigned arg_domains[kMaxKindArgs] = {};  // bit d: the argument's values are of schema domain d
};

class CompiledSpace {
 public:
  // Symbol space of (schema, world); `ground` names the grounding features. The word classes (Domain::words,
  // Domain::wordnet) come from `lexicon` when given, else from `s`: a space cut down to some symbols (the
  // experiments' subsets) keeps the whole schema's classes, so a phrase's features do not depend on the cut.
  static CompiledSpace symbols(const Schema& s, const World& w, const SymbolSpace& sp, const FeatureIdFn& ground,
                               const Schema* lexicon = nullptr);
  // Rule space: each rule is an item of kind "its category" with one value argument.
  static CompiledSpace rules(const Schema& s, const World& w, const RuleSpace& rs, const FeatureIdFn& ground,
                             const Schema* lexicon = nullptr);

  // Items and their static features (the ranks last: Item::rank_feats).
  int size() const { return static_cast<int>(items_.size()); }
  const Item& item(int i) const { return items_[i]; }
  const int* static_begin(int i) const { return static_feats_.data() + static_off_[i]; }
  const int* static_end(int i) const { return static_feats_.data() + static_off_[i + 1]; }
  const KindFeatures& kind_features(int k) const { return kind_feats_[k]; }
  int kind_count() const { return static_cast<int>(kind_feats_.size()); }  // kinds (symbols) or rule categories (rules)

  // Values: every schema value, the world's types and colours, the sets' counts.
  int value_id(const std::string& v) const;          // -1 when the space has no such value
  const std::string& value(int id) const { return values_[id]; }
  int value_count() const { return static_cast<int>(values_.size()); }
  unsigned value_domains(int v) const { return value_domains_[static_cast<size_t>(v)]; }  // the schema domains (bits) v is of
  int value_int(int v) const { return value_int_[static_cast<size_t>(v)]; }  // the value as a positive integer, else 0
  unsigned index_domains() const { return index_domains_; }  // the domains (bits) named "index"

  // Word classes (core/features/classes.h).
  int value_of_stem(const std::string& stem) const;  // the value whose Snowball stem this is; -1 when none
  // The values a word names through the schema's domain words (Domain::words); empty when none.
  const std::vector<int>& values_named_by(const std::string& lower_word) const;
  // The values a noun names through WordNet (Domain::wordnet: "desk" names table), only for words no
  // domain word names: the values it is nearest to (core/wordnet.h), both when two tie, none when more do.
  const std::vector<int>& values_related_to(const std::string& lower_noun) const;
  // Both, for a word with its part-of-speech tag: WordNet's only for a noun (NN*) no domain word names.
  std::vector<int> values_of_word(const std::string& lower_word, const std::string& pos) const;

  // Entities: the world's, then the sets (ArgSpec::Type::EntitySet), numbered after them.
  int entity_count() const { return static_cast<int>(entity_type_.size()); }
  int entity_type_value(int e) const { return entity_type_[static_cast<size_t>(e)]; }
  bool is_set(int e) const { return e >= real_entities_; }
  const family::Sets::SetInfo& set_info(int e) const { return sets_.sets[static_cast<size_t>(e - real_entities_)]; }
  bool is_robot(int e) const;  // the robot, a part of it, or a set of its parts ("the robot": H2SL's two hands)

  // Geometry, judged from the robot's viewpoint (DESIGN.md §6).
  bool relation_holds(int relation_value, int a, int b) const { return family::Geometry::relation_holds(geometry_, relation_value, a, b); }
  // Ranks (core/features/ranks.h). The axes (bits 1 near, 2 far, 4 left, 8 right) on which e is the n-th
  // of its class and type (1: the extreme); 0 when it has no peers.
  unsigned axes_at_rank(int e, int n) const { return family::Ranks::axes_at_rank(ranks_, e, n); }
  unsigned extreme_axes(int e) const { return axes_at_rank(e, 1); }
  int axis_rank(int e, int b) const { return ranks_.axis_rank[static_cast<size_t>(e)][static_cast<size_t>(b)]; }
  bool has_peers(int e) const { return ranks_.peers[static_cast<size_t>(e)] != 0; }
  // e is the middle one (or two) of 3+ of its class and type along their principal axis ("the two middle").
  bool central(int e) const { return ranks_.central[static_cast<size_t>(e)] != 0; }
  // a's 1-based rank among the entities of its class and type by distance to entity b (b left out): [0]
  // nearest first, [1] farthest first; {0, 0} for a set, the robot, a == b, or fewer than two of a's type
  // besides b. A table up to kMaxReferenceRanked world entities (|E|^2 cells, filled when the space is
  // compiled); counted on the fly over a's peers beyond that.
  static constexpr int kMaxReferenceRanked = family::Ranks::kMaxReferenceRanked;
  std::array<uint8_t, 2> reference_rank(int a, int b) const { return family::Ranks::reference_rank(ranks_, geometry_.centres, a, b); }

  // Each family's per-world tables.
  const family::Children::Tables& children_tables() const { return children_; }
  const family::Classes::Tables& classes_tables() const { return classes_; }
  const family::Geometry::Tables& geometry_tables() const { return geometry_; }
  const family::Counts::Tables& counts_tables() const { return counts_; }
  const family::Ranks::Tables& ranks_tables() const { return ranks_; }
  const family::Sets::Tables& sets_tables() const { return sets_; }

 private:
  friend struct family::Children;
  friend struct family::Words;
  friend struct family::Classes;
  friend struct family::Geometry;
  friend struct family::Counts;
  friend struct family::Ranks;
  friend struct family::Sets;
  std::vector<Item> items_;
  std::vector<int> static_off_, static_feats_;
  std::vector<KindFeatures> kind_feats_;
  std::vector<std::string> values_;
  std::unordered_map<std::string, int> value_index_;
  std::vector<unsigned> value_domains_;  // per value id
  std::vector<int> value_int_;           // per value id
  unsigned index_domains_ = 0;
  std::vector<int> entity_type_;         // per entity (sets too): its type's value
  int real_entities_ = 0;
  family::Children::Tables children_;
  family::Classes::Tables classes_;
  family::Geometry::Tables geometry_;
  family::Counts::Tables counts_;
  family::Ranks::Tables ranks_;
  family::Sets::Tables sets_;
  int intern_value(const std::string& v);
  void world_entities(const World& w, bool world_frame);  // entity types, geometry, entity bits
  void add_entity(Vec2 centre, double radius, int type);   // a set's entity, after the world's
  // names: per kind; nargs, set_args, entity_args: per kind, its argument count and the bits of its set
  // and entity arguments. Every family names its features.
  void finish_kinds(const std::vector<std::string>& names, const std::vector<int>& nargs, const std::vector<unsigned>& set_args,
                    const std::vector<unsigned>& entity_args, const FeatureIdFn& ground);
  void finish_values(const Schema& s, const World& w);  // index domains; every family's finish()
};

// [SECTION] Phrase and child context
// What a phrase contributes: its language feature ids (in the lang vocab) and each family's reading.
struct PhraseFeatures {
  std::vector<int> lang;
  family::Children::Phrase children;  // has_children
  family::Words::Phrase words;        // the values its own words, its subtree's and its head's words name
  family::Counts::Phrase counts;      // the count said with the head; a singular head
  family::Ranks::Phrase ranks;        // superlatives, ordinals, what a reference may measure
};
// The English word of a whole number: "seven" for 7 (1-19 and the tens to 90; "" otherwise).
std::string cardinal_word(int n);
// The rank an ordinal word names ("second", "2nd": 2; up to 10), or 0 for any other word.
int ordinal_of(const std::string& lower_word);
// The axis an English superlative names, as bits: 1 nearest/closest, 2 farthest/furthest/last, 4 leftmost,
// 8 rightmost; 0 for any other word. Shared by every word of an axis, so paraphrases mean the same.
unsigned superlative_axis(const std::string& lower_word);
PhraseFeatures phrase_features(const Phrase& p, const FeatureIdFn& lang, const CompiledSpace& cs);
std::vector<std::string> language_feature_strings(const Phrase& p);
// The same, with the words of a class (Domain::words) standing as names=<value> instead of themselves.
std::vector<std::string> language_feature_strings(const Phrase& p, const CompiledSpace* cs);

// Scratch space for evaluating factors; one per thread. Sized on first use. Each family's context.
struct Workspace {
  std::vector<double> u;              // Σ_l w[l, g] for the current phrase (when computed here)
  const double* u_ptr = nullptr;      // the u in use: ws.u, or a caller's cached copy
  family::Children::Context children;
  family::Words::Context words;
  family::Geometry::Context geometry;
  family::Counts::Context counts;
  family::Ranks::Context ranks;
  family::Sets::Context sets;
  std::vector<int> feats;             // the last evaluated item's grounding features
};

// The items' static rank features are off in the current phrase and context (family::Ranks::dropped):
// a superlative phrase, one measured from a reference, a child that names a rank, or the head's
// superlative beside a set a child chose (training drops them too).
inline bool ranks_dropped(const Workspace& ws) { return family::Ranks::dropped(ws.ranks, ws.sets.child_sets); }
// Prepares ws for one phrase: u from the weights, and each family's reading of the phrase.
void begin_phrase(const FactorModel& m, const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws);
// The same with a u computed earlier (phrase_weights): HDCG's passes over Γ(P) share one per phrase.
void begin_phrase(const std::vector<double>& u, const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws);
std::vector<double> phrase_weights(const FactorModel& m, const PhraseFeatures& pf);  // u[g] = Σ_l w[l, g]
// Sets the child context: the items (ids into cs) the children expressed; after begin_phrase for the same phrase.
void begin_context(const CompiledSpace& cs, const std::vector<const std::vector<int>*>& child_sets, Workspace& ws);
// The grounding feature ids of item i in the current context, into ws.feats: the static ones first
// (less the ranks when dropped), the children's kinds last.
void item_features(const CompiledSpace& cs, int i, Workspace& ws);
// The factor's score s for item i (uses ws.u): log-odds of φ = true.
double item_score(const CompiledSpace& cs, int i, const Workspace& ws);

// [SECTION] Attribution
// What a factor's score is made of: one term w[l, g] per language feature l of the phrase and grounding
// feature g of item i in the current context (after begin_phrase with `m` and begin_context). The terms
// sum to item_score, the logit of p(φ = true). Largest |weight| first.
struct Contribution {
  int lang = -1, ground = -1;  // ids in m.lang and m.ground
  double weight = 0;
};
std::vector<Contribution> explain(const FactorModel& m, const CompiledSpace& cs, const PhraseFeatures& pf, int i, Workspace& ws);

}  // namespace hdcg
