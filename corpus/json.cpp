#include "corpus/json.h"

#include <charconv>
#include <cmath>
#include <cstring>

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

struct Parser {
  const std::string& s;
  size_t max_depth;
  size_t i = 0;
  int line = 1;
  size_t depth = 0;

  [[noreturn]] void fail(const std::string& m) { throw ParseError(line, m); }

  void ws() {
    while (i < s.size()) {
      char c = s[i];
      if (c == '\n') ++line, ++i;
      else if (c == ' ' || c == '\t' || c == '\r') ++i;
      else break;
    }
  }

  Value value() {
    ws();
    if (i >= s.size()) fail("unexpected end of JSON");
    char c = s[i];
    int start_line = line;
    Value v;
    if (c == '{') v = object();
    else if (c == '[') v = array();
    else if (c == '"') v = Value(string());
    else if (c == 't' || c == 'f' || c == 'n') v = literal();
    else if (c == '-' || (c >= '0' && c <= '9')) v = number();
    else fail(std::string("unexpected character '") + (std::isprint(static_cast<unsigned char>(c)) ? std::string(1, c) : "\\x" + hex(c)) + "'");
    v.set_line(start_line);
    return v;
  }

  static std::string hex(char c) {
    const char* d = "0123456789abcdef";
    unsigned char u = static_cast<unsigned char>(c);
    return {d[u >> 4], d[u & 15]};
  }

  void enter() {
    if (++depth > max_depth) fail("JSON nested deeper than " + std::to_string(max_depth) + " levels");
  }

  Value object() {
    enter();
    ++i;
    Value v = Value::object();
    ws();
    if (i < s.size() && s[i] == '}') {
      ++i;
      --depth;
      return v;
    }
    for (;;) {
      ws();
      if (i >= s.size() || s[i] != '"') fail("expected a string key in object");
      std::string k = string();
      if (v.get(k)) fail("duplicate key \"" + k + "\"");
      ws();
      if (i >= s.size() || s[i] != ':') fail("expected ':' after key \"" + k + "\"");
      ++i;
      Value m = value();
      v.set(k, std::move(m));
      ws();
      if (i < s.size() && s[i] == ',') {
        ++i;
        continue;
      }
      if (i < s.size() && s[i] == '}') {
        ++i;
        break;
      }
      fail(i >= s.size() ? "unexpected end of JSON inside an object" : "expected ',' or '}' in object");
    }
    --depth;
    return v;
  }

  Value array() {
    enter();
    ++i;
    Value v = Value::array();
    ws();
    if (i < s.size() && s[i] == ']') {
      ++i;
      --depth;
      return v;
    }
    for (;;) {
      v.push(value());
      ws();
      if (i < s.size() && s[i] == ',') {
        ++i;
        continue;
      }
      if (i < s.size() && s[i] == ']') {
        ++i;
        break;
      }
      fail(i >= s.size() ? "unexpected end of JSON inside an array" : "expected ',' or ']' in array");
    }
    --depth;
    return v;
  }

  static void utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) out += static_cast<char>(cp);
    else if (cp < 0x800) out += static_cast<char>(0xC0 | (cp >> 6)), out += static_cast<char>(0x80 | (cp & 0x3F));
    else if (cp < 0x10000)
      out += static_cast<char>(0xE0 | (cp >> 12)), out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)),
          out += static_cast<char>(0x80 | (cp & 0x3F));
    else
      out += static_cast<char>(0xF0 | (cp >> 18)), out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F)),
          out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)), out += static_cast<char>(0x80 | (cp & 0x3F));
  }

  unsigned hex4() {
    if (i + 4 > s.size()) fail("truncated \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      char c = s[i++];
      v <<= 4;
      if (c >= '0' && c <= '9') v |= c - '0';
      else if (c >= 'a' && c <= 'f') v |= c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') v |= c - 'A' + 10;
      else fail("bad \\u escape");
    }
    return v;
  }

  std::string string() {
    ++i;
    std::string out;
    for (;;) {
      if (i >= s.size()) fail("unterminated string");
      char c = s[i++];
      if (c == '"') break;
      if (c == '\n') fail("newline inside a string");
      if (static_cast<unsigned char>(c) < 0x20) fail("control character inside a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i >= s.size()) fail("unterminated string");
      char e = s[i++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00) {
            if (i + 2 > s.size() || s[i] != '\\' || s[i + 1] != 'u') fail("unpaired surrogate in \\u escape");
            i += 2;
            unsigned lo = hex4();
            if (lo < 0xDC00 || lo >= 0xE000) fail("unpaired surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          utf8(out, cp);
          break;
        }
        default: fail(std::string("bad escape '\\") + e + "'");
      }
    }
    return out;
  }

  Value literal() {
    auto match = [&](const char* w) {
      size_t n = std::strlen(w);
      if (s.compare(i, n, w) == 0) {
        i += n;
        return true;
      }
      return false;
    };
    if (match("true")) return Value(true);
    if (match("false")) return Value(false);
    if (match("null")) return Value();
    fail("unknown literal");
  }

  Value number() {
    size_t b = i;
    if (s[i] == '-') ++i;
    while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' || s[i] == 'e' ||
                            s[i] == 'E' || s[i] == '+' || s[i] == '-'))
      ++i;
    double d = 0;
    auto [p, ec] = std::from_chars(s.data() + b, s.data() + i, d);
    if (ec != std::errc() || p != s.data() + i) fail("malformed number '" + s.substr(b, i - b) + "'");
    if (!std::isfinite(d)) fail("number out of range '" + s.substr(b, i - b) + "'");
    return Value(d);
  }
};

void escape(const std::string& s, std::string& out) {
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
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

bool is_scalar_array(const Value& v) {
  for (const auto& x : v.items())
    if (x.is_array() || x.is_object()) return false;
  return true;
}

void write(const Value& v, std::string& out, int indent) {
  switch (v.type()) {
    case Value::Type::Null: out += "null"; return;
    case Value::Type::Bool: out += v.as_bool() ? "true" : "false"; return;
    case Value::Type::Number: out += format_number(v.as_number()); return;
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
          write(v.items()[k], out, indent);
        }
        out += ']';
        return;
      }
      out += "[\n";
      for (size_t k = 0; k < v.items().size(); ++k) {
        out.append(indent + 2, ' ');
        write(v.items()[k], out, indent + 2);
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
        write(v.members()[k].second, out, indent + 2);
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
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, p);
}

Value parse_json(const std::string& text, size_t max_depth) {
  Parser p{text, max_depth};
  p.ws();
  if (p.i >= text.size()) throw ParseError(1, "empty file: expected a JSON document");
  Value v = p.value();
  p.ws();
  if (p.i != text.size()) p.fail("text after the JSON document");
  return v;
}

std::string write_json(const Value& v) {
  std::string out;
  write(v, out, 0);
  out += '\n';
  return out;
}

}  // namespace hdcg::json
