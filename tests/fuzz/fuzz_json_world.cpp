// Native JSON worlds (hdcg-world): read, validate, write.
#include "core/example.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_json_world(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  accepted([&] {
    World w = world_from_json_text(input_path("worlds/fuzz_world.json"), *text);
    validate_world(w);
    world_to_json_text(w);
  });
  return 0;
}

}  // namespace hdcg::fuzz
