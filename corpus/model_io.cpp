// Trained models as versioned JSON.
#include <algorithm>
#include <cmath>

#include "core/features.h"
#include "core/train_options.h"
#include "core/version.h"
#include "corpus/formats.h"
#include "corpus/json.h"

namespace hdcg {

using json::Value;

namespace {

Value strings(const std::vector<std::string>& v) {
  Value a = Value::array();
  for (const auto& s : v) a.push(s);
  return a;
}

Value factor_to(const FactorModel& f) {
  Value v = Value::object();
  v.set("language_features", strings(f.lang.strings()));
  v.set("grounding_features", strings(f.ground.strings()));
  Value w = Value::array();
  const size_t G = static_cast<size_t>(f.ground.size());
  for (size_t i = 0; i < f.w.size(); ++i)
    if (f.w[i] != 0) {
      Value t = Value::array();
      t.push(static_cast<double>(i / G));
      t.push(static_cast<double>(i % G));
      t.push(f.w[i]);
      w.push(t);
    }
  v.set("weights", w);
  return v;
}

[[noreturn]] void fail(const std::string& path, const Value& v, const std::string& m) { throw InputError(path, v.line(), m); }

const Value& need(const std::string& path, const Value& o, const char* k) {
  const Value* v = o.is_object() ? o.get(k) : nullptr;
  if (!v) fail(path, o, std::string("missing key \"") + k + "\"");
  return *v;
}

constexpr double kMaxModelWeight = 1e6;
// The weight table is dense (language x grounding features): checked before it is allocated.
// The bundled corpus's model holds 35,224; H2SL's corpora need well under a million.
constexpr double kMaxTableWeights = 16777216;  // 128 MB of doubles

FactorModel factor_from(const std::string& path, const Value& v) {
  FactorModel f;
  for (const char* key : {"language_features", "grounding_features"}) {
    const Value& a = need(path, v, key);
    if (!a.is_array()) fail(path, a, std::string("\"") + key + "\" must be an array of strings");
    for (const auto& s : a.items()) {
      if (!s.is_string()) fail(path, s, "feature names must be strings");
      (key[0] == 'l' ? f.lang : f.ground).intern(s.as_string());
    }
  }
  const double table = static_cast<double>(f.lang.size()) * static_cast<double>(f.ground.size());
  if (table > kMaxTableWeights)
    fail(path, need(path, v, "grounding_features"),
         std::to_string(f.lang.size()) + " language x " + std::to_string(f.ground.size()) + " grounding features make a table of " +
             std::to_string(static_cast<long long>(table)) + " weights, over the limit of " +
             std::to_string(static_cast<long long>(kMaxTableWeights)) +
             ": the file is damaged or was not written by hdcg train");
  f.resize_weights();
  const Value& w = need(path, v, "weights");
  if (!w.is_array()) fail(path, w, "\"weights\" must be an array of [language, grounding, weight]");
  for (const auto& t : w.items()) {
    if (!t.is_array() || t.size() != 3 || !t.items()[0].is_number() || !t.items()[1].is_number() || !t.items()[2].is_number())
      fail(path, t, "a weight must be [language feature, grounding feature, value]");
    double l = t.items()[0].as_number(), g = t.items()[1].as_number();
    if (l < 0 || g < 0 || l >= f.lang.size() || g >= f.ground.size() || l != std::floor(l) || g != std::floor(g))
      fail(path, t, "weight index out of range");
    double wv = t.items()[2].as_number();
    // Trained weights are small (L2-regularised); a non-finite or absurd one makes every score NaN or infinite.
    if (!std::isfinite(wv) || std::fabs(wv) > kMaxModelWeight)
      fail(path, t.items()[2], "weight " + json::format_number(wv) + " is not a trained weight (|w| must be at most " +
                                   json::format_number(kMaxModelWeight) + "): the file is damaged or was not written by hdcg train");
    f.w[static_cast<size_t>(l) * f.ground.size() + static_cast<size_t>(g)] = wv;
  }
  return f;
}

}  // namespace

std::string model_to_json_text(const Model& m) {
  Value v = Value::object();
  v.set("format", "hdcg-model");
  v.set("version", 1);
  Value by = Value::object();  // which build wrote it (read by people; the reader does not need it)
  by.set("program", "hdcg");
  by.set("version", hdcg::version());
  by.set("revision", hdcg::revision());
  v.set("written_by", by);
  v.set("schema", m.schema);
  v.set("schema_signature", m.schema_signature);
  Value t = Value::object();
  Value lt = Value::array(), gt = Value::array();
  for (const auto& x : language_templates()) lt.push(x.name);
  for (const auto& x : grounding_templates()) gt.push(x.name);
  t.set("language", lt);
  t.set("grounding", gt);
  v.set("feature_templates", t);
  Value o = Value::object();
  for (const auto& spec : train_option_table()) {
    double x = spec.get(m.trained_with);
    if (spec.type == TrainOptionSpec::Type::Flag) o.set(spec.name, x != 0);
    else o.set(spec.name, x);
  }
  v.set("trained_with", o);
  v.set("training_examples", m.training_examples);
  if (m.empty_roots >= 0) v.set("empty_roots", m.empty_roots);
  if (!m.open_values.empty()) {
    Value ov = Value::object();
    for (const auto& [domain, values] : m.open_values) {
      Value a = Value::array();
      for (const auto& x : values) a.push(x);
      ov.set(domain, a);
    }
    v.set("open_values", ov);
  }
  v.set("symbols", factor_to(m.symbols));
  v.set("rules", factor_to(m.rules));
  return json::write_json(v);
}

Model model_from_json_text(const std::string& path, const std::string& text) {
  Value v;
  try {
    v = json::parse_json(text);
  } catch (const json::ParseError& e) {
    throw InputError(path, e.line, e.what());
  }
  if (!v.is_object()) fail(path, v, "expected a model object");
  const Value& f = need(path, v, "format");
  if (!f.is_string() || f.as_string() != "hdcg-model") fail(path, f, "not a model file (\"format\" is not \"hdcg-model\")");
  const Value& ver = need(path, v, "version");
  if (!ver.is_number() || ver.as_number() != 1)
    fail(path, ver, "unsupported model version (this build reads version 1)");
  Model m;
  const Value& s = need(path, v, "schema");
  const Value& sig = need(path, v, "schema_signature");
  if (!s.is_string() || !sig.is_string()) fail(path, s, "\"schema\" and \"schema_signature\" must be strings");
  m.schema = s.as_string();
  m.schema_signature = sig.as_string();
  // Every feature template the model names must be one this build computes, in any order: the list is
  // gathered family by family (core/features/families.h), and a build may name templates an older one
  // computed without naming them (issue 25's family split named eight, their features unchanged).
  const Value& t = need(path, v, "feature_templates");
  auto check = [&](const char* key, const std::vector<FeatureTemplate>& have) {
    const Value& a = need(path, t, key);
    if (!a.is_array()) fail(path, a, std::string("\"") + key + "\" feature templates must be an array of names");
    for (const auto& x : a.items()) {
      const std::string name = x.is_string() ? x.as_string() : "";
      const bool known = std::any_of(have.begin(), have.end(), [&](const FeatureTemplate& ft) { return name == ft.name; });
      if (!known)
        fail(path, x, std::string("the model's ") + key + " feature template '" + name + "' is not one this build computes; retrain");
    }
  };
  check("language", language_templates());
  check("grounding", grounding_templates());
  if (const Value* o = v.get("trained_with"); o && o->is_object())
    for (const auto& spec : train_option_table()) {
      const Value* x = o->get(spec.name);
      if (x && x->is_number()) spec.set(m.trained_with, x->as_number());
      if (x && x->is_bool()) spec.set(m.trained_with, x->as_bool() ? 1 : 0);
    }
  if (const Value* x = v.get("training_examples"); x && x->is_number()) m.training_examples = static_cast<int>(std::fmin(std::fmax(x->as_number(), 0.0), 1e9));
  if (const Value* x = v.get("empty_roots")) {
    if (!x->is_number() || x->as_number() < 0 || x->as_number() > 1e9 || x->as_number() != std::floor(x->as_number()))
      fail(path, *x, "\"empty_roots\" must be a whole number from 0 to 10^9 (the training examples whose root grounds to nothing), not " +
                         (x->is_number() ? json::format_number(x->as_number()) : std::string("a ") + (x->is_string() ? "string" : "non-number")));
    m.empty_roots = static_cast<int>(x->as_number());
    if (v.get("training_examples") && m.empty_roots > m.training_examples)
      fail(path, *x, "\"empty_roots\" is " + std::to_string(m.empty_roots) + ", more than the model's " + std::to_string(m.training_examples) +
                         " training examples");
  }
  if (const Value* ov = v.get("open_values")) {
    if (!ov->is_object()) fail(path, *ov, "\"open_values\" must be an object: open domain -> [values its training corpus used]");
    for (const auto& [domain, list] : ov->members()) {
      if (!list.is_array()) fail(path, list, "\"open_values\" of '" + domain + "' must be an array of strings");
      auto& dst = m.open_values[domain];
      for (const auto& x : list.items()) {
        if (!x.is_string() || x.as_string().empty()) fail(path, x, "\"open_values\" of '" + domain + "' must be non-empty strings");
        if (dst.size() >= static_cast<size_t>(kMaxOpenInteger))
          fail(path, x, "\"open_values\" of '" + domain + "' holds more than " + std::to_string(kMaxOpenInteger) + " values");
        dst.push_back(x.as_string());
      }
    }
  }
  m.symbols = factor_from(path, need(path, v, "symbols"));
  m.rules = factor_from(path, need(path, v, "rules"));
  // Files written before "train_rules" was recorded: a rule model is there when it has weights.
  const Value* tw = v.get("trained_with");
  if (!tw || !tw->is_object() || !tw->get("train_rules")) m.trained_with.train_rules = !m.rules.w.empty() || m.training_examples == 0;
  return m;
}

Model read_model(const std::string& path) { return model_from_json_text(path, read_file(path)); }

void write_model(const std::string& path, const Model& m) { write_file_atomic(path, model_to_json_text(m)); }

std::string grammar_to_json_text(const Pcfg& g) {
  Value v = Value::object();
  v.set("format", "hdcg-grammar");
  v.set("version", 1);
  Value syms = Value::array(), tags = Value::array();
  for (size_t i = 0; i < g.symbols.size(); ++i) syms.push(g.symbols[i]), tags.push(static_cast<bool>(g.is_tag[i]));
  v.set("symbols", syms);
  v.set("is_tag", tags);
  Value b = Value::array();
  for (const auto& r : g.binary) {
    Value t = Value::array();
    t.push(r.parent), t.push(r.left), t.push(r.right), t.push(r.log_p);
    b.push(t);
  }
  v.set("binary", b);
  Value u = Value::array();
  for (const auto& r : g.unary) {
    Value t = Value::array();
    t.push(r.parent), t.push(r.child), t.push(r.log_p);
    u.push(t);
  }
  v.set("unary", u);
  auto table = [](const std::map<std::string, std::vector<std::pair<int, double>>>& m) {
    Value o = Value::object();
    for (const auto& [w, list] : m) {
      Value a = Value::array();
      for (const auto& [t, lp] : list) a.push(static_cast<double>(t)), a.push(lp);
      o.set(w, a);
    }
    return o;
  };
  v.set("lexicon", table(g.lexicon));
  v.set("signatures", table(g.signatures));
  Value r = Value::array();
  for (const auto& [a, lp] : g.roots) r.push(static_cast<double>(a)), r.push(lp);
  v.set("roots", r);
  return json::write_json(v);
}

Pcfg grammar_from_json_text(const std::string& path, const std::string& text) {
  Value v;
  try {
    v = json::parse_json(text);
  } catch (const json::ParseError& e) {
    throw InputError(path, e.line, e.what());
  }
  const Value& f = need(path, v, "format");
  if (!f.is_string() || f.as_string() != "hdcg-grammar") fail(path, f, "not a grammar file (\"format\" is not \"hdcg-grammar\")");
  const Value& ver = need(path, v, "version");
  if (!ver.is_number() || ver.as_number() != 1) fail(path, ver, "unsupported grammar version (this build reads version 1)");
  Pcfg g;
  const Value& syms = need(path, v, "symbols");
  const Value& tags = need(path, v, "is_tag");
  if (!syms.is_array() || !tags.is_array() || syms.size() != tags.size()) fail(path, syms, "\"symbols\" and \"is_tag\" must be arrays of one length");
  for (size_t i = 0; i < syms.size(); ++i) {
    if (!syms.items()[i].is_string() || !tags.items()[i].is_bool()) fail(path, syms.items()[i], "bad symbol entry");
    g.symbols.push_back(syms.items()[i].as_string());
    g.is_tag.push_back(tags.items()[i].as_bool());
  }
  const double S = static_cast<double>(g.symbols.size());
  auto sym = [&](const Value& x) {
    if (!x.is_number() || x.as_number() < 0 || x.as_number() >= S || x.as_number() != std::floor(x.as_number()))
      fail(path, x, "symbol index out of range (0 to " + std::to_string(g.symbols.size()) + " - 1)");
    return static_cast<int>(x.as_number());
  };
  // Log-probabilities: finite and at most 0 (a probability of at most 1).
  auto num = [&](const Value& x) {
    if (!x.is_number()) fail(path, x, "expected a number (a log-probability)");
    if (!std::isfinite(x.as_number()) || x.as_number() > 1e-9)
      fail(path, x, "a log-probability must be a finite number <= 0, not " + json::format_number(x.as_number()));
    return x.as_number();
  };
  auto list = [&](const char* key) -> const std::vector<Value>& {
    const Value& l = need(path, v, key);
    if (!l.is_array()) fail(path, l, std::string("\"") + key + "\" must be an array");
    return l.items();
  };
  for (const auto& t : list("binary")) {
    if (!t.is_array() || t.size() != 4) fail(path, t, "a binary rule is [parent, left, right, log p]");
    g.binary.push_back({sym(t.items()[0]), sym(t.items()[1]), sym(t.items()[2]), num(t.items()[3])});
  }
  for (const auto& t : list("unary")) {
    if (!t.is_array() || t.size() != 3) fail(path, t, "a unary rule is [parent, child, log p]");
    g.unary.push_back({sym(t.items()[0]), sym(t.items()[1]), num(t.items()[2])});
    if (g.unary.back().parent == g.unary.back().child)
      fail(path, t, "unary rule " + g.symbols[static_cast<size_t>(g.unary.back().child)] + " -> itself (a self-loop) is not allowed");
  }
  auto table = [&](const char* key, std::map<std::string, std::vector<std::pair<int, double>>>& m) {
    const Value& o = need(path, v, key);
    if (!o.is_object()) fail(path, o, std::string("\"") + key + "\" must be an object");
    for (const auto& [w, a] : o.members()) {
      if (!a.is_array() || a.size() % 2) fail(path, a, "entries are [tag, log p, tag, log p, ...]");
      for (size_t i = 0; i < a.size(); i += 2) m[w].push_back({sym(a.items()[i]), num(a.items()[i + 1])});
    }
  };
  table("lexicon", g.lexicon);
  table("signatures", g.signatures);
  const Value& r = need(path, v, "roots");
  if (!r.is_array() || r.size() % 2) fail(path, r, "\"roots\" is [label, log p, ...]");
  for (size_t i = 0; i < r.size(); i += 2) g.roots.push_back({sym(r.items()[i]), num(r.items()[i + 1])});
  g.index();
  return g;
}

}  // namespace hdcg
