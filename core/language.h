// language.h — utterances as parse trees Λ: phrases over words, in order.
//
// [SECTION] Symbols a phrase is annotated with
// [SECTION] Parse tree
// [SECTION] Penn Treebank brackets
//
// Contract
// - A Phrase owns its words and child phrases by value. `layout` records how
//   they interleave: one entry per item, true = next word, false = next child
//   phrase. An empty layout means "all words, then all children" (H2SL's
//   convention when it did not record word order).
// - Each phrase carries its annotation: the constituents it grounds to
//   (φ = true) and the rules it expresses. Constituents are values (kind name
//   and argument strings), independent of any enumerated symbol space.
// - `rules_override` marks rules set by hand (derive_rules keeps them);
//   `reviewed` is false for a model's proposals not yet checked by a person
//   (`hdcg annotate`). Both are compared by ==.
// - `line` fields are where a node was read (0 when unknown); never compared.
#pragma once

#include <compare>
#include <stdexcept>
#include <string>
#include <vector>

namespace hdcg {

// [SECTION] Symbols a phrase is annotated with
struct Rule {
  std::string category;  // "region_type", "spatial_relation", "object_type", ...
  std::string value;     // "kitchen", "back", "box", ...
  auto operator<=>(const Rule&) const = default;
  std::string str() const { return category + ":" + value; }  // "region_type:kitchen"
};
Rule parse_rule(const std::string& s);  // "category:value"; throws std::invalid_argument

struct Constituent {
  std::string kind;               // "region", "spatial_relation", "goal", ...
  std::vector<std::string> args;  // entity ids or enumerated values, in the schema's order
  int line = 0;
  bool operator==(const Constituent& o) const { return kind == o.kind && args == o.args; }
  bool operator<(const Constituent& o) const { return kind != o.kind ? kind < o.kind : args < o.args; }
  std::string str() const;  // "spatial_relation(back,r5)"
};
Constituent parse_constituent(const std::string& s);  // inverse of str(); throws std::invalid_argument

// [SECTION] Parse tree
struct Word {
  std::string text;  // "kitchen"
  std::string pos;   // Penn Treebank tag: "NN" (PRP$ and WP$ spelled as such)
  int line = 0;
  bool operator==(const Word& o) const { return text == o.text && pos == o.pos; }
};

constexpr int kMaxTreeDepth = 200;  // phrases from the root to the deepest leaf: every reader and writer holds to it

struct Phrase {
  std::string label;                      // "NP", "VP", "PP", ...
  std::vector<Word> words;
  std::vector<Phrase> children;
  std::vector<bool> layout;               // interleaving, see the contract above
  std::vector<Constituent> groundings;    // annotated constituents (φ = true)
  std::vector<Rule> rules;                // annotated rules
  bool rules_override = false;            // the rules were set by hand: derivation keeps them
  bool reviewed = true;                   // false: groundings/rules proposed by a model, not yet checked by a person
  int line = 0;

  bool operator==(const Phrase& o) const;
  std::vector<bool> effective_layout() const;     // layout, or the default when empty
  std::vector<const Word*> yield() const;         // all words of the subtree, in order
  std::string text() const;                       // yield joined by spaces
  size_t phrase_count() const;                    // this phrase and all descendants
  size_t word_count() const;                      // words of the whole subtree
  size_t depth() const;                           // phrase levels: 1 for a phrase without children
  // Visits phrases children-first (bottom-up), as the engines do.
  template <class F> void visit_postorder(F&& f) const {
    for (const auto& c : children) c.visit_postorder(f);
    f(*this);
  }
  template <class F> void visit_postorder_mut(F&& f) {
    for (auto& c : children) c.visit_postorder_mut(f);
    f(*this);
  }
  void normalise_layout();  // drop the layout when it equals the default
};

// A phrase's place in its tree: child indices from the root ({} is the root).
using PhrasePath = std::vector<int>;
const Phrase* phrase_at(const Phrase& root, const PhrasePath& path);  // nullptr when the path leaves the tree
// Per phrase in post-order (the engines' numbering, the root last): its children's post-order indices.
std::vector<std::vector<int>> postorder_children(const Phrase& root);

// [SECTION] Penn Treebank brackets
struct PtbError : std::runtime_error {
  size_t offset;
  PtbError(const std::string& m, size_t off) : std::runtime_error(m), offset(off) {}
};
Phrase parse_ptb(const std::string& text);        // "(VP (VB go) (PP ...))"; throws PtbError
std::string to_ptb(const Phrase& p);              // inverse of parse_ptb, one line
std::string to_ptb_indented(const Phrase& p);     // the same, a phrase per line, indented by depth (parse_ptb reads it)

std::string to_lower(std::string s);                         // ASCII lower case (filters, case-insensitive search)
// The offset of the first byte that is not well-formed UTF-8 (overlong forms, surrogates and code
// points past U+10FFFF included), or std::string::npos when all of `s` is.
size_t utf8_error_offset(const std::string& s, size_t from = 0);  // checks s[from..]
// The offset of the first control character (below U+0020 or U+007F; tab kept when tab_ok), or npos.
size_t control_char_offset(const std::string& s, bool tab_ok = true);
std::vector<std::string> tokenize(const std::string& text);  // lower-case words, punctuation dropped
std::string snowball_stem(const std::string& lower_word);    // Snowball's English stem (libstemmer); thread-safe
std::string file_slug(const std::vector<std::string>& words, size_t max = 80);  // "go_to_the_kitchen": letters, digits, hyphens; "" when none

// Rearranges each phrase's interleaving of words and child phrases (keeping
// the order of words among themselves and of children among themselves) so
// that the tree's yield reads `tokens`. For sources that did not record word
// order (H2SL's order="0"). Returns false, leaving the tree as it was, when no
// arrangement fits. Polynomial: a failed (phrase, word, child, position) state
// is never tried twice; a budget of 5 M steps bounds it besides (then false).
bool fit_layout(Phrase& root, const std::vector<std::string>& tokens);

}  // namespace hdcg
