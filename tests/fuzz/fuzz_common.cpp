#include "tests/fuzz/fuzz_common.h"

#include "core/example.h"

#include <cstdio>
#include <cstdlib>

#ifndef HDCG_FUZZ_BASE_DIR
#define HDCG_FUZZ_BASE_DIR "assets/corpus/navigation"
#endif

namespace hdcg::fuzz {

const std::vector<Target>& targets() {
  static const std::vector<Target> t = {
      {"fuzz_h2sl_xml", fuzz_h2sl_xml},
      {"fuzz_h2sl_world", fuzz_h2sl_world},
      {"fuzz_h2sl_rules", fuzz_h2sl_rules},
      {"fuzz_h2sl_grammar", fuzz_h2sl_grammar},
      {"fuzz_json", fuzz_json},
      {"fuzz_json_example", fuzz_json_example},
      {"fuzz_json_world", fuzz_json_world},
      {"fuzz_json_schema", fuzz_json_schema},
      {"fuzz_json_model", fuzz_json_model},
      {"fuzz_json_grammar", fuzz_json_grammar},
      {"fuzz_ptb", fuzz_ptb},
      {"fuzz_parse", fuzz_parse},
      {"fuzz_roundtrip_json", fuzz_roundtrip_json},
      {"fuzz_roundtrip_h2sl", fuzz_roundtrip_h2sl},
      {"fuzz_journal", fuzz_journal},
      {"fuzz_engine_ptb", fuzz_engine_ptb},
      {"fuzz_parse_nbest", fuzz_parse_nbest},
      {"fuzz_queue", fuzz_queue},
      {"fuzz_kinds", fuzz_kinds},
  };
  return t;
}

std::optional<std::string> input_text(const uint8_t* data, size_t size) {
  if (size == 0 || size > kMaxFileBytes) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(data), size);
  if (s.find('\0') != std::string::npos) return std::nullopt;
  return s;
}

const Pcfg& bundled_grammar() {
  static const Pcfg g = [] {
    Corpus c = load_corpus({SchemaLibrary::default_dir() + "/../corpus"});
    std::vector<const Phrase*> trees;
    for (const auto& e : c.examples) trees.push_back(&e.tree);
    return Pcfg::estimate(trees);
  }();
  return g;
}

std::string input_path(const std::string& file_name) {
  return std::string(HDCG_FUZZ_BASE_DIR) + "/" + file_name;
}

void read_and_validate_example(const char* format, const std::string& file_name, const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return;
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  const std::string path = input_path(file_name);
  accepted([&] {
    Example ex = find_format(format)->read(path, *text, lib);
    if (const Schema* s = lib.find(ex.schema))
      validate_example(ex, *s);
    else
      validate_world(ex.world);
  });
}

void fail_roundtrip(const char* target, const std::string& what, const std::string& a,
                    const std::string& b) {
  std::fprintf(stderr, "%s: round-trip mismatch: %s\n--- first ---\n%s\n--- second ---\n%s\n",
               target, what.c_str(), a.c_str(), b.c_str());
  std::abort();
}

}  // namespace hdcg::fuzz
