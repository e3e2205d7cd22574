// The factor graph an engine searched: its nodes and edges per kind, the active part, HDCG's two graphs,
// and the size limit.
#include "core/factor_graph.h"

#include <gtest/gtest.h>

#include "../test_util.h"
#include "core/train.h"

using namespace hdcg;
using NK = GraphNode::Kind;

namespace {

// Fig. 2's world and the paper's sentence, annotated as the bundled corpus does (built in code).
Example paper_example() {
  Example ex;
  ex.schema = "navigation";
  ex.world = test::fig2_world();
  ex.instruction = "go to the kitchen that is down the hall";
  ex.tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (SBAR (WHNP (WDT that)) (S (VP (VBZ is) (PP (RB down) (NP (DT the) (NN hall)))))))))");
  auto set = [&](PhrasePath p, std::vector<const char*> cs) {
    Phrase* q = const_cast<Phrase*>(phrase_at(ex.tree, p));
    for (const char* c : cs) q->groundings.push_back(parse_constituent(c));
  };
  set({}, {"goal(r2)"});
  set({0}, {"region(r2)"});
  set({0, 0}, {"region(r2)"});
  set({0, 0, 0}, {"region(r2)", "region(r3)"});
  for (PhrasePath p : {PhrasePath{0, 0, 1}, PhrasePath{0, 0, 1, 1}, PhrasePath{0, 0, 1, 1, 0}, PhrasePath{0, 0, 1, 1, 0, 0}})
    set(p, {"spatial_relation(back,r5)"});
  set({0, 0, 1, 1, 0, 0, 0}, {"region(r5)"});
  return ex;
}

struct Graphs : ::testing::Test {
  Schema schema = test::navigation_schema();
  Example ex = paper_example();
  std::shared_ptr<const Model> model;
  void SetUp() override {
    derive_rules(schema, ex.world, ex.tree);
    std::vector<Example> copies(8, ex);  // enough data for the model to learn this one example
    std::vector<const Example*> ptrs;
    for (const auto& c : copies) ptrs.push_back(&c);
    model = std::make_shared<const Model>(train(ptrs, schema, TrainOptions{}, nullptr));
  }
};

}  // namespace

TEST_F(Graphs, TheDcgGraphHasAVariableAndAFactorPerPhraseAndConstituent) {
  Grounder g(model, schema, ex.world);
  Workspace ws;
  InferenceResult r = g.infer(ex.tree, Engine::DCG, EngineOptions{}, ws);
  FactorGraph fg = factor_graph(ex.tree, g, r, GraphKind::Symbols, false);
  const int P = 10, C = 70;
  EXPECT_EQ(fg.count(NK::Phrase), P);
  EXPECT_EQ(fg.count(NK::Constituent), C);
  EXPECT_EQ(fg.count(NK::Variable), P * C);
  EXPECT_EQ(fg.count(NK::Factor), P * C);
  // Per factor: its phrase, its variable, its constituent, and one edge per child phrase (9 child links in the tree).
  EXPECT_EQ(static_cast<int>(fg.edges.size()), 3 * P * C + 9 * C);
  // Active: exactly the chosen sets.
  int active = 0;
  for (const auto& n : fg.nodes) active += n.kind == NK::Variable && n.active;
  int chosen = 0;
  for (const auto& p : r.phrases) chosen += static_cast<int>(p.chosen.size());
  EXPECT_EQ(active, chosen);
  FactorGraph only = factor_graph(ex.tree, g, r, GraphKind::Symbols, true);
  EXPECT_EQ(only.count(NK::Variable), chosen);
  EXPECT_EQ(only.count(NK::Phrase), P);
  for (const auto& n : only.nodes) EXPECT_TRUE(n.kind == NK::Phrase || n.active) << n.id;
  EXPECT_THROW(factor_graph(ex.tree, g, r, GraphKind::Rules, false), GraphError);  // DCG has no rule pass
  try {
    factor_graph(ex.tree, g, r, GraphKind::Symbols, false, 500);
    FAIL() << "a graph over the limit was built";
  } catch (const GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("1480 nodes"), std::string::npos) << e.what();
  }
}

TEST_F(Graphs, HdcgsSymbolGraphIsTheWinningReducedSpaceThePapers70To9) {
  Grounder g(model, schema, ex.world);
  Workspace ws;
  InferenceResult r = g.infer(ex.tree, Engine::HDCG, EngineOptions{}, ws);
  ASSERT_GE(r.best_reduced, 0);
  EXPECT_EQ(r.groundings, ex.tree.groundings);
  FactorGraph fg = factor_graph(ex.tree, g, r, GraphKind::Symbols, false);
  ASSERT_EQ(fg.items.size(), 9u) << "Γ(P) for P = {kitchen, hallway, back}";
  std::vector<std::string> relations;
  for (const auto& n : fg.nodes)
    if (n.kind == NK::Constituent && n.label.rfind("spatial_relation", 0) == 0) relations.push_back(n.label);
  EXPECT_EQ(relations, (std::vector<std::string>{"spatial_relation(back,r2)", "spatial_relation(back,r3)", "spatial_relation(back,r5)"}));
  EXPECT_EQ(fg.count(NK::Variable), 10 * 9);
  FactorGraph rules = factor_graph(ex.tree, g, r, GraphKind::Rules, false);
  EXPECT_EQ(static_cast<int>(rules.items.size()), g.space().rules().size());
  EXPECT_EQ(rules.count(NK::Variable), 10 * g.space().rules().size());
}
