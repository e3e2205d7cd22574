// schema.h — a domain schema: the constituent kinds, their argument types and
// the rules each kind required (DESIGN.md §1). Schemas are data: they are read
// from assets/schemas/*.json by corpus/ and never compiled in.
//
// [SECTION] Declarations
// [SECTION] Queries
//
// Contract
// - A Domain is an enumerated value set ("spatial_relation": below, above, ...).
//   It may also draw values from the world: `world_attribute` "type" or
//   "color" adds the distinct types/colours of entities of `world_class`.
// - A Kind's arguments are entities (of one class) or domain values. Its
//   `required` list says which rules an instance needs: each template names a
//   rule category and where the value comes from (an enum argument itself, or
//   an attribute of an entity argument: "type", "color" or "id").
// - `distinct_entities` drops instances whose entity arguments repeat.
// - An EntitySet argument (H2SL's containers: "a row of cones") takes a set of
//   entities of one class as one value, the members' ids in world order joined
//   by '+' ("cone0+cone1+cone2"). Its candidates are every subset of at least
//   `min_members` entities that agree on `same` ("type": one type per set), so
//   a kind over it has 2^n - n - 1 instances per n same-type entities; the
//   space's size is counted before anything is enumerated (symbols.h). A rule
//   template over a set argument gives one rule per distinct attribute value
//   of its members ("type": the members' type; "color": each member colour).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/language.h"
#include "core/world.h"

namespace hdcg {

// [SECTION] Declarations
struct Domain {
  std::string name;
  std::vector<std::string> values;
  EntityClass world_class = EntityClass::Object;
  std::string world_attribute;  // "", "type" or "color"
  // Words that name a value besides the value itself ("near": by, beside, next, ...), lower case. The
  // grounding features "word_is"/"yield_is" fire for them as for the value's own name, so paraphrases
  // share what they mean. Keys are values of the domain (or, for a from_world domain, any world value).
  std::map<std::string, std::vector<std::string>> words;
  // The nouns WordNet relates to a value name it too (core/wordnet.h: "desk" a table, "stool" a chair),
  // when no domain word names them: for domains of physical things, whose words no list can exhaust.
  bool wordnet = false;
  // An open domain takes values the schema does not list (H2SL's symbol dictionary comes from its
  // corpus): "integer" any whole number 1..kMaxOpenInteger ("number": seven, twelve), "token" any
  // value without spaces or '+'. Validation accepts them; training adds the values its corpus uses
  // (extend_open_domains) and the model records them (Model::open_values), so a space holds the listed
  // values plus those, never every possible one.
  enum class Open { Closed, Integer, Token };
  Open open = Open::Closed;
};
constexpr int kMaxOpenInteger = 1000;  // the largest value an "integer" open domain accepts
const char* to_string(Domain::Open o);  // "closed", "integer", "token"
// Why `value` cannot be a value of open domain d ("" when it can; always non-empty for a closed one).
std::string open_value_problem(const Domain& d, const std::string& value);

struct ArgSpec {
  enum class Type { Entity, Enum, EntitySet };
  std::string name;
  Type type = Type::Entity;
  EntityClass entity_class = EntityClass::Object;  // Type::Entity, Type::EntitySet
  std::string domain;                               // Type::Enum
  int min_members = 2;                              // Type::EntitySet: the smallest set
  std::string same = "type";                        // Type::EntitySet: "type" (members share it) or "" (any)
  bool entity_like() const { return type != Type::Enum; }
};

// An entity-set value: the members' ids, joined by '+' (ids cannot hold '+').
constexpr char kMemberSeparator = '+';
std::vector<std::string> split_members(const std::string& value);    // "a+b" -> {a, b}; "" -> {}
std::string join_members(const std::vector<std::string>& ids);        // {a, b} -> "a+b"
// The entity ids an argument value names: itself for an entity, the members for a set, none for an enum.
std::vector<std::string> entities_of_arg(const ArgSpec& spec, const std::string& value);
// Every id a constituent's arguments could name, sets split into their members, in order (no schema needed:
// an id never holds '+'); callers keep those the world has.
std::vector<std::string> ids_named(const Constituent& c);

struct RuleTemplate {
  std::string category;   // rule category produced
  int arg = 0;            // which argument supplies the value
  std::string attribute;  // "" for an enum argument; "type" | "color" | "id" for an entity
};

constexpr int kMaxKindArgs = 6;  // arguments a kind may have (compiled items hold this many)

struct Kind {
  std::string name;
  std::string help;
  std::vector<ArgSpec> args;
  std::vector<RuleTemplate> required;
  bool distinct_entities = false;
  bool has_entity_set() const;  // some argument is Type::EntitySet
};

struct Schema {
  std::string name;
  std::string description;
  std::vector<Domain> domains;
  std::vector<Kind> kinds;
  // Which way the robot faces when relations and ranks are judged ("front", "the leftmost"): its own
  // heading (false), or the world's +x axis whatever its orientation says (true: H2SL's corpora, whose
  // annotators read "front" as +x in worlds where the robot's quaternion turns it round).
  bool world_frame = false;

