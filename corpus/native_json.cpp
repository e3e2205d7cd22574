// The project's own versioned JSON: examples, worlds and schemas.
#include <filesystem>

#include "corpus/formats.h"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "corpus/json.h"
#include "corpus/native_json_detail.h"

namespace hdcg {

namespace fs = std::filesystem;
using json::Value;

namespace {

constexpr int kVersion = 1;

struct Reader {
  const std::string& path;
  [[noreturn]] void fail(const Value& v, const std::string& m) const { throw InputError(path, v.line(), m); }
  [[noreturn]] void fail(int line, const std::string& m) const { throw InputError(path, line, m); }

  const Value& need(const Value& obj, const char* key) const {
    const Value* v = obj.get(key);
    if (!v) fail(obj, std::string("missing key \"") + key + "\"");
    return *v;
  }
  std::string str(const Value& obj, const char* key) const {
    const Value& v = need(obj, key);
    if (!v.is_string()) fail(v, std::string("\"") + key + "\" must be a string, not " + v.type_name());
    return v.as_string();
  }
  std::string str_or(const Value& obj, const char* key, const std::string& dflt) const {
    return obj.get(key) ? str(obj, key) : dflt;
  }
  double num(const Value& v, const char* what) const {
    if (!v.is_number()) fail(v, std::string(what) + " must be a number, not " + v.type_name());
    return v.as_number();
  }
  const Value& arr(const Value& obj, const char* key) const {
    const Value& v = need(obj, key);
    if (!v.is_array()) fail(v, std::string("\"") + key + "\" must be an array, not " + v.type_name());
    return v;
  }
  std::vector<double> numbers(const Value& v, size_t n, const char* what) const {
    if (!v.is_array() || v.size() != n)
      fail(v, std::string(what) + " must be an array of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (const auto& x : v.items()) out.push_back(num(x, what));
    return out;
  }
  void header(const Value& root, const char* format) const {
    if (!root.is_object()) fail(root, std::string("expected a JSON object, found ") + root.type_name());
    std::string f = str(root, "format");
    if (f != format) fail(root, "\"format\" is \"" + f + "\", expected \"" + format + "\"");
    const Value& ver = need(root, "version");
    double v = num(ver, "\"version\"");
    if (v != kVersion)
      fail(ver, "unsupported " + std::string(format) + " version " + json::format_number(v) + " (this build reads version " +
                    std::to_string(kVersion) + ")");
  }
};

// A label, tag or key: a short token of letters, digits and _ - . $ (what every format can name).
bool is_token(const std::string& t, bool dollar) {
  if (t.empty() || t.size() > 64) return false;
  for (unsigned char c : t)
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == '.' || (dollar && c == '$'))) return false;
  return true;
}
// Text: no control characters but tab, newline and return (JSON can escape them; XML 1.0 cannot carry them).
void check_text(const Reader& r, const Value& at, const std::string& what, const std::string& t) {
  for (unsigned char c : t)
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "%04X", c);
      r.fail(at, what + " holds a control character (U+" + buf + ")");
    }
}

