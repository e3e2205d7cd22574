// classes.h — word classes: the words a schema domain lists for its values, WordNet's nouns, numbers.
//
// A word of a domain's class (Domain::words, and each value's own name in a domain that has words)
// stands as names=VALUE and names_pos=VALUE/POS instead of its word, stem and word/POS features, so
// that "leave" is what "exit" taught. In a "wordnet" domain a noun WordNet relates to a value joins
// its class ("desk": table), the nearest value only, both when two tie, none when more do. An open
// domain of whole numbers names its values by their English words ("seven": 7). The classes are
// built once per space from the schema (or the lexicon a cut-down space keeps); no grounding feature
// of its own: the values a word names reach the other families through PhraseFeatures.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "core/features/family.h"

namespace hdcg::family {

struct Classes {
  struct Ids {};
  struct Tables {
    std::unordered_map<std::string, std::vector<int>> named_by;  // word -> value ids (Domain::words)
    std::unordered_map<std::string, std::vector<int>> related;   // noun -> value ids (Domain::wordnet)
    std::unordered_map<std::string, int> stem_index;             // Snowball stem of a value -> its id (the first value's)
  };
  struct Phrase {};
  struct Context {};

  static void templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>& ground);
  static void intern(const KindShape&, const FeatureIdFn&, KindFeatures&) {}
  static void finish(CompiledSpace& cs, const Schema& s, const World& w);  // the stems of the values
  static void read_phrase(const PhraseReading&, const CompiledSpace&, PhraseFeatures&) {}
  static void begin_phrase(const CompiledSpace&, const PhraseFeatures&, Workspace&) {}
  static void begin_context(const CompiledSpace&, Workspace&) {}
  static void child_item(const CompiledSpace&, int, Workspace&) {}
  static void end_context(const CompiledSpace&, const std::vector<const std::vector<int>*>&, Workspace&) {}

  // The classes of schema s's space from `lexicon`'s domains (its values interned into the space).
  static void build(CompiledSpace& cs, const Schema& s, const World& w, const Schema& lexicon);
  // The names=/names_pos= strings of a word its class names; false (nothing appended) when none does.
  static bool word_strings(const CompiledSpace& cs, const Word& w, std::vector<std::string>& out);

  template <class Space, class K, class Ws, class F>
  static void item(const Space&, const K&, int, const Item&, const Ws&, F&&) {}
  template <class Space, class K, class Ws, class F>
  static void arg(const Space&, const K&, const Item&, const Arg&, const Ws&, ItemScratch&, F&&) {}
  template <class Space, class K, class Ws, class F>
  static void item_end(const Space&, const K&, const Item&, const Ws&, const ItemScratch&, F&&) {}
};

}  // namespace hdcg::family
