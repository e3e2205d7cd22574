// factor_graph.h — the factor graph an engine searched, laid along the parse
// tree (the paper's Figs. 3-5, 7 and 8), for the inspector and the DOT export.
//
// Contract
// - Nodes: one Phrase node λ_i per phrase; one Constituent node γ_j per item
//   of the graph's space; per phrase and item a Variable φ_ij and its Factor
//   f_ij. Edges: f_ij–λ_i, f_ij–φ_ij, f_ij–γ_j, and f_ij–λ_c for each child
//   phrase c of i (the factor reads the children's assignments: one edge per
//   child phrase, not per child variable, so the graph stays linear in size).
// - Which graph: Symbols — the DCG's Γ(Υ), or for HDCG the winning Γ(P) (the
//   paper's 70 → 9); Rules — HDCG's rule pass over the rule space Γ_ρ.
// - active: φ_ij = true in the returned solution (Fig. 7). only_active keeps
//   the phrases, the active variables, their factors and constituents.
// - Sizes are computed before anything is built; a graph over `max_nodes` is
//   refused with a GraphError naming the count and the limit.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/engine.h"

namespace hdcg {

enum class GraphKind { Symbols, Rules };
const char* to_string(GraphKind k);             // "symbols" | "rules"

struct GraphError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct GraphNode {
  enum class Kind { Phrase, Constituent, Variable, Factor } kind = Kind::Phrase;
  std::string id;     // "lambda3", "gamma12", "phi3_12", "f3_12": unique, DOT-safe
  std::string label;  // "NP: the kitchen", "region(r2)", ...
  int phrase = -1;    // post-order index (Phrase, Variable, Factor)
  int item = -1;      // item id in the graph's space (Constituent, Variable, Factor)
  bool active = false;
};

struct GraphEdge {
  int from = 0, to = 0;  // node indices
};

struct FactorGraph {
  GraphKind kind = GraphKind::Symbols;
  std::vector<GraphNode> nodes;
  std::vector<GraphEdge> edges;
  std::vector<int> items;  // the graph's space: item ids, in space order
  int count(GraphNode::Kind k) const;
};

constexpr long long kMaxGraphNodes = 2000000;
FactorGraph factor_graph(const Phrase& tree, const Grounder& g, const InferenceResult& r, GraphKind kind, bool only_active,
                         long long max_nodes = kMaxGraphNodes);

}  // namespace hdcg
