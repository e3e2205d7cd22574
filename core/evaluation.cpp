#include "core/evaluation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/parser.h"
#include "core/raw_text.h"
#include "core/train.h"

namespace hdcg {

static std::vector<std::string> sorted_strings(const std::vector<Constituent>& cs) {
  std::vector<std::string> out;
  for (const auto& c : cs) out.push_back(c.str());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

// A row for `ex` with what it expects; `error` set when the model's schema is not the example's.
ExampleResult start_row(const Schema& s, const Example& ex, Engine e) {
  ExampleResult r;
  r.engine = e;
  r.file = ex.source_path;
  r.instruction = ex.instruction;
  r.expected = sorted_strings(ex.tree.groundings);
  if (ex.schema != s.name) r.error = "the example uses schema '" + ex.schema + "', the model '" + s.name + "'";
  return r;
}

// What the inference answered and cost.
void take_inference(ExampleResult& r, const InferenceResult& res) {
  r.inferred = sorted_strings(res.groundings);
  r.phrases = static_cast<int>(res.phrases.size());
  r.space_size = res.space_size;
  r.factor_evaluations = res.factor_evaluations;
  r.cpu_seconds = res.cpu_seconds;
  r.confidence = answer_confidence(res);
}

}  // namespace

ExampleResult evaluate_example(const Model& m, const Schema& s, const Example& ex, Engine e, const EngineOptions& opt,
                               Workspace& ws) {
  ExampleResult r = start_row(s, ex, e);
  if (!r.error.empty()) return r;
  try {
    Grounder g(m, s, ex.world);
    InferenceResult res = g.infer(ex.tree, e, opt, ws);
    Correctness c = score(res, g.space(), ex.tree);
    if (auto unseen = unseen_open_values(g.schema(), ex.world, ex.tree); !unseen.empty()) {
      r.note = "the annotation uses ";
      for (size_t i = 0; i < unseen.size(); ++i) r.note += (i ? ", " : "") + unseen[i];
      r.note += unseen.size() == 1 ? ", a value" : ", values";
      r.note += " of an open domain the model never saw in training: it cannot ground them";
    }
    r.root_correct = c.root;
    r.complete_correct = c.complete;
    take_inference(r, res);
  } catch (const std::exception& x) {
    r.error = x.what();
  }
  return r;
}

std::vector<ExampleResult> evaluate(const Model& m, const Schema& s, const std::vector<const Example*>& examples,
                                    const std::vector<Engine>& engines, const EngineOptions& opt, const ExperimentProgress& progress) {
  std::vector<ExampleResult> out;
  Workspace ws;
  long total = static_cast<long>(examples.size() * engines.size()), done = 0;
  for (size_t i = 0; i < examples.size(); ++i)
    for (Engine e : engines) {
      if (progress && !progress(done, total, examples[i]->source_path)) return out;
      out.push_back(evaluate_example(m, s, *examples[i], e, opt, ws));
      out.back().index = static_cast<int>(i);
      ++done;
    }
  if (progress) progress(done, total, "done");
  return out;
}

std::vector<ExampleResult> cross_validate(const std::vector<const Example*>& examples, const Schema& s, const TrainOptions& train_opt,
                                          int folds, const std::vector<Engine>& engines, const EngineOptions& opt,
                                          const ExperimentProgress& progress) {
  return cross_validate(examples, s, train_opt, folds, engines, opt, LambdaSelection{}, progress);
}

double select_lambda(const std::vector<const Example*>& examples, const Schema& s, const TrainOptions& train_opt,
                     const std::vector<Engine>& engines, const EngineOptions& opt, const LambdaSelection& select) {
  if (select.grid.empty()) return train_opt.lambda;
  const int inner = std::max(2, std::min<int>(select.inner_folds, static_cast<int>(examples.size())));
  if (examples.size() < 2) return *std::max_element(select.grid.begin(), select.grid.end());
  double best_lambda = select.grid.front();
  int best = -1;
  for (double lambda : select.grid) {
    TrainOptions t = train_opt;
    t.lambda = lambda;
    int correct = 0;
    for (const auto& r : cross_validate(examples, s, t, inner, engines, opt)) correct += r.root_correct;
    if (correct > best || (correct == best && lambda > best_lambda)) best = correct, best_lambda = lambda;
  }
  return best_lambda;
}

std::vector<ExampleResult> cross_validate(const std::vector<const Example*>& examples, const Schema& s, const TrainOptions& train_opt,
                                          int folds, const std::vector<Engine>& engines, const EngineOptions& opt,
                                          const LambdaSelection& select, const ExperimentProgress& progress) {
  CrossValidation cv;
  cv.select = select;
  return cross_validate(examples, s, train_opt, folds, engines, opt, cv, progress);
}

namespace {

// The held-out example from raw text: its instruction parsed by `g`, then grounded; the root scored.
ExampleResult evaluate_raw(const Model& m, const Schema& s, const Example& ex, const Pcfg& g, Engine e, const EngineOptions& opt,
                           Workspace& ws) {
  ExampleResult r = start_row(s, ex, e);
  if (!r.error.empty()) return r;
  try {
    Grounder gr(m, s, ex.world);
    RawGrounding rg = ground_raw_text(gr, g, tokenize(ex.instruction), e, opt, ws);  // no words, too many: not found
    if (!rg.found) {
      r.parse = "no parse";
      return r;
    }
    r.parse = rg.parse.fallback.empty() ? "exact" : rg.parse.fallback;
    take_inference(r, rg.result);
    r.root_correct = r.inferred == r.expected;
  } catch (const std::exception& x) {
    r.error = x.what();
  }
  return r;
}

}  // namespace

std::vector<ExampleResult> cross_validate(const std::vector<const Example*>& examples, const Schema& s, const TrainOptions& train_opt,
                                          int folds, const std::vector<Engine>& engines, const EngineOptions& opt,
                                          const CrossValidation& cv, const ExperimentProgress& progress) {
  if (folds < 2) throw std::invalid_argument("cross-validation needs at least 2 folds");
  if (examples.size() < static_cast<size_t>(folds))
    throw std::invalid_argument(std::to_string(examples.size()) + " example(s) cannot be split into " + std::to_string(folds) + " folds");
  std::vector<ExampleResult> out;
  Workspace ws;
  long total = static_cast<long>(examples.size() * engines.size() + static_cast<size_t>(folds)), done = 0;
  for (int f = 0; f < folds; ++f) {
    std::vector<const Example*> tr = cv.train_also;
    std::vector<size_t> te;
    for (size_t i = 0; i < examples.size(); ++i)
      if (static_cast<int>(i % static_cast<size_t>(folds)) == f) te.push_back(i);
      else tr.push_back(examples[i]);
    TrainOptions fold_opt = train_opt;
    if (!cv.select.grid.empty()) {
      if (progress && !progress(done, total, "fold " + std::to_string(f + 1) + ": choosing lambda inside the training folds")) return out;
      fold_opt.lambda = select_lambda(tr, s, train_opt, engines, opt, cv.select);
    }
    if (progress && !progress(done, total, "fold " + std::to_string(f + 1) + ": training")) return out;
    Model m = train(tr, s, fold_opt);
    Pcfg grammar;
    if (cv.raw_text) {
      std::vector<const Phrase*> trees;
      for (const Example* ex : tr) trees.push_back(&ex->tree);
      grammar = Pcfg::estimate(trees);
    }
    ++done;
    for (size_t i : te)
      for (Engine e : engines) {
        if (progress && !progress(done, total, "fold " + std::to_string(f + 1) + ": " + examples[i]->source_path)) return out;
        out.push_back(cv.raw_text ? evaluate_raw(m, s, *examples[i], grammar, e, opt, ws) : evaluate_example(m, s, *examples[i], e, opt, ws));
        out.back().index = static_cast<int>(i);
        out.back().fold = f;
        out.back().lambda = fold_opt.lambda;
        ++done;
      }
  }
  if (progress) progress(done, total, "done");
  return out;
}

Calibration calibration(const std::vector<ExampleResult>& rows, Engine e, int bins) {
  Calibration c;
  bins = std::max(bins, 1);
  std::vector<Calibration::Bin> all(static_cast<size_t>(bins));
  for (int b = 0; b < bins; ++b) all[static_cast<size_t>(b)].low = static_cast<double>(b) / bins, all[static_cast<size_t>(b)].high = static_cast<double>(b + 1) / bins;
  for (const auto& r : rows) {
    if (r.engine != e || !r.error.empty()) continue;
    int b = std::min(bins - 1, std::max(0, static_cast<int>(r.confidence * bins)));
    auto& bin = all[static_cast<size_t>(b)];
    ++bin.examples, bin.correct += r.root_correct, bin.mean_confidence += r.confidence;
    ++c.examples;
  }
  for (auto& bin : all) {
    if (!bin.examples) continue;
    bin.mean_confidence /= bin.examples;
    c.ece += static_cast<double>(bin.examples) / c.examples * std::fabs(static_cast<double>(bin.correct) / bin.examples - bin.mean_confidence);
    c.bins.push_back(bin);
  }
  return c;
}

EvaluationTotals totals(const std::vector<ExampleResult>& rows, Engine e) {
  EvaluationTotals t;
  for (const auto& r : rows) {
    if (r.engine != e) continue;
    ++t.examples;
    if (!r.error.empty()) {
      ++t.refused;
      continue;
    }
    t.root_correct += r.root_correct;
    t.complete_correct += r.complete_correct;
    t.factor_evaluations += r.factor_evaluations;
    t.phrases += r.phrases;
    t.cpu_seconds += r.cpu_seconds;
  }
  return t;
}

}  // namespace hdcg
