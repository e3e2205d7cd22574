#include "corpus/json.h"

#include "core/language.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>
#include <nlohmann/json.hpp>

namespace hdcg::json {

const char* Value::type_name() const {
  switch (type_) {
    case Type::Null: return "null";
    case Type::Bool: return "a boolean";
    case Type::Number: return "a number";
    case Type::String: return "a string";
    case Type::Array: return "an array";
    case Type::Object: return "an object";
  }
  return "?";
}

const Value* Value::get(const std::string& key) const {
  for (const auto& [k, v] : members_)
    if (k == key) return &v;
  return nullptr;
}

Value& Value::set(const std::string& key, Value v) {
  type_ = Type::Object;
  for (auto& [k, old] : members_)
    if (k == key) return old = std::move(v);
  members_.emplace_back(key, std::move(v));
  return members_.back().second;
}

namespace {

// ---------------------------------------------------------------------------
// Reading: nlohmann's SAX parser, fed through an iterator that counts lines.

// The line of the character nlohmann's lexer read last. A '\n' belongs to the
// line it ends: the count goes up only when the character after it is read.
// So after a number, whose one character of lookahead may be that '\n', the
// line is still the number's own.
struct LineCounter {
  int line = 1;
  bool after_newline = false;
};

// A forward iterator over the text: nlohmann's iterator_input_adapter reads
// each character once (*it, then ++it; its unget() re-uses the last one).
class CountingIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator() = default;
  CountingIterator(const char* p, LineCounter* lines) : p_(p), lines_(lines) {}

  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    if (lines_->after_newline) ++lines_->line;
    lines_->after_newline = *p_ == '\n';
    ++p_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }

