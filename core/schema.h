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
};

struct ArgSpec {
  enum class Type { Entity, Enum };
  std::string name;
  Type type = Type::Entity;
  EntityClass entity_class = EntityClass::Object;  // Type::Entity
  std::string domain;                               // Type::Enum
};

struct RuleTemplate {
  std::string category;   // rule category produced
  int arg = 0;            // which argument supplies the value
  std::string attribute;  // "" for an enum argument; "type" | "color" | "id" for an entity
};

struct Kind {
  std::string name;
  std::string help;
  std::vector<ArgSpec> args;
  std::vector<RuleTemplate> required;
  bool distinct_entities = false;
};

struct Schema {
  std::string name;
  std::string description;
  std::vector<Domain> domains;
  std::vector<Kind> kinds;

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
