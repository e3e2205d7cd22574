#include "core/experiment.h"

#include <algorithm>
#include <cmath>

#include "core/numerics.h"
#include "core/train.h"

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
