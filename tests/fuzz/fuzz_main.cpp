// The libFuzzer entry point of one target: compiled once per target with
// HDCG_FUZZ_FUNCTION set to its function (see tests/fuzz/CMakeLists.txt).
#include "tests/fuzz/fuzz_common.h"

#ifndef HDCG_FUZZ_FUNCTION
#error "define HDCG_FUZZ_FUNCTION to the target's function, e.g. fuzz_h2sl_xml"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return hdcg::fuzz::HDCG_FUZZ_FUNCTION(data, size);
}
