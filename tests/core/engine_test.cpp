// Oracle tests for the three engines on spaces small enough to enumerate.
#include "core/engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <type_traits>

#include "../test_util.h"
#include "core/train.h"

using namespace hdcg;

namespace {

// A tiny domain: 2 regions of 2 types, one relation: 2 + 2 + 2 = 6 constituents.
Schema tiny_schema() {
  Schema s;
  s.name = "tiny";
  s.domains.push_back({"spatial_relation", {"back"}});
  ArgSpec region{"region", ArgSpec::Type::Entity, EntityClass::Region, ""};
  ArgSpec rel{"relation", ArgSpec::Type::Enum, EntityClass::Object, "spatial_relation"};
  s.kinds.push_back({"region", "", {region}, {{"region_type", 0, "type"}}, false});
  s.kinds.push_back({"spatial_relation", "", {rel, region}, {{"spatial_relation", 0, ""}, {"region_type", 1, "type"}}, false});
  s.kinds.push_back({"goal", "", {region}, {{"region_type", 0, "type"}}, false});
  return s;
}

World tiny_world() {
  World w = test::fig2_world();
  World t;
  t.entities = {w.entities[1], w.entities[4], w.entities[7]};  // r2 kitchen, r5 hallway, robot
  return t;
}

Example tiny_example() {
  Example ex;
  ex.schema = "tiny";
  ex.world = tiny_world();
  ex.tree = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))");
  ex.tree.groundings = {parse_constituent("goal(r2)")};
  ex.tree.children[0].groundings = {parse_constituent("region(r2)")};
  ex.tree.children[0].children[0].groundings = {parse_constituent("region(r2)")};
  derive_rules(tiny_schema(), ex.world, ex.tree);
  return ex;
}

// A model whose vocabularies cover the tiny example, with random weights.
Model random_model(const Schema& s, const Example& ex, unsigned seed) {
  Model m;
  m.schema = s.name;
  m.schema_signature = schema_signature(s);
  std::vector<const Example*> corpus = {&ex};
  Objective so(corpus, s, m.symbols, false);
  Objective ro(corpus, s, m.rules, true);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1.0);
  for (auto& w : m.symbols.w) w = n(rng);
  for (auto& w : m.rules.w) w = n(rng);
  return m;
}

struct Flat {
  std::vector<const Phrase*> nodes;
  std::vector<std::vector<int>> kids;
};
void flatten(const Phrase& p, Flat& f) {
  std::vector<int> k;
  for (const auto& c : p.children) {
    flatten(c, f);
    k.push_back(static_cast<int>(f.nodes.size()) - 1);
  }
  f.nodes.push_back(&p);
  f.kids.push_back(k);
}

double log_sig(double s) { return s >= 0 ? -std::log1p(std::exp(-s)) : s - std::log1p(std::exp(s)); }

// log p(Φ) of a full assignment (per-node sets, as bitmasks over `items`), by the factors directly.
std::vector<PhraseFeatures> features_of(const FactorModel& fm, const CompiledSpace& cs, const Flat& f) {
  std::vector<PhraseFeatures> out;
  for (const Phrase* p : f.nodes) out.push_back(phrase_features(*p, lookup(fm.lang), cs));
  return out;
}

double log_p(const FactorModel& fm, const CompiledSpace& cs, const std::vector<PhraseFeatures>& pfs,
             const std::vector<int>& items, const Flat& f, const std::vector<unsigned>& masks, Workspace& ws) {
  double lp = 0;
  for (size_t j = 0; j < f.nodes.size(); ++j) {
    begin_phrase(fm, cs, pfs[j], ws);
    std::vector<std::vector<int>> sets;
    for (int c : f.kids[j]) {
      std::vector<int> s;
      for (size_t k = 0; k < items.size(); ++k)
        if ((masks[c] >> k) & 1) s.push_back(items[k]);
      sets.push_back(s);
    }
    std::vector<const std::vector<int>*> ptrs;
    for (auto& s : sets) ptrs.push_back(&s);
    begin_context(cs, ptrs, ws);
    for (size_t k = 0; k < items.size(); ++k) {
      double s = item_score(cs, items[k], ws);
      lp += (masks[j] >> k) & 1 ? log_sig(s) : log_sig(-s);
    }
  }
  return lp;
}

// Calls fn(masks) for every assignment of n items at each node.
template <class F>
void for_all(size_t nodes, size_t n, F&& fn) {
  std::vector<unsigned> masks(nodes, 0);
  const unsigned lim = 1u << n;
  for (;;) {
    fn(masks);
    size_t j = 0;
    while (j < nodes && ++masks[j] == lim) masks[j++] = 0;
    if (j == nodes) break;
  }
}

// Every symbol assignment's score Σ_P p(P) p(Φ | P), Φ within Γ(P), p(P) summed over every rule assignment
// of the tree (per-node masks over the full space): what HDCG approximates (Eq. 4), by brute force.
std::map<std::vector<unsigned>, double> exhaustive_hdcg(const Model& m, const Grounder& g, const Flat& f, Workspace& ws) {
  const int R = g.space().rules().size();
  std::vector<int> rule_items(R);
  for (int i = 0; i < R; ++i) rule_items[i] = i;
  std::map<unsigned, double> pP;
  auto rpfs = features_of(m.rules, g.compiled_rules(), f);
  auto spfs = features_of(m.symbols, g.compiled_symbols(), f);
  for_all(f.nodes.size(), R, [&](const std::vector<unsigned>& masks) {
    pP[masks.back()] += std::exp(log_p(m.rules, g.compiled_rules(), rpfs, rule_items, f, masks, ws));
  });
  std::map<std::vector<unsigned>, double> score;
  for (const auto& entry : pP) {
    const auto P = entry.first;
    const double p = entry.second;  // a copy: clang 14 cannot capture a structured binding
    std::vector<int> rules;
    for (int r = 0; r < R; ++r)
      if ((P >> r) & 1) rules.push_back(r);
    std::vector<int> sub = g.space().admitted(rules);
    for_all(f.nodes.size(), sub.size(), [&](const std::vector<unsigned>& masks) {
      std::vector<unsigned> full(masks.size(), 0);
      for (size_t j = 0; j < masks.size(); ++j)
        for (size_t k = 0; k < sub.size(); ++k)
          if ((masks[j] >> k) & 1) full[j] |= 1u << sub[k];
      score[full] += p * std::exp(log_p(m.symbols, g.compiled_symbols(), spfs, sub, f, masks, ws));
    });
  }
  return score;
}

}  // namespace

