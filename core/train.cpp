// The only file that includes LBFGS++ (and so Eigen).
#include "core/train.h"

#include <time.h>

#include <LBFGS.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <unordered_map>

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
    const int example = static_cast<int>(examples_.size());
    // Static classes: item i's static vector, whole (cls_full) and without its ranks (cls_drop).
    std::vector<int> cls_full(static_cast<size_t>(cs.size())), cls_drop(static_cast<size_t>(cs.size()));
    {
      ExampleData e;
      e.class_off.push_back(0);
      std::unordered_map<std::string, int> classes;
      std::vector<char> seen;
      auto class_of = [&](const int* b0, const int* b1) {
        std::string key(reinterpret_cast<const char*>(b0), reinterpret_cast<const char*>(b1));
        auto [it, fresh] = classes.try_emplace(std::move(key), static_cast<int>(e.class_off.size()) - 1);
        if (fresh) {
          e.class_feats.insert(e.class_feats.end(), b0, b1);
          e.class_off.push_back(static_cast<int>(e.class_feats.size()));
        }
        return it->second;
      };
      for (int i = 0; i < cs.size(); ++i) {
        for (const int* f = cs.static_begin(i); f != cs.static_end(i); ++f) {
          if (static_cast<size_t>(*f) >= seen.size()) seen.resize(static_cast<size_t>(*f) + 1, 0);
          if (!seen[static_cast<size_t>(*f)]) seen[static_cast<size_t>(*f)] = 1, e.all_static.push_back(*f);
        }
        cls_full[static_cast<size_t>(i)] = class_of(cs.static_begin(i), cs.static_end(i));
        cls_drop[static_cast<size_t>(i)] = class_of(cs.static_begin(i), cs.static_end(i) - cs.item(i).rank_feats);
        e.class_kind.resize(e.class_off.size() - 1, 0);
        e.class_kind[static_cast<size_t>(cls_full[static_cast<size_t>(i)])] = cs.item(i).kind;
        e.class_kind[static_cast<size_t>(cls_drop[static_cast<size_t>(i)])] = cs.item(i).kind;
      }
      examples_.push_back(std::move(e));
    }
    for (const Phrase* p : phrases) {
      PhraseData d;
      d.example = example;
      PhraseFeatures pf = phrase_features(*p, growing(m.lang), cs);
      d.lang = pf.lang;
      std::vector<std::vector<int>> child_ids;
      for (const auto& c : p->children) child_ids.push_back(ids_of(c));
      std::vector<const std::vector<int>*> child_sets;
      for (const auto& c : child_ids) child_sets.push_back(&c);
      begin_phrase(empty, cs, pf, ws);
      begin_context(cs, child_sets, ws);
      const bool drop_ranks = ranks_dropped(ws);
      std::vector<int> on = ids_of(*p);
      d.offsets.push_back(0);
      // The features item_features ends with when the phrase has children: one per kind the children
      // expressed, the same for every item of a kind.
      std::vector<std::vector<int>> tail(static_cast<size_t>(cs.kind_count()));
      d.kind_off.push_back(0);
      for (size_t k = 0; k < tail.size(); ++k) {
        if (ws.children.phrase.has_children)
          for (int ck : ws.children.child_kinds)
            if (int g = cs.kind_features(static_cast<int>(k)).children.child_kind[static_cast<size_t>(ck)]; g >= 0) tail[k].push_back(g);
        d.kind_feats.insert(d.kind_feats.end(), tail[k].begin(), tail[k].end());
        d.kind_off.push_back(static_cast<int>(d.kind_feats.size()));
      }
      std::unordered_map<std::string, int> entries;
      std::string key;
      for (int i = 0; i < cs.size(); ++i) {
        item_features(cs, i, ws);
        // item_features lists the static features first (all of them valid ids), less the ranks when dropped.
        const size_t n_static = static_cast<size_t>(cs.static_end(i) - cs.static_begin(i) - (drop_ranks ? cs.item(i).rank_feats : 0));
        const int cls = (drop_ranks ? cls_drop : cls_full)[static_cast<size_t>(i)];
        const size_t n_tail = tail[static_cast<size_t>(cs.item(i).kind)].size();
        ws.feats.resize(ws.feats.size() - n_tail);  // kept once per kind (kind_feats)
        const char label = std::binary_search(on.begin(), on.end(), i) ? 1 : 0;
        key.assign(reinterpret_cast<const char*>(&cls), sizeof cls);
        key.push_back(label);
        key.append(reinterpret_cast<const char*>(ws.feats.data() + n_static), (ws.feats.size() - n_static) * sizeof(int));
        auto [it, fresh] = entries.try_emplace(key, static_cast<int>(d.label.size()));
        if (fresh) {
          d.cls.push_back(cls);
          d.feats.insert(d.feats.end(), ws.feats.begin() + static_cast<std::ptrdiff_t>(n_static), ws.feats.end());
          d.offsets.push_back(static_cast<int>(d.feats.size()));
          d.label.push_back(label);
          d.count.push_back(1);
        } else {
          d.count[static_cast<size_t>(it->second)] += 1;
        }
      }
      pairs_ += static_cast<size_t>(cs.size());
      entries_ += d.label.size();
      data_.push_back(std::move(d));
    }
  }
  n_ground_ = m.ground.size();
  m.resize_weights();
  dim_ = m.w.size();
}

