// The libFuzzer entry point of every target: one binary (hdcg_fuzz), linked once, and a symbolic link
// per target (build-asan/bin/fuzz_h2sl_xml -> hdcg_fuzz, see tests/fuzz/CMakeLists.txt). The name it
// is run by picks the target's function; HDCG_FUZZ_TARGET=NAME does too.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tests/fuzz/fuzz_common.h"

namespace {
hdcg::fuzz::FuzzFn chosen = nullptr;  // set once, before the first input (LLVMFuzzerInitialize)
}

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  std::string name = *argc > 0 ? (*argv)[0] : "";
  if (const char* env = std::getenv("HDCG_FUZZ_TARGET"); env && *env) name = env;
  if (size_t slash = name.rfind('/'); slash != std::string::npos) name = name.substr(slash + 1);
  std::string known;
  for (const auto& t : hdcg::fuzz::targets()) {
    if (name == t.name) chosen = t.fn;
    known += std::string(known.empty() ? "" : " ") + t.name;
  }
  if (!chosen) {
    std::fprintf(stderr, "hdcg_fuzz: no target '%s': run it by one of its links (%s) or set HDCG_FUZZ_TARGET\n", name.c_str(),
                 known.c_str());
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return chosen(data, size); }