TEST(Dcg, UnboundedBeamEqualsExhaustiveEnumeration) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  for (unsigned seed : test::oracle_seeds({1u, 2u, 3u})) {
    Model m = random_model(s, ex, seed);
    Grounder g(m, s, ex.world);
    ASSERT_EQ(g.space().size(), 6);
    Flat f;
    flatten(ex.tree, f);
    std::vector<int> items(6);
    for (int i = 0; i < 6; ++i) items[i] = i;
    Workspace ws;
    double best = -INFINITY;
    std::vector<unsigned> arg;
    auto pfs = features_of(m.symbols, g.compiled_symbols(), f);
    for_all(f.nodes.size(), 6, [&](const std::vector<unsigned>& masks) {
      double lp = log_p(m.symbols, g.compiled_symbols(), pfs, items, f, masks, ws);
      if (lp > best) best = lp, arg = masks;
    });
    EngineOptions opt;
    opt.beam = EngineOptions::kMaxBeam;  // unbounded: more than every subset
    opt.max_candidates = 1LL << 26;      // and every child context searched (no cap: no warning)
    InferenceResult r = g.infer(ex.tree, Engine::DCG, opt, ws);
    // Random weights may ground the root to nothing or to another type than the words name; no search was cut short.
    for (const auto& w : r.warnings)
      EXPECT_TRUE(w.find("grounds to nothing") != std::string::npos || w.find("of another type") != std::string::npos) << w;
    EXPECT_NEAR(r.log_prob, best, 1e-9) << "seed " << seed;
    for (size_t j = 0; j < f.nodes.size(); ++j) {
      unsigned mask = 0;
      for (int id : r.phrases[j].chosen) mask |= 1u << id;
      EXPECT_EQ(mask, arg[j]) << "phrase " << j << " seed " << seed;
    }
    // A beam of 1 keeps only the greedy path: never better than the optimum.
    opt.beam = 1;
    EXPECT_LE(g.infer(ex.tree, Engine::DCG, opt, ws).log_prob, best + 1e-9);
  }
}

TEST(Hdcg, UnboundedBeamsEqualExhaustiveMarginalisationOverRuleSets) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  for (unsigned seed : test::oracle_seeds({4u, 5u})) {
    Model m = random_model(s, ex, seed);
    Grounder g(m, s, ex.world);
    ASSERT_EQ(g.space().rules().size(), 3);  // kitchen, hallway, back
    Flat f;
    flatten(ex.tree, f);
    Workspace ws;
    const std::map<std::vector<unsigned>, double> score = exhaustive_hdcg(m, g, f, ws);
    double best = -1;
    std::vector<unsigned> arg;
    for (const auto& [k, v] : score)
      if (v > best) best = v, arg = k;
    EngineOptions opt;
    opt.beam = EngineOptions::kMaxBeam;  // unbounded: more than every subset
    opt.rule_beam = EngineOptions::kMaxBeam;
    opt.rule_threshold = 0;  // every rule set, however unlikely
    InferenceResult r = g.infer(ex.tree, Engine::HDCG, opt, ws);
    EXPECT_NEAR(std::exp(r.log_prob), best, 1e-9) << "seed " << seed;
    for (size_t j = 0; j < f.nodes.size(); ++j) {
      unsigned mask = 0;
      for (int id : r.phrases[j].chosen) mask |= 1u << id;
      EXPECT_EQ(mask, arg[j]) << "phrase " << j;
    }
    EXPECT_EQ(r.reduced.size(), 8u);  // every rule set of 3 rules
  }
}

// Two seeds of random_model(): the first whose optimum grounds the root to nothing and the first whose
// optimum does not, found with the unconstrained engine and wide beams (cheaper than unbounded ones;
// the tests below compare each seed with exhaustive enumeration and fail if none had an empty optimum),
// so that they check both cases whatever the features are.
namespace {
std::vector<unsigned> seeds_with_and_without_an_empty_optimum(Engine engine) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  EngineOptions opt;
  opt.beam = opt.rule_beam = 64;
  opt.rule_threshold = 0;
  opt.allow_empty_root = true;
  unsigned empty = 0, other = 0;
  Workspace ws;
  for (unsigned seed = 1; seed <= 200 && (!empty || !other); ++seed) {
    Model m = random_model(s, ex, seed);
    const bool none = Grounder(m, s, ex.world).infer(ex.tree, engine, opt, ws).groundings.empty();
    if (none && !empty) empty = seed;
    if (!none && !other) other = seed;
  }
  EXPECT_TRUE(empty && other) << "200 seeds and not both kinds of optimum";
  if (test::kSanitized) return {empty};  // the case the constraint changes (as oracle_seeds keeps one)
  return {empty, other};
}
}  // namespace

