// Native JSON examples: read, write, read; the two examples are equal and the two texts too.
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_roundtrip_json(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  const Format& json = *find_format("json");
  const std::string path = input_path("fuzz_example.json");
  Example a;
  if (!accepted([&] { a = json.read(path, *text, lib); })) return 0;
  const std::string once = json.write(a, lib);
  Example b;
  if (!accepted([&] { b = json.read(path, once, lib); }))
    fail_roundtrip("fuzz_roundtrip_json", "the written example is refused", *text, once);
  const std::string twice = json.write(b, lib);
  if (!(a == b))
    fail_roundtrip("fuzz_roundtrip_json", "the example read back differs", once, twice);
  if (once != twice) fail_roundtrip("fuzz_roundtrip_json", "writing is not stable", once, twice);
  return 0;
}

}  // namespace hdcg::fuzz