Entity entity_from(const Reader& r, const Value& v) {
  if (!v.is_object()) r.fail(v, std::string("an entity must be an object, not ") + v.type_name());
  Entity e;
  e.line = v.line();
  e.id = r.str(v, "id");
  std::string cls = r.str(v, "class");
  auto ec = entity_class_from(cls);
  if (!ec) r.fail(r.need(v, "class"), "unknown entity class \"" + cls + "\" (expected region or object)");
  e.cls = *ec;
  e.type = r.str(v, "type");
  e.color = r.str_or(v, "color", "na");
  if (const Value* rect = v.get("rect")) {
    auto n = r.numbers(*rect, 4, "\"rect\"");
    e.shape = Shape::Rect;
    std::copy(n.begin(), n.end(), e.rect);
  } else if (const Value* c2 = v.get("centre")) {
    auto c = r.numbers(*c2, 2, "\"centre\"");
    auto x = r.numbers(r.need(v, "extent"), 2, "\"extent\"");
    e.shape = Shape::Rect;
    e.rect[0] = c[0] - x[0] / 2, e.rect[1] = c[1] - x[1] / 2, e.rect[2] = c[0] + x[0] / 2, e.rect[3] = c[1] + x[1] / 2;
  } else if (const Value* poly = v.get("polygon")) {
    if (!poly->is_array()) r.fail(*poly, "\"polygon\" must be an array of [x, y] points");
    e.shape = Shape::Polygon;
    for (const auto& p : poly->items()) {
      auto xy = r.numbers(p, 2, "a polygon point");
      e.polygon.push_back({xy[0], xy[1]});
    }
  }
  if (const Value* p = v.get("position")) {
    auto xyz = r.numbers(*p, 3, "\"position\"");
    e.position = {xyz[0], xyz[1], xyz[2]};
  }
  if (const Value* q = v.get("orientation")) {
    auto o = r.numbers(*q, 4, "\"orientation\"");
    e.orientation = {o[0], o[1], o[2], o[3]};
  }
  if (const Value* x = v.get("extra")) {
    if (!x->is_object()) r.fail(*x, "\"extra\" must be an object of strings");
    for (const auto& [k, val] : x->members()) {
      if (!val.is_string()) r.fail(val, "\"extra\" values must be strings");
      if (!is_token(k, false) || std::isdigit(static_cast<unsigned char>(k[0])) || k[0] == '-' || k[0] == '.')
        r.fail(val, "\"extra\" key '" + k + "' is not a name (a letter or _ first, then letters, digits and _ - .)");
      check_text(r, val, "\"extra\" value of " + k, val.as_string());
      e.extra[k] = val.as_string();
    }
  }
  for (const auto& [k, val] : v.members()) {
    static const char* known[] = {"id", "class", "type", "color", "rect", "centre", "extent",
                                  "polygon", "position", "orientation", "extra"};
    if (std::find(std::begin(known), std::end(known), k) == std::end(known))
      r.fail(val, "unknown entity key \"" + k + "\"");
  }
  return e;
}

Value numbers_value(std::initializer_list<double> xs) {
  Value a = Value::array();
  for (double x : xs) a.push(Value(x));
  return a;
}

Value entity_to(const Entity& e) {
  Value v = Value::object();
  v.set("id", e.id);
  v.set("class", to_string(e.cls));
  v.set("type", e.type);
  if (e.color != "na") v.set("color", e.color);
  if (e.shape == Shape::Rect) v.set("rect", numbers_value({e.rect[0], e.rect[1], e.rect[2], e.rect[3]}));
  if (e.shape == Shape::Polygon) {
    Value p = Value::array();
    for (const auto& q : e.polygon) p.push(numbers_value({q.x, q.y}));
    v.set("polygon", p);
  }
  if (e.cls == EntityClass::Object || !(e.position == Vec3{}))
    v.set("position", numbers_value({e.position.x, e.position.y, e.position.z}));
  if (!(e.orientation == Quat{}))
    v.set("orientation", numbers_value({e.orientation.x, e.orientation.y, e.orientation.z, e.orientation.w}));
  if (!e.extra.empty()) {
    Value x = Value::object();
    for (const auto& [k, s] : e.extra) x.set(k, s);
    v.set("extra", x);
  }
  return v;
}

World world_from(const Reader& r, const Value& root, bool with_header) {
  if (with_header) r.header(root, "hdcg-world");
  else if (!root.is_object()) r.fail(root, "\"world\" must be an object or a file name");
  World w;
  w.line = root.line();
  w.name = r.str_or(root, "name", "");
  if (const Value* t = root.get("time")) w.time = r.num(*t, "\"time\"");
  for (const auto& e : r.arr(root, "entities").items()) w.entities.push_back(entity_from(r, e));
  for (const auto& [k, val] : root.members()) {
    static const char* known[] = {"format", "version", "name", "time", "entities"};
    if (std::find(std::begin(known), std::end(known), k) == std::end(known)) r.fail(val, "unknown world key \"" + k + "\"");
  }
  return w;
}

Value world_to(const World& w, bool with_header) {
  Value v = Value::object();
  if (with_header) {
    v.set("format", "hdcg-world");
    v.set("version", kVersion);
  }
  if (!w.name.empty()) v.set("name", w.name);
  if (w.time != 0) v.set("time", w.time);
  Value ents = Value::array();
  for (const auto& e : w.entities) ents.push(entity_to(e));
  v.set("entities", ents);
  return v;
}

