// H2SL XML examples, both dialects (the reader picks adcg or master from the text).
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_h2sl_xml(const uint8_t* data, size_t size) {
  read_and_validate_example("h2sl", "example_0001.xml", data, size);
  return 0;
}

}  // namespace hdcg::fuzz
