// Native JSON models (hdcg-model): read, check against the bundled schemas, write.
#include "core/model.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_json_model(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  accepted([&] {
    Model m = model_from_json_text(input_path("fuzz_model.json"), *text);
    const SchemaLibrary& lib = SchemaLibrary::builtin();
    if (const Schema* s = lib.find(m.schema)) m.check_schema(*s);
    model_to_json_text(m);
  });
  return 0;
}

}  // namespace hdcg::fuzz