Phrase phrase_from(const Reader& r, const Value& v, int depth) {
  if (depth >= kMaxTreeDepth) r.fail(v, "parse tree nested deeper than " + std::to_string(kMaxTreeDepth) + " phrases");
  if (!v.is_object()) r.fail(v, std::string("a phrase must be an object, not ") + v.type_name());
  Phrase p;
  p.line = v.line();
  p.label = r.str(v, "label");
  if (!p.label.empty() && !is_token(p.label, false))
    r.fail(v, "phrase label '" + p.label + "' is not a label (letters, digits and _ - . only, e.g. \"NP\")");
  if (const Value* g = v.get("groundings")) {
    if (!g->is_array()) r.fail(*g, "\"groundings\" must be an array of constituent strings");
    for (const auto& x : g->items()) {
      if (!x.is_string()) r.fail(x, "a grounding must be a string like \"region(r1)\"");
      try {
        Constituent c = parse_constituent(x.as_string());
        c.line = x.line();
        p.groundings.push_back(std::move(c));
      } catch (const std::invalid_argument& e) {
        r.fail(x, e.what());
      }
    }
  }
  if (const Value* rs = v.get("rules")) {
    if (!rs->is_array()) r.fail(*rs, "\"rules\" must be an array of \"category:value\" strings");
    for (const auto& x : rs->items()) {
      if (!x.is_string()) r.fail(x, "a rule must be a string like \"region_type:kitchen\"");
      try {
        p.rules.push_back(parse_rule(x.as_string()));
      } catch (const std::invalid_argument& e) {
        r.fail(x, e.what());
      }
    }
  }
  if (const Value* o = v.get("rules_override")) {
    if (!o->is_bool()) r.fail(*o, "\"rules_override\" must be true or false");
    p.rules_override = o->as_bool();
  }
  if (const Value* o = v.get("reviewed")) {
    if (!o->is_bool()) r.fail(*o, "\"reviewed\" must be true or false");
    p.reviewed = o->as_bool();
  }
  for (const auto& c : r.arr(v, "children").items()) {
    if (!c.is_object()) r.fail(c, "a child must be a word {\"word\", \"pos\"} or a phrase {\"label\", ...}");
    if (c.get("word")) {
      Word w{r.str(c, "word"), r.str(c, "pos"), c.line()};
      if (!is_token(w.pos, true))
        r.fail(c, "part of speech '" + w.pos + "' is not a tag (letters, digits and _ - . $ only, e.g. \"NN\")");
      check_text(r, c, "the word", w.text);
      p.words.push_back(w);
      p.layout.push_back(true);
    } else {
      p.children.push_back(phrase_from(r, c, depth + 1));
      p.layout.push_back(false);
    }
  }
  p.normalise_layout();
  for (const auto& [k, val] : v.members())
    if (k != "label" && k != "groundings" && k != "rules" && k != "children" && k != "rules_override" && k != "reviewed")
      r.fail(val, "unknown phrase key \"" + k + "\"");
  return p;
}

Value phrase_to(const Phrase& p) {
  Value v = Value::object();
  v.set("label", p.label);
  Value g = Value::array();
  for (const auto& c : p.groundings) g.push(c.str());
  v.set("groundings", g);
  Value rs = Value::array();
  for (const auto& r : p.rules) rs.push(r.str());
  v.set("rules", rs);
  if (p.rules_override) v.set("rules_override", true);
  if (!p.reviewed) v.set("reviewed", false);
  Value ch = Value::array();
  size_t wi = 0, ci = 0;
  for (bool is_word : p.effective_layout()) {
    if (is_word) {
      Value w = Value::object();
      w.set("word", p.words[wi].text);
      w.set("pos", p.words[wi].pos);
      ++wi;
      ch.push(w);
    } else {
      ch.push(phrase_to(p.children[ci++]));
    }
  }
  v.set("children", ch);
  return v;
}

}  // namespace