  // [SECTION] Queries
  const Kind* find_kind(const std::string& name) const;         // nullptr when absent
  int kind_index(const std::string& name) const;                // -1 when absent
  const Domain* find_domain(const std::string& name) const;     // nullptr when absent
  std::vector<std::string> domain_values(const Domain& d, const World& w) const;  // listed ∪ world's
  std::vector<std::string> rule_categories() const;             // every category a kind can require
  // Checks the schema itself (dangling domains, bad templates); empty when sound.
  std::vector<std::string> problems() const;
  bool uses_wordnet() const;  // some domain is "wordnet": features need WordNet's database (core/wordnet.h)
};

// Open domains (Domain::open)
// - The values of open domains that `groundings` use and `s` does not list (nor the world supplies),
//   per domain, sorted (integers numerically); each was accepted by open_value_problem.
// - extend_open_domains: a copy of s with those values appended to their domains' lists.
using OpenValues = std::map<std::string, std::vector<std::string>>;  // domain -> values beyond its list
void collect_open_values(const Schema& s, const Phrase& tree, OpenValues& out);  // adds the tree's (its groundings')
Schema extend_open_domains(const Schema& s, const OpenValues& extra);
Schema with_open_values_of(const Schema& s, const Phrase& tree);  // s extended by the values `tree` uses
// The values `tree` uses of open domains that are not in `s` (after extension): "number 12", one per value.
std::vector<std::string> unseen_open_values(const Schema& s, const World& w, const Phrase& tree);

// Why a world does not fit a schema ("" when it does): entities other than the robot whose class no
// kind takes, or whose type a closed domain the kinds' rules use does not list ("kitchen" for h2sl).
// Their constituents would not exist or would lack their rules: an answer of nothing, silently.
std::string world_fit_problem(const Schema& s, const World& w);

// Why a constituent is not valid in (schema, world); nullopt when it is.
std::optional<std::string> check_constituent(const Schema& s, const World& w, const Constituent& c);
// The rules a constituent required; the constituent must pass check_constituent.
std::vector<Rule> required_rules(const Schema& s, const World& w, const Constituent& c, const EntityIndex* index = nullptr);

// Rule derivation (DESIGN.md §4)
// - Each phrase's rules := the rules its groundings require (first-seen order),
//   except a phrase whose rules_override is set: its rules are kept as they are.
// - With root_union, the root's rules are the union over the whole tree, so the
//   root describes every constituent expressed anywhere (the paper's Fig. 8).
//   H2SL's rule_examples use root_union = false.
struct DeriveOptions {
  bool root_union = true;
};
void derive_rules(const Schema& s, const World& w, Phrase& root, DeriveOptions opt = {});
std::vector<Rule> derived_rules(const Schema& s, const World& w, const Phrase& p);  // one phrase

}  // namespace hdcg
