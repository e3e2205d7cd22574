// agreement.h — inter-annotator agreement between two annotations of the same
// examples (`hdcg agree`): Cohen's κ and exact-match rates for groundings and
// rules, and labelled bracket F1 for the trees.
//
// Contract
// - Pairing: an example of A pairs with an example of B of the same
//   instruction and an equal world (World ==); several of a key pair in order.
//   What is left pairs by instruction and world name, and such a pair is
//   refused ("the worlds differ: ..."): the same example, its world edited.
//   The rest is unmatched and not counted. A pair whose schemas differ (or
//   whose schema is unknown) is refused with the reason too.
// - Phrases: when the trees differ (labels, words, tags or shape), only the
//   phrases of A and B with the same label over the same words are compared
//   (a unary chain's equal spans pair in order, inner first). The bracket F1
//   of every compared pair is reported (1 for equal trees).
// - Grounding variables: compared phrase × constituent of the pair's symbol
//   space Γ(Υ) of (schema, world); 1 when the phrase grounds to it. Rule
//   variables: compared phrase × rule of the rule space Γ_ρ, plus any rule
//   either annotation of the pair uses outside Γ_ρ (set by hand).
// - Cohen's κ = (p_o − p_e)/(1 − p_e), p_e = pA(1)·pB(1) + pA(0)·pB(0), pooled
//   over every variable of every compared pair; κ = 1 when p_e = 1 (then p_o
//   = 1: both annotations constant and equal); NaN when there is no variable.
// - Exact match: the share of compared phrases whose sets (groundings, resp.
//   rules) are equal; order, `reviewed` and `rules_override` are ignored.
#pragma once

#include <string>
#include <vector>

#include "core/example.h"
#include "core/parser.h"
#include "corpus/formats.h"

namespace hdcg {

// The 2×2 table of one kind of binary variable: n_ab counts A = a, B = b.
struct AgreementTable {
  long long n11 = 0, n10 = 0, n01 = 0, n00 = 0;
  void add(bool a, bool b) { ++(a ? (b ? n11 : n10) : (b ? n01 : n00)); }
  void add(const AgreementTable& o) { n11 += o.n11, n10 += o.n10, n01 += o.n01, n00 += o.n00; }
  long long total() const { return n11 + n10 + n01 + n00; }
  double observed() const;  // p_o; NaN when empty
  double expected() const;  // p_e; NaN when empty
  double kappa() const;     // Cohen's κ as in the contract
};

struct PairAgreement {
  std::string file_a, file_b, instruction;
  std::string refused;    // why the pair is not compared; "" when it is
  bool same_tree = true;  // the trees have the same labels, words, tags and shape
  BracketScore brackets;  // B's tree against A's
  int phrases_a = 0, phrases_b = 0;
  int phrases = 0;                          // compared: same label and word span
  int grounding_exact = 0, rule_exact = 0;  // compared phrases whose sets are equal
  AgreementTable groundings, rules;
};

struct UnmatchedExample {
  std::string file, instruction;
};

struct Agreement {
  std::vector<PairAgreement> pairs;  // compared and refused, in A's order
  std::vector<UnmatchedExample> unmatched_a, unmatched_b;
  int compared = 0, refused = 0;  // pairs
  int phrases = 0, grounding_exact = 0, rule_exact = 0;
  AgreementTable groundings, rules;
  double mean_bracket_f1 = 0;  // over compared pairs
  double grounding_exact_rate() const {
    return phrases ? static_cast<double>(grounding_exact) / phrases : 0;
  }
  double rule_exact_rate() const { return phrases ? static_cast<double>(rule_exact) / phrases : 0; }
};

// Why two worlds differ ("" when equal): the first differing name, time or entity.
std::string world_difference(const World& a, const World& b);
// One pair, already matched; refused (with the reason) when schemas or worlds differ.
PairAgreement compare_annotations(const Example& a, const Example& b,
                                  const SchemaLibrary& lib = SchemaLibrary::builtin());
// Pairs A's examples with B's (see the contract) and pools the figures over the compared pairs.
Agreement agreement(const std::vector<Example>& a, const std::vector<Example>& b,
                    const SchemaLibrary& lib = SchemaLibrary::builtin());

}  // namespace hdcg
