// cli_util.h — how every command reports a failure: bad input (InputError,
// already "file:line: message") exits 1, anything else prints "error: ..."
// and exits `other` (2 by default).
#pragma once

#include <exception>
#include <ostream>

#include "corpus/formats.h"

namespace hdcg::cli {

template <class F>
int reporting(std::ostream& err, F&& body, int other = 2) {
  try {
    return body();
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return other;
  }
}

}  // namespace hdcg::cli
