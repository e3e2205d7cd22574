#include "core/factor_graph.h"

#include <algorithm>

namespace hdcg {

const char* to_string(GraphKind k) { return k == GraphKind::Rules ? "rules" : "symbols"; }

int FactorGraph::count(GraphNode::Kind k) const {
  return static_cast<int>(std::count_if(nodes.begin(), nodes.end(), [&](const GraphNode& n) { return n.kind == k; }));
}

FactorGraph factor_graph(const Phrase& tree, const Grounder& g, const InferenceResult& r, GraphKind kind, bool only_active,
                         long long max_nodes) {
  std::vector<std::vector<int>> kids = postorder_children(tree);
  std::vector<const Phrase*> order;
  tree.visit_postorder([&](const Phrase& p) { order.push_back(&p); });
  if (order.size() != r.phrases.size()) throw GraphError("the result is not of this tree (" + std::to_string(r.phrases.size()) +
                                                         " phrases, the tree has " + std::to_string(order.size()) + ")");
  if (kind == GraphKind::Rules && r.engine != Engine::HDCG) throw GraphError("only HDCG has a rule pass");
  FactorGraph fg;
  fg.kind = kind;
  // The graph's space and, per phrase, its active items.
  std::vector<std::vector<int>> active(order.size());
  if (kind == GraphKind::Rules) {
    const RuleSpace& rs = g.space().rules();
    for (int i = 0; i < rs.size(); ++i) fg.items.push_back(i);
    for (size_t j = 0; j < order.size(); ++j)
      for (const auto& rule : r.phrases[j].rules)
        if (int id = rs.find(rule); id >= 0) active[j].push_back(id);
  } else {
    if (r.engine == Engine::HDCG && r.best_reduced >= 0) fg.items = g.space().admitted(r.reduced[static_cast<size_t>(r.best_reduced)].rules);
    else
      for (int i = 0; i < g.space().size(); ++i) fg.items.push_back(i);
    for (size_t j = 0; j < order.size(); ++j) active[j] = r.phrases[j].chosen;
  }
  for (auto& a : active) std::sort(a.begin(), a.end());
  // Sizes first.
  long long P = static_cast<long long>(order.size()), pairs = 0;
  for (size_t j = 0; j < order.size(); ++j) pairs += only_active ? static_cast<long long>(active[j].size()) : static_cast<long long>(fg.items.size());
  long long nodes = P + (only_active ? pairs : static_cast<long long>(fg.items.size())) + 2 * pairs;
  if (nodes > max_nodes)
    throw GraphError("the " + std::string(to_string(kind)) + " graph would have " + std::to_string(nodes) + " nodes (the limit is " +
                     std::to_string(max_nodes) + "): show only the active part");
  auto item_label = [&](int id) { return kind == GraphKind::Rules ? g.space().rules()[id].str() : g.space()[id].str(); };
  std::vector<int> phrase_node(order.size());
  for (size_t j = 0; j < order.size(); ++j) {
    phrase_node[j] = static_cast<int>(fg.nodes.size());
    fg.nodes.push_back({GraphNode::Kind::Phrase, "lambda" + std::to_string(j), order[j]->label + ": " + order[j]->text(), static_cast<int>(j), -1, false});
  }
  // Constituents: each once (only the ones some phrase expresses when only_active).
  std::vector<int> item_node;  // by position in fg.items
  std::vector<int> position(static_cast<size_t>(kind == GraphKind::Rules ? g.space().rules().size() : g.space().size()), -1);
  for (size_t k = 0; k < fg.items.size(); ++k) position[static_cast<size_t>(fg.items[k])] = static_cast<int>(k);
  item_node.assign(fg.items.size(), -1);
  auto constituent = [&](int item) {
    int k = position[static_cast<size_t>(item)];
    if (item_node[static_cast<size_t>(k)] < 0) {
      item_node[static_cast<size_t>(k)] = static_cast<int>(fg.nodes.size());
      bool on = false;
      for (const auto& a : active) on |= std::binary_search(a.begin(), a.end(), item);
      fg.nodes.push_back({GraphNode::Kind::Constituent, "gamma" + std::to_string(item), item_label(item), -1, item, on});
    }
    return item_node[static_cast<size_t>(k)];
  };
  if (!only_active)
    for (int item : fg.items) constituent(item);
  for (size_t j = 0; j < order.size(); ++j) {
    for (int item : fg.items) {
      bool on = std::binary_search(active[j].begin(), active[j].end(), item);
      if (only_active && !on) continue;
      if (position[static_cast<size_t>(item)] < 0) continue;
      std::string suffix = std::to_string(j) + "_" + std::to_string(item);
      int v = static_cast<int>(fg.nodes.size());
      fg.nodes.push_back({GraphNode::Kind::Variable, "phi" + suffix, "φ " + item_label(item), static_cast<int>(j), item, on});
      int f = static_cast<int>(fg.nodes.size());
      fg.nodes.push_back({GraphNode::Kind::Factor, "f" + suffix, "", static_cast<int>(j), item, on});
      fg.edges.push_back({f, phrase_node[j]});
      fg.edges.push_back({f, v});
      fg.edges.push_back({f, constituent(item)});
      for (int c : kids[j]) fg.edges.push_back({f, phrase_node[static_cast<size_t>(c)]});
    }
  }
  return fg;
}

}  // namespace hdcg