// A model whose training roots all grounded to something returns the best assignment whose root grounds to
// something: on the tiny space, the exhaustive optimum over those assignments; allow_empty_root, the optimum.
TEST(Dcg, WhenNoTrainingRootIsEmptyTheAnswerIsTheBestWhoseRootGroundsToSomething) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  Flat f;
  flatten(ex.tree, f);
  std::vector<int> items(6);
  for (int i = 0; i < 6; ++i) items[i] = i;
  int empty_optima = 0;
  for (unsigned seed : seeds_with_and_without_an_empty_optimum(Engine::DCG)) {
    Model m = random_model(s, ex, seed);
    m.training_examples = 1, m.empty_roots = 0;
    ASSERT_TRUE(m.roots_never_empty());
    Grounder g(m, s, ex.world);
    Workspace ws;
    double best = -INFINITY, best_nonempty = -INFINITY;
    auto pfs = features_of(m.symbols, g.compiled_symbols(), f);
    for_all(f.nodes.size(), 6, [&](const std::vector<unsigned>& masks) {
      double lp = log_p(m.symbols, g.compiled_symbols(), pfs, items, f, masks, ws);
      best = std::max(best, lp);
      if (masks.back()) best_nonempty = std::max(best_nonempty, lp);
    });
    if (best_nonempty < best) ++empty_optima;
    EngineOptions opt;
    opt.beam = EngineOptions::kMaxBeam;
    opt.max_candidates = 1LL << 26;
    InferenceResult r = g.infer(ex.tree, Engine::DCG, opt, ws);
    EXPECT_NEAR(r.log_prob, best_nonempty, 1e-9) << "seed " << seed;
    EXPECT_FALSE(r.groundings.empty()) << "seed " << seed;
    ASSERT_EQ(r.empty_root_passed_over.has_value(), best_nonempty < best) << "seed " << seed;
    if (r.empty_root_passed_over) {
      EXPECT_NEAR(*r.empty_root_passed_over, best, 1e-9) << "seed " << seed;
    }
    // Every solution kept is still ranked (the confidence is over them all), and the passing over is said.
    EXPECT_EQ(std::any_of(r.solutions.begin(), r.solutions.end(), [](const auto& so) { return so.root.empty(); }), true) << "seed " << seed;
    EXPECT_EQ(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) { return w.find("grounds the root to nothing") != std::string::npos; }),
              best_nonempty < best) << "seed " << seed;
    opt.allow_empty_root = true;
    const InferenceResult any = g.infer(ex.tree, Engine::DCG, opt, ws);
    EXPECT_NEAR(any.log_prob, best, 1e-9) << "seed " << seed;
    EXPECT_FALSE(any.empty_root_passed_over) << "seed " << seed;
    // A model that recorded an empty training root, or none (written before), is not constrained.
    opt.allow_empty_root = false;
    for (int recorded : test::kSanitized ? std::vector<int>{1} : std::vector<int>{1, -1}) {
      m.empty_roots = recorded;
      Grounder g1(m, s, ex.world);
      EXPECT_NEAR(g1.infer(ex.tree, Engine::DCG, opt, ws).log_prob, best, 1e-9) << "seed " << seed << ", empty_roots " << recorded;
    }
  }
  EXPECT_GT(empty_optima, 0) << "no seed's optimum grounds the root to nothing: the test shows nothing";
}

TEST(Hdcg, WhenNoTrainingRootIsEmptyTheAnswerIsTheBestMarginalisedSolutionWhoseRootGroundsToSomething) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  Flat f;
  flatten(ex.tree, f);
  int empty_optima = 0;
  for (unsigned seed : seeds_with_and_without_an_empty_optimum(Engine::HDCG)) {
    Model m = random_model(s, ex, seed);
    m.training_examples = 1, m.empty_roots = 0;
    Grounder g(m, s, ex.world);
    Workspace ws;
    const std::map<std::vector<unsigned>, double> score = exhaustive_hdcg(m, g, f, ws);
    double best = -1, best_nonempty = -1;
    for (const auto& [k, v] : score) {
      best = std::max(best, v);
      if (k.back()) best_nonempty = std::max(best_nonempty, v);
    }
    if (best_nonempty < best) ++empty_optima;
    EngineOptions opt;
    opt.beam = EngineOptions::kMaxBeam;
    opt.rule_beam = EngineOptions::kMaxBeam;
    opt.rule_threshold = 0;
    opt.max_candidates = 1LL << 26;
    InferenceResult r = g.infer(ex.tree, Engine::HDCG, opt, ws);
    EXPECT_NEAR(std::exp(r.log_prob), best_nonempty, 1e-9) << "seed " << seed;
    EXPECT_FALSE(r.groundings.empty()) << "seed " << seed;
    ASSERT_EQ(r.empty_root_passed_over.has_value(), best_nonempty < best) << "seed " << seed;
    if (r.empty_root_passed_over) {
      EXPECT_NEAR(std::exp(*r.empty_root_passed_over), best, 1e-9) << "seed " << seed;
    }
    unsigned answer = 0;
    for (int id : r.phrases.back().chosen) answer |= 1u << id;
    double z = 0, same_root = 0;
    for (const auto& [k, v] : score) z += v, same_root += k.back() == answer ? v : 0;
    EXPECT_NEAR(answer_confidence(r), same_root / z, 1e-6) << "over every solution, the empty ones too: seed " << seed;
    opt.allow_empty_root = true;
    EXPECT_NEAR(std::exp(g.infer(ex.tree, Engine::HDCG, opt, ws).log_prob), best, 1e-9) << "seed " << seed;
  }
  EXPECT_GT(empty_optima, 0) << "no seed's optimum grounds the root to nothing: the test shows nothing";
}

// A bounded beam against an independent exact top-K: on the chain NP < PP < VP, the K best of
// (entry of the child's top-K) x (every subset of the phrase), level by level, by brute force.
TEST(Dcg, BoundedBeamsEqualAnIndependentExactTopK) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  for (unsigned seed : {4u, 5u, 6u})
    for (int K : {1, 2, 3, 5, 8}) {
      Model m = random_model(s, ex, seed);
      Grounder g(m, s, ex.world);
      Flat f;
      flatten(ex.tree, f);
      ASSERT_EQ(f.nodes.size(), 3u);  // a chain: node j's one child is node j - 1
      std::vector<int> items(6);
      for (int i = 0; i < 6; ++i) items[i] = i;
      Workspace ws;
      auto pfs = features_of(m.symbols, g.compiled_symbols(), f);
      // Score of phrase j's own factors for `mask`, given the child's set: log_p over a one-node "tree".
      auto own = [&](size_t j, unsigned mask, unsigned child_mask) {
        Flat one;
        one.nodes = {f.nodes[j]};
        one.kids = {f.kids[j].empty() ? std::vector<int>{} : std::vector<int>{1}};
        std::vector<PhraseFeatures> pf = {pfs[j]};
        return log_p(m.symbols, g.compiled_symbols(), pf, items, one, {mask, child_mask}, ws);
      };
      std::vector<std::pair<double, unsigned>> beam = {{0.0, 0u}};  // (score so far, the previous node's set)
      for (size_t j = 0; j < 3; ++j) {
        std::vector<std::pair<double, unsigned>> next;
        for (const auto& [lp, child] : beam)
          for (unsigned mask = 0; mask < 64; ++mask) next.push_back({lp + own(j, mask, child), mask});
        std::sort(next.begin(), next.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        next.resize(std::min(next.size(), static_cast<size_t>(K)));
        beam = next;
      }
      EngineOptions opt;
      opt.beam = K;
      InferenceResult r = g.infer(ex.tree, Engine::DCG, opt, ws);
      const auto& root = r.phrases.back().beam;
      ASSERT_EQ(root.size(), beam.size()) << "seed " << seed << " K " << K;
      for (size_t k = 0; k < beam.size(); ++k) {
        EXPECT_NEAR(root[k].log_prob, beam[k].first, 1e-9) << "seed " << seed << " K " << K << " entry " << k;
        unsigned mask = 0;
        for (int id : root[k].on) mask |= 1u << id;
        EXPECT_EQ(mask, beam[k].second) << "seed " << seed << " K " << K << " entry " << k;
      }
    }
}