namespace detail {

Example example_from_json(const std::string& path, const std::string& text, const SchemaLibrary&) {
  Reader r{path};
  Value root;
  try {
    root = json::parse_json(text);
  } catch (const json::ParseError& e) {
    throw InputError(path, e.line, e.what());
  }
  r.header(root, "hdcg-example");
  Example ex;
  ex.id = file_stem(path);
  ex.source_path = path;
  ex.source_format = "json";
  ex.schema = r.str(root, "schema");
  ex.instruction = r.str_or(root, "instruction", "");
  if (const Value* iv = root.get("instruction")) check_text(r, *iv, "the instruction", ex.instruction);
  const Value& w = r.need(root, "world");
  if (w.is_string()) {
    ex.world_ref = w.as_string();
    // A reference names a regular file inside the example's folder: relative, no "..", no link out of it.
    fs::path ref(ex.world_ref);
    for (unsigned char c : ex.world_ref)
      if (c < 0x20 || c == 0x7f)  // a NUL would cut the path the system opens short
        r.fail(w, "world reference holds a control character (U+00" + std::string(1, "0123456789ABCDEF"[c >> 4]) +
                      "0123456789ABCDEF"[c & 15] + "): a file name cannot");
    if (ex.world_ref.empty() || ref.is_absolute() || ref.has_root_name() || ref.has_root_directory())
      r.fail(w, "world reference '" + ex.world_ref + "' must be a path relative to the example's folder (e.g. \"worlds/w.json\")");
    for (const auto& part : ref.lexically_normal())
      if (part == "..") r.fail(w, "world reference '" + ex.world_ref + "' leads out of the example's folder (\"..\" is not allowed)");
    fs::path wp = fs::path(path).parent_path() / ex.world_ref;
    {
      std::error_code e1, e2;
      fs::path base = fs::weakly_canonical(fs::absolute(fs::path(path).parent_path()), e1);
      fs::path target = fs::weakly_canonical(fs::absolute(wp), e2);
      if (!e1 && !e2) {
        auto rel = target.lexically_relative(base);
        if (rel.empty() || *rel.begin() == "..")
          r.fail(w, "world reference '" + ex.world_ref + "' is a link that leads out of the example's folder");
      }
    }
    std::string wtext;
    try {
      wtext = read_file(wp.string());
    } catch (const IoError& e) {
      r.fail(w, "cannot read world file '" + wp.string() + "': " + e.what());
    }
    Value wroot;
    try {
      wroot = json::parse_json(wtext);
    } catch (const json::ParseError& e) {
      throw InputError(wp.string(), e.line, e.what());
    }
    const Value* f = wroot.is_object() ? wroot.get("format") : nullptr;
    if (!f || !f->is_string() || f->as_string() != "hdcg-world")
      r.fail(w, "'" + ex.world_ref + "' is not a world file (its \"format\" is not \"hdcg-world\")");
    ex.world = world_from(Reader{wp.string()}, wroot, true);
  } else {
    ex.world = world_from(r, w, false);
  }
  ex.tree = phrase_from(r, r.need(root, "tree"), 0);
  for (const auto& [k, val] : root.members()) {
    static const char* known[] = {"format", "version", "schema", "instruction", "world", "tree"};
    if (std::find(std::begin(known), std::end(known), k) == std::end(known))
      r.fail(val, "unknown example key \"" + k + "\"");
  }
  return ex;
}

std::string example_to_json(const Example& ex, const SchemaLibrary&) {
  Value v = Value::object();
  v.set("format", "hdcg-example");
  v.set("version", kVersion);
  v.set("schema", ex.schema);
  v.set("instruction", ex.instruction);
  if (!ex.world_ref.empty()) v.set("world", ex.world_ref);
  else v.set("world", world_to(ex.world, false));
  v.set("tree", phrase_to(ex.tree));
  return json::write_json(v);
}

}  // namespace detail

World world_from_json_text(const std::string& path, const std::string& text) {
  Value root;
  try {
    root = json::parse_json(text);
  } catch (const json::ParseError& e) {
    throw InputError(path, e.line, e.what());
  }
  World w = world_from(Reader{path}, root, true);
  if (w.name.empty()) w.name = file_stem(path);
  return w;
}

std::string world_to_json_text(const World& w) { return json::write_json(world_to(w, true)); }

// Names and values appear inside constituents ("kind(a,b+c)") and rules ("category:value").
constexpr const char* kNameRule =
    "cannot be written in a constituent or a rule: use 1-64 letters, digits, '_', '-' or '.'";

