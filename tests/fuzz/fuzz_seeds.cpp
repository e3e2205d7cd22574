// hdcg_fuzz_seeds OUT: writes the seed inputs that no file of the repository
// holds (models, grammars, PTB trees, raw sentences), made from the bundled
// corpus, into OUT/<target>/. scripts/fuzz.sh runs it before fuzzing.
#include <cstdio>
#include <filesystem>

#include "core/parser.h"
#include "core/train.h"
#include "corpus/formats.h"
#include "corpus/json.h"

namespace fs = std::filesystem;
using namespace hdcg;

// The first `n` language and grounding features of f, with their weights: a small model file.
static FactorModel shrink(const FactorModel& f, int n) {
  FactorModel out;
  const int L = std::min(n, f.lang.size()), G = std::min(n, f.ground.size());
  for (int i = 0; i < L; ++i) out.lang.intern(f.lang.strings()[static_cast<size_t>(i)]);
  for (int j = 0; j < G; ++j) out.ground.intern(f.ground.strings()[static_cast<size_t>(j)]);
  out.resize_weights();
  for (int i = 0; i < L; ++i)
    for (int j = 0; j < G; ++j)
      out.w[static_cast<size_t>(i * G + j)] =
          f.w[static_cast<size_t>(i) * static_cast<size_t>(f.ground.size()) +
              static_cast<size_t>(j)];
  return out;
}

static void put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  write_file_atomic((dir / name).string(), bytes);
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT\n", argv[0]);
    return 2;
  }
  const fs::path out = argv[1];
  try {
    Corpus c = load_corpus({SchemaLibrary::default_dir() + "/../corpus"});
    std::vector<const Phrase*> trees;
    for (const auto& e : c.examples) trees.push_back(&e.tree);
    put(out / "fuzz_json_grammar", "bundled.json", grammar_to_json_text(Pcfg::estimate(trees)));
    std::vector<const Phrase*> few(trees.begin(),
                                   trees.begin() + std::min<size_t>(3, trees.size()));
    put(out / "fuzz_json_grammar", "three_trees.json", grammar_to_json_text(Pcfg::estimate(few)));
    for (size_t i = 0; i < c.examples.size() && i < 24; ++i) {
      const Example& ex = c.examples[i];
      put(out / "fuzz_ptb", ex.id + ".txt", to_ptb(ex.tree));
      if (i % 4 == 0) put(out / "fuzz_ptb", ex.id + "_indented.txt", to_ptb_indented(ex.tree));
      put(out / "fuzz_parse", ex.id + ".txt", ex.instruction);
      put(out / "fuzz_parse_nbest", ex.id + ".txt", std::string(1, static_cast<char>(i * 7)) + ex.instruction);
      if (i % 3 == 0) put(out / "fuzz_engine_ptb", ex.id + ".txt", to_ptb(ex.tree));
      // Journals as Autosave::write makes them, with times that are and are not times.
      if (i < 4) {
        json::Value j = json::Value::object();
        j.set("format", "hdcg-journal");
        j.set("version", 1);
        j.set("path", ex.source_path);
        j.set("world_path", "");
        j.set("world_ref", ex.world_ref);
        j.set("corpus", "");
        j.set("schema", ex.schema);
        const double times[] = {1766136073, 1e17, -1e300, 0};
        j.set("written_at", times[i]);
        Example inline_world = ex;
        inline_world.world_ref.clear();
        j.set("example", example_to(inline_world, "json"));
        put(out / "fuzz_journal", ex.id + ".json", json::write_json(j));
      }
    }
    // Wide and long: a VP of 300 NPs (the engines' contexts), 40 unknown words (the n-best chart: the
    // target's most).
    std::string wide = "(VP (VB go)";
    for (int i = 0; i < 300; ++i) wide += " (NP (DT the) (NN kitchen))";
    put(out / "fuzz_engine_ptb", "wide_300.txt", wide + ")");
    std::string unknown(1, 99);
    for (int i = 0; i < 40; ++i) unknown += " zork" + std::to_string(i);
    put(out / "fuzz_parse_nbest", "unknown_40.txt", unknown);
    // Models: trained briefly on one example and on two, so that they stay small (libFuzzer's
    // -max_len).
    for (size_t n : {1, 2}) {
      if (c.examples.size() < n) break;
      std::vector<const Example*> train_set;
      for (size_t i = 0; i < n; ++i) train_set.push_back(&c.examples[i]);
      const Schema& s = SchemaLibrary::builtin().get(train_set.front()->schema);
      TrainOptions opt;
      opt.max_iterations = 3;
      opt.train_rules = n == 1;
      Model m = train(train_set, s, opt);
      m.symbols = shrink(m.symbols, 12);
      m.rules = shrink(m.rules, 12);
      put(out / "fuzz_json_model", "trained_on_" + std::to_string(n) + ".json",
          model_to_json_text(m));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hdcg_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
