// family.h — what a feature family is, and the types every family shares.
//
// The grounding and language features are grouped in families (word identity, word classes, the
// children's context, geometry, counts, ranks and superlatives, sets and containers). A family is one
// unit: one header under core/features/ declaring it, one .cpp, one test file under
// tests/core/features/, one paragraph in docs/engines.md. The table that lists them, in the order the
// compiled space visits them, is core/features/families.h.
//
// Contract: a family is a struct of nested types and static functions (never instantiated):
//   Ids                       its per-kind feature ids, in the ground vocab (-1: unknown, dropped)
//   Tables                    what it precomputes per world (held by the CompiledSpace)
//   Phrase                    what it reads from a phrase (held by PhraseFeatures)
//   Context                   what it reads from the phrase and the children (held by the Workspace)
//   templates(lang, ground)   appends its feature templates (name, help)
//   intern(kind, g, kf)       names its features for one kind (or rule category), into its Ids in kf
//   finish(cs, schema, world) fills its per-value (and per-entity) tables, after every value and set exists
//   read_phrase(r, cs, pf)    fills its part of PhraseFeatures
//   begin_phrase(cs, pf, ws)  copies that part into the workspace (after the families before it)
//   begin_context(cs, ws)     resets its context for a new set of children
//   child_item(cs, id, ws)    one item a child expressed (the families in table order, per item)
//   end_context(cs, sets, ws) after every child item
//   item(cs, kf, i, it, ws, f)    the features of item i as a whole, before its arguments'
//   arg(cs, kf, it, x, ws, sc, f) the features of argument x of the item: f(id) for each (ids may be -1)
//   item_end(cs, kf, it, ws, sc, f) after every argument's (sc: what the arguments noted for it)
// (kf: the item's kind's KindFeatures, looked up once per item by the loop.)
// The per-factor three (item, arg, item_end) are templates over the space and workspace types so a
// family's header needs neither (both hold the family's own types); they are instantiated in
// core/features.cpp's one flat loop, inlined: no call through a pointer, no allocation, no string.
// What a family builds per world beyond its values (geometry, ranks, sets) is called explicitly by
// CompiledSpace::symbols/rules, in the order the families depend on each other.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/language.h"
#include "core/schema.h"

namespace hdcg {

class CompiledSpace;
struct KindFeatures;
struct Workspace;
struct PhraseFeatures;
struct World;

struct FeatureTemplate {
  const char* name;
  const char* help;
};

// How a compiler names features: grow a vocab (training) or look up in one (inference).
using FeatureIdFn = std::function<int(const std::string&)>;

// An item of a compiled space: a constituent (symbol model) or a rule (rule model).
struct Item {
  int16_t kind = 0;         // schema kind (symbols) or rule category (rules)
  int8_t nargs = 0;
  uint8_t entity_mask = 0;  // bit a set: argument a is an entity index; else a value id
  int32_t arg[kMaxKindArgs] = {};
  int16_t relation_arg = -1;  // the argument holding a spatial relation, if any
  int16_t rank_feats = 0;     // the last this many static features are ranks (off in a superlative phrase)
};

namespace family {

using ArgIds = int[kMaxKindArgs];

// A kind (or a rule category) as the families' intern() sees it.
struct KindShape {
  const std::string& name;                     // "object", "rule.spatial_relation"
  int nargs = 0;
  unsigned set_args = 0, entity_args = 0;      // bit a: argument a is a set, an entity; else a value
  const std::vector<std::string>& all_kinds;   // every kind's name, by kind index
  std::string arg_prefix(int a) const { return name + "." + std::to_string(a); }
  bool is_value(int a) const { return !((set_args | entity_args) & (1u << a)); }
};

// An argument of the item being evaluated.
struct Arg {
  int a = 0;        // its index in the item
  bool ent = false; // an entity (or a set); else a value
  int e = -1;       // the entity index, when ent
  int v = -1;       // the value: its own id, or the entity's type
};

// What the arguments of one item note for the features after them (the children's refmask).
struct ItemScratch {
  unsigned referenced = 0;  // bit a: argument a appears in a child's constituent
};

// The phrase as the families read it: the phrase, and the words said with its head, outside its PPs
// (the phrase's own words and those of its children that are not PPs, recursively; a PP led by a
// superlative gives its leading word: "the two blocks (nearest the robot)").
struct PhraseReading {
  const hdcg::Phrase& p;
  std::vector<const Word*> head;
  std::vector<char> head_modifier;  // per head word: a noun modifying the next noun of its own phrase ("the hall closet")
};

std::string lower(const std::string& s);  // ASCII lower case
// Snowball's stem, kept only where it takes off an inflection ("offices" -> "offic"), else the word
// less a plural -s ("officer" stays itself).
std::string stem(const std::string& lower_word);

}  // namespace family
}  // namespace hdcg
