// raw_text.h — grounding an instruction from raw text: the robust PCFG's best trees, each grounded,
// and the tree whose grounding the model believes most kept (joint reranking).
//
// Contract
// - ground_raw_text() parses `words` with Pcfg::parse_robust (at most `n_trees` trees), grounds every
//   tree with `e`, and returns the tree and result of the highest joint score
//   log p(tree) + log p(Φ*|tree). A tree whose root grounds to nothing scores below every tree whose
//   root grounds to something (an instruction names where to go), so an attachment the grammar
//   prefers but the model cannot ground ("go down [the hall to the stairs]") gives way to the one it
//   can ("go [down the hall] [to the stairs]"). Ties keep the grammar's order.
// - found = false when the grammar gives no tree (parse_robust never dead-ends on words it accepts;
//   Pcfg::length_problem() says which it refuses). Bounded: n_trees inferences.
// - result.factor_evaluations and result.cpu_seconds are totals over every tree grounded: the cost of
//   the answer, not of the chosen tree alone.
// - A tree the engine refuses (EngineError: a search over its limits) is skipped; only when every
//   tree is refused does the first refusal pass through.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "core/engine.h"
#include "core/parser.h"

namespace hdcg {

struct RawGrounding {
  bool found = false;
  Pcfg::Parse parse;          // the tree chosen
  InferenceResult result;     // its grounding
  int trees = 0;              // how many trees were grounded (refused ones not counted)
  int chosen = 0;             // the chosen tree's rank in the grammar's order (0: the grammar's best)
  // The parse doubt: the share of the trees' joint probability, exp(log p(tree) + log p(Φ*|tree))
  // normalised over them, whose root answer is the chosen tree's (1: every tree gives this answer). When
  // the chosen tree grounds to something, the trees that ground to nothing are left out, as in the choice.
  double agreement = 1;
};
constexpr int kRawTextTrees = 5;
RawGrounding ground_raw_text(const Grounder& g, const Pcfg& grammar, const std::vector<std::string>& words, Engine e,
                             const EngineOptions& opt, Workspace& ws, int n_trees = kRawTextTrees);
// The same choice over trees already parsed, in the grammar's order (the workbench's parse list):
// found = false when `parses` is empty.
RawGrounding choose_tree(const Grounder& g, const std::vector<Pcfg::Parse>& parses, Engine e, const EngineOptions& opt,
                         Workspace& ws);

}  // namespace hdcg
