// generator.h — worlds of N typed regions and annotated instructions over
// them, from grammar templates with variation, in the navigation schema.
//
// Contract
// - Deterministic for a seed: the same options give byte-identical files
//   (the generator uses its own integer RNG, not <random>'s distributions).
// - Worlds: N rectangular regions on a grid map with corridors of hallways,
//   10 region types, the robot in the first region facing +x.
// - Each example is fully annotated: every phrase's constituents, and rules
//   derived from them (the root the union). A referring expression is made
//   unambiguous by a spatial relation, "nearest"/"farthest", or a chain of
//   prepositional phrases, and only relations that hold geometrically, from
//   the robot's viewpoint, are said.
// - Scales: a world of 10,000 regions has 100,000 constituents.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/example.h"
#include "core/schema.h"

namespace hdcg {

struct GeneratorOptions {
  int regions = 12;     // N per world
  uint64_t seed = 1;
  int examples = 10;    // M in all
  int worlds = 1;       // examples are spread over this many worlds
  std::string prefix = "gen";  // file names: <prefix>_0001.json, worlds/<prefix>_world_01.json
  std::vector<World> given_worlds;  // when set, examples are made over these instead of new worlds
};

struct GeneratedCorpus {
  std::vector<World> worlds;       // worlds[i].name is its file stem
  std::vector<Example> examples;   // world_ref "worlds/<name>.json"
};

World generate_world(int regions, uint64_t seed, const std::string& name);
GeneratedCorpus generate_corpus(const GeneratorOptions& opt, const Schema& navigation);

// Writes the corpus into dir (examples, and worlds/ beside them); atomic per file.
void write_generated(const GeneratedCorpus& c, const std::string& dir);

}  // namespace hdcg
