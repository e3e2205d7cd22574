// wordnet.h — nouns WordNet relates to a noun, for word classes that reach past the schema's lists.
//
// Contract
// - The lexicon is Princeton WordNet 3.0 as Debian packages it (wordnet-base, read with its own
//   library, libwordnet from wordnet-dev). The database folder is $WNSEARCHDIR, else $WNHOME/dict,
//   else /usr/share/wordnet. It is opened once per process: a failed open stays failed until restart.
// - Only nouns of physical things count: senses in the lexicographer files noun.artifact,
//   noun.object and noun.location (a "table" of furniture, not of data; a "counter" for drinks,
//   not a person who counts).
// - The neighbours of a noun are the single-word lemmas within two IS-A steps of one of its usual
//   senses (the physical ones among its first kUsualSenses in WordNet's order, which is by
//   frequency), at most one step up:
//     0  a synonym                       sofa → couch
//     1  a kind of it, or the kind it is  desk → table;  refrigerator → fridge;  seat → chair
//     2  a kind of a kind of it, or a sibling kind under a class of at most kMaxSiblingClass kinds
//                                         stool → chair (both seats)
//   reached in a usual sense of the lemma too (its first kUsualSenses + 1: "seat" as furniture is
//   its third). A lemma reached several ways keeps the least (distance, sense, via).
// - Thread-safe. libwordnet is not reentrant: every call into it is made under one lock, and each
//   noun's answer is computed once per process and kept.
#pragma once

#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace hdcg {

struct RelatedNoun {
  std::string lemma;  // lower case, one word
  int distance = 0;   // 0, 1 or 2 (above)
  int sense = 1;      // the lemma's sense number in the synset reached (1: its most usual meaning)
  int via = 1;        // which sense of the noun asked about it was reached from
  auto key() const { return std::tuple(distance, sense, via); }
  bool operator<(const RelatedNoun& o) const { return key() < o.key(); }
};

// The database cannot be opened; what() names the folder tried.
struct WordNetMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kUsualSenses = 2;
inline constexpr int kMaxSiblingClass = 40;

// Whether the database opens; when it does not, `why` says which folder was tried.
bool wordnet_available(std::string* why = nullptr);
// "WordNet 3.0, index.noun 4786655 bytes": which database the answers come from (a model's schema
// signature records it). Throws WordNetMissing when the database is missing.
std::string wordnet_fingerprint();
// The neighbours of a noun (itself included, at 0), nearest first; empty for a word that is not a
// noun of a physical thing, and for a name that is no word ("", characters other than letters,
// digits, - ' . and spaces). Throws WordNetMissing when the database is missing.
const std::vector<RelatedNoun>& wordnet_neighbours(const std::string& noun);

}  // namespace hdcg