double Objective::shard(size_t begin, size_t end, const double* w, double* grad) const {
  const size_t G = static_cast<size_t>(n_ground_);
  double f = 0;
  std::vector<double> u(G, 0.0), acc(G, 0.0);
  std::vector<int> touched;
  std::vector<char> seen(G, 0);
  std::vector<double> kind_score, kind_residual;
  for (size_t di = begin; di < end; ++di) {
    const PhraseData& d = data_[di];
    const ExampleData& e = examples_[static_cast<size_t>(d.example)];
    touched.clear();
    for (int g : e.all_static)
      if (!seen[g]) seen[g] = 1, touched.push_back(g);
    for (int g : d.feats)
      if (!seen[g]) seen[g] = 1, touched.push_back(g);
    for (int g : d.kind_feats)
      if (!seen[g]) seen[g] = 1, touched.push_back(g);
    for (int g : touched) {
      double s = 0;
      for (int l : d.lang) s += w[static_cast<size_t>(l) * G + g];
      u[g] = s;
      acc[g] = 0;
    }
    const size_t n = d.label.size();
    const int* sf = e.class_feats.data();
    const size_t kinds = d.kind_off.size() - 1;
    kind_score.assign(kinds, 0.0);
    kind_residual.assign(kinds, 0.0);
    for (size_t k = 0; k < kinds; ++k)
      for (int q = d.kind_off[k]; q < d.kind_off[k + 1]; ++q) kind_score[k] += u[d.kind_feats[static_cast<size_t>(q)]];
    for (size_t i = 0; i < n; ++i) {
      const int c = d.cls[i], s0 = e.class_off[static_cast<size_t>(c)], s1 = e.class_off[static_cast<size_t>(c) + 1];
      const size_t kind = static_cast<size_t>(e.class_kind[static_cast<size_t>(c)]);
      double s = kind_score[kind];
      for (int k = s0; k < s1; ++k) s += u[sf[k]];
      for (int k = d.offsets[i]; k < d.offsets[i + 1]; ++k) s += u[d.feats[k]];
      // One exp for the loss and the residual: e = exp(-|s|), log σ(±s) = min(±s, 0) - log1p(e).
      const double ex = std::exp(-std::fabs(s));
      const double l1p = ex < 1e-4 ? ex * (1 - ex * (0.5 - ex * (1.0 / 3 - ex * 0.25))) : std::log1p(ex);
      const double sig = s >= 0 ? 1 / (1 + ex) : ex / (1 + ex);
      const bool y = d.label[i] != 0;
      const double cnt = d.count[i];
      f += cnt * ((y ? std::max(-s, 0.0) : std::max(s, 0.0)) + l1p);
      const double r = cnt * (sig - (y ? 1.0 : 0.0));
      kind_residual[kind] += r;
      for (int k = s0; k < s1; ++k) acc[sf[k]] += r;
      for (int k = d.offsets[i]; k < d.offsets[i + 1]; ++k) acc[d.feats[k]] += r;
    }
    for (size_t k = 0; k < kinds; ++k)
      for (int q = d.kind_off[k]; q < d.kind_off[k + 1]; ++q) acc[d.kind_feats[static_cast<size_t>(q)]] += kind_residual[k];
    for (int l : d.lang) {
      double* row = grad + static_cast<size_t>(l) * G;
      for (int g : touched) row[g] += acc[g];
    }
    for (int g : touched) seen[g] = 0;
  }
  return f;
}

