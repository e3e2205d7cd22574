// test_util.h — paths and fixtures shared by the tests.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/example.h"
#include "core/schema.h"
#include "core/world.h"

namespace hdcg::test {

inline std::string source_dir() { return HDCG_SOURCE_DIR; }

// Under a sanitizer (tests/CMakeLists.txt) an exhaustive oracle checks one random model rather than
// several: the enumeration is the same code, and there it costs ten times the release build's time.
#ifdef HDCG_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
// The first `kSanitized ? 1 : all` of the seeds.
inline std::vector<unsigned> oracle_seeds(std::initializer_list<unsigned> all) {
  std::vector<unsigned> v(all);
  if (kSanitized) v.resize(1);
  return v;
}

// Runs fn in a child process under a wall-clock limit (a hang fails the test instead of stalling the
// suite) and reports the child's peak memory. fn's exceptions count as failures: catch expected ones.
struct Bounded {
  bool ok = false;
  std::string why;   // when not ok: "timed out after N s", "exception: ...", "killed by signal N"
  long peak_mb = 0;  // the child's peak resident memory
};
inline Bounded run_bounded(unsigned seconds, const std::function<void()>& fn) {
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid == 0) {
    alarm(seconds);
    try {
      fn();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "run_bounded: exception: %s\n", e.what());
      _exit(3);
    }
    _exit(::testing::Test::HasFailure() ? 4 : 0);
  }
  Bounded b;
  int status = 0;
  rusage ru{};
  if (pid < 0 || wait4(pid, &status, 0, &ru) != pid) return {false, "fork/wait failed", 0};
  b.peak_mb = ru.ru_maxrss / 1024;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) b.ok = true;
  else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) b.why = "timed out after " + std::to_string(seconds) + " s";
  else if (WIFSIGNALED(status)) b.why = "killed by signal " + std::to_string(WTERMSIG(status));
  else if (WEXITSTATUS(status) == 3) b.why = "exception (see stderr)";
  else b.why = "failed assertions (see above), exit " + std::to_string(WEXITSTATUS(status));
  return b;
}
// ../shared/h2sl-corpus/<sub>, or "" when the shared corpora are absent.
// HDCG_SHARED_DIR in the environment overrides the build's path (a missing
// folder there shows that the suite passes without the shared corpora).
inline std::string h2sl_corpus(const std::string& sub) {
  const char* env = std::getenv("HDCG_SHARED_DIR");
  std::filesystem::path p = std::filesystem::path(env ? env : HDCG_SHARED_DIR) / "h2sl-corpus" / sub;
  return std::filesystem::is_directory(p) ? p.string() : std::string();
}

#define HDCG_REQUIRE_CORPUS(var, sub)                                                          \
  const std::string var = ::hdcg::test::h2sl_corpus(sub);                                      \
  if (var.empty()) GTEST_SKIP() << "../shared/h2sl-corpus/" sub " is absent: skipping this test"

// The paper's navigation schema, built in code (core tests read no files).
inline Schema navigation_schema() {
  Schema s;
  s.name = "navigation";
  s.domains.push_back({"spatial_relation", {"below", "above", "near", "far", "right", "left", "back", "front"}});
  ArgSpec region{"region", ArgSpec::Type::Entity, EntityClass::Region, ""};
  ArgSpec rel{"relation", ArgSpec::Type::Enum, EntityClass::Object, "spatial_relation"};
  s.kinds.push_back({"region", "", {region}, {{"region_type", 0, "type"}}, false});
  s.kinds.push_back({"spatial_relation", "", {rel, region}, {{"spatial_relation", 0, ""}, {"region_type", 1, "type"}}, false});
  s.kinds.push_back({"goal", "", {region}, {{"region_type", 0, "type"}}, false});
  return s;
}

inline Entity rect_region(const std::string& id, const std::string& type, double x0, double y0, double x1, double y1) {
  Entity e;
  e.id = id;
  e.cls = EntityClass::Region;
  e.type = type;
  e.shape = Shape::Rect;
  e.rect[0] = x0, e.rect[1] = y0, e.rect[2] = x1, e.rect[3] = y1;
  return e;
}

