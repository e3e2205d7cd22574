// H2SL XML examples, both dialects (the reader picks adcg or master from the text).
#include "core/example.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_h2sl_xml(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  const std::string path = input_path("example_0001.xml");
  accepted([&] {
    Example ex = find_format("h2sl")->read(path, *text, lib);
    if (const Schema* s = lib.find(ex.schema))
      validate_example(ex, *s);
    else
      validate_world(ex.world);
  });
  return 0;
}

}  // namespace hdcg::fuzz