TEST(G3, EqualsBruteForceAndRefusesHugeSpacesQuickly) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  Model m = random_model(s, ex, 7);
  Grounder g(m, s, ex.world);
  Workspace ws;
  EngineOptions opt;
  opt.beam = EngineOptions::kMaxBeam;  // unbounded here: 2^6 sets
  opt.max_candidates = 1LL << 26;      // and every child context searched (no cap: no warning)
  InferenceResult g3 = g.infer(ex.tree, Engine::G3, opt, ws);
  for (const auto& w : g3.warnings)  // random weights may ground the root to nothing; no search was cut short
    EXPECT_NE(w.find("grounds to nothing"), std::string::npos) << w;
  // Against an independent enumeration of every assignment (64 sets at each of 3 phrases), not DCG.
  Flat f;
  flatten(ex.tree, f);
  std::vector<int> items(6);
  for (int i = 0; i < 6; ++i) items[i] = i;
  auto pfs = features_of(m.symbols, g.compiled_symbols(), f);
  double best = -INFINITY;
  std::vector<unsigned> arg;
  for_all(f.nodes.size(), 6, [&](const std::vector<unsigned>& masks) {
    double lp = log_p(m.symbols, g.compiled_symbols(), pfs, items, f, masks, ws);
    if (lp > best) best = lp, arg = masks;
  });
  EXPECT_NEAR(g3.log_prob, best, 1e-9);
  for (size_t j = 0; j < f.nodes.size(); ++j) {
    unsigned mask = 0;
    for (int id : g3.phrases[j].chosen) mask |= 1u << id;
    EXPECT_EQ(mask, arg[j]) << "phrase " << j;
  }
  // Exact counts: one set factor per (set, child context). The leaf NP has one context (64 sets, all kept);
  // the PP one per NP entry (64 x 64, all 4,096 kept); the VP one per PP entry (4,096 x 64).
  ASSERT_EQ(g3.phrases.size(), 3u);
  EXPECT_EQ(g3.phrases[0].factor_evaluations, 64);
  EXPECT_EQ(g3.phrases[1].factor_evaluations, 64 * 64);
  EXPECT_EQ(g3.phrases[2].factor_evaluations, 64 * 64 * 64);
  EXPECT_EQ(g3.factor_evaluations, 64 + 64 * 64 + 64 * 64 * 64);
  opt.max_candidates = EngineOptions{}.max_candidates;
  opt.max_g3_sets = 32;
  try {
    g.infer(ex.tree, Engine::G3, opt, ws);
    FAIL() << "G3 should refuse 64 sets over a limit of 32";
  } catch (const EngineError& e) {
    EXPECT_NE(std::string(e.what()).find("64 sets, over the limit of 32"), std::string::npos) << e.what();
  }
  // The paper's 70-constituent world: 2^70 sets, refused at once.
  Schema nav = test::navigation_schema();
  Model mn;
  mn.schema = nav.name;
  mn.schema_signature = schema_signature(nav);
  Grounder gn(mn, nav, test::fig2_world());
  EXPECT_THROW(gn.infer(ex.tree, Engine::G3, EngineOptions{}, ws), EngineError);
}

TEST(Dcg, CountsFactorEvaluationsExactly) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  Model m = random_model(s, ex, 9);
  Grounder g(m, s, ex.world);
  Workspace ws;
  EngineOptions opt;
  opt.beam = 4;
  InferenceResult r = g.infer(ex.tree, Engine::DCG, opt, ws);
  // Leaf NP: one context; PP: 4 child entries; VP: 4 child entries; 6 constituents each.
  ASSERT_EQ(r.phrases.size(), 3u);
  EXPECT_EQ(r.phrases[0].factor_evaluations, 6);
  EXPECT_EQ(r.phrases[1].factor_evaluations, 4 * 6);
  EXPECT_EQ(r.phrases[2].factor_evaluations, 4 * 6);
  EXPECT_EQ(r.factor_evaluations, 6 + 24 + 24);
  for (const auto& p : r.phrases) {
    EXPECT_LE(p.beam.size(), 4u);
    for (size_t k = 1; k < p.beam.size(); ++k) EXPECT_GE(p.beam[k - 1].log_prob, p.beam[k].log_prob);
  }
}

TEST(Trace, RecordsEveryStepOnlyWhenAsked) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  Model m = random_model(s, ex, 11);
  Grounder g(m, s, ex.world);
  Workspace ws;
  EngineOptions opt;
  InferenceResult quiet = g.infer(ex.tree, Engine::HDCG, opt, ws);
  EXPECT_TRUE(quiet.trace.empty());
  opt.trace = true;
  InferenceResult r = g.infer(ex.tree, Engine::HDCG, opt, ws);
  long long factors = 0, kept = 0, beams = 0;
  for (const auto& e : r.trace.events) {
    factors += std::holds_alternative<TraceFactor>(e);
    beams += std::holds_alternative<TraceBeam>(e);
    if (const auto* rs = std::get_if<TraceRuleSet>(&e)) kept += rs->kept;
  }
  EXPECT_EQ(factors, r.factor_evaluations);
  EXPECT_EQ(kept, static_cast<long long>(r.reduced.size()));
  // One beam per phrase and pass: the rule pass's and each Γ(P)'s.
  EXPECT_EQ(beams, static_cast<long long>(r.phrases.size() * (1 + r.reduced.size())));
  ASSERT_TRUE(std::holds_alternative<TraceSolution>(r.trace.events.back()));
  EXPECT_DOUBLE_EQ(std::get<TraceSolution>(r.trace.events.back()).log_prob, r.log_prob);
  EXPECT_EQ(r.groundings, quiet.groundings);
  EXPECT_EQ(r.trace.message(), "");
}

