// train_options.h — the training options, declared once.
//
// Contract
// - train_option_table() lists every TrainOptions field with its name (the
//   key in a model file's "trained_with" record), its command-line flag, a
//   label and help text for the workbench's widgets, its type and its range.
//   The CLI's flags and help, the training panel's widgets and the model
//   file's record all iterate this table; defaults come from TrainOptions{}.
// - option_problem() says why a value is refused (out of range, not finite);
//   "" when it is accepted.
#pragma once

#include <string>
#include <vector>

#include "core/model.h"

namespace hdcg {

struct TrainOptionSpec {
  enum class Type { Real, Integer, Flag };
  const char* name;   // "lambda": the model file's key
  const char* flag;   // "--lambda": the CLI's flag ("" when the CLI sets it otherwise)
  const char* label;  // "lambda (L2 weight)"
  const char* help;   // one sentence
  Type type;
  double min, max;    // inclusive range (Flag: 0..1)
  double TrainOptions::*real = nullptr;
  int TrainOptions::*integer = nullptr;
  bool TrainOptions::*flag_member = nullptr;

  double get(const TrainOptions& o) const;          // the value as a number (Flag: 0 or 1)
  void set(TrainOptions& o, double v) const;        // no check: see option_problem()
  std::string format(const TrainOptions& o) const;  // "0.02", "200", "yes"
};

const std::vector<TrainOptionSpec>& train_option_table();
const TrainOptionSpec* find_train_option(const std::string& name);  // null when unknown
std::string option_problem(const TrainOptionSpec& spec, double v);  // "" when accepted
std::string options_problem(const TrainOptions& o);                 // the first refused field, or ""

}  // namespace hdcg
