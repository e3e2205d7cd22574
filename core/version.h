#pragma once
// [SECTION] Version
// The project version (CMakeLists.txt's project()) and the git revision the binary was built from,
// written at build time by cmake/revision.cmake: a commit hash, "...-dirty" when the checkout had
// uncommitted changes, "unknown" when it was built outside a git checkout. --version prints them;
// model files record them.
#include <string>

namespace hdcg {

const char* version();   // "0.1.0"
const char* revision();  // "68cfa92b1c3d", "68cfa92b1c3d-dirty" or "unknown"
std::string version_line(const std::string& program);  // "hdcg 0.1.0 (revision 68cfa92b1c3d)"

}  // namespace hdcg