// The tiny example with a random model, its grounder and a tracing option set.
struct Tiny {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  std::shared_ptr<const Model> m;
  Grounder g;
  Workspace ws;
  EngineOptions opt;
  explicit Tiny(unsigned seed) : m(std::make_shared<const Model>(random_model(s, ex, seed))), g(m, s, ex.world) { opt.trace = true; }
};

TEST(Trace, KeepsEveryRuleSetConsideredTheSkippedOnesToo) {
  Tiny tiny(11);
  Grounder& g = tiny.g;
  const Example& ex = tiny.ex;
  Workspace& ws = tiny.ws;
  EngineOptions& opt = tiny.opt;
  opt.rule_beam = 8;
  opt.rule_threshold = 0;  // nothing skipped
  InferenceResult all = g.infer(ex.tree, Engine::HDCG, opt, ws);
  opt.rule_threshold = 1;  // only the best set (and ties) kept
  InferenceResult one = g.infer(ex.tree, Engine::HDCG, opt, ws);
  auto sets = [](const InferenceResult& r, bool kept) {
    int n = 0;
    double p = 0;
    for (const auto& e : r.trace.events)
      if (const auto* rs = std::get_if<TraceRuleSet>(&e); rs && rs->kept == kept) ++n, p += std::exp(rs->log_p);
    return std::pair{n, p};
  };
  ASSERT_GE(sets(all, true).first, 2) << "the tiny model's root beam expresses several rule sets";
  EXPECT_EQ(sets(all, false).first, 0);
  EXPECT_NEAR(sets(all, true).second, 1.0, 1e-9);  // p(P) over every set considered
  EXPECT_EQ(sets(one, true).first, static_cast<int>(one.reduced.size()));
  EXPECT_EQ(sets(one, true).first + sets(one, false).first, sets(all, true).first) << "skipped sets are recorded, not dropped";
  EXPECT_NEAR(sets(one, true).second + sets(one, false).second, 1.0, 1e-9);
}

TEST(Trace, IsBoundedAndSaysWhereItStopped) {
  Tiny tiny(11);
  Grounder& g = tiny.g;
  const Example& ex = tiny.ex;
  Workspace& ws = tiny.ws;
  EngineOptions& opt = tiny.opt;
  InferenceResult full = g.infer(ex.tree, Engine::DCG, opt, ws);
  opt.trace_limit = 10;
  InferenceResult r = g.infer(ex.tree, Engine::DCG, opt, ws);
  EXPECT_EQ(r.trace.size(), 10u);
  EXPECT_TRUE(r.trace.truncated);
  EXPECT_NE(r.trace.message().find("limit"), std::string::npos);
  EXPECT_EQ(r.groundings, full.groundings) << "inference runs to the end";
  EXPECT_EQ(r.factor_evaluations, full.factor_evaluations);
}

// A limit on the factor events alone keeps every other event: each phrase's beam is recorded to the root.
TEST(Trace, AFactorLimitLeavesOutFactorsOnlyAndSaysSo) {
  Tiny tiny(11);
  EngineOptions& opt = tiny.opt;
  InferenceResult full = tiny.g.infer(tiny.ex.tree, Engine::DCG, opt, tiny.ws);
  auto count = [](const Trace& t, auto* tag) {
    using T = std::remove_pointer_t<decltype(tag)>;
    return std::count_if(t.events.begin(), t.events.end(), [](const TraceEvent& e) { return std::holds_alternative<T>(e); });
  };
  ASSERT_GT(count(full.trace, static_cast<TraceFactor*>(nullptr)), 7);
  EXPECT_EQ(full.trace.message(), "");
  opt.trace_factor_limit = 7;
  InferenceResult r = tiny.g.infer(tiny.ex.tree, Engine::DCG, opt, tiny.ws);
  EXPECT_EQ(count(r.trace, static_cast<TraceFactor*>(nullptr)), 7);
  EXPECT_EQ(r.trace.factors, 7u);
  EXPECT_EQ(count(r.trace, static_cast<TraceBeam*>(nullptr)), count(full.trace, static_cast<TraceBeam*>(nullptr))) << "every phrase's beam";
  EXPECT_EQ(count(r.trace, static_cast<TraceContext*>(nullptr)), count(full.trace, static_cast<TraceContext*>(nullptr)));
  EXPECT_FALSE(r.trace.truncated);
  EXPECT_TRUE(r.trace.factors_truncated);
  EXPECT_NE(r.trace.message().find("trace_factor_limit"), std::string::npos) << r.trace.message();
  EXPECT_EQ(r.groundings, full.groundings);
}

TEST(Explain, TheTermsSumToTheLogitOfEveryFactorTheEngineEvaluated) {
  Tiny tiny(5);
  Grounder& g = tiny.g;
  const Example& ex = tiny.ex;
  Workspace& ws = tiny.ws;
  EngineOptions& opt = tiny.opt;
  InferenceResult r = g.infer(ex.tree, Engine::DCG, opt, ws);
  // The root's children, as post-order indices: child c ends where the phrases of children 0..c end.
  std::vector<int> kids;
  int end = 0;
  for (const auto& c : ex.tree.children) kids.push_back((end += static_cast<int>(c.phrase_count())) - 1);
  const int root = static_cast<int>(r.phrases.size()) - 1;
  std::vector<std::vector<int>> sets;
  int checked = 0;
  for (const auto& e : r.trace.events) {
    if (const auto* c = std::get_if<TraceContext>(&e); c && c->phrase == root) {
      sets.clear();
      for (size_t k = 0; k < kids.size(); ++k) sets.push_back(r.phrases[static_cast<size_t>(kids[k])].beam[static_cast<size_t>(c->child_entries[k])].on);
    }
    const auto* f = std::get_if<TraceFactor>(&e);
    if (!f || f->phrase != root) continue;
    Grounder::Explanation x = g.explain(ex.tree, root, sets, f->item, false, ws);
    double sum = 0;
    for (const auto& t : x.terms) sum += t.weight;
    EXPECT_NEAR(sum, x.logit, 1e-9);
    EXPECT_NEAR(x.p_true, f->p_true, 1e-12) << "the explanation is of the factor the engine evaluated";
    for (size_t k = 1; k < x.terms.size(); ++k) EXPECT_GE(std::fabs(x.terms[k - 1].weight), std::fabs(x.terms[k].weight));
    ++checked;
  }
  EXPECT_GT(checked, 0);
  EXPECT_THROW(g.explain(ex.tree, root, {}, 0, false, ws), EngineError);  // the root has children
}

