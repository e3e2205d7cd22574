// rules_compare.h — derived rules against H2SL's own rule_examples/ files.
//
// Contract
// - For every example X.xml of a folder that loads, reads
//   rule_examples/rule_X.xml and compares, phrase by phrase (post-order), the
//   rules derived from X's groundings with the rules in the file, as sets.
// - H2SL's files give each phrase the rules of its own groundings, the root
//   included; pass root_union = false to compare on those terms.
#pragma once

#include <string>
#include <vector>

#include "corpus/formats.h"

namespace hdcg {

struct RuleAgreement {
  int examples = 0;          // example/rule-file pairs compared
  int skipped = 0;           // examples with a construct the project does not model (containers) or no rule file
  int failed = 0;            // examples or rule files that are corrupt (errors, listed in `errors`)
  std::vector<std::string> errors;  // "file:line: message" per corrupt file
  int phrases = 0;           // phrases compared
  int agree = 0;             // phrases whose derived set equals the file's
  std::vector<std::string> differences;  // "file:line: phrase NP: derived {...} vs H2SL {...}"
  double rate() const { return phrases ? static_cast<double>(agree) / phrases : 1.0; }
};

RuleAgreement compare_rule_examples(const std::string& dir, DeriveOptions opt = {false},
                                    const SchemaLibrary& lib = SchemaLibrary::builtin());

}  // namespace hdcg
