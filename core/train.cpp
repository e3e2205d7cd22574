// The only file that includes LBFGS++ (and so Eigen).
#include "core/train.h"

#include <time.h>

#include <LBFGS.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/features.h"
#include "core/numerics.h"
#include "core/symbols.h"

namespace hdcg {

namespace {

double wall_now() { return wall_seconds(); }

void flatten(const Phrase& p, std::vector<const Phrase*>& out) {
  for (const auto& c : p.children) flatten(c, out);
  out.push_back(&p);
}

}  // namespace

Objective::Objective(const std::vector<const Example*>& corpus, const Schema& s, FactorModel& m, bool rules) {
  Workspace ws;
  for (const Example* ex : corpus) {
    SymbolSpace sp = SymbolSpace::build(s, ex->world);
    CompiledSpace cs = rules ? CompiledSpace::rules(s, ex->world, sp.rules(), growing(m.ground))
                             : CompiledSpace::symbols(s, ex->world, sp, growing(m.ground));
    std::vector<const Phrase*> phrases;
    flatten(ex->tree, phrases);
    // Annotated ids per phrase.
    auto ids_of = [&](const Phrase& p) {
      std::vector<int> ids;
      if (rules) {
        // The rule model learns each phrase's subtree rules: the union of the
        // annotated rules over the phrase and its descendants, so that the
        // root's assignment is the union the paper's Fig. 8 describes and a
        // phrase sees its descendants' rules through its children.
        p.visit_postorder([&](const Phrase& q) {
          for (const auto& r : q.rules) {
            int id = sp.rules().find(r);
            if (id < 0)
              throw std::invalid_argument(ex->source_path + ":" + std::to_string(q.line) + ": rule " + r.str() +
                                          " is not in the example's rule space");
            ids.push_back(id);
          }
        });
      } else {
        for (const auto& g : p.groundings) {
          int id = sp.find(g);
          if (id < 0)
            throw std::invalid_argument(ex->source_path + ":" + std::to_string(g.line ? g.line : p.line) +
                                        ": constituent " + g.str() + " is not in the example's symbol space");
          ids.push_back(id);
        }
      }
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      return ids;
    };
    FactorModel empty;  // features need no weights
    for (const Phrase* p : phrases) {
      PhraseData d;
      PhraseFeatures pf = phrase_features(*p, growing(m.lang), cs);
      d.lang = pf.lang;
      std::vector<std::vector<int>> child_ids;
      for (const auto& c : p->children) child_ids.push_back(ids_of(c));
      std::vector<const std::vector<int>*> child_sets;
      for (const auto& c : child_ids) child_sets.push_back(&c);
      begin_phrase(empty, cs, pf, ws);
      begin_context(cs, child_sets, ws);
      std::vector<int> on = ids_of(*p);
      d.offsets.push_back(0);
      for (int i = 0; i < cs.size(); ++i) {
        item_features(cs, i, ws);
        d.feats.insert(d.feats.end(), ws.feats.begin(), ws.feats.end());
        d.offsets.push_back(static_cast<int>(d.feats.size()));
        d.label.push_back(std::binary_search(on.begin(), on.end(), i) ? 1 : 0);
      }
      pairs_ += static_cast<size_t>(cs.size());
      data_.push_back(std::move(d));
    }
  }
  n_ground_ = m.ground.size();
  m.resize_weights();
  dim_ = m.w.size();
}

double Objective::evaluate(const double* w, double* grad, double lambda) const {
  const size_t G = static_cast<size_t>(n_ground_);
  double f = 0;
  for (size_t i = 0; i < dim_; ++i) {
    f += 0.5 * lambda * w[i] * w[i];
    grad[i] = lambda * w[i];
  }
  std::vector<double> u(G, 0.0), acc(G, 0.0);
  std::vector<int> touched;
  std::vector<char> seen(G, 0);
  for (const auto& d : data_) {
    touched.clear();
    for (int g : d.feats)
      if (!seen[g]) seen[g] = 1, touched.push_back(g);
    for (int g : touched) {
      double s = 0;
      for (int l : d.lang) s += w[static_cast<size_t>(l) * G + g];
      u[g] = s;
      acc[g] = 0;
    }
    const size_t n = d.label.size();
    for (size_t i = 0; i < n; ++i) {
      double s = 0;
      for (int k = d.offsets[i]; k < d.offsets[i + 1]; ++k) s += u[d.feats[k]];
      double y = d.label[i];
      f -= y ? log_sigmoid(s) : log_sigmoid(-s);
      double r = sigmoid(s) - y;
      for (int k = d.offsets[i]; k < d.offsets[i + 1]; ++k) acc[d.feats[k]] += r;
    }
    for (int l : d.lang) {
      double* row = grad + static_cast<size_t>(l) * G;
      for (int g : touched) row[g] += acc[g];
    }
    for (int g : touched) seen[g] = 0;
  }
  return f;
}

namespace {

struct Cancelled {};

// LBFGS++ objective functor; the line search below reports each iteration.
struct Functor {
  const Objective& obj;
  double lambda;
  const ProgressFn& progress;
  const char* name;
  TrainReport& report;
  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
    ++report.evaluations;
    return obj.evaluate(x.data(), g.data(), lambda);
  }
  void iteration_done(double fx, double gnorm) {
    ++report.iterations;
    report.objective = fx;
    if (progress && !progress(TrainProgress{name, report.iterations, fx, gnorm})) throw Cancelled{};
  }
};

template <typename Scalar>
struct ReportingLineSearch {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  template <typename Foo>
  static void LineSearch(Foo& f, Scalar& fx, Vector& x, Vector& grad, Scalar& step, const Vector& drt,
                         const Vector& xp, const LBFGSpp::LBFGSParam<Scalar>& param) {
    LBFGSpp::LineSearchNocedalWright<Scalar>::LineSearch(f, fx, x, grad, step, drt, xp, param);
    f.iteration_done(fx, grad.norm());
  }
};

void fit(const Objective& obj, FactorModel& m, const TrainOptions& opt, const ProgressFn& progress, const char* name,
         TrainReport& report) {
  double t0 = wall_now();
  report.pairs = obj.pairs();
  report.weights = obj.dimension();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(obj.dimension()));
  if (obj.dimension() == 0) return;
  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = 1e-8;
  param.epsilon_rel = opt.tolerance;
  param.max_iterations = opt.max_iterations;
  param.past = 1;
  param.delta = opt.tolerance * 1e-2;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
  param.max_linesearch = 40;
  LBFGSpp::LBFGSSolver<double, ReportingLineSearch> solver(param);
  Functor f{obj, opt.lambda, progress, name, report};
  // The functor sees every trial point; keep the last accepted one on cancel.
  double fx = 0;
  Eigen::VectorXd xs = x;
  try {
    solver.minimize(f, xs, fx);
    report.objective = fx;
  } catch (const Cancelled&) {
    report.cancelled = true;
  } catch (const std::exception& e) {
    report.failure = e.what();
  }
  m.w.assign(xs.data(), xs.data() + xs.size());
  report.seconds = wall_now() - t0;
}

}  // namespace

Model train(const std::vector<const Example*>& corpus, const Schema& s, const TrainOptions& opt,
            const ProgressFn& progress, TrainReport* sym_report, TrainReport* rule_report) {
  Model m;
  m.schema = s.name;
  m.schema_signature = schema_signature(s);
  m.trained_with = opt;
  m.training_examples = static_cast<int>(corpus.size());
  TrainReport sr, rr;
  {
    Objective obj(corpus, s, m.symbols, false);
    fit(obj, m.symbols, opt, progress, "symbols", sr);
  }
  if (opt.train_rules && !sr.cancelled) {
    Objective obj(corpus, s, m.rules, true);
    fit(obj, m.rules, opt, progress, "rules", rr);
  }
  if (sym_report) *sym_report = sr;
  if (rule_report) *rule_report = rr;
  return m;
}

}  // namespace hdcg