TEST(Grounder, HoldsItsModelWhenGivenAShare) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  auto m = std::make_shared<const Model>(random_model(s, ex, 3));
  std::weak_ptr<const Model> watch = m;
  Grounder g(m, s, ex.world);
  m.reset();  // the session swapped in another model
  ASSERT_FALSE(watch.expired());
  Workspace ws;
  EXPECT_NO_THROW(g.infer(ex.tree, Engine::DCG, EngineOptions{}, ws));
}

TEST(Grounder, RefusesAModelOfAnotherSchema) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  Model m = random_model(s, ex, 1);
  Schema other = s;
  other.kinds.pop_back();
  EXPECT_THROW(Grounder(m, other, ex.world), EngineError);
  other = s;
  other.name = "else";
  EXPECT_THROW(Grounder(m, other, ex.world), EngineError);
}

TEST(EngineNames, RoundTrip) {
  for (Engine e : {Engine::DCG, Engine::HDCG, Engine::G3}) EXPECT_EQ(engine_from(to_string(e)), e);
  EXPECT_THROW(engine_from("g4"), std::invalid_argument);
}

TEST(Hdcg, SolutionsAreRankedByTheirScoreMarginalisedOverTheRuleSets) {
  Schema s = tiny_schema();
  Example ex = tiny_example();
  Model m = random_model(s, ex, 11);
  Grounder g(m, s, ex.world);
  Workspace ws;
  EngineOptions opt;
  opt.rule_beam = 8;
  opt.rule_threshold = 0;
  InferenceResult r = g.infer(ex.tree, Engine::HDCG, opt, ws);
  ASSERT_FALSE(r.solutions.empty());
  EXPECT_DOUBLE_EQ(r.solutions.front().log_prob, r.log_prob);
  EXPECT_EQ(r.solutions.front().root, r.phrases.back().chosen);
  double total = 0;
  for (size_t k = 0; k < r.solutions.size(); ++k) {
    total += std::exp(r.solutions[k].log_prob);
    if (k) {
      EXPECT_GE(r.solutions[k - 1].log_prob, r.solutions[k].log_prob);
    }
    EXPECT_FALSE(r.solutions[k].from.empty());
  }
  EXPECT_LE(total, 1 + 1e-9);
  InferenceResult d = g.infer(ex.tree, Engine::DCG, opt, ws);
  EXPECT_EQ(d.solutions.size(), d.phrases.back().beam.size());
}

// Reliability: a phrase's child contexts, G3's set factors and the beams are bounded (issue 14, items 5-7).
namespace {
Phrase many_children(int k) {
  std::string t = "(VP (VB go)";
  for (int i = 0; i < k; ++i) t += " (NP (DT the) (NN kitchen))";
  return parse_ptb(t + ")");
}
}  // namespace

TEST(Engine, APhraseWithTwelveChildrenSearchesTheMostProbableContextsAndSaysSo) {
  Tiny tiny(3);  // the fixture above: the tiny domain, a random model
  const Grounder& g = tiny.g;
  Phrase tree = many_children(12);  // 4^12 = 16.8 M combinations of the children's beam entries
  test::Bounded b = test::run_bounded(20, [&] {
    for (Engine e : {Engine::DCG, Engine::HDCG}) {
      Workspace ws;
      InferenceResult r = g.infer(tree, e, EngineOptions{}, ws);
      ASSERT_EQ(r.phrases.size(), 13u);  // 12 NPs and the VP
      // The root: 4096 contexts (the limit), each evaluating every item once.
      long long items = e == Engine::DCG ? g.space().size() : g.space().rules().size();
      EXPECT_EQ(r.root().rule_evaluations ? r.root().rule_evaluations : r.root().factor_evaluations, 4096 * items);
      ASSERT_FALSE(r.warnings.empty());
      EXPECT_NE(r.warnings[0].find("1.68e+07 contexts; the 4096 most probable were searched"), std::string::npos) << r.warnings[0];
      EXPECT_NE(r.warnings[0].find("max_contexts 4096"), std::string::npos);
      EXPECT_FALSE(r.groundings.empty() && r.log_prob == 0 && r.solutions.empty());
    }
  });
  EXPECT_TRUE(b.ok) << b.why;
  EXPECT_LT(b.peak_mb, 1024);
}

TEST(Engine, OverTheContextLimitTheMostProbableContextsAreSearchedInOrder) {
  Tiny tiny(5);  // the fixture above: the tiny domain, a random model
  const Grounder& g = tiny.g;
  Phrase tree = many_children(3);  // 4^3 = 64 contexts at the root
  EngineOptions opt;
  opt.trace = true;
  opt.max_contexts = 10;
  Workspace ws;
  InferenceResult r = g.infer(tree, Engine::DCG, opt, ws);
  ASSERT_EQ(r.warnings.size(), 1u);
  // Independently: every combination's summed child log-probability, sorted; the 10 best are those searched.
  const int root = static_cast<int>(r.phrases.size()) - 1;
  std::vector<std::vector<int>> searched;
  std::vector<std::vector<BeamEntry>> beams(r.phrases.size());
  for (const auto& ev : r.trace.events) {
    if (auto* b = std::get_if<TraceBeam>(&ev)) beams[static_cast<size_t>(b->phrase)] = b->entries;
    if (auto* c = std::get_if<TraceContext>(&ev); c && c->phrase == root) searched.push_back(c->child_entries);
  }
  ASSERT_EQ(searched.size(), 10u);
  std::vector<int> child_nodes;
  for (int j = 0; j < root; ++j) child_nodes.push_back(j);  // the three NPs are the root's only phrase children
  ASSERT_EQ(child_nodes.size(), 3u);
  std::vector<double> all;
  for (size_t a = 0; a < beams[0].size(); ++a)
    for (size_t b2 = 0; b2 < beams[1].size(); ++b2)
      for (size_t c = 0; c < beams[2].size(); ++c) all.push_back(beams[0][a].log_prob + beams[1][b2].log_prob + beams[2][c].log_prob);
  std::sort(all.rbegin(), all.rend());
  std::vector<double> got;
  for (const auto& ctx : searched)
    got.push_back(beams[0][static_cast<size_t>(ctx[0])].log_prob + beams[1][static_cast<size_t>(ctx[1])].log_prob +
                  beams[2][static_cast<size_t>(ctx[2])].log_prob);
  std::set<std::vector<int>> distinct(searched.begin(), searched.end());
  EXPECT_EQ(distinct.size(), 10u);
  std::sort(got.rbegin(), got.rend());
  for (size_t k = 0; k < 10; ++k) EXPECT_NEAR(got[k], all[k], 1e-12) << k;
  // Under the limit, every context and no warning.
  opt.max_contexts = 64;
  InferenceResult full = g.infer(tree, Engine::DCG, opt, ws);
  EXPECT_TRUE(full.warnings.empty());
}

