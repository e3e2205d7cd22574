#include "core/example.h"

#include "core/symbols.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace hdcg {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_phrase(const Phrase& p, const Example& ex, const Schema& s, const std::set<std::string>& categories,
                  bool annotated, PhrasePath& path, std::vector<Problem>& all) {
  std::vector<Problem> out;
  if (p.label.empty()) out.push_back({p.line, "phrase with an empty label"});
  if (p.words.empty() && p.children.empty())
    out.push_back({p.line, "empty phrase '" + p.label + "': no words and no child phrases"});
  if (!p.layout.empty()) {
    size_t nw = 0, nc = 0;
    for (bool b : p.layout) (b ? nw : nc)++;
    if (nw != p.words.size() || nc != p.children.size())
      out.push_back({p.line, "phrase '" + p.label + "': word order does not match its words and children"});
  }
  for (const auto& w : p.words) {
    if (w.text.empty()) out.push_back({w.line ? w.line : p.line, "word with empty text in phrase '" + p.label + "'"});
    if (w.pos.empty()) out.push_back({w.line ? w.line : p.line, "word '" + w.text + "' has no POS tag"});
  }
  std::set<std::string> seen;
  for (const auto& g : p.groundings) {
    int line = g.line ? g.line : p.line;
    if (auto why = check_constituent(s, ex.world, g)) out.push_back({line, *why});
    if (!seen.insert(g.str()).second) out.push_back({line, "constituent " + g.str() + " listed twice in one phrase"});
  }
  std::set<std::string> rseen;
  for (const auto& r : p.rules) {
    if (!categories.count(r.category))
      out.push_back({p.line, "rule " + r.str() + ": no kind of schema '" + s.name + "' requires category '" + r.category + "'"});
    else if (std::string why = rule_value_problem(s, ex.world, r); !why.empty())
      out.push_back({p.line, "rule " + r.str() + ": " + why});
    if (!rseen.insert(r.str()).second) out.push_back({p.line, "rule " + r.str() + " listed twice in one phrase"});
  }
  // Rules set by hand must still admit what the phrase grounds to (each grounding's required rules).
  if (p.rules_override)
    for (const auto& g : p.groundings) {
      if (check_constituent(s, ex.world, g)) continue;  // said above
      std::string missing;
      for (const auto& r : required_rules(s, ex.world, g))
        if (std::find(p.rules.begin(), p.rules.end(), r) == p.rules.end()) missing += (missing.empty() ? "" : ", ") + r.str();
      if (!missing.empty())
        out.push_back({g.line ? g.line : p.line, "the rules set by hand do not admit " + g.str() + " (it requires " + missing + ")"});
    }
  // Rules not set by hand follow the groundings (derive_rules): rules that differ are stale, left by an
  // edit that did not re-derive them (a deleted entity's type, a grounding removed outside the annotator).
  // The root's rules may also hold its phrases' rules (root_union) and nothing else.
  // A tree with rules and no grounding anywhere is a rule-only annotation (H2SL's rule_examples/):
  // its rules are the data, not derived, so they are not compared.
  if (annotated && !p.rules_override && out.empty()) {
    bool valid = true;
    for (const auto& g : p.groundings) valid &= !check_constituent(s, ex.world, g);
    if (valid) {
      std::vector<Rule> want = derived_rules(s, ex.world, p);
      auto has = [](const std::vector<Rule>& v, const Rule& r) { return std::find(v.begin(), v.end(), r) != v.end(); };
      std::string missing, extra;
      for (const auto& r : want)
        if (!has(p.rules, r)) missing += (missing.empty() ? "" : ", ") + r.str();
      for (const auto& r : p.rules) {
        bool from_below = false;
        if (path.empty() && !has(want, r))
          p.visit_postorder([&](const Phrase& q) { from_below |= &q != &p && has(q.rules, r); });
        if (!has(want, r) && !from_below) extra += (extra.empty() ? "" : ", ") + r.str();
      }
      if (!missing.empty() || !extra.empty()) {
        std::string m = "stale rules on phrase '" + p.label + "': ";
        if (!missing.empty()) m += "its groundings require " + missing + (extra.empty() ? "" : "; ");
        if (!extra.empty()) m += "nothing it grounds to requires " + extra;
        Problem pr{p.line, m + " (derive them again, or set them by hand)"};
        pr.warning = true;
        out.push_back(pr);
      }
    }
  }
  for (auto& pr : out) pr.in_tree = true, pr.phrase = path;
  all.insert(all.end(), out.begin(), out.end());
  for (size_t i = 0; i < p.children.size(); ++i) {
    path.push_back(static_cast<int>(i));
    check_phrase(p.children[i], ex, s, categories, annotated, path, all);
    path.pop_back();
  }
}

}  // namespace