// A fresh folder per test and process (two checkouts' suites may run at once), removed afterwards.
inline std::filesystem::path test_dir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? info->name() : "suite";
  std::filesystem::path d = std::filesystem::temp_directory_path() / (prefix + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// DESIGN.md §6: the paper's Fig. 2 world.
inline World fig2_world() {
  World w;
  w.name = "fig2";
  auto region = [&](const char* id, const char* type, double x0, double y0, double x1, double y1) {
    w.entities.push_back(rect_region(id, type, x0, y0, x1, y1));
  };
  region("r1", "lobby", 0, 0, 4, 4);
  region("r2", "kitchen", 16, 0, 20, 4);
  region("r3", "kitchen", 0, 4, 4, 8);
  region("r4", "office", 8, 4, 12, 8);
  region("r5", "hallway", 4, 1, 16, 3);
  region("r6", "stairs", 4, -3, 6, 1);
  region("r7", "stairs", 12, -3, 14, 1);
  Entity robot;
  robot.id = "robot";
  robot.type = "robot";
  robot.position = {1, 1, 0};
  w.entities.push_back(robot);
  return w;
}

// An example of the Fig. 2 world from a PTB tree with every phrase's groundings given in preorder
// (rules derived).
inline Example annotated_fig2(const std::string& ptb, const std::vector<std::vector<std::string>>& groundings) {
  Example ex;
  ex.schema = "navigation";
  ex.world = fig2_world();
  ex.tree = parse_ptb(ptb);
  size_t next = 0;
  std::function<void(Phrase&)> set = [&](Phrase& q) {
    for (const auto& g : groundings.at(next++)) q.groundings.push_back(parse_constituent(g));
    for (auto& c : q.children) set(c);
  };
  set(ex.tree);
  derive_rules(navigation_schema(), ex.world, ex.tree);
  return ex;
}

// A small schema with H2SL's containers (issue 15): objects, relations, indices, numbers, and sets of
// objects of one type as containers; and a world of three cones in a row across the robot's view (it
// faces +x; left is +y), a fourth cone far off, and two barrels.
inline Schema container_schema() {
  Schema s;
  s.name = "containers";
  s.domains.push_back({"spatial_relation", {"na", "left", "right", "center"}, EntityClass::Object, "", {}});
  s.domains.push_back({"index", {"1", "2", "3"}, EntityClass::Object, "", {}});
  s.domains.push_back({"number", {"2", "3", "4"}, EntityClass::Object, "", {{"3", {"three"}}}});
  s.domains.push_back({"container_type", {"group", "row"}, EntityClass::Object, "", {}});
  ArgSpec obj{"object", ArgSpec::Type::Entity, EntityClass::Object, ""};
  ArgSpec set{"objects", ArgSpec::Type::EntitySet, EntityClass::Object, ""};
  auto en = [](const char* name, const char* domain) { return ArgSpec{name, ArgSpec::Type::Enum, EntityClass::Object, domain}; };
  s.kinds.push_back({"object", "", {obj}, {{"object_type", 0, "type"}, {"object_color", 0, "color"}}, false});
  s.kinds.push_back({"spatial_relation", "", {en("spatial_relation", "spatial_relation")}, {{"spatial_relation", 0, ""}}, false});
  s.kinds.push_back({"index", "", {en("index", "index")}, {{"index", 0, ""}}, false});
  s.kinds.push_back({"number", "", {en("number", "number")}, {{"number", 0, ""}}, false});
  s.kinds.push_back({"container", "", {en("container_type", "container_type"), set},
                     {{"container_type", 0, ""}, {"object_type", 1, "type"}, {"object_color", 1, "color"}}, false});
  return s;
}

inline World cone_row_world() {
  World w;
  w.name = "cones";
  auto object = [&](const std::string& id, const std::string& type, const std::string& color, double x, double y) {
    Entity e;
    e.id = id, e.cls = EntityClass::Object, e.type = type, e.color = color, e.position = {x, y, 0};
    w.entities.push_back(e);
  };
  object("c0", "cone", "orange", 4, -2);
  object("c1", "cone", "orange", 4, 0);
  object("c2", "cone", "orange", 4, 2);
  object("c3", "cone", "orange", -10, 12);
  object("b0", "barrel", "red", -3, -3);
  object("b1", "barrel", "white", -3, -5);
  object("robot", "robot", "na", 0, 0);
  return w;
}

}  // namespace hdcg::test
