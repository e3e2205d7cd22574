// Native JSON examples (hdcg-example), with validation against their schema.
#include "core/example.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_json_example(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  // Inside the bundled corpus folder: "world": "worlds/nav_world_01.json" resolves.
  const std::string path = input_path("fuzz_example.json");
  accepted([&] {
    Example ex = find_format("json")->read(path, *text, lib);
    if (const Schema* s = lib.find(ex.schema))
      validate_example(ex, *s);
    else
      validate_world(ex.world);
  });
  return 0;
}

}  // namespace hdcg::fuzz
