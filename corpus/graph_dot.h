// graph_dot.h — a factor graph (core/factor_graph.h) as Graphviz DOT.
//
// Contract
// - One cluster per phrase (its λ node, its variables and factors); the
//   constituents outside, shared. Node ids are FactorGraph's ("lambda3",
//   "gamma12", "phi3_12", "f3_12"); shapes by kind: phrase box, constituent
//   ellipse, variable circle, factor small filled square. Active nodes (φ =
//   true in the solution) are drawn orange and bold.
// - Labels are escaped; the output always parses with `dot`.
#pragma once

#include <string>

#include "core/factor_graph.h"

namespace hdcg {

std::string factor_graph_to_dot(const FactorGraph& g, const std::string& title);

}  // namespace hdcg
