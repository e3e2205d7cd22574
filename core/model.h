// model.h — a trained grounding model: a symbol model and a rule model of the
// same log-linear form (features.h), each with its own weights.
//
// Contract
// - A Model is immutable once trained or loaded: engines take it by const
//   reference and keep their scratch in a Workspace, so the GUI can show a
//   model while a worker evaluates it.
// - `schema_signature` records the kinds and arguments the model was trained
//   with, the schema's domain words and the feature set's version
//   (kFeatureSetVersion); check_schema() refuses a schema that does not match.
// - Models are saved and loaded by corpus/ (versioned JSON).
#pragma once

#include <optional>
#include <string>

#include "core/features.h"
#include "core/schema.h"

namespace hdcg {

struct TrainOptions {
  double lambda = 0.02;        // L2 weight: objective = NLL + lambda/2 · |w|²
  int max_iterations = 2000;   // L-BFGS iterations per model, a bound: training stops when converged (0: no bound)
  double tolerance = 1e-5;     // relative gradient-norm tolerance
  bool train_rules = true;     // also train the rule model (needed by HDCG)
};

struct Model {
  std::string schema;             // the schema's name
  std::string schema_signature;   // see schema_signature()
  FactorModel symbols;            // p(φ | γ, λ, Φc, Γc, Υ)
  FactorModel rules;              // p(φ_ρ | ρ, λ, Φρc, Pc, Υ)
  TrainOptions trained_with;
  int training_examples = 0;
  // Training examples whose root grounds to nothing; -1 when not recorded (a model written before). With
  // none among them the engines return a root that grounds to something when their search kept one
  // (EngineOptions::allow_empty_root): an answer of nothing is one the training data never gave.
  int empty_roots = -1;
  bool roots_never_empty() const { return training_examples > 0 && empty_roots == 0; }
  // The values of the schema's open domains (Domain::open) that the training corpus used beyond those
  // listed: the model's spaces hold them (schema_for), and a value outside them is one it never saw.
  OpenValues open_values;
  Schema schema_for(const Schema& s) const { return extend_open_domains(s, open_values); }

  // Why `s` cannot be used with this model; nullopt when it can.
  std::optional<std::string> check_schema(const Schema& s) const;
  bool has_rule_model() const { return trained_with.train_rules; }  // HDCG needs one (trained with train_rules)
};

constexpr int kFeatureSetVersion = 13;  // 2: scale-free ranks, superlatives, domain words, Snowball stems; 3: word classes (names=),
                                        // any-kind word_is, yield_other, ordinal superlatives; 4: ordinals alone, far/near adjectives, last;
                                        // 5: WordNet nouns (Domain::wordnet); 6: sets (containers): geometry, counts, members, ranks in a set;
                                        // 7: counts said outside PPs (and "two", also an index) widen ranks and superlatives
                                        // ("the two leftmost"; "the last of the four barrels": one); the middle among a type;
                                        // 8: open domains of whole numbers named by their English words ("seven"); the children's axes
                                        // or-ed (a side over distance), the centre of a type, counted members of closed lines ("the column of four");
                                        // 9: stems take off inflections only ("officer" no longer names the office, "nearly" near);
                                        // 10: superlatives measured from a child relation's reference ("the office closest to the lab");
                                        // a compound's modifier noun of the head's domain names nothing ("the hall closet");
                                        // a WordNet noun tied between more than two values names none ("room");
                                        // 11: the head's superlative beside a child's set drops the static ranks, and no rank is
                                        // named outside the children's sets ("the farthest block of the column");
                                        // 12: any:child_expressed, one feature for every kind ("in a row" passes up "a row")
                                        // 13: a line's gaps within 40 % of their mean (was 35 %), and a line closed along its own axis
                                        // (a block beside a column does not open it); head_is, the words said with the head name the
                                        // argument ("the group (of four blocks)")
std::string schema_signature(const Schema& s);  // "kind(arg:type,...);...features:N;words ..." in schema order

}  // namespace hdcg
