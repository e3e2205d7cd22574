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
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/language.h"
#include "core/symbols.h"

namespace hdcg {

// [SECTION] Templates
struct FeatureTemplate {
  const char* name;
  const char* help;
};
const std::vector<FeatureTemplate>& language_templates();   // bias, word, word_pos, pos, label, ...
const std::vector<FeatureTemplate>& grounding_templates();  // kind, arg values, child_expressed, ...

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

// How a compiler names features: grow a vocab (training) or look up in one (inference).
using FeatureIdFn = std::function<int(const std::string&)>;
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
// An item of a compiled space: a constituent (symbol model) or a rule (rule model).
struct Item {
  int16_t kind = 0;         // schema kind (symbols) or rule category (rules)
  int8_t nargs = 0;
  uint8_t entity_mask = 0;  // bit a set: argument a is an entity index; else a value id
  int32_t arg[kMaxKindArgs] = {};
  int16_t relation_arg = -1;  // the argument holding a spatial relation, if any
  int16_t rank_feats = 0;     // the last this many static features are ranks (off in a superlative phrase)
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

  int size() const { return static_cast<int>(items_.size()); }
  const Item& item(int i) const { return items_[i]; }
  const int* static_begin(int i) const { return static_feats_.data() + static_off_[i]; }
  const int* static_end(int i) const { return static_feats_.data() + static_off_[i + 1]; }
  int value_id(const std::string& v) const;        // -1 when the space has no such value
  int value_of_stem(const std::string& stem) const;  // the value whose Snowball stem this is; -1 when none
  // The values a word names through the schema's domain words (Domain::words); empty when none.
  const std::vector<int>& values_named_by(const std::string& lower_word) const;
  // The values a noun names through WordNet (Domain::wordnet: "desk" names table), only for words no
  // domain word names: the values it is nearest to (core/wordnet.h), both when two tie, none when more do.
  const std::vector<int>& values_related_to(const std::string& lower_noun) const;
  // Both, for a word with its part-of-speech tag: WordNet's only for a noun (NN*) no domain word names.
  std::vector<int> values_of_word(const std::string& lower_word, const std::string& pos) const;
  const std::string& value(int id) const { return values_[id]; }
  int value_count() const { return static_cast<int>(values_.size()); }
  int entity_count() const { return static_cast<int>(centres_.size()); }
  int entity_type_value(int e) const { return entity_type_[e]; }
  bool is_robot(int e) const;  // the robot, a part of it, or a set of its parts ("the robot": H2SL's two hands)
  // Context-feature ids (in the ground vocab, -1 when unknown), per kind and argument.
  struct KindFeatures {
    int child_expressed = -1, children_empty = -1;
    std::vector<int> refmask;      // by bitmask of referenced arguments
    std::vector<int> child_kind;   // by kind a child expressed
    int referenced[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};
    int word_is[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};
    int yield_is[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};
    int in_child_relation[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};
    int superlative_named[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // the extreme the phrase's superlative names
    int superlative_other[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // another entity of its type, in a superlative phrase
    int yield_other[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // the subtree's words name another value of the argument's domain
    // Sets (ArgSpec::Type::EntitySet) and their members, in the children's context:
    int members_expressed[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // set: its members are the objects of its type the children expressed
    int within_child_set[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};   // set: a proper part of a set a child expressed
    int count_named[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};        // set: the subtree's words name its member count ("four chairs")
    int count_other[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};        // set: they name another number
    int count_referenced[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};   // set: a child expressed its count as a value (number(4))
    int extreme_named[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};      // set: its members are the first of their set (or type) on the axis named ("the two closest")
    int extreme_other[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};      // set: they are not, when an axis is named
    int cooccurs[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // value: an entity of the world has it and a value a child referenced (cone: orange)
    int ordinal_named[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // index value: the phrase's own ordinal names it ("fourth": 4)
    int ordinal_other[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // index value: the phrase's ordinal names another
    int in_child_set[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};       // entity: a member of a set a child expressed
    int counted_member_named[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // entity: in a closed line/group of the count a child named
    int counted_member_other[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // entity: not, when a child named a count
    int set_rank_named[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};     // entity: the n-th member on the axis named ("the second from the left")
    int set_rank_other[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};     // entity: another member, when an axis is named
    int ref_superlative_named[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // entity: the nearest/farthest of its type to a reference ("closest to the lobby")
    int ref_superlative_other[kMaxKindArgs] = {-1, -1, -1, -1, -1, -1};  // entity: another of its type, in such a phrase
    unsigned arg_domains[kMaxKindArgs] = {};  // bit d: the argument's values are of schema domain d
  };
  // The axes (superlative_axis bits) on which entity e is the extreme of its class and type; 0 when it
  // has no peers of its type.
  unsigned extreme_axes(int e) const;
  // The axes on which e is the n-th (1: the extreme; "the second nearest": n = 2) of its class and type.
  unsigned axes_at_rank(int e, int n) const;
  // e's 1-based rank on axis bit b (0 near, 1 far, 2 left, 3 right) among its class and type; 0 without peers.
  int axis_rank(int e, int b) const { return axis_rank_[static_cast<size_t>(e)][static_cast<size_t>(b)]; }
  bool has_peers(int e) const { return peers_[e]; }
  // a's 1-based rank among the entities of its class and type by distance to entity b (b left out): [0]
  // nearest first, [1] farthest first; {0, 0} for a set, the robot, a == b, or fewer than two of a's type
  // besides b. A table up to kMaxReferenceRanked world entities (|E|^2 cells, filled when the space is
  // compiled); counted on the fly over a's peers beyond that.
  static constexpr int kMaxReferenceRanked = 512;
  std::array<uint8_t, 2> reference_rank(int a, int b) const;
  bool distance_relation(int v) const;  // the relation value is near or far (what "closest to", "farthest from" say)
  // e is the middle one (or two) of 3+ of its class and type along their principal axis ("the two middle").
  bool central(int e) const { return central_[static_cast<size_t>(e)]; }
  // Sets (ArgSpec::Type::EntitySet) are entities too, numbered after the world's: a set has a centre and
  // a radius (its members'), the members' type, and what its features need, computed once per world.
  struct SetInfo {
    std::vector<int> members;     // world entity indices, in world order
    uint64_t mask = 0;            // the members' bits in their type's group (entity_bit); 0 for groups over 64
    int group_value = -1;         // the members' type, as a value id
    int count_value = -1;         // the member count as a value id ("4")
    std::vector<std::array<uint8_t, 5>> member_rank;  // per member: ranks nearest, farthest, leftmost, rightmost; middle (1/0)
  };
  bool is_set(int e) const { return e >= real_entities_; }
  const SetInfo& set_info(int e) const { return sets_[static_cast<size_t>(e - real_entities_)]; }
  uint64_t entity_bit(int e) const { return e < real_entities_ ? entity_bit_[static_cast<size_t>(e)] : 0; }
  int value_int(int v) const { return value_int_[static_cast<size_t>(v)]; }  // the value as a positive integer, else 0
  // The direction a container-type value names: 1 row (across the robot's view), 2 column (along it), 4 group; 0 none.
  unsigned line_direction(int v) const { return line_dir_[static_cast<size_t>(v)]; }
  // Per world entity, the sizes (bit k: k members; 63: more) of the closed sets of one type it belongs to,
  // by shape: [0] a line across the robot's view, [1] a line along it, [2] any shape.
  const std::array<uint64_t, 3>& member_counts(int e) const { return member_counts_[static_cast<size_t>(e)]; }
  // The axis a relation value names, as set-rank bits: 1 near/front, 2 far/back, 4 left, 8 right, 16 center; 0 none.
  unsigned relation_axis(int v) const { return relation_axis_[static_cast<size_t>(v)]; }
  // The values some entity has together with value v: a type's colours, a colour's types.
  const std::vector<int>& cooccurring(int v) const { return cooccurring_[static_cast<size_t>(v)]; }
  unsigned index_domains() const { return index_domains_; }  // the domains (bits) named "index"
  const std::vector<std::pair<int, unsigned>>& axis_values() const { return axis_values_; }  // (value, relation_axis) of each relation value
  // Kind-independent word features: a phrase's own word names an enumerated argument's value
  // (value_word_is) or an entity argument's type (entity_word_is), whatever the constituent's kind, so
  // that "behind" learnt to name a relation in "the back" serves the region of "behind the table".
  int value_word_is() const { return value_word_is_; }
  int entity_word_is() const { return entity_word_is_; }
  // The schema domains (bits) a value belongs to.
  unsigned value_domains(int v) const { return value_domains_[v]; }
  const KindFeatures& kind_features(int k) const { return kind_feats_[k]; }
  int kind_count() const { return static_cast<int>(kind_feats_.size()); }  // kinds (symbols) or rule categories (rules)
  // Geometry, judged from the robot's viewpoint (DESIGN.md §6).
  bool relation_holds(int relation_value, int a, int b) const;

 private:
  std::vector<Item> items_;
  std::vector<int> static_off_, static_feats_;
  std::vector<std::string> values_;
  std::unordered_map<std::string, int> value_index_;
  std::unordered_map<std::string, std::vector<int>> named_by_;  // word -> value ids (Domain::words)
  std::unordered_map<std::string, std::vector<int>> related_;   // noun -> value ids (Domain::wordnet)
  std::unordered_map<std::string, int> stem_index_;              // Snowball stem of a value -> its id
  void add_domain_words(const Schema& s, const World& w, const Schema& lexicon);
  std::vector<KindFeatures> kind_feats_;
  // Entities
  std::vector<Vec2> centres_;
  int robot_type_ = -1;  // the value of the robot's type (its parts share it), -1 without a robot
  std::vector<double> radius_;
  std::vector<int> entity_type_;
  std::vector<uint8_t> peers_, central_;
  std::vector<std::array<uint8_t, 4>> axis_rank_;  // per entity, 1-based rank on each axis (0: no peers)
  std::vector<std::array<uint8_t, 2>> ref_rank_;   // reference_rank, ref_n_ x ref_n_, row a (empty over kMaxReferenceRanked)
  int ref_n_ = 0;
  std::vector<int> peer_group_;                     // per world entity: its (class, type) group in peer_members_, -1 for the robot
  std::vector<std::vector<int>> peer_members_;
  int real_entities_ = 0;
  std::vector<SetInfo> sets_;
  std::unordered_map<std::string, int> set_index_;  // set value "a+b" -> its entity index
  std::vector<std::vector<std::string>> set_strings_;  // per set: its static features' suffixes
  std::vector<uint64_t> entity_bit_;
  std::vector<int> value_int_;
  std::vector<uint8_t> relation_axis_;
  std::vector<uint8_t> line_dir_;                         // per value: line_direction
  std::vector<std::array<uint64_t, 3>> member_counts_;    // per world entity: member_counts
  std::vector<std::vector<int>> cooccurring_;  // per value: the values one entity has with it (its type with its colour)
  std::vector<std::pair<int, unsigned>> axis_values_;
  unsigned index_domains_ = 0;
  // The entity index of a set value, computing its geometry and static features' strings the first time.
  int set_entity(const World& w, const std::string& value, const std::unordered_map<std::string, int>& entity_index,
                 std::vector<std::string>& static_strings);
  int value_word_is_ = -1, entity_word_is_ = -1;
  std::vector<unsigned> value_domains_;  // per value id
  Vec2 robot_{0, 0};
  double robot_yaw_ = 0;
  std::vector<int8_t> relation_code_;  // per value id: which geometric relation it names (-1: none)
  int intern_value(const std::string& v);
  // set_args/entity_args: per kind, the bits of its set and entity arguments (their own features).
  void finish_kinds(const std::vector<std::string>& kind_names, const std::vector<int>& nargs, const std::vector<unsigned>& set_args,
                    const std::vector<unsigned>& entity_args, const FeatureIdFn& ground);
  void finish_values(const Schema& s, const World& w);  // index_domains_, axis_values_, cooccurring_
  void set_world(const World& w, bool world_frame);
};

// [SECTION] Phrase and child context
// What a phrase contributes: its language feature ids (in the lang vocab) and
// the space's values its own words and its subtree's words name.
struct PhraseFeatures {
  std::vector<int> lang;
  std::vector<int> word_values;   // value ids named by the phrase's own words (not a compound's modifier: "the hall closet")
  std::vector<int> yield_values;  // value ids named by any word of the subtree (the same)
  int head_count = 0;             // the largest count (not an ordinal; > 1; not only an index) said outside PPs
  bool head_singular = false;     // outside PPs, a singular noun names an entity type, no plural noun and no count ("the farthest block")
  unsigned head_axes = 0;         // the superlatives said outside PPs, below the phrase too ("the two nearest (blocks) in the column")
  int head_rank = 1;              // the ordinal said outside PPs with them ("the second closest (office) to the lab": 2)
  unsigned reference_words = 0;   // nearest/closest (1), farthest/furthest (2) said outside PPs: a superlative a reference may measure
  int complement_child = -1;      // with such a word of the phrase's own, its child PP led by to/from ("the nearest X (to the Y)")
  bool has_children = false;
  unsigned superlative_axes = 0;  // superlative_axis() of the phrase's own words, or-ed
  unsigned yield_domains = 0;     // the domains (bits) of the values the subtree's words name
  int ordinal = 0;                // the rank the phrase's own ordinal word names ("the fourth block": 4), 0 none
  int superlative_rank = 1;       // "the second nearest": 2 (ordinal_of the phrase's own words; an ordinal
                                  // alone, "the second office", counts from the robot: the near axis)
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

// Scratch space for evaluating factors; one per thread. Sized on first use.
struct Workspace {
  std::vector<double> u;              // Σ_l w[l, g] for the current phrase (when computed here)
  const double* u_ptr = nullptr;      // the u in use: ws.u, or a caller's cached copy
  std::vector<uint32_t> item_mark;    // == epoch: expressed by a child
  std::vector<uint32_t> entity_mark;  // == epoch: an entity some child's item references
  std::vector<uint32_t> value_mark;   // == epoch: a value some child's item references
  std::vector<uint32_t> word_mark;    // == word_epoch: a value the phrase's own words name
  std::vector<uint32_t> yield_mark;   // == word_epoch: a value the subtree's words name
  std::vector<std::pair<int, int>> child_relations;  // (relation value, reference entity) from children
  std::vector<int> child_kinds;       // distinct kinds of the children's items
  // Sets the children expressed: their members (marked, with their ranks in the set), and per type the
  // bits of the objects the children expressed and of their sets' members (CompiledSpace::entity_bit).
  std::vector<uint32_t> member_mark;  // == epoch: a member of a child's set
  std::vector<std::array<uint8_t, 5>> member_rank;
  std::vector<uint16_t> member_size;  // the size of the set member_rank is from (the largest child set holding it)
  uint16_t largest_child_set = 0;     // the largest set the children expressed (not as a reference)
  std::vector<uint32_t> group_mark;   // per value (a type): == epoch when the two masks below are current
  std::vector<uint64_t> group_objects, group_set_members;
  bool child_sets = false;            // some child expressed a set (the member features are looked at only then)
  uint64_t child_counts = 0;          // bit k: a child's constituent names the number k (> 1, not as an index)
  unsigned child_dirs = 0;            // the container types' directions the children named (line_direction bits)
  unsigned child_axis = 0;            // the axes (relation_axis bits) the children's relations name (a side or the centre over distance), 0 none
  int child_index = 1;                // the index a child's constituent names (1 when none does)
  bool child_named_index = false;     // a child's constituent names an index
  int head_count = 0;                 // PhraseFeatures::head_count ("the two closest": 2), 0 none
  bool head_singular = false;         // PhraseFeatures::head_singular
  unsigned head_axes = 0;             // PhraseFeatures::head_axes: the axis when neither the phrase's words nor a child's relation name one
  unsigned reference_axes = 0;        // PhraseFeatures::reference_words when reference_entities is not empty: measured from them
  int head_rank = 1;                  // PhraseFeatures::head_rank
  unsigned reference_words = 0;       // PhraseFeatures::reference_words
  int complement_child = -1;          // PhraseFeatures::complement_child
  std::vector<int> reference_entities;  // what a superlative is measured from: near/far relations' references, the complement's entities
  unsigned word_axis = 0;             // the axis a relation the phrase's own words name
  uint32_t epoch = 0, word_epoch = 0;
  bool children_empty = true;
  bool has_children = false;
  unsigned superlative_axes = 0;      // of the current phrase
  unsigned yield_domains = 0;         // of the current phrase
  int superlative_rank = 1;           // of the current phrase
  int ordinal = 0;                    // of the current phrase (PhraseFeatures::ordinal)
  std::vector<int> feats;             // the last evaluated item's grounding features
};

// The items' static rank features are off in the current phrase and context: a superlative phrase, or a
// child that names a rank (an index past the first, or one on an axis: "the fourth block from the left"),
// judges ranks by superlative and set_rank instead (training drops them too).
// So are they when the superlative is measured from a reference ("the office closest to the lab").
inline bool ranks_dropped(const Workspace& ws) {
  return ws.superlative_axes != 0 || ws.reference_axes != 0 || (ws.child_named_index && (ws.child_index > 1 || ws.child_axis != 0));
}
// Prepares ws for one phrase: u from the weights, and the word marks.
void begin_phrase(const FactorModel& m, const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws);
// The same with a u computed earlier (phrase_weights): HDCG's passes over Γ(P) share one per phrase.
void begin_phrase(const std::vector<double>& u, const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws);
std::vector<double> phrase_weights(const FactorModel& m, const PhraseFeatures& pf);  // u[g] = Σ_l w[l, g]
// Sets the child context: the items (ids into cs) the children expressed; after begin_phrase for the same phrase.
void begin_context(const CompiledSpace& cs, const std::vector<const std::vector<int>*>& child_sets, Workspace& ws);
// The grounding feature ids of item i in the current context, into ws.feats.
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
