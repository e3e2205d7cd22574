#include "corpus/rules_compare.h"

#include <algorithm>
#include <filesystem>
#include <set>

namespace hdcg {

namespace fs = std::filesystem;

static std::string set_str(const std::vector<Rule>& rs) {
  std::vector<std::string> v;
  for (const auto& r : rs) v.push_back(r.str());
  std::sort(v.begin(), v.end());
  std::string s = "{";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s + "}";
}

RuleAgreement compare_rule_examples(const std::string& dir, DeriveOptions opt, const SchemaLibrary& lib) {
  RuleAgreement out;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".xml" && e.path().filename().string().rfind("example_", 0) == 0)
      files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    fs::path rf = fs::path(dir) / "rule_examples" / ("rule_" + fs::path(f).filename().string());
    if (!fs::exists(rf)) {
      ++out.skipped;
      continue;
    }
    Example ex, rx;
    try {
      ex = read_example(f, lib);
      rx = read_example(rf.string(), lib);
    } catch (const UnsupportedError&) {
      ++out.skipped;
      continue;
    } catch (const InputError& e) {
      ++out.failed;
      out.errors.push_back(e.what());
      continue;
    }
    const Schema& s = lib.get(ex.schema);
    Phrase derived = ex.tree;
    derive_rules(s, ex.world, derived, opt);
    std::vector<const Phrase*> a, b;
    derived.visit_postorder([&](const Phrase& p) { a.push_back(&p); });
    rx.tree.visit_postorder([&](const Phrase& p) { b.push_back(&p); });
    ++out.examples;
    if (a.size() != b.size()) {
      out.differences.push_back(rf.string() + ": the rule file's tree has " + std::to_string(b.size()) +
                                " phrases, the example's " + std::to_string(a.size()));
      continue;
    }
    for (size_t i = 0; i < a.size(); ++i) {
      ++out.phrases;
      std::set<Rule> x(a[i]->rules.begin(), a[i]->rules.end()), y(b[i]->rules.begin(), b[i]->rules.end());
      if (x == y) ++out.agree;
      else
        out.differences.push_back(rf.string() + ":" + std::to_string(b[i]->line) + ": phrase " + a[i]->label + " \"" +
                                  a[i]->text() + "\": derived " + set_str(a[i]->rules) + " vs H2SL " + set_str(b[i]->rules));
    }
  }
  return out;
}

}  // namespace hdcg
