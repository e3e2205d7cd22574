// parser.h — a probabilistic context-free grammar estimated from parse trees,
// and CKY with unary closure that returns the n best parses.
//
// Contract
// - estimate() reads the trees' rules: a phrase over items X1..Xk gives
//   A -> X1 X2 (k = 2), A -> X1 (k = 1, unary), and for k > 2 the
//   right-branching binarisation A -> X1 @A, @A -> X2 @A, ..., @A -> Xk-1 Xk;
//   parses splice the @A nodes back. Rule probabilities are relative
//   frequencies per parent; P(root label) is estimated too.
// - Words: P(word | tag) from counts. A word never seen is scored by its
//   signature (suffix, capitalisation, digits) through the tags of the
//   training words seen once, so that every sentence gets a parse when the
//   grammar has one for its tag sequence.
// - parse() returns up to n parses, most probable first, with log P(tree).
//   A sentence of more than kMaxWords words is refused (std::length_error
//   naming the limit): the chart grows with the cube of the length.
// - parse_robust() never dead-ends: every sentence of 1..kMaxWords words gets
//   at least one tree in the corpus's conventions (root label as trained,
//   VP for the bundled corpus). It tries, in order, and says in
//   Parse::fallback which step gave the tree ("" for the first):
//     1. parse() itself;
//     2. "filler words set aside": politeness and filler words (filler_tag():
//        "please", "now", "then", "just", ...; "could you", "i want you to"
//        opening the sentence) are
//        taken out, the rest parsed exactly, and the fillers put back as
//        words of the shallowest phrase at their position, tagged as the
//        lexicon tags them (else UH, MD, PRP, RB);
//     3. "smoothed grammar": the same words through a backoff grammar in
//        which a phrase may have any sequence of the items seen under its
//        label (each unseen rule at probability kBackoffRule), and a word may
//        take the tags of a known word with the same Snowball stem, or any
//        open-class tag of its signature (at kBackoffTag);
//     4. "fragments": the most probable cover of the sentence by phrases and
//        tagged words of that chart (each piece at kFragment), joined under
//        the most probable root label.
//   Steps 3-4 are bounded: at most kMaxBackoffRules unseen rules and
//   kBackoffBest trees (the smoothed chart is dense).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/budget.h"
#include "core/language.h"

namespace hdcg {

class Pcfg {
 public:
  struct Binary {
    int parent, left, right;
    double log_p;
  };
  struct Unary {
    int parent, child;
    double log_p;
  };
  struct Parse {
    Phrase tree;
    double log_prob;
    std::string fallback;  // "" for an exact parse, else which step of parse_robust() gave it
  };
  static constexpr double kBackoffRule = 1e-3;  // probability of a binary rule the trees never had
  static constexpr double kBackoffTag = 1e-2;   // factor on a tag a word was never seen with
  static constexpr double kFragment = 1e-4;     // probability of each fragment of a fragment parse
  static constexpr int kBackoffBest = 3;        // parse_robust's steps 3-4 return at most this many trees
  static constexpr size_t kMaxBackoffRules = 4096;  // unseen rules the smoothed grammar may add

  static constexpr size_t kMaxWords = 100;  // parse() refuses longer sentences
  static Pcfg estimate(const std::vector<const Phrase*>& trees);
  // Both hold the chart to `memory_budget` bytes (core/budget.h): over it, BudgetExceeded naming n and the words.
  std::vector<Parse> parse(const std::vector<std::string>& words, int n = 1,
                           size_t memory_budget = kDefaultMemoryBudget) const;  // throws std::length_error over kMaxWords
  std::vector<Parse> parse_robust(const std::vector<std::string>& words, int n = 1,
                                  size_t memory_budget = kDefaultMemoryBudget) const;  // never empty for 1..kMaxWords words
  static std::string length_problem(size_t words);  // "" or why a sentence of this length is not parsed
  static const char* filler_tag(const std::string& word);  // "UH" for "please", ...; nullptr for a word that is no filler
  static std::string signature(const std::string& word);  // "UNK-ing", "UNK-Cap", ...
  std::string most_likely_tag(const std::string& word) const;  // from the lexicon, else the signature's tags; "NN" when neither knows it
  // A tree to correct when parse() has none: a flat VP over the words, each with its most likely tag.
  Phrase flat_tree(const std::vector<std::string>& words) const;

  // The grammar's data (for saving and loading by corpus/).
  std::vector<std::string> symbols;           // phrase labels, tags and @-symbols
  std::vector<bool> is_tag;
  std::vector<Binary> binary;
  std::vector<Unary> unary;
  std::map<std::string, std::vector<std::pair<int, double>>> lexicon;     // word -> (tag, log P(word|tag))
  std::map<std::string, std::vector<std::pair<int, double>>> signatures;  // signature -> (tag, log P)
  std::vector<std::pair<int, double>> roots;                              // (label, log P(root))
  int symbol(const std::string& s) const;  // -1 when absent
  void index();                            // rebuilds lookups after loading
 private:
  struct Backoff {  // what parse_robust() adds to the grammar for one sentence
    std::vector<Binary> binary;
    std::vector<std::vector<std::pair<int, double>>> word_tags;  // per word: (tag, log P) beyond the lexicon's
    double fragment_log_p = 0;
  };
  Backoff backoff(const std::vector<std::string>& words) const;
  std::vector<Parse> chart_parse(const std::vector<std::string>& words, int n, const Backoff* backoff, size_t memory_budget) const;
  std::map<std::string, int> symbol_index_;
};

// Labelled bracket precision/recall/F1 of a parse against a gold tree (phrases only, no preterminals).
struct BracketScore {
  int matched = 0, predicted = 0, gold = 0;
  double precision() const { return predicted ? static_cast<double>(matched) / predicted : 0; }
  double recall() const { return gold ? static_cast<double>(matched) / gold : 0; }
  double f1() const { double p = precision(), r = recall(); return p + r > 0 ? 2 * p * r / (p + r) : 0; }
  void add(const BracketScore& o) { matched += o.matched, predicted += o.predicted, gold += o.gold; }
};
BracketScore score_brackets(const Phrase& predicted, const Phrase& gold);

}  // namespace hdcg
