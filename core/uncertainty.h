// uncertainty.h — how little the model knows about one raw sentence: the
// annotation queue's ranking signal (issue 29, docs/annotation-queue.md).
//
// Contract
// - assess_uncertainty() grounds the sentence from raw text (core/raw_text.h: the grammar's best trees,
//   each grounded, the joint choice) with `e`, and, when `e` is HDCG, runs DCG on the chosen tree as a
//   second opinion. Bounded as ground_raw_text (n_trees inferences) plus one.
// - Four signals, each in [0, 1] with 1 the most doubtful:
//     parse_doubt   = 1 − RawGrounding::agreement (the trees' joint probability giving another answer)
//     margin_doubt  = 1 − (p₁ − p₂), p the kept root solutions' probabilities normalised over them
//                     (one solution kept: p₂ = 0, so 0 doubt); 1 when the answer is not p₁, a more probable
//                     empty root having been passed over (InferenceResult::empty_root_passed_over)
//     disagreement  = 1 when DCG's root differs from HDCG's on the chosen tree, else 0 (DCG-only model: 0)
//     empty_root    = 1 when the root grounds to nothing although some phrase under it grounds to
//                     something (the instruction names something the model cannot put together);
//                     0.5 when nothing in the sentence grounds (not an instruction, or words the model
//                     never saw: worth a look either way); 0 when the root grounds to something
//   and the score combines them as one minus a certainty that each one lowers:
//     certainty = (1 − parse_doubt) · (1 − margin_doubt) · (1 − disagreement / 2) · (1 − empty_root)
//     score     = 1 − certainty        (1: know nothing; 0: every signal sure)
//   A sentence with no tree (too long, no words) scores 1 with found = false and `problem` saying why.
// - Deterministic for a model, a grammar and a world (no sampling); nothing is cached between calls.
#pragma once

#include <string>
#include <vector>

#include "core/engine.h"
#include "core/parser.h"

namespace hdcg {

struct Uncertainty {
  bool found = false;       // a tree was grounded
  std::string problem;      // why not, when !found
  double score = 1;         // the ranking key: higher first
  double parse_doubt = 0, margin_doubt = 0, disagreement = 0, empty_root = 0;
  std::string answer;       // the root's constituents, "goal(r4) goal(r5)"; "" when it grounds to nothing
  long long factor_evaluations = 0;
};

Uncertainty assess_uncertainty(const Grounder& g, const Pcfg& grammar, const std::vector<std::string>& words, Engine e,
                               const EngineOptions& opt, Workspace& ws);
// The combination above, from the four signals (exposed for the documentation's table and the tests).
double uncertainty_score(double parse_doubt, double margin_doubt, double disagreement, double empty_root);
// 1 − (p₁ − p₂) over the kept root solutions of one result (0 when fewer than two were kept).
double margin_doubt(const InferenceResult& r);

}  // namespace hdcg
