#include "core/features/classes.h"

#include <algorithm>
#include <tuple>
#include <unordered_set>

#include "core/features.h"
#include "core/wordnet.h"

namespace hdcg {

std::string cardinal_word(int n) {
  static const char* const small[] = {"",        "one",     "two",       "three",    "four",     "five",    "six",
                                      "seven",   "eight",   "nine",      "ten",      "eleven",   "twelve",  "thirteen",
                                      "fourteen", "fifteen", "sixteen",  "seventeen", "eighteen", "nineteen"};
  static const char* const tens[] = {"", "", "twenty", "thirty", "forty", "fifty", "sixty", "seventy", "eighty", "ninety"};
  if (n > 0 && n < 20) return small[n];
  if (n >= 20 && n < 100 && n % 10 == 0) return tens[n / 10];
  return "";
}

int CompiledSpace::value_of_stem(const std::string& s) const {
  auto it = classes_.stem_index.find(s);
  return it == classes_.stem_index.end() ? -1 : it->second;
}

const std::vector<int>& CompiledSpace::values_named_by(const std::string& w) const {
  static const std::vector<int> none;
  auto it = classes_.named_by.find(w);
  return it == classes_.named_by.end() ? none : it->second;
}

const std::vector<int>& CompiledSpace::values_related_to(const std::string& w) const {
  static const std::vector<int> none;
  auto it = classes_.related.find(w);
  return it == classes_.related.end() ? none : it->second;
}

std::vector<int> CompiledSpace::values_of_word(const std::string& lw, const std::string& pos) const {
  std::vector<int> out;
  auto put = [&](const std::vector<int>& ids) {
    for (int v : ids)
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  };
  const std::string st = family::stem(lw);
  put(values_named_by(lw));
  put(values_named_by(st));
  if (out.empty() && pos.rfind("NN", 0) == 0) {
    put(values_related_to(lw));
    if (out.empty()) put(values_related_to(st));
  }
  return out;
}

namespace family {

void Classes::templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>&) {
  lang.push_back({"names", "a word of the phrase names a schema value through the domain's words (names=outside for leave, exit) "
                           "or, in a \"wordnet\" domain, through WordNet (names=table for desk)"});
}

bool Classes::word_strings(const CompiledSpace& cs, const Word& w, std::vector<std::string>& out) {
  const std::vector<int> named = cs.values_of_word(lower(w.text), w.pos);
  for (int v : named) {
    out.push_back("names=" + cs.value(v));
    out.push_back("names_pos=" + cs.value(v) + "/" + w.pos);
  }
  return !named.empty();
}

void Classes::finish(CompiledSpace& cs, const Schema&, const World&) {
  // The first value of a stem keeps it.
  cs.classes_.stem_index.clear();
  for (int v = 0; v < cs.value_count(); ++v) cs.classes_.stem_index.try_emplace(stem(cs.value(v)), v);
}

void Classes::build(CompiledSpace& cs, const Schema& s, const World& world, const Schema& lexicon) {
  Tables& t = cs.classes_;
  // `word` (and its Snowball stem: "corridors" as "corridor") names `value`.
  auto name = [&](const std::string& word, const std::string& value) {
    int v = cs.value_id(value);
    if (v < 0) return;
    for (const std::string& key : {word, stem(word)}) {
      auto& ids = t.named_by[key];
      if (std::find(ids.begin(), ids.end(), v) == ids.end()) ids.push_back(v);
    }
  };
  for (const auto& d : lexicon.domains) {
    if (d.words.empty() && !d.wordnet) continue;
    // The lexicon's values are values of this space too (a cut-down space's dropped values have no items,
    // but the words that name them still name them), each in the space's domain of its name.
    unsigned bit = 0;
    for (size_t k = 0; k < s.domains.size() && k < 32; ++k)
      if (s.domains[k].name == d.name) bit = 1u << k;
    for (const auto& value : lexicon.domain_values(d, world)) cs.value_domains_[static_cast<size_t>(cs.intern_value(value))] |= bit;
    // A domain with words is a set of word classes; each value's own name belongs to its class.
    for (const auto& value : d.values) name(value, value);
    for (const auto& [value, list] : d.words)
      for (const auto& word : list) name(word, value);
  }
  // An open domain of whole numbers names its values by their English words as well ("seven" names 7,
  // "twelve" 12), so the values its corpus brought need no word list. (Ordinals name no value: "second"
  // would name number 2 as well, the values being shared; ordinal_of gives their rank.)
  for (const auto& d : lexicon.domains) {
    if (d.open != Domain::Open::Integer) continue;
    unsigned bit = 0;
    for (size_t k = 0; k < s.domains.size() && k < 32; ++k)
      if (s.domains[k].name == d.name) bit = 1u << k;
    for (const auto& value : lexicon.domain_values(d, world)) {
      const int v = cs.intern_value(value);
      cs.value_domains_[static_cast<size_t>(v)] |= bit;
      if (std::string w = cardinal_word(cs.value_int(v)); !w.empty()) name(w, value);  // value_int: 0 unless a number
    }
  }
  // WordNet's nouns of each listed value's own name (not of its domain words: "toilet" for bathroom would
  // bring the pot and the throne), for the words no list names and that are no listed value: each keeps
  // the values it is nearest to, by (distance, the lemma's sense, the value's sense); a tie of two keeps both
  // ("stool" is as near a chair as a couch), a tie of more than two none. Nothing here depends on the world.
  std::unordered_set<std::string> listed;
  for (const auto& d : lexicon.domains)
    for (const auto& value : d.values) listed.insert(value), listed.insert(stem(value));
  std::unordered_map<std::string, std::pair<std::tuple<int, int, int>, std::vector<int>>> best;
  for (const auto& d : lexicon.domains) {
    if (!d.wordnet) continue;
    for (const auto& value : d.values) {
      int v = cs.value_id(value);
      if (v < 0) continue;
      for (const RelatedNoun& r : wordnet_neighbours(value))
        for (const std::string& key : {r.lemma, stem(r.lemma)}) {
          if (t.named_by.count(key) || listed.count(key)) continue;
          auto [it, fresh] = best.try_emplace(key, r.key(), std::vector<int>{});
          auto& [least, ids] = it->second;
          if (r.key() < least) least = r.key(), ids.clear();
          if (r.key() == least && std::find(ids.begin(), ids.end(), v) == ids.end()) ids.push_back(v);
        }
    }
  }
  // A noun WordNet relates equally to more than two values is a word for what they have in common
  // ("room": bathroom, bedroom, kitchen, lobby), not for one of them: it names none.
  for (auto& [key, entry] : best)
    if (entry.second.size() <= 2) t.related[key] = std::move(entry.second);
}

}  // namespace family
}  // namespace hdcg
