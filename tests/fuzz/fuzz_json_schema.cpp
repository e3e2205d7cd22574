// Native JSON schemas (hdcg-schema): read, check, sign, write.
#include "core/model.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_json_schema(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  accepted([&] {
    Schema s = schema_from_json_text(input_path("fuzz_schema.json"), *text);
    s.problems();
    s.rule_categories();
    schema_signature(s);
    schema_to_json_text(s);
  });
  return 0;
}

}  // namespace hdcg::fuzz