Schema schema_from_json_text(const std::string& path, const std::string& text) {
  Reader r{path};
  Value root;
  try {
    root = json::parse_json(text);
  } catch (const json::ParseError& e) {
    throw InputError(path, e.line, e.what());
  }
  r.header(root, "hdcg-schema");
  Schema s;
  s.name = r.str(root, "name");
  s.description = r.str_or(root, "description", "");
  for (const auto& d : r.arr(root, "domains").items()) {
    Domain dom;
    dom.name = r.str(d, "name");
    if (!is_token(dom.name, false)) r.fail(d, "domain name '" + dom.name + "' " + kNameRule);
    for (const auto& x : r.arr(d, "values").items()) {
      if (!x.is_string()) r.fail(x, "domain values must be strings");
      const std::string& v = x.as_string();
      if (!is_token(v, false)) r.fail(x, "value '" + v + "' of domain '" + dom.name + "' " + kNameRule);
      if (std::find(dom.values.begin(), dom.values.end(), v) != dom.values.end())
        r.fail(x, "value '" + v + "' is listed twice in domain '" + dom.name + "'");
      dom.values.push_back(v);
    }
    if (d.get("from_world")) {
      std::string fw = r.str(d, "from_world");  // "object.type", "region.type", "object.color"
      auto dot = fw.find('.');
      auto cls = entity_class_from(fw.substr(0, dot));
      std::string attr = dot == std::string::npos ? "" : fw.substr(dot + 1);
      if (!cls || (attr != "type" && attr != "color"))
        r.fail(*d.get("from_world"), "\"from_world\" must be CLASS.type or CLASS.color, e.g. \"object.type\"");
      dom.world_class = *cls;
      dom.world_attribute = attr;
    }
    if (const Value* wn = d.get("wordnet")) {
      if (!wn->is_bool()) r.fail(*wn, "\"wordnet\" must be true or false");
      dom.wordnet = wn->as_bool();
    }
    if (const Value* op = d.get("open")) {
      std::string o = op->is_string() ? op->as_string() : "";
      if (o == "integer") dom.open = Domain::Open::Integer;
      else if (o == "token") dom.open = Domain::Open::Token;
      else if (o != "closed") r.fail(*op, "\"open\" must be \"integer\" (whole numbers), \"token\" (any word) or \"closed\"");
      for (const auto& v : dom.values)
        if (std::string why = open_value_problem(dom, v); dom.open != Domain::Open::Closed && !why.empty()) r.fail(*op, "listed value: " + why);
    }
    if (const Value* ws = d.get("words")) {
      if (!ws->is_object()) r.fail(*ws, "\"words\" must be an object: value -> [words that name it]");
      for (const auto& [value, list] : ws->members()) {
        if (!list.is_array()) r.fail(list, "\"words\" of '" + value + "' must be an array of words");
        for (const auto& x : list.items()) {
          if (!x.is_string() || x.as_string().empty()) r.fail(x, "\"words\" of '" + value + "' must be non-empty strings");
          std::string word = x.as_string();
          for (char c : word)
            if (std::isupper(static_cast<unsigned char>(c)) || std::isspace(static_cast<unsigned char>(c)))
              r.fail(x, "word '" + word + "' must be one lower-case word");
          dom.words[value].push_back(word);
        }
      }
    }
    s.domains.push_back(dom);
  }
  if (root.get("frame")) {
    const std::string frame = r.str(root, "frame");
    if (frame != "robot" && frame != "world")
      r.fail(*root.get("frame"), "\"frame\" must be \"robot\" (relations as the robot faces) or \"world\" (as if it faced +x)");
    s.world_frame = frame == "world";
  }
  for (const auto& kv : r.arr(root, "kinds").items()) {
    Kind k;
    k.name = r.str(kv, "name");
    if (!is_token(k.name, false)) r.fail(kv, "kind name '" + k.name + "' " + kNameRule);
    k.help = r.str_or(kv, "help", "");
    if (const Value* de = kv.get("distinct_entities")) {
      if (!de->is_bool()) r.fail(*de, "\"distinct_entities\" must be true or false");
      k.distinct_entities = de->as_bool();
    }
    for (const auto& a : r.arr(kv, "args").items()) {
      ArgSpec spec;
      spec.name = r.str(a, "name");
      if (!is_token(spec.name, false)) r.fail(a, "argument name '" + spec.name + "' " + kNameRule);
      if (a.get("entity")) {
        auto cls = entity_class_from(r.str(a, "entity"));
        if (!cls) r.fail(a, "argument \"entity\" must be region or object");
        spec.type = ArgSpec::Type::Entity;
        spec.entity_class = *cls;
      } else if (a.get("entity_set")) {
        auto cls = entity_class_from(r.str(a, "entity_set"));
        if (!cls) r.fail(a, "argument \"entity_set\" must be region or object");
        spec.type = ArgSpec::Type::EntitySet;
        spec.entity_class = *cls;
        if (const Value* m = a.get("min")) {
          if (!m->is_number() || m->as_number() != std::floor(m->as_number()) || m->as_number() < 1 || m->as_number() > 64)
            r.fail(*m, "\"min\" must be a whole number from 1 to 64");
          spec.min_members = static_cast<int>(m->as_number());
        }
        spec.same = r.str_or(a, "same", "");
        if (!spec.same.empty() && spec.same != "type") r.fail(a, "\"same\" must be \"type\" (the members share a type) or absent");
      } else {
        spec.type = ArgSpec::Type::Enum;
        spec.domain = r.str(a, "domain");
      }
      k.args.push_back(spec);
    }
    for (const auto& t : r.arr(kv, "requires").items()) {
      RuleTemplate rt;
      rt.category = r.str(t, "category");
      if (!is_token(rt.category, false)) r.fail(t, "rule category '" + rt.category + "' " + kNameRule);
      std::string arg = r.str(t, "arg");
      rt.arg = -1;
      for (size_t i = 0; i < k.args.size(); ++i)
        if (k.args[i].name == arg) rt.arg = static_cast<int>(i);
      if (rt.arg < 0) r.fail(t, "kind '" + k.name + "' has no argument '" + arg + "'");
      rt.attribute = r.str_or(t, "attribute", "");
      k.required.push_back(rt);
    }
    s.kinds.push_back(k);
  }
  auto probs = s.problems();
  if (!probs.empty()) r.fail(root, probs.front());
  return s;
}

