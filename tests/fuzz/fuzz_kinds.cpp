// Kind tables (corpus/kinds.h, `hdcg eval --kinds`): the bytes as a table. Accepted, every entry has a
// kind among kinds(), the entries given back by unmatched({}) are matched by their own paths, and the
// entries' count is size().
#include "corpus/kinds.h"

#include <algorithm>
#include <stdexcept>

#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_kinds(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  accepted([&] {
    KindTable t = kind_table_from_text(*text, input_path("fuzz.kinds.tsv"));
    const std::vector<std::string> files = t.unmatched({});
    if (files.size() != t.size() || t.size() == 0) throw std::logic_error("kind table: entries and size disagree");
    for (const std::string& f : files) {
      const std::string& k = t.kind_of(f);
      if (k.empty() || std::find(t.kinds().begin(), t.kinds().end(), k) == t.kinds().end())
        throw std::logic_error("kind table: an entry's own file has no listed kind");
    }
    if (!t.unmatched(files).empty()) throw std::logic_error("kind table: an entry is not matched by its own file");
  });
  return 0;
}

}  // namespace hdcg::fuzz
