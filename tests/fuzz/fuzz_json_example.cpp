// Native JSON examples (hdcg-example), with validation against their schema.
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_json_example(const uint8_t* data, size_t size) {
  // Inside the bundled corpus folder: "world": "worlds/nav_world_01.json" resolves.
  read_and_validate_example("json", "fuzz_example.json", data, size);
  return 0;
}

}  // namespace hdcg::fuzz
