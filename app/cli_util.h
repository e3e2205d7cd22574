// cli_util.h — how every command reports a failure: bad input (InputError,
// already "file:line: message") exits 1, an unreadable input 2, an unwritable
// output 3, out of memory 4; anything else prints "error: ..." and exits
// `other` (1 by default).
#pragma once

#include <exception>
#include <new>
#include <ostream>
#include <stdexcept>

#include "core/wordnet.h"
#include "corpus/formats.h"

namespace hdcg::cli {

// Exit codes, the same for every command (README "Exit codes"):
//   0 done; 1 bad input (a file's content, an argument, a limit, nothing to do); 2 an input cannot be read;
//   3 an output cannot be written; 4 out of memory or an internal error.
enum Exit { kOk = 0, kBadInput = 1, kUnreadable = 2, kUnwritable = 3, kInternal = 4 };

// The exit code for a corpus some of whose files failed to load: 2 when one could not be read at all, else 1.
inline int load_failure(const Corpus& c) {
  for (const auto& i : c.issues)
    if (i.unreadable) return kUnreadable;
  return kBadInput;
}

template <class F>
int reporting(std::ostream& err, F&& body, int other = kBadInput) {
  try {
    return body();
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kBadInput;
  } catch (const WriteError& e) {
    err << "error: " << e.what() << "\n";
    return kUnwritable;
  } catch (const IoError& e) {
    err << "error: " << e.what() << "\n";
    return kUnreadable;
  } catch (const WordNetMissing& e) {  // a database the schema needs cannot be read
    err << "error: " << e.what() << "\n";
    return kUnreadable;
  } catch (const std::bad_alloc&) {
    err << "error: out of memory\n";
    return kInternal;
  } catch (const std::logic_error& e) {
    if (!dynamic_cast<const std::invalid_argument*>(&e) && !dynamic_cast<const std::length_error*>(&e) &&
        !dynamic_cast<const std::out_of_range*>(&e)) {
      err << "internal error: " << e.what() << "\n";
      return kInternal;
    }
    err << "error: " << e.what() << "\n";
    return other;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return other;
  }
}

}  // namespace hdcg::cli
