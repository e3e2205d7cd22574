// words.h — word identity: the phrase's words and labels, and the values and types they name.
//
// Language features: bias, the label, each word (lower-cased), its stem, word/POS, POS, the number of
// words and of children, the children's labels and the label with them (a word of a class stands as
// its class instead: core/features/classes.h). Static grounding features: the kind, each value, each
// entity's type and colour. In context: a word of the phrase's own names the argument's value or type
// (word_is, per kind and once more whatever the kind: any.value:word_is, any.entity:word_is), a word
// of the subtree does (yield_is), a word said with the head outside its PPs does (head_is: "the group (of
// four blocks)" names the group, "the block (in the row)" not the row), or the subtree names another value of the argument's domain
// (yield_other: "walk behind the table" says something of the relation, so not `na`).
// A noun before another noun of the same domain modifies it and names nothing ("the hall closet").
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/features/family.h"

namespace hdcg::family {

struct Words {
  struct Ids {
    ArgIds word_is = {-1, -1, -1, -1, -1, -1};
    ArgIds yield_is = {-1, -1, -1, -1, -1, -1};
    ArgIds head_is = {-1, -1, -1, -1, -1, -1};
    ArgIds yield_other = {-1, -1, -1, -1, -1, -1};
    int any_value_word_is = -1, any_entity_word_is = -1;  // the same ids for every kind
  };
  struct Tables {};
  struct Phrase {
    std::vector<int> word_values;   // value ids named by the phrase's own words (not a compound's modifier)
    std::vector<int> yield_values;  // value ids named by any word of the subtree (the same)
    std::vector<int> head_values;   // value ids named by the words said with the head, outside the PPs (the same)
    unsigned yield_domains = 0;     // the domains (bits) of the values the subtree's words name
  };
  struct Context {
    std::vector<uint32_t> word_mark;   // == word_epoch: a value the phrase's own words name
    std::vector<uint32_t> yield_mark;  // == word_epoch: a value the subtree's words name
    std::vector<uint32_t> head_mark;   // == word_epoch: a value the words said with the head name
    uint32_t word_epoch = 0;
    unsigned yield_domains = 0;
  };

  static void templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>& ground);
  static void intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf);
  static void finish(CompiledSpace&, const Schema&, const World&) {}
  static void read_phrase(const PhraseReading& r, const CompiledSpace& cs, PhraseFeatures& pf);
  static void begin_phrase(const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws);
  static void begin_context(const CompiledSpace&, Workspace&) {}
  static void child_item(const CompiledSpace&, int, Workspace&) {}
  static void end_context(const CompiledSpace&, const std::vector<const std::vector<int>*>&, Workspace&) {}

  // Language strings of the phrase as a whole (bias, label, counts of words and children, child labels),
  // and of one word that no class names (word, stem, word/POS); POS is the orchestrator's, for every word.
  static void phrase_strings(const hdcg::Phrase& p, std::vector<std::string>& out);
  static void word_strings(const Word& w, std::vector<std::string>& out);
  // Static features' strings: the kind's name; an entity's type and colour; a set's type; a value.
  using Push = std::function<void(const std::string&)>;
  static void static_entity(const std::string& arg_name, const std::string& type, const std::string& color, const Push& push);
  static void static_value(const std::string& arg_name, const std::string& value, const Push& push);
  // The values a word names (by its own name, its stem, or its class), appended to dst without repeats.
  static void values_of(const CompiledSpace& cs, const Word& w, std::vector<int>& dst);
  // Word i of q is a noun modifying the noun after it, in the same domain ("the hall closet").
  static bool is_modifier(const CompiledSpace& cs, const hdcg::Phrase& q, size_t i);

  template <class Space, class K, class Ws, class F>
  static void item(const Space&, const K&, int, const Item&, const Ws&, F&&) {}
  template <class Space, class K, class Ws, class F>
  static void arg(const Space&, const K& kf, const Item&, const Arg& x, const Ws& ws, ItemScratch&, F&& f) {
    const Ids& k = kf.words;
    const Context& c = ws.words;
    const size_t v = static_cast<size_t>(x.v);
    if (c.word_mark[v] == c.word_epoch) f(k.word_is[x.a]), f(x.ent ? k.any_entity_word_is : k.any_value_word_is);
    if (!x.ent && c.yield_mark[v] != c.word_epoch && (c.yield_domains & kf.arg_domains[x.a])) f(k.yield_other[x.a]);
    if (c.yield_mark[v] == c.word_epoch) f(k.yield_is[x.a]);
    if (c.head_mark[v] == c.word_epoch) f(k.head_is[x.a]);
  }
  template <class Space, class K, class Ws, class F>
  static void item_end(const Space&, const K&, const Item&, const Ws&, const ItemScratch&, F&&) {}
};

}  // namespace hdcg::family