std::string schema_to_json_text(const Schema& s) {
  Value v = Value::object();
  v.set("format", "hdcg-schema");
  v.set("version", kVersion);
  v.set("name", s.name);
  v.set("description", s.description);
  Value ds = Value::array();
  for (const auto& d : s.domains) {
    Value dv = Value::object();
    dv.set("name", d.name);
    Value vals = Value::array();
    for (const auto& x : d.values) vals.push(x);
    dv.set("values", vals);
    if (!d.world_attribute.empty()) dv.set("from_world", std::string(to_string(d.world_class)) + "." + d.world_attribute);
    if (!d.words.empty()) {
      Value wv = Value::object();
      for (const auto& [value, list] : d.words) {
        Value lv = Value::array();
        for (const auto& w : list) lv.push(w);
        wv.set(value, lv);
      }
      dv.set("words", wv);
    }
    if (d.wordnet) dv.set("wordnet", true);
    if (d.open != Domain::Open::Closed) dv.set("open", std::string(to_string(d.open)));
    ds.push(dv);
  }
  v.set("domains", ds);
  if (s.world_frame) v.set("frame", "world");
  Value ks = Value::array();
  for (const auto& k : s.kinds) {
    Value kv = Value::object();
    kv.set("name", k.name);
    kv.set("help", k.help);
    if (k.distinct_entities) kv.set("distinct_entities", true);
    Value args = Value::array();
    for (const auto& a : k.args) {
      Value av = Value::object();
      av.set("name", a.name);
      if (a.type == ArgSpec::Type::Entity) {
        av.set("entity", to_string(a.entity_class));
      } else if (a.type == ArgSpec::Type::EntitySet) {
        av.set("entity_set", to_string(a.entity_class));
        av.set("min", static_cast<double>(a.min_members));
        if (!a.same.empty()) av.set("same", a.same);
      } else {
        av.set("domain", a.domain);
      }
      args.push(av);
    }
    kv.set("args", args);
    Value req = Value::array();
    for (const auto& t : k.required) {
      Value tv = Value::object();
      tv.set("category", t.category);
      tv.set("arg", k.args[t.arg].name);
      if (!t.attribute.empty()) tv.set("attribute", t.attribute);
      req.push(tv);
    }
    kv.set("requires", req);
    ks.push(kv);
  }
  v.set("kinds", ks);
  return json::write_json(v);
}

}  // namespace hdcg
