// PTB trees of any shape (a VP of hundreds of NPs, deep chains) grounded by DCG and HDCG in the
// paper's Fig. 2 world, with a model trained once on the bundled paper example, under a memory
// budget of 64 MiB: the search ends, or stops with BudgetExceeded / EngineError naming the limit.
// libFuzzer's -rss_limit_mb catches a budget that does not hold.
#include "core/engine.h"
#include "core/train.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

namespace {
struct Fixture {
  Example ex;
  Model model;
  std::unique_ptr<Grounder> g;
  Fixture() {
    ex = read_example(input_path("paper_fig6.json"));
    const Schema& s = SchemaLibrary::builtin().get(ex.schema);
    TrainOptions opt;
    opt.max_iterations = 5;
    std::vector<const Example*> corpus = {&ex};
    model = train(corpus, s, opt);
    g = std::make_unique<Grounder>(model, s, ex.world);
  }
};
}  // namespace

int fuzz_engine_ptb(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  static const Fixture f;
  Phrase tree;
  if (!accepted([&] { tree = parse_ptb(*text); })) return 0;
  EngineOptions opt;
  opt.memory_budget = size_t(64) << 20;
  opt.beam = 1 + static_cast<int>(data[0] % 16);
  Workspace ws;
  for (Engine e : {Engine::DCG, Engine::HDCG}) {
    try {
      InferenceResult r = f.g->infer(tree, e, opt, ws);
      if (r.phrases.size() != tree.phrase_count())
        fail_roundtrip("fuzz_engine_ptb", "a result per phrase", std::to_string(tree.phrase_count()), std::to_string(r.phrases.size()));
    } catch (const BudgetExceeded&) {
    } catch (const EngineError&) {
    }
  }
  return 0;
}

}  // namespace hdcg::fuzz
