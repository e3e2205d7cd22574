// symbols.h — the symbol space Γ(Υ), the rule space, and reduced spaces Γ(P).
//
// [SECTION] RuleSpace
// [SECTION] SymbolSpace
//
// Contract
// - SymbolSpace::build enumerates every constituent the schema can build from
//   a world: kinds in schema order; within a kind, arguments vary with the
//   last argument fastest, entity arguments in world order, enum arguments in
//   domain order. The id of a constituent is its position in that order, so
//   it is stable for a given (schema, world).
// - The rule space is every rule some constituent of the space required, in
//   first-required order. Each constituent's required rules are kept as ids.
// - admitted(P) is Γ(P): the ids, in space order, of the constituents whose
//   required rules all lie in P.
// - The size is computed before anything is built: a space over max_size
//   constituents is refused with a SpaceError naming the world, the largest
//   kinds and the limit (never a run out of memory or time).
// - Spaces are immutable after build; share them freely across threads.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/schema.h"

namespace hdcg {

// [SECTION] RuleSpace
class RuleSpace {
 public:
  int add(const Rule& r);                       // id of r, adding it if new
  int find(const Rule& r) const;                // -1 when absent
  const Rule& operator[](int id) const { return rules_[id]; }
  int size() const { return static_cast<int>(rules_.size()); }
  const std::vector<Rule>& all() const { return rules_; }

 private:
  std::vector<Rule> rules_;
  std::unordered_map<std::string, int> index_;
};

// [SECTION] SymbolSpace
struct SpaceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class SymbolSpace {
 public:
  static constexpr long long kMaxSize = 1000000;  // constituents (about 400 MB): the default limit
  static SymbolSpace build(const Schema& s, const World& w, long long max_size = kMaxSize);  // Γ(Υ); throws SpaceError
  // Constituents per kind before building (an upper bound where a kind's entity arguments must differ).
  static std::vector<double> size_per_kind(const Schema& s, const World& w);
  // Why the space cannot be built ("" when it can): over max_size, naming the world, the largest kinds, the limit.
  static std::string size_problem(const Schema& s, const World& w, long long max_size = kMaxSize);

  int size() const { return static_cast<int>(symbols_.size()); }
  const Constituent& operator[](int id) const { return symbols_[id]; }
  int find(const Constituent& c) const;                   // -1 when absent
  int kind_of(int id) const { return kind_[id]; }         // index into the schema's kinds
  const std::vector<int>& count_per_kind() const { return per_kind_; }
  const std::vector<int>& required(int id) const { return requires_[id]; }  // rule ids
  const RuleSpace& rules() const { return rules_; }

  std::vector<int> admitted(const std::vector<int>& rule_ids) const;  // Γ(P), ids in order
  std::vector<int> admitted(const std::vector<Rule>& rules) const;    // rules not in the space admit nothing new

 private:
  std::vector<Constituent> symbols_;
  std::vector<int> kind_;
  std::vector<int> per_kind_;
  std::vector<std::vector<int>> requires_;
  std::unordered_map<std::string, int> index_;
  RuleSpace rules_;
};

}  // namespace hdcg
