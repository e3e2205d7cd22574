// budget.h — the memory budget every search holds to (docs/engines.md "Memory").
//
// Contract
// - A search (the engines' beams, contexts and candidates, HDCG's passes and
//   solutions, the trace, the parser's n-best chart) counts the bytes it holds
//   in a MemoryMeter before it grows, and stops with BudgetExceeded naming what
//   it was doing, the sizes and the budget when the next step would pass it:
//   a clear refusal instead of a run out of memory.
// - The count is an estimate of the payload (vector elements and fixed
//   sizes), not the allocator's overhead: set the budget below the memory the
//   process may use. Default kDefaultMemoryBudget; `--memory MIB` raises it.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace hdcg {

constexpr size_t kDefaultMemoryBudget = size_t(1) << 30;  // 1 GiB
constexpr size_t kMinMemoryBudget = size_t(1) << 20;      // 1 MiB: below it nothing useful runs

struct BudgetExceeded : std::length_error {
  using std::length_error::length_error;
};

inline std::string mib(size_t bytes) {
  size_t m = (bytes + (size_t(1) << 20) - 1) >> 20;
  return std::to_string(m) + " MiB";
}

class MemoryMeter {
 public:
  explicit MemoryMeter(size_t budget = kDefaultMemoryBudget) : budget_(budget) {}
  // Counts `bytes` more, or throws BudgetExceeded: "<what>: <sizes> would hold N MiB, over the budget".
  template <class What>
  void need(size_t bytes, What&& what) {
    if (bytes > budget_ || used_ > budget_ - bytes)
      throw BudgetExceeded(what() + " would hold " + mib(used_ + bytes) + ", over the memory budget of " + mib(budget_) +
                           " (--memory MIB raises it)");
    used_ += bytes;
  }
  void release(size_t bytes) { used_ -= bytes < used_ ? bytes : used_; }
  size_t used() const { return used_; }
  size_t budget() const { return budget_; }

 private:
  size_t budget_;
  size_t used_ = 0;
};

}  // namespace hdcg
