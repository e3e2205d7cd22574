// The factor graph of the paper's example as DOT: Graphviz's `dot` parses it, with the node counts per kind.
#include "corpus/graph_dot.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "../test_util.h"
#include "core/train.h"
#include "corpus/formats.h"

using namespace hdcg;
namespace fs = std::filesystem;

namespace {

// Runs `dot -Tplain FILE`; its output, or "" when dot is missing or fails (*ok false).
std::string run_dot(const std::string& file, bool* ok) {
  std::string cmd = "dot -Tplain '" + file + "' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  int rc = p ? pclose(p) : -1;
  *ok = rc == 0;
  return out;
}

// Nodes in dot's plain output, by the id prefix that names their kind.
std::map<std::string, int> kinds(const std::string& plain) {
  std::map<std::string, int> n;
  std::istringstream in(plain);
  std::string word, id;
  while (in >> word) {
    if (word != "node") continue;
    in >> id;
    for (const char* k : {"lambda", "gamma", "phi", "f"})
      if (id.rfind(k, 0) == 0) {
        ++n[k];
        break;
      }
  }
  return n;
}

}  // namespace

TEST(GraphDot, ThePapersExampleParsesWithGraphvizWithTheExpectedNodesPerKind) {
  Corpus c = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
  std::vector<const Example*> ex;
  for (const auto& e : c.examples) ex.push_back(&e);
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  auto m = std::make_shared<const Model>(train(ex, s, TrainOptions{}, nullptr));
  Example fig6 = read_example(test::source_dir() + "/assets/corpus/navigation/paper_fig6.json");
  Grounder g(m, s, fig6.world);
  Workspace ws;
  fs::path dir = test::test_dir("hdcg_dot_");
  struct Case {
    Engine engine;
    GraphKind kind;
    int items;
  } cases[] = {{Engine::DCG, GraphKind::Symbols, 70}, {Engine::HDCG, GraphKind::Symbols, 9}, {Engine::HDCG, GraphKind::Rules, g.space().rules().size()}};
  for (const auto& k : cases) {
    InferenceResult r = g.infer(fig6.tree, k.engine, EngineOptions{}, ws);
    FactorGraph fg = factor_graph(fig6.tree, g, r, k.kind, false);
    std::string file = (dir / (std::string(to_string(k.engine)) + "-" + to_string(k.kind) + ".dot")).string();
    write_file_atomic(file, factor_graph_to_dot(fg, "\"go to the kitchen\" \\ test"));
    bool ok = false;
    std::string plain = run_dot(file, &ok);
    ASSERT_TRUE(ok) << "dot failed on " << file << " (Graphviz is installed by scripts/deps.sh):\n" << plain.substr(0, 2000);
    auto n = kinds(plain);
    EXPECT_EQ(n["lambda"], 10) << file;
    EXPECT_EQ(n["gamma"], k.items) << file;
    EXPECT_EQ(n["phi"], 10 * k.items) << file;
    EXPECT_EQ(n["f"], 10 * k.items) << file;
  }
  fs::remove_all(dir);
}
