// cli_util.h — how every command reports a failure: bad input (InputError,
// already "file:line: message") exits 1, an unreadable input 2, an unwritable
// output 3, out of memory 4; anything else prints "error: ..." and exits
// `other` (1 by default).
#pragma once

#include <signal.h>

#include <csignal>
#include <exception>
#include <filesystem>
#include <new>
#include <ostream>
#include <stdexcept>

#include "core/language.h"
#include "core/wordnet.h"
#include "corpus/formats.h"

namespace hdcg::cli {

// Exit codes, the same for every command (README "Exit codes"):
//   0 done; 1 bad input (a file's content, an argument, a limit, nothing to do); 2 an input cannot be read;
//   3 an output cannot be written; 4 out of memory or an internal error.
enum Exit { kOk = 0, kBadInput = 1, kUnreadable = 2, kUnwritable = 3, kInternal = 4, kInterrupted = 130 };

// Ctrl+C while it lives: raised() turns true (the long commands poll it between steps and report what
// they did); the previous handler is restored when it goes. A signal can only set a flag at static
// storage, hence the one static below.
class InterruptFlag {
 public:
  InterruptFlag() {
    flag() = 0;
    struct sigaction sa {};
    sa.sa_handler = [](int) { flag() = 1; };
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &previous_);
  }
  ~InterruptFlag() { sigaction(SIGINT, &previous_, nullptr); }
  InterruptFlag(const InterruptFlag&) = delete;
  InterruptFlag& operator=(const InterruptFlag&) = delete;
  bool raised() const { return flag() != 0; }

 private:
  static volatile std::sig_atomic_t& flag() {
    static volatile std::sig_atomic_t f = 0;
    return f;
  }
  struct sigaction previous_ {};
};

// The exit code for a corpus some of whose files failed to load: 2 when one could not be read at all, else 1.
inline int load_failure(const Corpus& c) {
  for (const auto& i : c.issues)
    if (i.unreadable) return kUnreadable;
  return kBadInput;
}

// A filesystem error as a person reads it ("PATH: cannot create directories: Not a directory"), and its
// exit code: 3 when an output could not be made (create, copy, rename, remove, resize), else 2.
inline int filesystem_failure(std::ostream& err, const std::filesystem::filesystem_error& e) {
  std::string what = e.what();
  const std::string prefix = "filesystem error: ";
  if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
  if (size_t b = what.find(" ["); b != std::string::npos) what = what.substr(0, b);  // the paths, given first below
  std::string path = e.path1().string();
  err << "error: " << (path.empty() ? "" : path + ": ") << what << "\n";
  for (const char* op : {"create", "copy", "rename", "remove", "resize", "write", "symlink", "permissions"})
    if (what.find(op) != std::string::npos) return kUnwritable;
  return kUnreadable;
}

// Outputs never replace inputs (issue 27): the files a command read, an example and the world it
// refers to, are refused as its output unless `force`. The message names both and the way out.
inline std::vector<std::string> example_inputs(const Example& ex) {
  std::vector<std::string> out;
  if (!ex.source_path.empty()) out.push_back(ex.source_path);
  if (!ex.source_path.empty() && !ex.world_ref.empty())
    out.push_back((std::filesystem::path(ex.source_path).parent_path() / ex.world_ref).string());
  return out;
}
inline std::string overwrite_problem(const std::string& output, const std::vector<std::string>& inputs, bool force) {
  if (force) return "";
  std::error_code ec;
  if (!std::filesystem::exists(output, ec)) return "";
  for (const auto& in : inputs) {
    std::error_code e2;
    if (!in.empty() && std::filesystem::equivalent(output, in, e2))
      return "refusing to write " + output + ": it is " + (in == output ? "an input" : "the input " + in) +
             " of this command, which it would replace (give --force to replace it)";
  }
  return "";
}

// Text given on the command line or in a text file, checked where it enters (issue 27): "" when it is
// UTF-8 without control characters, else what is wrong and the byte offset (0-based).
inline std::string text_problem(const std::string& what, const std::string& s) {
  if (size_t at = utf8_error_offset(s); at != std::string::npos)
    return what + " is not valid UTF-8 at byte " + std::to_string(at) + " (0x" +
           "0123456789abcdef"[static_cast<unsigned char>(s[at]) >> 4] + "0123456789abcdef"[static_cast<unsigned char>(s[at]) & 15] + ")";
  if (size_t at = control_char_offset(s); at != std::string::npos) {
    unsigned char c = static_cast<unsigned char>(s[at]);
    return what + " holds a control character (U+00" + std::string(1, "0123456789ABCDEF"[c >> 4]) + "0123456789ABCDEF"[c & 15] +
           ") at byte " + std::to_string(at);
  }
  return "";
}

template <class F>
int reporting(std::ostream& err, F&& body, int other = kBadInput) {
  try {
    return body();
  } catch (const std::filesystem::filesystem_error& e) {
    return filesystem_failure(err, e);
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
