#include "core/language.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <unordered_set>

#include <libstemmer.h>

namespace hdcg {

Rule parse_rule(const std::string& s) {
  auto p = s.find(':');
  if (p == std::string::npos || p == 0 || p + 1 == s.size())
    throw std::invalid_argument("rule '" + s + "' is not of the form category:value");
  return Rule{s.substr(0, p), s.substr(p + 1)};
}

std::string Constituent::str() const {
  std::string s = kind + "(";
  for (size_t i = 0; i < args.size(); ++i) {
    if (i) s += ",";
    s += args[i];
  }
  return s + ")";
}

Constituent parse_constituent(const std::string& s) {
  auto open = s.find('(');
  if (open == std::string::npos || open == 0 || s.back() != ')')
    throw std::invalid_argument("constituent '" + s + "' is not of the form kind(arg,...)");
  Constituent c;
  c.kind = s.substr(0, open);
  std::string inner = s.substr(open + 1, s.size() - open - 2);
  if (!inner.empty()) {
    size_t start = 0;
    for (;;) {
      auto comma = inner.find(',', start);
      std::string a = inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (a.empty()) throw std::invalid_argument("constituent '" + s + "' has an empty argument");
      c.args.push_back(a);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  for (char ch : s)
    if (std::isspace(static_cast<unsigned char>(ch)))
      throw std::invalid_argument("constituent '" + s + "' contains a space");
  return c;
}

const Phrase* phrase_at(const Phrase& root, const PhrasePath& path) {
  const Phrase* p = &root;
  for (int i : path) {
    if (i < 0 || static_cast<size_t>(i) >= p->children.size()) return nullptr;
    p = &p->children[static_cast<size_t>(i)];
  }
  return p;
}

static void collect_children(const Phrase& p, std::vector<std::vector<int>>& out) {
  std::vector<int> mine;
  for (const auto& c : p.children) {
    collect_children(c, out);
    mine.push_back(static_cast<int>(out.size()) - 1);
  }
  out.push_back(std::move(mine));
}

std::vector<std::vector<int>> postorder_children(const Phrase& root) {
  std::vector<std::vector<int>> out;
  collect_children(root, out);
  return out;
}

std::string to_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool Phrase::operator==(const Phrase& o) const {
  return label == o.label && words == o.words && children == o.children &&
         effective_layout() == o.effective_layout() && groundings == o.groundings && rules == o.rules &&
         rules_override == o.rules_override && reviewed == o.reviewed;
}

std::vector<bool> Phrase::effective_layout() const {
  if (!layout.empty()) {
    size_t nw = 0;
    for (bool b : layout) nw += b;
    if (nw == words.size() && layout.size() - nw == children.size()) return layout;
    // An inconsistent layout (validate() reports it) reads as the default.
  }
  std::vector<bool> l(words.size(), true);
  l.insert(l.end(), children.size(), false);
  return l;
}

void Phrase::normalise_layout() {
  if (layout.empty()) return;
  std::vector<bool> l(words.size(), true);
  l.insert(l.end(), children.size(), false);
  if (layout == l) layout.clear();
}

static void collect_yield(const Phrase& p, std::vector<const Word*>& out) {
  size_t wi = 0, ci = 0;
  for (bool is_word : p.effective_layout()) {
    if (is_word) {
      if (wi < p.words.size()) out.push_back(&p.words[wi++]);
    } else if (ci < p.children.size()) {
      collect_yield(p.children[ci++], out);
    }
  }
}

std::vector<const Word*> Phrase::yield() const {
  std::vector<const Word*> out;
  collect_yield(*this, out);
  return out;
}

std::string Phrase::text() const {
  std::string s;
  for (const Word* w : yield()) {
    if (!s.empty()) s += ' ';
    s += w->text;
  }
  return s;
}

size_t Phrase::depth() const {
  size_t d = 0;
  for (const auto& c : children) d = std::max(d, c.depth());
  return d + 1;
}

size_t Phrase::phrase_count() const {
  size_t n = 1;
  for (const auto& c : children) n += c.phrase_count();
  return n;
}

size_t Phrase::word_count() const {
  size_t n = words.size();
  for (const auto& c : children) n += c.word_count();
  return n;
}

std::string file_slug(const std::vector<std::string>& words, size_t max) {
  std::string slug;
  for (const auto& w : words) {
    std::string clean;
    for (char ch : w)
      if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-') clean += ch;
    if (clean.empty()) continue;
    if (!slug.empty() && slug.size() + 1 + clean.size() > max) break;
    slug += (slug.empty() ? "" : "_") + clean.substr(0, max);
  }
  return slug;
}

namespace {

struct PtbParser {
  const std::string& s;
  size_t i = 0;
  int depth = 0;

  void ws() {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  }
  [[noreturn]] void fail(const std::string& m) { throw PtbError(m + " at offset " + std::to_string(i), i); }
  std::string token() {
    ws();
    size_t b = i;
    while (i < s.size() && s[i] != '(' && s[i] != ')' && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (b == i) fail("expected a label or a word");
    return s.substr(b, i - b);
  }
  // Parses "(LABEL ...)" where the body is either one word (a preterminal) or
  // a sequence of bracketed items. Sets is_word for preterminals.
  void item(Phrase& parent) {
    ws();
    if (i >= s.size() || s[i] != '(') fail("expected '('");
    if (++depth > 1000) fail("brackets nested deeper than 1000");
    ++i;
    std::string label = token();
    ws();
    if (i < s.size() && s[i] != '(' && s[i] != ')') {
      Word w{token(), label};
      ws();
      if (i >= s.size() || s[i] != ')') fail("expected ')' after word '" + w.text + "'");
      ++i;
      parent.words.push_back(w);
      parent.layout.push_back(true);
    } else {
      if (depth > kMaxTreeDepth) fail("parse tree nested deeper than " + std::to_string(kMaxTreeDepth) + " phrases");
      Phrase p;
      p.label = label;
      body(p);
      parent.children.push_back(std::move(p));
      parent.layout.push_back(false);
    }
    --depth;
  }
  void body(Phrase& p) {
    for (;;) {
      ws();
      if (i >= s.size()) fail("unbalanced brackets: missing ')'");
      if (s[i] == ')') {
        ++i;
        break;
      }
      item(p);
    }
    if (p.words.empty() && p.children.empty()) fail("phrase '" + p.label + "' is empty");
    p.normalise_layout();
  }
};

}  // namespace

size_t utf8_error_offset(const std::string& s, size_t from) {
  const auto* b = reinterpret_cast<const unsigned char*>(s.data());
  const size_t n = s.size();
  for (size_t i = from; i < n;) {
    unsigned c = b[i];
    size_t len;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;       // no overlong forms
      else if (c == 0xED) hi = 0x9F;  // no surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      else if (c == 0xF4) hi = 0x8F;  // nothing past U+10FFFF
    } else {
      return i;
    }
    if (i + len > n) return i;
    if (b[i + 1] < lo || b[i + 1] > hi) return i;
    for (size_t k = 2; k < len; ++k)
      if (b[i + k] < 0x80 || b[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string::npos;
}

size_t control_char_offset(const std::string& s, bool tab_ok) {
  for (size_t i = 0; i < s.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && !(tab_ok && c == '\t')) || c == 0x7f) return i;
  }
  return std::string::npos;
}

Phrase parse_ptb(const std::string& text) {
  PtbParser pp{text};
  pp.ws();
  if (pp.i >= text.size()) throw PtbError("empty tree", 0);
  Phrase holder;
  pp.item(holder);
  pp.ws();
  if (pp.i != text.size()) pp.fail("text after the tree");
  // A bare "(ROOT (S ...))" wrapper or a preterminal at top level.
  if (holder.children.size() == 1 && holder.words.empty()) return std::move(holder.children[0]);
  throw PtbError("the tree's top must be a phrase, not a single word", 0);
}

// indent < 0: one line; else a child phrase starts a new line indented by two more spaces.
static void write_ptb(const Phrase& p, std::string& out, int indent) {
  out += "(" + p.label;
  size_t wi = 0, ci = 0;
  for (bool is_word : p.effective_layout()) {
    if (is_word) {
      const Word& w = p.words[wi++];
      out += " (" + w.pos + " " + w.text + ")";
    } else if (indent < 0) {
      out += ' ';
      write_ptb(p.children[ci++], out, indent);
    } else {
      out += "\n" + std::string(static_cast<size_t>(indent + 2), ' ');
      write_ptb(p.children[ci++], out, indent + 2);
    }
  }
  out += ")";
}

std::string to_ptb(const Phrase& p) {
  std::string out;
  write_ptb(p, out, -1);
  return out;
}

std::string to_ptb_indented(const Phrase& p) {
  std::string out;
  write_ptb(p, out, 0);
  return out;
}

std::string snowball_stem(const std::string& w) {
  struct Holder {  // a stemmer is not safe to share: one per thread
    sb_stemmer* st = sb_stemmer_new("english", nullptr);
    ~Holder() {
      if (st) sb_stemmer_delete(st);
    }
  };
  thread_local Holder h;
  if (!h.st || w.empty()) return w;
  const sb_symbol* s = sb_stemmer_stem(h.st, reinterpret_cast<const sb_symbol*>(w.data()), static_cast<int>(w.size()));
  if (!s) return w;
  return std::string(reinterpret_cast<const char*>(s), static_cast<size_t>(sb_stemmer_length(h.st)));
}

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur), cur.clear();
  };
  for (char ch : text) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '\'' || c == '-' || c >= 0x80) {
      cur += static_cast<char>(std::tolower(c));
    } else {
      flush();
    }
  }
  flush();
  return out;
}

