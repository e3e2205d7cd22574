// Raw sentences through the PCFG parser, with the grammar `hdcg parse` uses by
// default: estimated from the bundled corpus (assets/corpus, found through the
// schema folder as app/cli_engine.cpp's load_grammar does).
//
// Bound: the first kMaxWords words only. CKY is cubic in the length, and long
// sentences are fuzz_parse_nbest's.
#include "core/parser.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

namespace {
constexpr size_t kMaxWords = 12;
}  // namespace

int fuzz_parse(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  const Pcfg& g = bundled_grammar();
  auto words = tokenize(*text);
  if (words.empty()) return 0;
  if (words.size() > kMaxWords) words.resize(kMaxWords);
  accepted([&] {
    auto parses = g.parse(words, 3);
    for (const auto& p : parses) {
      score_brackets(p.tree, parses.front().tree);
      Phrase back = parse_ptb(to_ptb(p.tree));
      if (!(back == p.tree))
        fail_roundtrip("fuzz_parse", "a parse does not survive PTB", to_ptb(p.tree), to_ptb(back));
    }
    if (parses.empty()) g.flat_tree(words);
    // The robust parser never dead-ends, and its trees cover the words in order.
    auto robust = g.parse_robust(words, 2);
    if (robust.empty()) fail_roundtrip("fuzz_parse", "parse_robust returned no tree", *text, "");
    for (const auto& p : robust) {
      std::string said;
      for (const Word* w : p.tree.yield()) said += (said.empty() ? "" : " ") + w->text;
      std::string given;
      for (const auto& w : words) given += (given.empty() ? "" : " ") + w;
      if (said != given) fail_roundtrip("fuzz_parse", "a robust parse does not cover the words in order", given, said);
    }
  });
  return 0;
}

}  // namespace hdcg::fuzz
