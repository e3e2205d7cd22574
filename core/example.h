// example.h — an annotated example and the checks a corpus must pass.
//
// [SECTION] Example
// [SECTION] Validation
//
// Contract
// - An Example is world + instruction + parse tree, each phrase annotated with
//   its constituents and rules (DESIGN.md §4). It is a value.
// - `world_ref` is the path the world was loaded from when the example refers
//   to a separate world file ("" when the world is inline). Writers keep it.
// - validate() never throws: it returns every problem found, each with the
//   source line of the offending node (0 when unknown).
#pragma once

#include <string>
#include <vector>

#include "core/language.h"
#include "core/schema.h"
#include "core/world.h"

namespace hdcg {

// [SECTION] Example
struct Example {
  std::string id;             // file stem: "example_0002"
  std::string schema = "h2sl";
  std::string instruction;    // the utterance as typed
  World world;
  std::string world_ref;      // relative path of a shared world file, or ""
  Phrase tree;
  std::string source_format;  // "json", "h2sl-master", "h2sl-adcg" (informative, not compared)
  std::string source_path;    // where it was read (informative, not compared)

  bool operator==(const Example& o) const {
    return id == o.id && schema == o.schema && instruction == o.instruction && world == o.world &&
           world_ref == o.world_ref && tree == o.tree;
  }
};

// [SECTION] Validation
struct Problem {
  int line = 0;
  std::string message;
  bool in_world = false; // the problem is in the world (its line is the world's: a referenced world file's)
  bool in_tree = false;  // the problem is in a phrase of the tree (a word, a grounding, a rule) ...
  PhrasePath phrase;     // ... this one (the annotator selects it)
  // A warning is the data's own doubtful point, not an error: the example loads, trains and is
  // evaluated as it is, never silently repaired (H2SL files whose tree reads its words in another
  // order than the instruction's).
  bool warning = false;
};
bool has_errors(const std::vector<Problem>& ps);  // some problem is not a warning
// Why rule r names no value its category takes in (schema, world) ("region_type:bogus"); "" when it does.
std::string rule_value_problem(const Schema& s, const World& w, const Rule& r);

std::vector<Problem> validate_world(const World& w);                       // ids, geometry, numbers
std::vector<Problem> validate_example(const Example& ex, const Schema& s);  // world + tree + annotations

}  // namespace hdcg
