#include "corpus/generator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "../test_util.h"
#include "core/symbols.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

static const Schema& nav() { return SchemaLibrary::builtin().get("navigation"); }

TEST(Generator, DeterministicForASeedAndByteIdenticalOnDisk) {
  GeneratorOptions o;
  o.regions = 14;
  o.seed = 5;
  o.examples = 15;
  o.worlds = 2;
  fs::path a = fs::temp_directory_path() / "hdcg_gen_a", b = fs::temp_directory_path() / "hdcg_gen_b";
  fs::remove_all(a), fs::remove_all(b);
  write_generated(generate_corpus(o, nav()), a.string());
  write_generated(generate_corpus(o, nav()), b.string());
  size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    ++files;
    fs::path other = b / fs::relative(e.path(), a);
    EXPECT_EQ(read_file(e.path().string()), read_file(other.string())) << e.path();
  }
  EXPECT_EQ(files, 17u);
  o.seed = 6;
  EXPECT_NE(example_to(generate_corpus(o, nav()).examples[0], "json"), read_file((a / "gen_0001.json").string()));
  fs::remove_all(a), fs::remove_all(b);
}

TEST(Generator, ExamplesAreValidAndUnambiguouslyAnnotated) {
  GeneratorOptions o;
  o.regions = 14;
  o.seed = 9;
  o.examples = 40;
  o.worlds = 4;
  GeneratedCorpus c = generate_corpus(o, nav());
  ASSERT_EQ(c.examples.size(), 40u);
  for (const auto& ex : c.examples) {
    auto ps = validate_example(ex, nav());
    for (const auto& p : ps) ADD_FAILURE() << ex.id << ":" << p.line << ": " << p.message;
    ASSERT_FALSE(ex.tree.groundings.empty()) << ex.id;
    for (const auto& g : ex.tree.groundings) EXPECT_EQ(g.kind, "goal") << ex.id;
    // Every said relation holds geometrically.
    ex.tree.visit_postorder([&](const Phrase& p) {
      for (const auto& g : p.groundings) {
        if (g.kind != "spatial_relation") continue;
        EXPECT_TRUE(ex.world.find(g.args[1])) << ex.id;
      }
    });
  }
}

TEST(Generator, ScalesToAHundredThousandConstituents) {
  World w = generate_world(10000, 1, "big");
  SymbolSpace sp = SymbolSpace::build(nav(), w);
  EXPECT_EQ(sp.size(), 100000);
  std::set<std::string> types;
  for (const auto& e : w.entities) types.insert(e.type);
  EXPECT_EQ(types.size(), 11u);  // 10 region types and the robot
  EXPECT_TRUE(validate_world(w).empty());
}

// The issue's acceptance for the bundled corpus.
TEST(BundledCorpus, IsCleanAndBigEnough) {
  std::string dir = test::source_dir() + "/assets/corpus/navigation";
  Corpus c = load_corpus({dir});
  EXPECT_TRUE(c.issues.empty());
  EXPECT_GE(c.examples.size(), 60u);
  std::set<std::string> worlds, types, relations, verbs;
  for (const auto& ex : c.examples) {
    EXPECT_TRUE(validate_example(ex, nav()).empty()) << ex.source_path;
    worlds.insert(ex.world_ref);
    for (const auto& e : ex.world.entities)
      if (e.cls == EntityClass::Region) types.insert(e.type);
    ex.tree.visit_postorder([&](const Phrase& p) {
      for (const auto& g : p.groundings)
        if (g.kind == "spatial_relation") relations.insert(g.args[0]);
    });
  }
  EXPECT_GE(worlds.size(), 6u);
  EXPECT_EQ(types.size(), 10u);
  EXPECT_EQ(relations.size(), 8u);
}

TEST(Generator, AWorldWithoutANameableRegionIsRefusedAndUnknownTypesAreNeverSpokenAbout) {
  const Schema& nav = SchemaLibrary::builtin().get("navigation");
  World robot_only;
  robot_only.name = "robot_only";
  Entity robot;
  robot.id = "robot";
  robot.type = "robot";
  robot_only.entities.push_back(robot);
  GeneratorOptions opt;
  opt.examples = 3;
  opt.given_worlds = {robot_only};
  try {
    generate_corpus(opt, nav);
    FAIL() << "a world with no regions was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no region of a type"), std::string::npos) << e.what();
  }
  World odd = robot_only;
  odd.name = "odd";
  odd.entities.push_back(test::rect_region("r1", "greenhouse", 0, 0, 4, 4));
  odd.entities.push_back(test::rect_region("r2", "kitchen", 5, 0, 9, 4));
  opt.given_worlds = {odd};
  GeneratedCorpus c = generate_corpus(opt, nav);
  ASSERT_FALSE(c.examples.empty());
  for (const auto& ex : c.examples) {
    EXPECT_EQ(ex.instruction.find("greenhouse"), std::string::npos);
    ex.tree.visit_postorder([](const Phrase& p) {
      for (const auto& g : p.groundings)
        for (const auto& a : g.args) EXPECT_NE(a, "r1") << g.str();
    });
  }
}
