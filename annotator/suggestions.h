// suggestions.h — a model's proposals for the open tree, per phrase, and
// accepting them into the annotation.
//
// Contract
// - suggest() runs one engine on the tree (its structure only: the human's
//   groundings are not read) and returns, per phrase, the constituents the
//   returned solution expresses, each with the share of the phrase's beam
//   probability in which it is on (1.0: every kept assignment has it).
// - A suggestion belongs to a phrase by path, label and text: after a tree
//   edit, suggestion_for() returns null for a phrase that changed.
// - Accepting only adds: a suggestion never removes or replaces a human
//   choice. accept_all() fills the phrases that have no groundings yet, and
//   the phrases a model proposed that nobody reviewed (hdcg annotate, the
//   annotation queue: their proposal is replaced by the suggestion, reviewed),
//   and leaves every phrase a person already annotated as it is.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/engine.h"
#include "core/language.h"
#include "core/model.h"

namespace hdcg {

struct SuggestedConstituent {
  Constituent constituent;
  double p = 0;  // share of the phrase's beam probability with φ = true
};

struct PhraseSuggestion {
  PhrasePath path;
  std::string label, text;
  std::vector<SuggestedConstituent> on;
  bool rejected = false;  // the annotator said no (R): kept, to show and to restore, but never accepted by accept_all
};

struct Suggestions {
  Engine engine = Engine::HDCG;
  std::vector<PhraseSuggestion> phrases;  // reading order (pre-order)
  double log_prob = 0;                    // of the returned solution
  long long factor_evaluations = 0;
  double cpu_seconds = 0;
  int space_size = 0;
  std::vector<std::string> warnings;      // the engine's doubts about the answer (InferenceResult::warnings)
};

// Throws EngineError when the model cannot run on this schema/engine (HDCG without a rule model, ...).
Suggestions suggest(const Model& m, const Schema& s, const World& w, const Phrase& tree, Engine e, const EngineOptions& opt);
const PhraseSuggestion* suggestion_for(const Suggestions& sg, const Phrase& root, const PhrasePath& p);
// A suggestion is pending while it is for the phrase as it is, suggests something, is not rejected and
// some constituent it suggests is not ticked yet. In reading order.
bool is_pending(const PhraseSuggestion& ps, const Phrase& phrase);
std::vector<PhrasePath> pending_suggestions(const Suggestions& sg, const Phrase& root);
// The first phrase with a pending suggestion after `from` in reading order, wrapping; nullopt when none.
std::optional<PhrasePath> next_pending(const Suggestions& sg, const Phrase& root, const PhrasePath& from);
// The phrase with its suggestion added to its groundings (rules re-derived; reviewed).
Phrase accept_phrase(const Schema& s, const World& w, const Phrase& root, const PhraseSuggestion& ps);
// Every phrase without groundings, or with a model's unreviewed ones, takes its suggestion, unless it suggests nothing or
// was rejected; *filled counts the phrases filled, *kept a person's annotated ones left alone, *rejected (may be null)
// the rejected ones skipped.
Phrase accept_all(const Schema& s, const World& w, const Phrase& root, const Suggestions& sg, int* filled, int* kept,
                  int* rejected = nullptr);
// A whole tree annotated with the suggestions (groundings replaced, rules derived, every phrase unreviewed): `hdcg annotate`.
Phrase annotate_with(const Schema& s, const World& w, const Phrase& tree, const Suggestions& sg);

}  // namespace hdcg
