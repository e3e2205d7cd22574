// corpus/json.h: parse, write, parse and write again; the writer is deterministic, so the two texts
// are equal.
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_json(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  json::Value v;
  if (!accepted([&] { v = json::parse_json(*text); })) return 0;
  std::string once = json::write_json(v);
  json::Value again;
  if (!accepted([&] { again = json::parse_json(once); }))
    fail_roundtrip("fuzz_json", "the written text is refused", *text, once);
  std::string twice = json::write_json(again);
  if (once != twice) fail_roundtrip("fuzz_json", "writing is not stable", once, twice);
  return 0;
}

}  // namespace hdcg::fuzz
