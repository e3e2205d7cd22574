#include "core/train_options.h"

#include <cmath>
#include <cstdio>

namespace hdcg {

const std::vector<TrainOptionSpec>& train_option_table() {
  using T = TrainOptionSpec::Type;
  static const std::vector<TrainOptionSpec> table = [] {
    std::vector<TrainOptionSpec> t;
    TrainOptionSpec lambda{"lambda", "--lambda", "lambda (L2 weight)",
                           "L2 regularisation: the objective is NLL + lambda/2 |w|^2; larger values give smaller weights",
                           T::Real, 0, 1e6};
    lambda.real = &TrainOptions::lambda;
    TrainOptionSpec iters{"max_iterations", "--max-iter", "max iterations",
                          "the most L-BFGS iterations for each of the two models; training stops when converged (0: no bound)", T::Integer, 0, 100000};
    iters.integer = &TrainOptions::max_iterations;
    TrainOptionSpec tol{"tolerance", "--tolerance", "gradient tolerance",
                        "stop when the gradient norm falls below this fraction of the weights' norm", T::Real, 1e-12, 1};
    tol.real = &TrainOptions::tolerance;
    TrainOptionSpec rules{"train_rules", "", "rule model (HDCG)",
                          "also train the rule model, which HDCG needs (the CLI: --engine hdcg; dcg trains the symbol model only)",
                          T::Flag, 0, 1};
    rules.flag_member = &TrainOptions::train_rules;
    t = {lambda, iters, tol, rules};
    return t;
  }();
  return table;
}

double TrainOptionSpec::get(const TrainOptions& o) const {
  switch (type) {
    case Type::Real: return o.*real;
    case Type::Integer: return o.*integer;
    case Type::Flag: return o.*flag_member ? 1 : 0;
  }
  return 0;
}

void TrainOptionSpec::set(TrainOptions& o, double v) const {
  switch (type) {
    case Type::Real: o.*real = v; break;
    case Type::Integer: o.*integer = static_cast<int>(std::lround(v)); break;
    case Type::Flag: o.*flag_member = v != 0; break;
  }
}

std::string TrainOptionSpec::format(const TrainOptions& o) const {
  char b[64];
  switch (type) {
    case Type::Real: std::snprintf(b, sizeof b, "%g", o.*real); break;
    case Type::Integer: std::snprintf(b, sizeof b, "%d", o.*integer); break;
    case Type::Flag: return o.*flag_member ? "yes" : "no";
  }
  return b;
}

const TrainOptionSpec* find_train_option(const std::string& name) {
  for (const auto& s : train_option_table())
    if (name == s.name) return &s;
  return nullptr;
}

std::string option_problem(const TrainOptionSpec& spec, double v) {
  if (!std::isfinite(v)) return std::string(spec.name) + " must be a finite number";
  if (v < spec.min || v > spec.max) {
    char b[160];
    std::snprintf(b, sizeof b, "%s must be between %g and %g (got %g)", spec.name, spec.min, spec.max, v);
    return b;
  }
  if (spec.type == TrainOptionSpec::Type::Integer && v != std::floor(v)) return std::string(spec.name) + " must be a whole number";
  return "";
}

std::string options_problem(const TrainOptions& o) {
  for (const auto& s : train_option_table())
    if (std::string why = option_problem(s, s.get(o)); !why.empty()) return why;
  return "";
}

}  // namespace hdcg