 private:
  const char* p_ = nullptr;
  LineCounter* lines_ = nullptr;
};

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 1,
// column 5: syntax error while parsing value - ...": keep the part after the
// position. What it shows as "last read: '...'" is cut to the error's line and
// to its last 40 bytes, and bytes that are not valid UTF-8 are shown as \xNN.
std::string short_message(const std::string& what) {
  std::string m = what;
  if (m.rfind("[json.exception.", 0) == 0) {
    size_t p = m.find("] ");
    if (p != std::string::npos) m.erase(0, p + 2);
  }
  if (m.rfind("parse error", 0) == 0) {
    size_t p = m.find(": ");
    if (p != std::string::npos) m.erase(0, p + 2);
  }
  static const std::string kLastRead = "last read: '";
  if (size_t lr = m.find(kLastRead); lr != std::string::npos) {
    size_t b = lr + kLastRead.size();
    size_t e = m.rfind("'; expected ");
    if (e == std::string::npos || e < b) e = m.back() == '\'' ? m.size() - 1 : b;
    // What nlohmann read since the last string or number may span lines
    // ("[<U+000A>tru"): keep the error's own line, ending newline included.
    static const std::string kNewline = "<U+000A>";
    if (e > b + kNewline.size()) {
      size_t nl = m.rfind(kNewline, e - kNewline.size() - 1);
      if (nl != std::string::npos && nl >= b) {
        m.erase(b, nl + kNewline.size() - b);
        e -= nl + kNewline.size() - b;
      }
    }
    if (e > b + 40) {
      size_t cut = e - 40;
      while (cut < e && (static_cast<unsigned char>(m[cut]) & 0xC0) == 0x80) ++cut;
      m.replace(b, cut - b, "...");
    }
  }
  std::string out;
  for (size_t i = 0; i < m.size();) {
    unsigned char c = static_cast<unsigned char>(m[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    bool ok = n > 0 && i + n <= m.size();
    for (size_t k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(m[i + k]) & 0xC0) == 0x80;
    if (ok) {
      out.append(m, i, n);
      i += n;
    } else {
      const char* d = "0123456789abcdef";
      out += "\\x";
      out += d[c >> 4];
      out += d[c & 15];
      ++i;
    }
  }
  return out;
}

// Builds Values from nlohmann's SAX events. The open arrays and objects are a
// stack (no recursion, like nlohmann's parser); each value takes the current
// line when its event arrives.
class Builder final : public nlohmann::json_sax<nlohmann::json> {
 public:
  Builder(const std::string& text, const LineCounter& lines, size_t max_depth)
      : text_(text), lines_(lines), max_depth_(max_depth) {}

  Value take() { return std::move(result_); }

  bool null() override { return add(Value()); }
  bool boolean(bool b) override { return add(Value(b)); }
  bool number_integer(number_integer_t n) override { return add(Value(static_cast<double>(n))); }
  bool number_unsigned(number_unsigned_t n) override { return add(Value(static_cast<double>(n))); }
  // nlohmann refuses numbers beyond the double range (1e999) itself; below it
  // (1e-999) strtod gives 0, refused here as before: a nonzero digit read as 0.
  bool number_float(number_float_t d, const string_t& text) override {
    if (!std::isfinite(d)) fail("number overflow parsing '" + text + "'");
    if (d == 0 &&
        text.substr(0, text.find_first_of("eE")).find_first_of("123456789") != std::string::npos)
      fail("number underflow parsing '" + text + "'");
    return add(Value(d));
  }
  bool string(string_t& s) override { return add(Value(std::move(s))); }
  bool binary(binary_t&) override { fail("binary values are not JSON"); }

  bool start_object(std::size_t) override { return open(Value::object()); }
  bool key(string_t& k) override {
    Frame& f = open_.back();
    if (f.value.get(k)) fail("duplicate key \"" + k + "\"");
    f.key = std::move(k);
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(Value::array()); }
  bool end_array() override { return close(); }

  // position is the count of characters nlohmann's lexer has read, the
  // offending one included (or the end of the text).
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    size_t end = std::min(position > 0 ? position - 1 : 0, text_.size());
    int line = 1;
    for (size_t i = 0; i < end; ++i) line += text_[i] == '\n';
    throw ParseError(line, short_message(ex.what()));
  }

 private:
  struct Frame {
    Value value;
    std::string key;  // the member being read, in an object
  };

  [[noreturn]] void fail(const std::string& m) const { throw ParseError(lines_.line, m); }

  bool open(Value v) {
    if (open_.size() >= max_depth_)
      fail("JSON nested deeper than " + std::to_string(max_depth_) + " levels");
    v.set_line(lines_.line);
    open_.push_back({std::move(v), {}});
    return true;
  }

  bool close() {
    Value v = std::move(open_.back().value);
    open_.pop_back();
    return place(std::move(v));
  }

  bool add(Value v) {
    v.set_line(lines_.line);
    return place(std::move(v));
  }

  bool place(Value v) {
    if (open_.empty()) {
      result_ = std::move(v);
    } else if (Frame& f = open_.back(); f.value.is_array()) {
      f.value.push(std::move(v));
    } else {
      f.value.set(f.key, std::move(v));
    }
    return true;
  }

  const std::string& text_;
  const LineCounter& lines_;
  size_t max_depth_;
  std::vector<Frame> open_;
  Value result_;
};

// ---------------------------------------------------------------------------
// Writing. nlohmann's dump() puts every array element on its own line; this
// writer keeps scalar arrays on one line and numbers in format_number's form,
// byte for byte as the files under assets/ were written.

void escape(const std::string& raw, std::string& out) {
  // Bytes that are not UTF-8 (a file name's, say) become U+FFFD: the output is always valid JSON.
  std::string fixed;
  const std::string* text = &raw;
  if (size_t bad = utf8_error_offset(raw); bad != std::string::npos) {
    size_t at = 0;
    while (bad != std::string::npos) {
      fixed.append(raw, at, bad - at);
      fixed += "\xef\xbf\xbd";
      at = bad + 1;
      bad = utf8_error_offset(raw, at);
    }
    fixed.append(raw, at, std::string::npos);
    text = &fixed;
  }
  const std::string& s = *text;
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

// Where a value sits in the document, for the non-finite guard's message.
struct PathStep {
  const PathStep* parent;
  const std::string* key;  // a member, or
  size_t index;            // an array element when key is null
};

std::string path_text(const PathStep* p) {
  std::vector<const PathStep*> steps;
  for (; p; p = p->parent) steps.push_back(p);
  std::string out;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    if ((*it)->key) {
      if (!out.empty()) out += '.';
      out += *(*it)->key;
    } else {
      out += "[" + std::to_string((*it)->index) + "]";
    }
  }
  return out.empty() ? "the top-level value" : "\"" + out + "\"";
}

bool is_scalar_array(const Value& v) {
  for (const auto& x : v.items())
    if (x.is_array() || x.is_object()) return false;
  return true;
}

void write(const Value& v, std::string& out, int indent, const PathStep* path) {
  switch (v.type()) {
    case Value::Type::Null: out += "null"; return;
    case Value::Type::Bool: out += v.as_bool() ? "true" : "false"; return;
    case Value::Type::Number:
      if (!std::isfinite(v.as_number()))
        throw std::invalid_argument("write_json: " + path_text(path) + " holds " +
                                    format_number(v.as_number()) + ", which JSON cannot represent");
      out += format_number(v.as_number());
      return;
    case Value::Type::String: escape(v.as_string(), out); return;
    case Value::Type::Array: {
      if (v.items().empty()) {
        out += "[]";
        return;
      }
      if (is_scalar_array(v)) {  // short scalar arrays on one line: [1, 2, 3]
        out += '[';
        for (size_t k = 0; k < v.items().size(); ++k) {
          if (k) out += ", ";
          PathStep step{path, nullptr, k};
          write(v.items()[k], out, indent, &step);
        }
        out += ']';
        return;
      }
      out += "[\n";
      for (size_t k = 0; k < v.items().size(); ++k) {
        out.append(indent + 2, ' ');
        PathStep step{path, nullptr, k};
        write(v.items()[k], out, indent + 2, &step);
        out += k + 1 < v.items().size() ? ",\n" : "\n";
      }
      out.append(indent, ' ');
      out += ']';
      return;
    }
    case Value::Type::Object: {
      if (v.members().empty()) {
        out += "{}";
        return;
      }
      out += "{\n";
      for (size_t k = 0; k < v.members().size(); ++k) {
        out.append(indent + 2, ' ');
        escape(v.members()[k].first, out);
        out += ": ";
        PathStep step{path, &v.members()[k].first, 0};
        write(v.members()[k].second, out, indent + 2, &step);
        out += k + 1 < v.members().size() ? ",\n" : "\n";
      }
      out.append(indent, ' ');
      out += '}';
      return;
    }
  }
}

}  // namespace

std::string format_number(double d) {
  if (d == 0) return "0";
  // Whole numbers below 2^53 are written as integers ("100000", not the shorter "1e+05"): counts
  // read as integers in every JSON reader, Python's included.
  if (std::abs(d) < 9007199254740992.0 && d == std::trunc(d)) return std::to_string(static_cast<long long>(d));
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, p);
}

Value parse_json(const std::string& text, size_t max_depth) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ParseError(1, "empty file: expected a JSON document");
  LineCounter lines;
  Builder builder(text, lines, max_depth);
  // Errors arrive in Builder::parse_error, which throws; strict: nothing may
  // follow the document but whitespace. A UTF-8 BOM at the start is skipped.
  if (!nlohmann::json::sax_parse(CountingIterator(text.data(), &lines),
                                 CountingIterator(text.data() + text.size(), &lines), &builder))
    throw ParseError(lines.line, "malformed JSON");  // not reached: Builder throws instead
  return builder.take();
}

std::string write_json(const Value& v) {
  std::string out;
  write(v, out, 0, nullptr);
  out += '\n';
  return out;
}

}  // namespace hdcg::json