static std::string fmt_size(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string rule_value_problem(const Schema& s, const World& w, const Rule& r) {
  // The values a category takes: each template's enumerated domain (an open one takes any well-formed
  // value), or the attribute of the world's entities of the argument's class.
  bool any = false;
  for (const auto& k : s.kinds)
    for (const auto& t : k.required) {
      if (t.category != r.category || t.arg >= static_cast<int>(k.args.size())) continue;
      any = true;
      const ArgSpec& a = k.args[static_cast<size_t>(t.arg)];
      if (a.type == ArgSpec::Type::Enum) {
        const Domain* d = s.find_domain(a.domain);
        if (!d) continue;
        auto vals = s.domain_values(*d, w);
        if (std::find(vals.begin(), vals.end(), r.value) != vals.end()) return "";
        if (d->open != Domain::Open::Closed && open_value_problem(*d, r.value).empty()) return "";
      } else {
        for (const auto& e : w.entities) {
          if (e.cls != a.entity_class) continue;
          const std::string& v = t.attribute == "color" ? e.color : t.attribute == "id" ? e.id : e.type;
          if (v == r.value) return "";
        }
      }
    }
  if (!any) return "no kind of schema '" + s.name + "' requires category '" + r.category + "'";
  return "'" + r.value + "' is not a value of " + r.category + " in this schema and world";
}

bool has_errors(const std::vector<Problem>& ps) {
  for (const auto& p : ps)
    if (!p.warning) return true;
  return false;
}

std::vector<Problem> validate_world(const World& w) {
  std::vector<Problem> out;
  std::set<std::string> ids;
  if (!std::isfinite(w.time)) out.push_back({w.line, "the world's time is not a finite number"});
  for (const auto& e : w.entities) {
    if (e.id.empty()) out.push_back({e.line, "entity with an empty id"});
    else if (std::string why = entity_id_problem(e.id); !why.empty()) out.push_back({e.line, why});
    else if (!ids.insert(e.id).second) out.push_back({e.line, "duplicate entity id '" + e.id + "'"});
    if (e.type.empty()) out.push_back({e.line, "entity '" + e.id + "' has no type"});
    if (!finite(e.position)) out.push_back({e.line, "entity '" + e.id + "' has a non-finite position"});
    if (!std::isfinite(e.orientation.x) || !std::isfinite(e.orientation.y) || !std::isfinite(e.orientation.z) ||
        !std::isfinite(e.orientation.w))
      out.push_back({e.line, "entity '" + e.id + "' has a non-finite orientation"});
    for (const Vec2& v : e.polygon)
      if (!std::isfinite(v.x) || !std::isfinite(v.y)) {
        out.push_back({e.line, "region '" + e.id + "' has a non-finite polygon point"});
        break;
      }
    if (e.cls == EntityClass::Region) {
      if (e.shape == Shape::None) out.push_back({e.line, "region '" + e.id + "' has no geometry (rect or polygon)"});
      if (e.shape == Shape::Rect) {
        bool fin = true;
        for (double v : e.rect) fin &= std::isfinite(v);
        if (!fin) out.push_back({e.line, "region '" + e.id + "' has a non-finite rectangle"});
        else if (e.rect[2] <= e.rect[0] || e.rect[3] <= e.rect[1])
          out.push_back({e.line, "region '" + e.id + "' has a degenerate rectangle (x-max <= x-min or y-max <= y-min)"});
        else if (e.rect[2] - e.rect[0] < kMinRegionSize || e.rect[3] - e.rect[1] < kMinRegionSize)
          out.push_back({e.line, "region '" + e.id + "' is smaller than " + std::to_string(kMinRegionSize).substr(0, 3) +
                                     " m across (" + fmt_size(e.rect[2] - e.rect[0]) + " x " + fmt_size(e.rect[3] - e.rect[1]) + " m)"});
      }
      if (e.shape == Shape::Polygon) {
        if (e.polygon.size() < 3) out.push_back({e.line, "region '" + e.id + "' has a polygon of fewer than 3 points"});
        else if (std::fabs(polygon_area(e.polygon)) < 1e-9)
          out.push_back({e.line, "region '" + e.id + "' has a degenerate polygon (zero area)"});
      }
    }
  }
  return out;
}

std::vector<Problem> validate_example(const Example& ex, const Schema& s) {
  std::vector<Problem> out = validate_world(ex.world);
  for (auto& p : out) p.in_world = true;
  if (std::string why = SymbolSpace::size_problem(s, ex.world); !why.empty()) out.push_back({ex.world.line, why});
  if (ex.schema != s.name)
    out.push_back({0, "example uses schema '" + ex.schema + "' but was checked against '" + s.name + "'"});
  auto cats = s.rule_categories();
  std::set<std::string> categories(cats.begin(), cats.end());
  bool annotated = false, has_rules = false;
  ex.tree.visit_postorder([&](const Phrase& q) { annotated |= !q.groundings.empty(), has_rules |= !q.rules.empty(); });
  PhrasePath path;
  check_phrase(ex.tree, ex, s, categories, annotated, path, out);
  if (!annotated && !has_rules) {
    Problem pr{ex.tree.line, "nothing is annotated: no phrase has a grounding or a rule (a draft until one does)"};
    pr.warning = true, pr.in_tree = true;
    out.push_back(pr);
  }
  // An annotated tree whose root grounds to nothing: an answer the engines cannot be right about.
  if (annotated && ex.tree.groundings.empty()) {
    Problem pr{ex.tree.line, "the root grounds to nothing, though its phrases ground to something"};
    pr.warning = true, pr.in_tree = true;
    out.push_back(pr);
  }
  if (!ex.instruction.empty()) {
    auto toks = tokenize(ex.instruction);
    std::vector<std::string> leaves;
    for (const Word* w : ex.tree.yield())
      for (auto& t : tokenize(w->text)) leaves.push_back(t);
    if (toks != leaves) {
      size_t i = 0;
      while (i < toks.size() && i < leaves.size() && toks[i] == leaves[i]) ++i;
      std::string want = i < toks.size() ? "'" + toks[i] + "'" : "the end";
      std::string got = i < leaves.size() ? "'" + leaves[i] + "'" : "the end";
      Problem pr{ex.tree.line, "word order broken: the tree reads " + got + " at word " + std::to_string(i + 1) +
                                   " where the instruction has " + want};
      pr.warning = true;
      out.push_back(pr);
    }
  }
  return out;
}

}  // namespace hdcg
