// Long sentences of unknown words through the n-best parser: up to kFuzzMaxWords words, n from the
// first byte (1..100), the chart under a 256 MiB budget. (40 words at n = 100 take about 4 s under ASan
// and the coverage instrumentation, 100 words 33 s: past libFuzzer's 10 s unit timeout. The whole
// Pcfg::kMaxWords at n = 100 is tests/core/parser_test.cpp's.) The n best come sorted, each over the words
// in order; a chart over the budget is refused with BudgetExceeded. (fuzz_parse covers short
// sentences of the bundled vocabulary with the robust parser.)
#include "core/parser.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_parse_nbest(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  auto text = input_text(data + 1, size - 1);
  if (!text) return 0;
  const int n = 1 + data[0] % 100;
  auto words = tokenize(*text);
  if (words.empty()) return 0;
  constexpr size_t kFuzzMaxWords = 40;
  if (words.size() > kFuzzMaxWords) words.resize(kFuzzMaxWords);
  try {
    auto parses = bundled_grammar().parse(words, n, size_t(256) << 20);
    if (parses.size() > static_cast<size_t>(n)) fail_roundtrip("fuzz_parse_nbest", "more parses than asked", std::to_string(n), "");
    for (size_t i = 0; i < parses.size(); ++i) {
      if (i && parses[i].log_prob > parses[i - 1].log_prob) fail_roundtrip("fuzz_parse_nbest", "not sorted", *text, to_ptb(parses[i].tree));
      std::string said, given;
      for (const Word* w : parses[i].tree.yield()) said += (said.empty() ? "" : " ") + w->text;
      for (const auto& w : words) given += (given.empty() ? "" : " ") + w;
      if (said != given) fail_roundtrip("fuzz_parse_nbest", "a parse does not cover the words in order", given, said);
    }
  } catch (const BudgetExceeded&) {
  }
  return 0;
}

}  // namespace hdcg::fuzz
