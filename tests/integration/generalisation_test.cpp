// Generalisation (issue 13), measured, not assumed: a model trained on the bundled corpus (14-region
// worlds, at most two regions of a type) grounds instructions over 100-region generated worlds, where
// "the nearest kitchen" is one among ten. Seeds 21-23 were not used while the features were developed.
#include <gtest/gtest.h>

#include <iostream>

#include "../test_util.h"
#include "core/engine.h"
#include "core/evaluation.h"
#include "core/train.h"
#include "corpus/formats.h"
#include "corpus/generator.h"

using namespace hdcg;

TEST(Generalisation, TheBundledModelGroundsHundredRegionWorlds) {
  Corpus nav = load_corpus({test::source_dir() + "/assets/corpus/navigation"});
  ASSERT_EQ(nav.examples.size(), 77u);
  std::vector<const Example*> train_set;
  for (const auto& e : nav.examples) train_set.push_back(&e);
  const Schema& s = SchemaLibrary::builtin().get("navigation");
  Model m = train(train_set, s, TrainOptions{});
  int correct[2] = {0, 0}, n = 0;
  for (uint64_t seed : {21u, 22u, 23u}) {
    GeneratorOptions go;
    go.regions = 100;
    go.seed = seed;
    go.examples = 40;
    go.worlds = 4;
    go.prefix = "g";
    GeneratedCorpus gc = generate_corpus(go, s);
    ASSERT_EQ(gc.examples.size(), 40u);
    std::vector<const Example*> test_set;
    for (const auto& e : gc.examples) test_set.push_back(&e);
    auto rows = evaluate(m, s, test_set, {Engine::DCG, Engine::HDCG}, EngineOptions{});
    for (const auto& r : rows) {
      ASSERT_TRUE(r.error.empty()) << r.error;
      correct[r.engine == Engine::HDCG] += r.root_correct;
    }
    n += 40;
  }
  std::cout << "100-region generated worlds (seeds 21-23): DCG " << correct[0] << "/" << n << ", HDCG " << correct[1] << "/" << n
            << " root correct\n";
  // Issue 13's acceptance: HDCG >= 80 % at the default rule threshold (0-2 % before the scale-free features).
  EXPECT_GE(correct[1], 96);  // 80 % of 120
  EXPECT_GE(correct[0], 96);
}