TEST(G3, WideBeamsOverManyChildrenAreBoundedOrRefused) {
  Tiny tiny(11);  // the fixture above: the tiny domain, a random model
  const Grounder& g = tiny.g;
  Phrase tree = many_children(3);
  test::Bounded b = test::run_bounded(20, [&] {
    Workspace ws;
    EngineOptions opt;
    opt.beam = 100;  // 100^3 contexts x 2^6 sets at the root: bounded by max_contexts and max_candidates
    InferenceResult r = g.infer(tree, Engine::G3, opt, ws);
    EXPECT_FALSE(r.warnings.empty());
    opt.max_g3_evaluations = 1000;
    try {
      g.infer(tree, Engine::G3, opt, ws);
      ADD_FAILURE() << "G3 should refuse over max_g3_evaluations";
    } catch (const EngineError& e) {
      EXPECT_NE(std::string(e.what()).find("over the limit of 1000"), std::string::npos) << e.what();
    }
  });
  EXPECT_TRUE(b.ok) << b.why;
  EXPECT_LT(b.peak_mb, 1024);
}

TEST(Engine, BeamsOverTheLimitAreRefusedNamingIt) {
  Tiny tiny(1);  // the fixture above: the tiny domain, a random model
  const Grounder& g = tiny.g;
  Workspace ws;
  EngineOptions opt;
  opt.beam = 100000;
  EXPECT_NE(options_problem(opt).find("beam 100000 is out of range: 1 to 10000"), std::string::npos) << options_problem(opt);
  EXPECT_THROW(g.infer(tiny.ex.tree, Engine::DCG, opt, ws), EngineError);
  opt.beam = 4;
  opt.rule_beam = 2147483647;
  EXPECT_NE(options_problem(opt).find("rule beam"), std::string::npos);
  opt.rule_beam = 4;
  opt.rule_threshold = std::nan("");
  EXPECT_FALSE(options_problem(opt).empty());
}

// Issue 27, items 3-5: memory is bounded by construction. A VP with 600 NP children took 1.3-1.5 GB
// (1,000: out of memory at 4 GB): the best-first context heap copied a 600-int tuple per state. Its
// states are 16 bytes now, and everything the search holds is counted against the memory budget.
TEST(Engine, AThousandChildrenAreSearchedInBoundedMemory) {
  Tiny tiny(7);  // the fixture above: the tiny domain, a random model
  const Grounder& g = tiny.g;
  Phrase tree = many_children(1000);
  test::Bounded b = test::run_bounded(120, [&] {
    for (Engine e : {Engine::DCG, Engine::HDCG}) {
      Workspace ws;
      InferenceResult r = g.infer(tree, e, EngineOptions{}, ws);
      ASSERT_EQ(r.phrases.size(), 1001u);
      ASSERT_FALSE(r.warnings.empty());
      EXPECT_NE(r.warnings[0].find("the 4096 most probable were searched"), std::string::npos) << r.warnings[0];
    }
  });
  EXPECT_TRUE(b.ok) << b.why;
  EXPECT_LT(b.peak_mb, 512);
}

TEST(Engine, OverTheMemoryBudgetTheSearchIsRefusedNamingTheSizes) {
  Tiny tiny(7);
  const Grounder& g = tiny.g;
  Phrase tree = many_children(600);
  EngineOptions opt;
  opt.memory_budget = kMinMemoryBudget;  // 1 MiB: 4096 contexts of 600 ints do not fit
  EXPECT_EQ(options_problem(opt), "");
  Workspace ws;
  try {
    g.infer(tree, Engine::DCG, opt, ws);
    ADD_FAILURE() << "600 children's contexts fit in 1 MiB?";
  } catch (const BudgetExceeded& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("phrase VP \"go the kitchen"), std::string::npos) << m;
    EXPECT_NE(m.find("4096 contexts of its 600 children would hold"), std::string::npos) << m;
    EXPECT_NE(m.find("over the memory budget of 1 MiB (--memory MIB raises it)"), std::string::npos) << m;
  }
  opt.memory_budget = kMinMemoryBudget - 1;
  EXPECT_NE(options_problem(opt).find("must be at least 1 MiB"), std::string::npos) << options_problem(opt);
  // A wide beam on every pass of HDCG holds its beams, passes and solutions within the budget too.
  opt.memory_budget = kMinMemoryBudget;
  opt.beam = 10000;
  opt.rule_beam = 10000;
  opt.rule_threshold = 0;
  Phrase small = many_children(4);
  try {
    InferenceResult r = g.infer(small, Engine::HDCG, opt, ws);
    EXPECT_FALSE(r.groundings.empty() && r.solutions.empty());
  } catch (const BudgetExceeded& e) {
    EXPECT_NE(std::string(e.what()).find("over the memory budget of 1 MiB"), std::string::npos) << e.what();
  }
}

TEST(Trace, StopsAtHalfTheMemoryBudgetAndSaysSo) {
  Tiny tiny(11);
  const Grounder& g = tiny.g;
  Phrase tree = many_children(6);  // 4096 contexts at the root: ~30k factor events
  EngineOptions opt;
  opt.trace = true;
  opt.memory_budget = kMinMemoryBudget;
  Workspace ws;
  InferenceResult r = g.infer(tree, Engine::DCG, opt, ws);
  EXPECT_TRUE(r.trace.truncated);
  EXPECT_LE(r.trace.bytes, kMinMemoryBudget / 2);
  EXPECT_NE(r.trace.message().find("half the memory budget of 1 MiB"), std::string::npos) << r.trace.message();
  opt.trace = false;
  EXPECT_EQ(g.infer(tree, Engine::DCG, opt, ws).groundings, r.groundings) << "inference ran to the end";
}