namespace {

bool matches(const Word& w, const std::vector<std::string>& tokens, size_t pos, size_t& end) {
  auto t = tokenize(w.text);
  if (pos + t.size() > tokens.size()) return false;
  for (size_t k = 0; k < t.size(); ++k)
    if (tokens[pos + k] != t[k]) return false;
  end = pos + t.size();
  return true;
}

size_t token_count(const Phrase& p) {
  size_t n = 0;
  for (const auto& w : p.words) n += tokenize(w.text).size();
  for (const auto& c : p.children) n += token_count(c);
  return n;
}

// Depth-first over interleavings of each phrase's words and children, with the failed states
// (phrase, next word, next child, position) remembered: every state is tried once, so the search is
// polynomial in the tree and the sentence, and a step budget bounds it besides.
struct Fitter {
  const std::vector<std::string>& tokens;
  std::unordered_set<std::string> failed;  // keys of states known to fail
  long long steps = 0;
  static constexpr long long kBudget = 5000000;
  bool out_of_budget = false;

  static std::string key(const Phrase* p, size_t wi, size_t ci, size_t pos) {
    std::string k(sizeof p + 3 * sizeof(size_t), '\0');
    std::memcpy(k.data(), &p, sizeof p);
    std::memcpy(k.data() + sizeof p, &wi, sizeof wi);
    std::memcpy(k.data() + sizeof p + sizeof(size_t), &ci, sizeof ci);
    std::memcpy(k.data() + sizeof p + 2 * sizeof(size_t), &pos, sizeof pos);
    return k;
  }

