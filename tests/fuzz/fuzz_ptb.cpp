// Penn Treebank brackets: parse, write (one line and indented), parse again, equal.
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_ptb(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  Phrase p;
  if (!accepted([&] { p = parse_ptb(*text); })) return 0;
  for (const std::string& written : {to_ptb(p), to_ptb_indented(p)}) {
    Phrase q;
    if (!accepted([&] { q = parse_ptb(written); }))
      fail_roundtrip("fuzz_ptb", "the written tree is refused", *text, written);
    if (!(p == q)) fail_roundtrip("fuzz_ptb", "the tree read back differs", to_ptb(p), to_ptb(q));
  }
  return 0;
}

}  // namespace hdcg::fuzz
