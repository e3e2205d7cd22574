// H2SL XML worlds: a bare <world> of objects, or an example's <world> (read_world_any's XML path).
#include "core/example.h"
#include "corpus/native_json_detail.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_h2sl_world(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  accepted([&] {
    World w = detail::world_from_h2sl_xml(input_path("world.xml"), *text);
    validate_world(w);
    world_to_h2sl_xml(w);  // objects only: refuses regions with InputError
  });
  return 0;
}

}  // namespace hdcg::fuzz
