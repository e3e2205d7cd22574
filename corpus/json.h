// json.h — a small JSON document type that remembers source lines.
//
// Reading is nlohmann-json's SAX parser (iterative: no recursion however deep
// the text nests); corpus/json.cpp builds Values from its events. Validation
// messages must name the line of the offending value, and nlohmann's events
// carry no positions, so the text reaches nlohmann through an iterator that
// counts newlines as the lexer reads characters; each value takes the line of
// the character read last when its event arrives (its last character: no
// token spans lines). A '\n' counts only once the character after it is read,
// so the one character of lookahead the lexer reads after a number, when that
// is the line's '\n', leaves the number on its own line. Syntax errors take
// the line of the character nlohmann stopped at (its error position).
//
// Writing is our own, not nlohmann's dump(), which puts every array element
// on its own line: deterministic (2-space indent, keys in the order they were
// set, scalar arrays on one line, shortest round-trip numbers), so JSON ->
// JSON is byte-stable.
//
// Contract
// - parse_json throws ParseError{line, message} on malformed text (nlohmann's
//   message without its "[json.exception...] parse error at line L, column C: "
//   prefix), on invalid UTF-8, on numbers out of double range (1e999, 1e-999), on
//   nesting deeper than max_depth and on duplicate keys. A UTF-8 BOM at the
//   start is skipped. Numbers are never NaN or infinite. Callers limit the
//   size of the documents they read.
// - Objects keep insertion order.
// - write_json writes bytes of a string that are not UTF-8 as U+FFFD (its output is always JSON).
// - write_json throws std::invalid_argument naming the key path when a number
//   is NaN or infinite (callers validate first; this is a last guard).
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hdcg::json {

struct ParseError : std::runtime_error {
  int line;
  ParseError(int l, const std::string& m) : std::runtime_error(m), line(l) {}
};

class Value {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };

  Value() = default;
  Value(bool b) : type_(Type::Bool), bool_(b) {}
  Value(double d) : type_(Type::Number), num_(d) {}
  Value(int i) : type_(Type::Number), num_(i) {}
  Value(const char* s) : type_(Type::String), str_(s) {}
  Value(std::string s) : type_(Type::String), str_(std::move(s)) {}
  static Value array() { Value v; v.type_ = Type::Array; return v; }
  static Value object() { Value v; v.type_ = Type::Object; return v; }

  Type type() const { return type_; }
  int line() const { return line_; }
  void set_line(int l) { line_ = l; }
  const char* type_name() const;

  bool is_null() const { return type_ == Type::Null; }
  bool is_string() const { return type_ == Type::String; }
  bool is_number() const { return type_ == Type::Number; }
  bool is_array() const { return type_ == Type::Array; }
  bool is_object() const { return type_ == Type::Object; }
  bool is_bool() const { return type_ == Type::Bool; }

  bool as_bool() const { return bool_; }
  double as_number() const { return num_; }
  const std::string& as_string() const { return str_; }

  // Arrays
  const std::vector<Value>& items() const { return items_; }
  std::vector<Value>& items() { return items_; }
  void push(Value v) { items_.push_back(std::move(v)); }
  size_t size() const { return type_ == Type::Object ? members_.size() : items_.size(); }

  // Objects
  const std::vector<std::pair<std::string, Value>>& members() const { return members_; }
  const Value* get(const std::string& key) const;       // nullptr when absent
  Value& set(const std::string& key, Value v);          // replaces or appends

 private:
  Type type_ = Type::Null;
  bool bool_ = false;
  double num_ = 0;
  std::string str_;
  std::vector<Value> items_;
  std::vector<std::pair<std::string, Value>> members_;
  int line_ = 0;
};

Value parse_json(const std::string& text, size_t max_depth = 512);  // 512: a 200-phrase tree is 2 levels a phrase
std::string write_json(const Value& v);  // pretty, deterministic, ends with '\n'; throws on NaN/inf
std::string format_number(double d);     // whole numbers below 2^53 as integers ("100000"), else shortest round-trip ("0.5", "1e+20")

}  // namespace hdcg::json