double Objective::evaluate(const double* w, double* grad, double lambda) const {
  double f = 0;
  for (size_t i = 0; i < dim_; ++i) {
    f += 0.5 * lambda * w[i] * w[i];
    grad[i] = lambda * w[i];
  }
  // Shards of about equal entries.
  std::vector<size_t> cut{0};
  size_t acc = 0, next = 1;
  for (size_t di = 0; di < data_.size(); ++di) {
    acc += data_[di].label.size();
    if (next < static_cast<size_t>(kShards) && acc * kShards >= entries_ * next) cut.push_back(di + 1), ++next;
  }
  while (cut.size() < static_cast<size_t>(kShards) + 1) cut.push_back(data_.size());
  cut.back() = data_.size();
  // Shard 0 adds into grad itself (which holds λw); the others into their own buffers, added after in
  // shard order: the same sums whether the shards run on threads or one after the other.
  std::vector<std::vector<double>> grads(kShards - 1, std::vector<double>(dim_, 0.0));
  std::vector<double> values(kShards, 0.0);
  auto run = [&](int k) {
    values[static_cast<size_t>(k)] = shard(cut[static_cast<size_t>(k)], cut[static_cast<size_t>(k) + 1], w,
                                           k == 0 ? grad : grads[static_cast<size_t>(k) - 1].data());
  };
  std::vector<std::thread> pool;
  try {
    if (std::thread::hardware_concurrency() > 1 && entries_ > 100000)
      for (int k = 1; k < kShards; ++k) pool.emplace_back(run, k);
  } catch (const std::system_error&) {  // no thread to be had: the rest run here
  }
  for (int k = static_cast<int>(pool.size()) + 1; k < kShards; ++k) run(k);
  run(0);
  for (auto& t : pool) t.join();
  for (int k = 0; k < kShards; ++k) f += values[static_cast<size_t>(k)];
  for (int k = 1; k < kShards; ++k) {
    const double* g = grads[static_cast<size_t>(k) - 1].data();
    for (size_t i = 0; i < dim_; ++i) grad[i] += g[i];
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
  double tolerance = 0;
  int max_iterations = 0;
  double first_gnorm = 0, fraction = 0;
  void iteration_done(double fx, double gnorm, double xnorm) {
    ++report.iterations;
    report.objective = fx;
    if (report.iterations == 1) first_gnorm = gnorm;
    const double target = std::max(1e-8, tolerance * xnorm);  // LBFGS++'s test: |g| <= max(epsilon, epsilon_rel |x|)
    if (first_gnorm > target && gnorm > 0)
      fraction = std::max(fraction, std::clamp(std::log(first_gnorm / gnorm) / std::log(first_gnorm / target), 0.0, 1.0));
    if (max_iterations > 0) fraction = std::max(fraction, static_cast<double>(report.iterations) / max_iterations);
    if (progress && !progress(TrainProgress{name, report.iterations, fx, gnorm, fraction})) throw Cancelled{};
  }
};

template <typename Scalar>
struct ReportingLineSearch {
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  template <typename Foo>
  static void LineSearch(Foo& f, Scalar& fx, Vector& x, Vector& grad, Scalar& step, const Vector& drt,
                         const Vector& xp, const LBFGSpp::LBFGSParam<Scalar>& param) {
    LBFGSpp::LineSearchNocedalWright<Scalar>::LineSearch(f, fx, x, grad, step, drt, xp, param);
    f.iteration_done(fx, grad.norm(), x.norm());
  }
};

void fit(const Objective& obj, FactorModel& m, const TrainOptions& opt, const ProgressFn& progress, const char* name,
         TrainReport& report) {
  double t0 = wall_now();
  report.pairs = obj.pairs();
  report.entries = obj.entries();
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
  // A longer history than LBFGS++'s 6: H2SL's corpora (150-180k weights) converge in ~270-460 iterations
  // instead of ~590, and the cap (TrainOptions::max_iterations) is a bound, not where training stops.
  param.m = 20;
  LBFGSpp::LBFGSSolver<double, ReportingLineSearch> solver(param);
  Functor f{obj, opt.lambda, progress, name, report};
  f.tolerance = opt.tolerance;
  f.max_iterations = opt.max_iterations;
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
  report.at_cap = opt.max_iterations > 0 && report.iterations >= opt.max_iterations && !report.cancelled && report.failure.empty();
}

}  // namespace

Model train(const std::vector<const Example*>& corpus, const Schema& given, const TrainOptions& opt,
            const ProgressFn& progress, TrainReport* sym_report, TrainReport* rule_report) {
  Model m;
  // The open domains take the values the corpus uses; the model records them (Model::open_values).
  for (const Example* ex : corpus) collect_open_values(given, ex->tree, m.open_values);
  const Schema s = m.schema_for(given);
  m.schema = s.name;
  m.schema_signature = schema_signature(s);
  m.trained_with = opt;
  m.training_examples = static_cast<int>(corpus.size());
  m.empty_roots = static_cast<int>(std::count_if(corpus.begin(), corpus.end(), [](const Example* ex) { return ex->tree.groundings.empty(); }));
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
