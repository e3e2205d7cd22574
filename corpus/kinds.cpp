#include "corpus/kinds.h"

#include <algorithm>
#include <map>

#include "corpus/formats.h"

namespace hdcg {

namespace {

bool ends_path(const std::string& path, const std::string& name) {
  if (name.size() > path.size()) return false;
  if (path.compare(path.size() - name.size(), name.size(), name) != 0) return false;
  return name.size() == path.size() || path[path.size() - name.size() - 1] == '/' || name.front() == '/';
}

}  // namespace

const std::string& KindTable::kind_of(const std::string& example_path) const {
  static const std::string none;
  for (const auto& [file, kind] : entries_)
    if (ends_path(example_path, file)) return kind;
  return none;
}

std::vector<std::string> KindTable::unmatched(const std::vector<std::string>& paths) const {
  std::vector<std::string> out;
  for (const auto& [file, kind] : entries_)
    if (std::none_of(paths.begin(), paths.end(), [&, f = file](const std::string& p) { return ends_path(p, f); })) out.push_back(file);
  return out;
}

KindTable kind_table_from_text(const std::string& text, const std::string& source) {
  KindTable t;
  std::map<std::string, int> first_line;
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') {
      if (nl == text.size()) break;
      continue;
    }
    const size_t tab = line.find('\t');
    if (tab == std::string::npos || line.find('\t', tab + 1) != std::string::npos)
      throw InputError(source, line_no, "expected 'kind<TAB>file' (one tab), got '" + line.substr(0, 60) + "'");
    std::string kind = line.substr(0, tab), file = line.substr(tab + 1);
    if (kind.empty()) throw InputError(source, line_no, "the kind is empty");
    if (kind == "(unlisted)") throw InputError(source, line_no, "'(unlisted)' is the row of the examples no entry names: use another kind");
    if (file.empty()) throw InputError(source, line_no, "the file is empty");
    if (auto [it, fresh] = first_line.try_emplace(file, line_no); !fresh)
      throw InputError(source, line_no, "'" + file + "' is listed twice (first at line " + std::to_string(it->second) + ")");
    if (t.entries_.size() >= kMaxKindEntries)
      throw InputError(source, line_no, "more than " + std::to_string(kMaxKindEntries) + " entries");
    if (std::find(t.kinds_.begin(), t.kinds_.end(), kind) == t.kinds_.end()) t.kinds_.push_back(kind);
    t.entries_.emplace_back(std::move(file), std::move(kind));
    if (nl == text.size()) break;
  }
  if (t.entries_.empty()) throw InputError(source, 0, "no 'kind<TAB>file' line");
  return t;
}

KindTable read_kind_table(const std::string& path) { return kind_table_from_text(read_file(path), path); }

}  // namespace hdcg