  bool items(Phrase& p, size_t wi, size_t ci, size_t pos, size_t end, std::vector<bool>& layout) {
    if (wi == p.words.size() && ci == p.children.size()) return pos == end;
    if (++steps > kBudget) {
      out_of_budget = true;
      return false;
    }
    std::string k = key(&p, wi, ci, pos);
    if (failed.count(k)) return false;
    size_t next;
    if (wi < p.words.size() && matches(p.words[wi], tokens, pos, next)) {
      layout.push_back(true);
      if (items(p, wi + 1, ci, next, end, layout)) return true;
      layout.pop_back();
    }
    if (ci < p.children.size()) {
      size_t n = token_count(p.children[ci]);
      if (pos + n <= end && fit(p.children[ci], pos, pos + n)) {
        layout.push_back(false);
        if (items(p, wi, ci + 1, pos + n, end, layout)) return true;
        layout.pop_back();
      }
    }
    if (!out_of_budget) failed.insert(std::move(k));
    return false;
  }

  bool fit(Phrase& p, size_t pos, size_t end) {
    std::vector<bool> layout;
    if (!items(p, 0, 0, pos, end, layout)) return false;
    p.layout = std::move(layout);
    p.normalise_layout();
    return true;
  }
};

}  // namespace

bool fit_layout(Phrase& root, const std::vector<std::string>& tokens) {
  Phrase trial = root;
  Fitter f{tokens, {}};
  if (!f.fit(trial, 0, tokens.size())) return false;
  root = std::move(trial);
  return true;
}

}  // namespace hdcg
