#include "core/experiment.h"

#include <algorithm>
#include <cmath>

#include <stdexcept>

#include "core/numerics.h"
#include "core/parser.h"
#include "core/train.h"
#include "core/uncertainty.h"

namespace hdcg {


SymbolTypes symbol_types(const std::vector<const Example*>& subset, const Schema& s) {
  SymbolTypes t;
  for (const Example* ex : subset)
    ex->tree.visit_postorder([&](const Phrase& p) {
      for (const auto& g : p.groundings) {
        const Kind* k = s.find_kind(g.kind);
        if (!k) continue;
        for (size_t a = 0; a < k->args.size() && a < g.args.size(); ++a) {
          if (k->args[a].type == ArgSpec::Type::Enum) {
            t.values.insert(g.args[a]);
          } else {
            for (const auto& id : entities_of_arg(k->args[a], g.args[a]))  // a set's members too
              if (const Entity* e = ex->world.find(id)) t.entity_types.insert(e->type);
          }
        }
      }
    });
  return t;
}

Schema restrict_schema(const Schema& s, const SymbolTypes& t) {
  Schema r = s;
  for (auto& d : r.domains) {
    std::vector<std::string> keep;
    for (const auto& v : s.domain_values(d, World{}))
      if (t.values.count(v)) keep.push_back(v);
    // World-drawn values (object types) present in the subset join too.
    if (!d.world_attribute.empty())
      for (const auto& v : t.values)
        if (std::find(keep.begin(), keep.end(), v) == keep.end() && t.entity_types.count(v)) keep.push_back(v);
    d.values = keep;
    d.world_attribute.clear();
  }
  return r;
}

World restrict_world(const World& w, const SymbolTypes& t) {
  World r;
  r.name = w.name;
  r.time = w.time;
  for (const auto& e : w.entities)
    if (t.entity_types.count(e.type) || (e.cls == EntityClass::Object && e.type == "robot")) r.entities.push_back(e);
  return r;
}

std::set<std::string> individual_groundings(const std::vector<const Example*>& subset) {
  std::set<std::string> out;
  for (const Example* ex : subset)
    ex->tree.visit_postorder([&](const Phrase& p) {
      for (const auto& g : p.groundings) out.insert(g.str());
    });
  return out;
}

std::vector<ScalingRow> run_scaling(const std::vector<Example>& corpus, const Schema& s, const Model& m,
                                    const ScalingOptions& opt, const ExperimentProgress& progress) {
  std::vector<ScalingRow> rows;
  Rng rng{opt.seed};
  Workspace ws;
  EngineOptions eo;
  eo.beam = opt.beam;
  eo.rule_threshold = opt.rule_threshold;
  eo.allow_empty_root = opt.allow_empty_root;
  std::vector<int> sizes;
  for (int k : opt.subset_sizes)
    if (k >= 1) sizes.push_back(std::min<int>(k, static_cast<int>(corpus.size())));
  long total = 0, done = 0;
  for (int k : sizes) total += static_cast<long>(k) * opt.repeats;
  for (int k : sizes) {
    for (int rep = 0; rep < opt.repeats; ++rep) {
      std::vector<const Example*> subset;
      for (size_t i : rng.sample(corpus.size(), static_cast<size_t>(k))) subset.push_back(&corpus[i]);
      SymbolTypes types = symbol_types(subset, s);
      Schema rs = restrict_schema(s, types);
      std::set<std::string> ind = individual_groundings(subset);
      for (const Example* ex : subset) {
        if (progress && !progress(done, total, "scaling: subset of " + std::to_string(k))) return rows;
        ++done;
        World w = restrict_world(ex->world, types);
        Grounder g(m, rs, w, &s);  // the space cut down, the language as the whole schema has it
        int phrases = static_cast<int>(ex->tree.phrase_count());
        for (Engine e : {Engine::DCG, Engine::HDCG}) {
          InferenceResult r = g.infer(ex->tree, e, eo, ws);
          rows.push_back({"corpus", to_string(e), k, rep, ex->id, g.space().size(), phrases, r.factor_evaluations,
                          r.cpu_seconds, score(r, g.space(), ex->tree).root ? 1 : 0});
        }
        // G3 over the individual groundings of the subset found in this world.
        std::vector<int> cand;
        for (const auto& str : ind) {
          int id = g.space().find(parse_constituent(str));
          if (id >= 0) cand.push_back(id);
        }
        std::sort(cand.begin(), cand.end());
        if (!cand.empty() && static_cast<int>(cand.size()) <= opt.g3_max_groundings) {
          EngineOptions g3 = eo;
          g3.candidates = &cand;
          g3.max_g3_sets = 1LL << opt.g3_max_groundings;
          InferenceResult r = g.infer(ex->tree, Engine::G3, g3, ws);
          rows.push_back({"corpus", "g3", k, rep, ex->id, static_cast<int>(cand.size()), phrases, r.factor_evaluations,
                          r.cpu_seconds});
        }
      }
    }
  }
  if (progress) progress(total, total, "scaling");
  return rows;
}

std::vector<ScalingRow> run_scaling_generated(const std::vector<std::pair<int, std::vector<Example>>>& worlds,
                                              const Schema& s, const Model& m, const ScalingOptions& opt,
                                              const ExperimentProgress& progress) {
  std::vector<ScalingRow> rows;
  Workspace ws;
  EngineOptions eo;
  eo.beam = opt.beam;
  eo.rule_threshold = opt.rule_threshold;
  eo.allow_empty_root = opt.allow_empty_root;
  long total = 0, done = 0;
  for (const auto& [n, exs] : worlds) total += static_cast<long>(exs.size());
  for (const auto& [n, exs] : worlds) {
    if (exs.empty()) continue;
    Grounder g(m, s, exs[0].world);
    for (const auto& ex : exs) {
      if (progress && !progress(done, total, "generated worlds: " + std::to_string(n) + " regions")) return rows;
      ++done;
      for (Engine e : {Engine::DCG, Engine::HDCG}) {
        InferenceResult r = g.infer(ex.tree, e, eo, ws);
        rows.push_back({"generated", to_string(e), n, 0, ex.id, g.space().size(), static_cast<int>(ex.tree.phrase_count()),
                        r.factor_evaluations, r.cpu_seconds, score(r, g.space(), ex.tree).root ? 1 : 0});
      }
    }
  }
  if (progress) progress(total, total, "generated worlds");
  return rows;
}

std::vector<LearningRow> run_learning_curve(const std::vector<Example>& corpus, const Schema& s,
                                            const LearningOptions& opt, const ExperimentProgress& progress) {
  std::vector<LearningRow> rows;
  Rng rng{opt.seed};
  Workspace ws;
  EngineOptions eo;
  eo.beam = opt.beam;
  long total = static_cast<long>(opt.percents.size()) * opt.repeats, done = 0;
  // Grounders depend on the model; build the test set's worlds once per model.
  for (int pct : opt.percents) {
    for (int rep = 0; rep < opt.repeats; ++rep) {
      if (progress && !progress(done, total, "learning curve: " + std::to_string(pct) + "%")) return rows;
      ++done;
      size_t k = static_cast<size_t>(std::lround(pct / 100.0 * static_cast<double>(corpus.size())));
      std::vector<const Example*> train_set;
      for (size_t i : rng.sample(corpus.size(), k)) train_set.push_back(&corpus[i]);
      Model m;
      if (train_set.empty()) {
        m.schema = s.name;
        m.schema_signature = schema_signature(s);
      } else {
        m = train(train_set, s, opt.train);
      }
      for (Engine e : {Engine::DCG, Engine::HDCG}) {
        LearningRow row{pct, rep, to_string(e), static_cast<int>(k), 0, 0};
        for (const auto& ex : corpus) {
          Grounder g(m, s, ex.world);
          InferenceResult r = g.infer(ex.tree, e, eo, ws);
          row.correct += score(r, g.space(), ex.tree).root;
          ++row.tested;
        }
        rows.push_back(row);
      }
    }
  }
  if (progress) progress(total, total, "learning curve");
  return rows;
}

std::vector<QueueSimulationRow> run_queue_simulation(const std::vector<Example>& corpus, const Schema& s,
                                                     const QueueSimulationOptions& opt,
                                                     const ExperimentProgress& progress) {
  const size_t n = corpus.size();
  const size_t n_test = std::max<size_t>(1, static_cast<size_t>(std::lround(opt.test_share * static_cast<double>(n))));
  if (opt.start < 1 || opt.batch < 1) throw std::invalid_argument("the start and the batch must be at least 1");
  if (n < n_test + static_cast<size_t>(opt.start) + 1)
    throw std::invalid_argument("the corpus has " + std::to_string(n) + " examples: too few to hold out " +
                                std::to_string(n_test) + " and start from " + std::to_string(opt.start));
  for (const auto& st : opt.strategies)
    if (st != "uncertainty" && st != "random" && st != "order")
      throw std::invalid_argument("unknown strategy '" + st + "' (uncertainty, random or order)");
  std::vector<QueueSimulationRow> rows;
  const size_t pool_size = n - n_test;
  const long rounds = static_cast<long>((pool_size - static_cast<size_t>(opt.start) + static_cast<size_t>(opt.batch) - 1) /
                                        static_cast<size_t>(opt.batch)) + 1;
  const long total = rounds * static_cast<long>(opt.strategies.size() * opt.seeds.size());
  long done = 0;
  Workspace ws;
  for (uint64_t seed : opt.seeds) {
    Rng rng{seed};
    std::vector<size_t> shuffled = rng.sample(n, n);
    std::vector<size_t> test(shuffled.begin(), shuffled.begin() + static_cast<std::ptrdiff_t>(n_test));
    std::vector<size_t> pool(shuffled.begin() + static_cast<std::ptrdiff_t>(n_test), shuffled.end());
    std::sort(pool.begin(), pool.end());  // corpus order: what "order" walks down
    std::vector<size_t> start_pick = rng.sample(pool.size(), static_cast<size_t>(opt.start));
    std::vector<size_t> random_order = rng.sample(pool.size(), pool.size());  // the random strategy's, fixed per seed
    for (const auto& strategy : opt.strategies) {
      std::vector<bool> taken(pool.size(), false);
      std::vector<const Example*> annotated;
      for (size_t k : start_pick) taken[k] = true, annotated.push_back(&corpus[pool[k]]);
      for (;;) {
        if (progress && !progress(done, total, strategy + ", seed " + std::to_string(seed) + ": " +
                                                   std::to_string(annotated.size()) + " annotated"))
          return rows;
        ++done;
        QueueSimulationRow row;
        row.strategy = strategy, row.seed = seed, row.annotated = static_cast<int>(annotated.size());
        double t0 = wall_seconds();
        Model m = train(annotated, s, opt.train);
        row.train_seconds = wall_seconds() - t0;
        for (size_t t : test) {
          const Example& ex = corpus[t];
          Grounder g(m, s, ex.world);
          for (Engine e : {Engine::DCG, Engine::HDCG}) {
            InferenceResult r = g.infer(ex.tree, e, opt.engine, ws);
            (e == Engine::DCG ? row.dcg_correct : row.hdcg_correct) += score(r, g.space(), ex.tree).root;
          }
          ++row.tested;
        }
        std::vector<size_t> left;
        for (size_t k = 0; k < pool.size(); ++k)
          if (!taken[k]) left.push_back(k);
        if (left.empty()) {
          rows.push_back(row);
          break;
        }
        // The next batch.
        t0 = wall_seconds();
        std::vector<size_t> next;
        if (strategy == "order") {
          next = left;
        } else if (strategy == "random") {
          for (size_t k : random_order)
            if (!taken[k]) next.push_back(k);
        } else {
          std::vector<const Phrase*> trees;
          for (const Example* a : annotated) trees.push_back(&a->tree);
          Pcfg grammar = Pcfg::estimate(trees);
          std::vector<std::pair<double, size_t>> scored;
          std::vector<size_t> shuffled_left;  // the pool left, in the random order: ties among equal scores keep it
          for (size_t k : random_order)
            if (!taken[k]) shuffled_left.push_back(k);
          for (size_t k : shuffled_left) {
            const Example& ex = corpus[pool[k]];
            std::vector<std::string> words = tokenize(ex.instruction.empty() ? ex.tree.text() : ex.instruction);
            Grounder g(m, s, ex.world);
            double sc = 1;
            try {
              sc = assess_uncertainty(g, grammar, words, Engine::HDCG, opt.engine, ws).score;
            } catch (const std::exception&) {  // a search over its limits: as doubtful as can be
            }
            scored.emplace_back(-sc, k);  // highest score first; ties in the random order
          }
          std::stable_sort(scored.begin(), scored.end(),
                           [](const auto& a, const auto& b) { return a.first < b.first; });
          for (const auto& p : scored) next.push_back(p.second);
        }
        row.rank_seconds = wall_seconds() - t0;
        rows.push_back(row);
        next.resize(std::min(next.size(), static_cast<size_t>(opt.batch)));
        for (size_t k : next) taken[k] = true, annotated.push_back(&corpus[pool[k]]);
      }
    }
  }
  if (progress) progress(total, total, "queue simulation");
  return rows;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  f.points = static_cast<int>(std::min(x.size(), y.size()));
  if (f.points < 2) return f;
  double mx = 0, my = 0;
  for (int i = 0; i < f.points; ++i) mx += x[i], my += y[i];
  mx /= f.points, my /= f.points;
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = 0; i < f.points; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r2 = syy > 0 ? (sxy * sxy) / (sxx * syy) : 1.0;
  if (f.points > 2) {
    double s2 = std::max(0.0, syy - f.slope * sxy) / (f.points - 2);
    f.slope_se = std::sqrt(s2 / sxx);
    f.intercept_se = std::sqrt(s2 * (1.0 / f.points + mx * mx / sxx));
  }
  return f;
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double standard_error(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  double m = mean(v), ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1)) / std::sqrt(static_cast<double>(v.size()));
}

}  // namespace hdcg
