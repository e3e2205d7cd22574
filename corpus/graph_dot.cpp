#include "corpus/graph_dot.h"

namespace hdcg {

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string node_line(const GraphNode& n) {
  std::string attrs;
  switch (n.kind) {
    case GraphNode::Kind::Phrase: attrs = "shape=box, style=\"rounded,filled\", fillcolor=\"#dde6f2\""; break;
    case GraphNode::Kind::Constituent: attrs = "shape=ellipse"; break;
    case GraphNode::Kind::Variable: attrs = "shape=circle, width=0.3, fixedsize=true, fontsize=8"; break;
    case GraphNode::Kind::Factor: attrs = "shape=square, width=0.12, fixedsize=true, style=filled, fillcolor=black, label=\"\""; break;
  }
  if (n.active) attrs += ", color=\"#e07000\", penwidth=2";
  std::string label = n.kind == GraphNode::Kind::Factor ? "" : ", label=" + quoted(n.kind == GraphNode::Kind::Variable ? "φ" : n.label);
  if (n.kind == GraphNode::Kind::Variable) label += ", tooltip=" + quoted(n.label);
  return "  " + n.id + " [" + attrs + label + "];\n";
}

}  // namespace

std::string factor_graph_to_dot(const FactorGraph& g, const std::string& title) {
  std::string out = "graph factor_graph {\n  label=" + quoted(title) + ";\n  labelloc=t;\n  node [fontname=\"DejaVu Sans\", fontsize=10];\n";
  int phrases = g.count(GraphNode::Kind::Phrase);
  std::vector<std::vector<const GraphNode*>> cluster(static_cast<size_t>(phrases));
  for (const auto& n : g.nodes)
    if (n.kind == GraphNode::Kind::Constituent) out += node_line(n);
    else if (n.phrase >= 0 && n.phrase < phrases) cluster[static_cast<size_t>(n.phrase)].push_back(&n);
  for (size_t j = 0; j < cluster.size(); ++j) {
    out += "  subgraph cluster_" + std::to_string(j) + " {\n    style=dashed; color=\"#9aa4b2\";\n";
    for (const GraphNode* n : cluster[j]) out += "  " + node_line(*n);
    out += "  }\n";
  }
  for (const auto& e : g.edges) {
    const GraphNode& a = g.nodes[static_cast<size_t>(e.from)];
    const GraphNode& b = g.nodes[static_cast<size_t>(e.to)];
    bool on = a.active && b.active;
    out += "  " + a.id + " -- " + b.id + (on ? " [color=\"#e07000\", penwidth=1.5]" : " [color=\"#9aa4b2\"]") + ";\n";
  }
  return out + "}\n";
}

}  // namespace hdcg
