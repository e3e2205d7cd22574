// kinds.h — a table of example kinds, for accuracy by kind of instruction
// (`hdcg eval --kinds FILE`; issue 28's rows in docs/engines.md).
//
// Contract
// - The text has one `kind<TAB>file` a line; blank lines and lines starting with # are skipped. A file is
//   named by its path or by its last component ("hw_fig2_0037.json"); an example matches an entry whose
//   name is its path or ends its path at a '/' boundary.
// - Refused, as InputError naming the file and the line: a line without exactly one tab, an empty kind
//   or file, the kind "(unlisted)" (the row of the examples no entry names), a file listed twice (with the line of the first), more than kMaxKindEntries lines, and a
//   text with no entry at all.
// - kind_of() gives "" for an example no entry names; kinds() lists the kinds in the order they first
//   appear.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hdcg {

constexpr size_t kMaxKindEntries = 100000;

class KindTable {
 public:
  const std::string& kind_of(const std::string& example_path) const;  // "" when no entry names it
  const std::vector<std::string>& kinds() const { return kinds_; }
  size_t size() const { return entries_.size(); }
  // The entries no path of `paths` matches (a typo, a file not evaluated), in the table's order.
  std::vector<std::string> unmatched(const std::vector<std::string>& paths) const;

 private:
  friend KindTable kind_table_from_text(const std::string& text, const std::string& source);
  std::vector<std::pair<std::string, std::string>> entries_;  // (file, kind)
  std::vector<std::string> kinds_;
};

KindTable kind_table_from_text(const std::string& text, const std::string& source);  // throws InputError
KindTable read_kind_table(const std::string& path);  // read_file + kind_table_from_text

}  // namespace hdcg
