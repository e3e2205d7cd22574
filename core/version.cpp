#include "core/version.h"

namespace hdcg {

std::string version_line(const std::string& program) {
  return program + " " + version() + " (revision " + revision() + ")";
}

}  // namespace hdcg