// Issue 27, item 4: --beam 1000 --rule-beam 1000 --rule-threshold 0 ran for minutes (10^10 candidate
// assignments); the whole inference makes at most max_total_candidates, then says which pass stopped.
TEST(Engine, OverTheCandidateLimitTheSearchIsRefusedNamingThePassAndTheBeams) {
  Tiny tiny(5);
  const Grounder& g = tiny.g;
  Phrase tree = many_children(3);
  EngineOptions opt;
  opt.max_total_candidates = 100;
  Workspace ws;
  for (Engine e : {Engine::DCG, Engine::HDCG}) {
    try {
      g.infer(tree, e, opt, ws);
      ADD_FAILURE() << "64 contexts x 4 at the root fit in 100 candidates?";
    } catch (const EngineError& x) {
      std::string m = x.what();
      EXPECT_NE(m.find("the search made more than 100 candidate assignments (EngineOptions::max_total_candidates) by " +
                       std::string(e == Engine::DCG ? "its pass" : "the rule pass")),
                std::string::npos) << m;
      EXPECT_NE(m.find("with a beam of 4"), std::string::npos) << m;
    }
  }
  opt.max_total_candidates = EngineOptions{}.max_total_candidates;
  EXPECT_NO_THROW(g.infer(tree, Engine::HDCG, opt, ws));
}

// A doubtful answer (issue 28, "failure visible"): the root names every kitchen of the world although
// the NP is narrowed by a PP, a relative clause or a superlative; a bare NP's every kitchen is no doubt,
// nor is one kitchen, nor an answer of several types or of relations.
TEST(WholeTypeDoubt, EveryEntityOfTheTypeDespiteANarrowedNounPhraseIsSaid) {
  const Schema nav = test::navigation_schema();
  const World w = test::fig2_world();
  const EntityTypeIndex types = EntityTypeIndex::of(w);
  EXPECT_EQ(types.count.at("region kitchen"), 2);
  const std::vector<Constituent> both = {parse_constituent("goal(r2)"), parse_constituent("goal(r3)")};
  Phrase rel = parse_ptb("(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (SBAR (WHNP (WDT that)) (S (VP (VBZ is) (PP (IN down) (NP (DT the) (NN hall)))))))))");
  std::string d = whole_type_doubt(rel, both, types, nav);
  EXPECT_NE(d.find("every kitchen of the world (2)"), std::string::npos) << d;
  EXPECT_NE(d.find("\"the kitchen that is down the hall\""), std::string::npos) << d;
  Phrase sup = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (JJS nearest) (NN kitchen))))");
  EXPECT_NE(whole_type_doubt(sup, both, types, nav), "");
  Phrase bare = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN kitchen))))");
  EXPECT_EQ(whole_type_doubt(bare, both, types, nav), "") << "a bare NP names every kitchen: no doubt";
  EXPECT_EQ(whole_type_doubt(rel, {parse_constituent("goal(r2)")}, types, nav), "") << "one kitchen";
  EXPECT_EQ(whole_type_doubt(rel, {parse_constituent("goal(r2)"), parse_constituent("goal(r5)")}, types, nav), "") << "two types";
  EXPECT_EQ(whole_type_doubt(rel, {parse_constituent("goal(r6)"), parse_constituent("goal(r7)"), parse_constituent("goal(r2)")}, types, nav),
            "");
  EXPECT_NE(whole_type_doubt(rel, {parse_constituent("goal(r6)"), parse_constituent("goal(r7)")}, types, nav).find("every stairs of the world (2)"), std::string::npos)
      << "both stairs";
  EXPECT_EQ(whole_type_doubt(rel, {parse_constituent("spatial_relation(near,r2)"), parse_constituent("spatial_relation(near,r3)")}, types, nav),
            "")
      << "relations are not judged";
}

// The answer is of another type than the destination names (issue 28): "go to the kitchen adjacent to the
// office" parsed with the PP on the verb answered the office; said, naming both. An answer that includes
// the type named, an NP naming no type of the world, no destination PP: no doubt.
TEST(DestinationTypeDoubt, AnAnswerOfAnotherTypeThanTheDestinationIsSaid) {
  const Schema nav = test::navigation_schema();
  const World w = test::fig2_world();
  const EntityTypeIndex types = EntityTypeIndex::of(w);
  auto words = [](const Word& word) { return std::vector<std::string>{word.text == "hall" ? "hallway" : word.text}; };
  const Phrase flat = parse_ptb("(VP (VB go) (PP (TO to) (NP (NP (DT the) (NN kitchen)) (ADJP (JJ adjacent)))) (PP (TO to) (NP (DT the) (NN office))))");
  const std::string d = destination_type_doubt(flat, {parse_constituent("goal(r4)")}, types, nav, words);
  EXPECT_NE(d.find("another type (office)"), std::string::npos) << d;
  EXPECT_NE(d.find("\"the kitchen\" names (kitchen)"), std::string::npos) << d;
  EXPECT_EQ(destination_type_doubt(flat, {parse_constituent("goal(r2)")}, types, nav, words), "") << "a kitchen";
  EXPECT_EQ(destination_type_doubt(flat, {parse_constituent("goal(r2)"), parse_constituent("goal(r4)")}, types, nav, words), "")
      << "the kitchen and the office: the type named is in it";
  const Phrase path = parse_ptb("(VP (VB go) (PP (IN down) (NP (DT the) (NN hall))) (PP (TO to) (NP (DT the) (NN kitchen))))");
  EXPECT_NE(destination_type_doubt(path, {parse_constituent("goal(r5)")}, types, nav, words), "") << "the hall is the path, not the goal";
  EXPECT_EQ(destination_type_doubt(path, {parse_constituent("goal(r2)")}, types, nav, words), "");
  const Phrase unknown = parse_ptb("(VP (VB go) (PP (TO to) (NP (DT the) (NN canteen))))");
  EXPECT_EQ(destination_type_doubt(unknown, {parse_constituent("goal(r4)")}, types, nav, words), "") << "a noun naming no type of the world";
  const Phrase find = parse_ptb("(VP (VB find) (NP (DT the) (NN kitchen)))");
  EXPECT_EQ(destination_type_doubt(find, {parse_constituent("goal(r4)")}, types, nav, words), "") << "no destination PP";
  EXPECT_EQ(destination_type_doubt(flat, {parse_constituent("spatial_relation(near,r4)")}, types, nav, words), "") << "relations are not judged";
}
