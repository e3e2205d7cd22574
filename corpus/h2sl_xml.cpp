// H2SL's XML, both dialects: "master" (2014-2017, the paper's corpus) and
// "adcg" (2016-2019). See ../shared/h2sl-corpus/README.md for the formats.
//
// Safety: libxml2 is run with XML_PARSE_NONET and without XML_PARSE_NOENT,
// XML_PARSE_DTDLOAD or XML_PARSE_HUGE (so its depth and amplification limits
// stay on), and any document with a DOCTYPE is refused outright: H2SL files
// never have one, and that closes external entities and entity bombs.
#include <libxml/SAX2.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlstring.h>
#include <libxml/xmlwriter.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <unordered_map>

#include "corpus/formats.h"
#include "corpus/json.h"
#include "corpus/native_json_detail.h"

namespace hdcg::detail {

using json::format_number;
static std::string json_number(double d) { return format_number(d); }

namespace {

const std::set<std::string>& phrase_labels() {
  static const std::set<std::string> s = {"ADJP", "ADVP", "CONJP", "FRAG", "INTJ", "LST",   "NAC",    "NP",
                                          "NX",   "PP",   "PRN",   "PRT",  "QP",   "RRC",   "S",      "SBAR",
                                          "SBARQ", "SINV", "SQ",   "UCP",  "VP",   "WHADJP", "WHADVP", "WHNP",
                                          "WHPP", "WHVP", "X",     "ROOT"};
  return s;
}

const std::set<std::string>& pos_tags() {
  static const std::set<std::string> s = {"CC",  "CD",  "DT",  "EX",  "FW",  "IN",   "JJ",  "JJR", "JJS",
                                          "LS",  "MD",  "NN",  "NNS", "NNP", "NNPS", "PDT", "POS", "PRP",
                                          "PRPD", "RB", "RBR", "RBS", "RP",  "SYM",  "TO",  "UH",  "VB",
                                          "VBD", "VBG", "VBN", "VBP", "VBZ", "WDT",  "WP",  "WPD", "WRB"};
  return s;
}

std::string pos_from_xml(const std::string& t) {
  if (t == "PRPD") return "PRP$";
  if (t == "WPD") return "WP$";
  return t;
}
std::string pos_to_xml(const std::string& t) {
  if (t == "PRP$") return "PRPD";
  if (t == "WP$") return "WPD";
  return t;
}

struct DocDeleter {
  void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
struct CtxtDeleter {
  void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

std::string name_of(const xmlNode* n) { return reinterpret_cast<const char*>(n->name); }

// Element lines: libxml2 keeps 16 bits in xmlNode::line (65,535 stands for "or more"), so the SAX hook
// below records each element's true line in its (otherwise unused) psvi field, and line_of reads it.
void start_element_recording_line(void* ctx, const xmlChar* local, const xmlChar* prefix, const xmlChar* uri, int nb_ns,
                                  const xmlChar** ns, int nb_attrs, int nb_defaulted, const xmlChar** attrs) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(ctx);
  xmlSAX2StartElementNs(ctx, local, prefix, uri, nb_ns, ns, nb_attrs, nb_defaulted, attrs);
  if (ctxt->node && ctxt->input && ctxt->input->line >= 65535)
    ctxt->node->psvi = reinterpret_cast<void*>(static_cast<intptr_t>(ctxt->input->line));
}
void record_lines(xmlParserCtxt* ctxt) {
  if (ctxt && ctxt->sax) ctxt->sax->startElementNs = start_element_recording_line;
}
int line_of(const xmlNode* n) {
  if (!n) return 0;
  if (n->type == XML_ELEMENT_NODE && n->line >= 65535 && n->psvi) return static_cast<int>(reinterpret_cast<intptr_t>(n->psvi));
  return static_cast<int>(xmlGetLineNo(n));
}

struct XmlReader {
  std::string path;
  bool master = false;

  [[noreturn]] void fail(const xmlNode* n, const std::string& m) const {
    throw InputError(path, line_of(n), m);
  }
  static bool has(const xmlNode* n, const char* a) { return xmlHasProp(n, reinterpret_cast<const xmlChar*>(a)); }
  std::string attr(const xmlNode* n, const char* a) const {
    xmlChar* v = xmlGetProp(n, reinterpret_cast<const xmlChar*>(a));
    if (!v) fail(n, "<" + name_of(n) + "> lacks the attribute '" + a + "'");
    std::string s(reinterpret_cast<char*>(v));
    xmlFree(v);
    return s;
  }
  std::string attr_or(const xmlNode* n, const char* a, const std::string& d) const {
    return has(n, a) ? attr(n, a) : d;
  }

  std::vector<double> numbers(const xmlNode* n, const char* a, size_t count) const {
    std::string s = attr(n, a);
    std::vector<double> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) {
      char* end = nullptr;
      double d = std::strtod(item.c_str(), &end);
      if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(d))
        fail(n, "attribute " + std::string(a) + "=\"" + s + "\" is not " + std::to_string(count) + " comma-separated numbers");
      out.push_back(d);
    }
    if (out.size() != count)
      fail(n, "attribute " + std::string(a) + "=\"" + s + "\" has " + std::to_string(out.size()) + " numbers, expected " +
                  std::to_string(count));
    return out;
  }

  static std::vector<const xmlNode*> elements(const xmlNode* n) {
    std::vector<const xmlNode*> out;
    for (const xmlNode* c = n->children; c; c = c->next)
      if (c->type == XML_ELEMENT_NODE) out.push_back(c);
    return out;
  }

  Entity object(const xmlNode* n) const {
    Entity e;
    e.line = line_of(n);
    e.cls = EntityClass::Object;
    e.id = has(n, "id") ? attr(n, "id") : attr(n, "name");
    e.type = attr(n, "object_type");
    e.color = attr_or(n, "object_color", "na");
    if (has(n, "position")) {
      auto p = numbers(n, "position", 3);
      e.position = {p[0], p[1], p[2]};
    }
    if (has(n, "orientation")) {
      auto q = numbers(n, "orientation", 4);
      e.orientation = {q[0], q[1], q[2], q[3]};
    }
    for (const xmlAttr* a = n->properties; a; a = a->next) {
      std::string k = reinterpret_cast<const char*>(a->name);
      if (k == "id" || k == "name" || k == "object_type" || k == "object_color" || k == "position" || k == "orientation")
        continue;
      e.extra[k] = attr(n, k.c_str());
    }
    return e;
  }

  World world(const xmlNode* n) const {
    World w;
    w.line = line_of(n);
    if (has(n, "time")) {
      std::string t = attr(n, "time");
      char* end = nullptr;
      w.time = std::strtod(t.c_str(), &end);
      if (t.empty() || *end != '\0') fail(n, "world time=\"" + t + "\" is not a number");
    }
    for (const xmlNode* c : elements(n)) {
      if (name_of(c) != "object") fail(c, "unknown tag <" + name_of(c) + "> in <world> (expected <object>)");
      w.entities.push_back(object(c));
    }
    return w;
  }

  Constituent con(const xmlNode* n, std::string kind, std::vector<std::string> args) const {
    Constituent c{std::move(kind), std::move(args)};
    c.line = line_of(n);
    return c;
  }

  // A container's object_ids="a,b,c" as the set value "a+b+c" (schema.h; the reader's caller puts the
  // members in world order, canonicalise_sets below).
  std::string members(const xmlNode* n) const {
    const std::string ids = attr(n, "object_ids");
    std::vector<std::string> out;
    std::stringstream ss(ids);
    std::string id;
    while (std::getline(ss, id, ',')) {
      if (id.empty() || !entity_id_problem(id).empty())
        fail(n, "object_ids=\"" + ids + "\" is not a comma-separated list of object ids");
      out.push_back(id);
    }
    if (out.empty() || ids.back() == ',') fail(n, "object_ids=\"" + ids + "\" is not a comma-separated list of object ids");
    return join_members(out);
  }

  // Master: <region region_type=R><object name=X .../></region>
  std::pair<std::string, std::string> master_region(const xmlNode* n) const {
    std::string rel = attr(n, "region_type");
    auto kids = elements(n);
    if (kids.size() != 1 || name_of(kids[0]) != "object") fail(n, "<region> must hold exactly one <object>");
    return {rel, attr(kids[0], "name")};
  }

  void grounding(const xmlNode* n, Phrase& p) const {
    std::string t = name_of(n);
    if (t == "object") {
      p.groundings.push_back(con(n, "object", {has(n, "id") ? attr(n, "id") : attr(n, "name")}));
    } else if (t == "region") {
      if (has(n, "region_type")) {
        auto [rel, obj] = master_region(n);
        if (rel == "na" && obj == "na") fail(n, "<region> with region_type=\"na\" and no object grounds nothing");
        if (obj == "na") p.groundings.push_back(con(n, "spatial_relation", {rel}));
        else if (rel == "na") p.groundings.push_back(con(n, "object", {obj}));
        else p.groundings.push_back(con(n, "region", {rel, obj}));
      } else {
        for (const xmlNode* c : elements(n)) fail(c, "unknown tag <" + name_of(c) + "> in <region>");
        p.groundings.push_back(con(n, "region", {attr(n, "spatial_relation_type"), attr(n, "object_id")}));
      }
    } else if (t == "constraint") {
      if (has(n, "payload")) {
        p.groundings.push_back(con(n, "constraint", {attr(n, "constraint_type"), attr(n, "payload"), attr(n, "reference"),
                                                     attr_or(n, "reference_relation", "na")}));
      } else {
        const xmlNode *parent = nullptr, *child = nullptr;
        for (const xmlNode* c : elements(n)) {
          std::string ct = name_of(c);
          if (ct == "parent") parent = c;
          else if (ct == "child") child = c;
          else fail(c, "unknown tag <" + ct + "> in <constraint> (expected <parent> and <child>)");
        }
        if (!parent || !child) fail(n, "<constraint> needs a <parent> and a <child>");
        auto one_region = [&](const xmlNode* side) {
          auto k = elements(side);
          if (k.size() != 1 || name_of(k[0]) != "region") fail(side, "<" + name_of(side) + "> must hold one <region>");
          return master_region(k[0]);
        };
        auto [prel, pobj] = one_region(parent);
        auto [crel, cobj] = one_region(child);
        if (prel != "na")
          fail(parent, "a constraint's parent region with region_type=\"" + prel + "\" cannot be represented (only \"na\")");
        p.groundings.push_back(con(n, "constraint", {attr(n, "constraint_type"), pobj, cobj, crel}));
      }
    } else if (t == "spatial_relation") {
      p.groundings.push_back(con(n, "spatial_relation", {attr(n, "spatial_relation_type")}));
    } else if (t == "object_type") {
      p.groundings.push_back(con(n, "object_type", {attr(n, "object_type")}));
    } else if (t == "object_color") {
      p.groundings.push_back(
          con(n, "object_color", {has(n, "object_color_type") ? attr(n, "object_color_type") : attr(n, "object_color")}));
    } else if (t == "index") {
      p.groundings.push_back(con(n, "index", {attr(n, "value")}));
    } else if (t == "number") {
      p.groundings.push_back(con(n, "number", {attr(n, "value")}));
    } else if (t == "object_property") {
      p.groundings.push_back(
          con(n, "object_property", {attr(n, "object_type"), attr(n, "spatial_relation_type"), attr(n, "index")}));
    } else if (t == "container_type") {
      p.groundings.push_back(con(n, "container_type", {attr(n, "container_type")}));
    } else if (t == "container") {
      for (const xmlNode* c : elements(n)) fail(c, "unknown tag <" + name_of(c) + "> in <container> (its members are object_ids)");
      p.groundings.push_back(con(n, "container", {attr(n, "container_type"), members(n)}));
    } else if (t == "region_container") {
      // <region_container spatial_relation_type=R><container container_type=T object_ids="a,b"/></region_container>
      auto kids = elements(n);
      if (kids.size() != 1 || name_of(kids[0]) != "container")
        fail(n, "<region_container> must hold exactly one <container>, found " + std::to_string(kids.size()) + " elements");
      for (const xmlNode* c : elements(kids[0])) fail(c, "unknown tag <" + name_of(c) + "> in <container> (its members are object_ids)");
      p.groundings.push_back(con(n, "region_container", {attr(n, "spatial_relation_type"), attr(kids[0], "container_type"), members(kids[0])}));
    } else if (t == "abstract_container") {
      p.groundings.push_back(con(n, "abstract_container", {attr(n, "object_type"), attr(n, "number"), attr(n, "index"),
                                                           attr_or(n, "object_color", "na")}));
    } else if (t == "region_abstract_container") {
      p.groundings.push_back(con(n, "region_abstract_container", {attr(n, "spatial_relation_type"), attr(n, "object_type"),
                                                                  attr(n, "number"), attr(n, "index"), attr_or(n, "object_color", "na")}));
    } else if (t.rfind("rule_", 0) == 0) {
      static const std::map<std::string, std::pair<std::string, std::string>> rules = {
          {"rule_object_type", {"object_type", "object_type"}},
          {"rule_object_color", {"object_color", "object_color"}},
          {"rule_spatial_relation", {"spatial_relation", "spatial_relation_type"}},
          {"rule_index", {"index", "index"}},
          {"rule_number", {"number", "number_value"}},
          {"rule_constraint_type", {"constraint_type", "constraint_type"}},
          {"rule_constraint_payload_type", {"constraint_payload_type", "constraint_payload_type"}},
          {"rule_constraint_reference_type", {"constraint_reference_type", "constraint_reference_type"}},
          {"rule_container_type", {"container_type", "container_type"}},
      };
      auto it = rules.find(t);
      if (it == rules.end()) fail(n, "unknown rule <" + t + ">");
      Rule r{it->second.first, attr(n, it->second.second.c_str())};
      if (std::find(p.rules.begin(), p.rules.end(), r) == p.rules.end()) p.rules.push_back(r);
    } else {
      fail(n, "unknown grounding <" + t + ">");
    }
  }

  struct Item {
    bool is_word;
    size_t index;
  };

  Phrase phrase(const xmlNode* n, int depth, std::vector<int>& word_orders, bool& had_rules) {
    if (depth >= kMaxTreeDepth) fail(n, "parse tree nested deeper than " + std::to_string(kMaxTreeDepth) + " phrases");
    Phrase p;
    p.label = name_of(n);
    p.line = line_of(n);
    bool rules_here = false;
    for (const xmlNode* c : elements(n)) {
      std::string t = name_of(c);
      if (t == "grounding_set" || t == "grounding") {
        std::vector<const xmlNode*> sets;
        if (t == "grounding") {
          for (const xmlNode* g : elements(c)) {
            if (name_of(g) != "grounding_set") fail(g, "unknown tag <" + name_of(g) + "> in <grounding>");
            sets.push_back(g);
          }
        } else {
          sets.push_back(c);
        }
        for (const xmlNode* s : sets)
          for (const xmlNode* g : elements(s)) {
            if (name_of(g).rfind("rule_", 0) == 0) rules_here = true;
            grounding(g, p);
          }
      } else if (pos_tags().count(t) && has(c, "text")) {
        Word w{attr(c, "text"), pos_from_xml(t), line_of(c)};
        std::string o = attr_or(c, "order", "0");
        char* end = nullptr;
        long ord = std::strtol(o.c_str(), &end, 10);
        if (o.empty() || *end != '\0' || ord < 0) fail(c, "word order=\"" + o + "\" is not a non-negative integer");
        for (const xmlNode* g : elements(c)) fail(g, "unknown tag <" + name_of(g) + "> inside word <" + t + ">");
        word_orders.push_back(static_cast<int>(ord));
        p.words.push_back(w);
        p.layout.push_back(true);
      } else if (phrase_labels().count(t)) {
        p.children.push_back(phrase(c, depth + 1, word_orders, had_rules));
        p.layout.push_back(false);
      } else if (pos_tags().count(t)) {
        fail(c, "word <" + t + "> lacks the attribute 'text'");
      } else {
        fail(c, "unknown tag <" + t + "> in phrase <" + p.label + ">");
      }
    }
    if (!rules_here) p.rules.clear();
    had_rules |= rules_here;
    // Carried on the phrase (not by post-order index) so that it follows the phrase when order attributes
    // reorder the tree; derive_missing reads it and clears it.
    p.rules_override = rules_here;
    return p;
  }
};

// Word order, when the order attributes are informative (distinct): each
// phrase's items sorted by the smallest order in them.
int min_order(const Phrase& p, const std::vector<int>& orders, size_t& next) {
  // Words are numbered in document order of the reader: the phrase's own
  // words come in `p.words` order, interleaved with children by layout.
  int m = INT32_MAX;
  size_t ci = 0;
  for (bool is_word : p.effective_layout()) {
    if (is_word) m = std::min(m, orders[next++]);
    else m = std::min(m, min_order(p.children[ci++], orders, next));
  }
  return m;
}

void apply_order(Phrase& p, const std::vector<int>& orders, size_t& next) {
  struct It {
    int key;
    bool is_word;
    size_t idx;
  };
  std::vector<It> items;
  size_t wi = 0, ci = 0;
  for (bool is_word : p.effective_layout()) {
    if (is_word) items.push_back({orders[next++], true, wi++});
    else {
      size_t probe = next;
      int k = min_order(p.children[ci], orders, probe);
      // A phrase without words has no order of its own: it stays after the item before it.
      if (k == INT32_MAX) k = items.empty() ? -1 : items.back().key;
      apply_order(p.children[ci], orders, next);
      items.push_back({k, false, ci++});
    }
  }
  std::stable_sort(items.begin(), items.end(), [](const It& a, const It& b) { return a.key < b.key; });
  std::vector<Word> words;
  std::vector<Phrase> children;
  std::vector<bool> layout;
  for (const auto& it : items) {
    if (it.is_word) words.push_back(p.words[it.idx]);
    else children.push_back(std::move(p.children[it.idx]));
    layout.push_back(it.is_word);
  }
  p.words = std::move(words);
  p.children = std::move(children);
  p.layout = std::move(layout);
  p.normalise_layout();
}

// Rules for the phrases whose file gave none (marked by the reader with rules_override, which is cleared here).
void derive_missing(const SchemaLibrary& lib, const Example& ex, Phrase& root) {
  const Schema* s = lib.find(ex.schema);
  Phrase derived = root;
  derived.visit_postorder_mut([](Phrase& p) { p.rules_override = false; });
  if (s) derive_rules(*s, ex.world, derived, DeriveOptions{true});
  // Walk both trees (the same shape) in post-order; keep the file's rules where it had them.
  std::vector<Phrase*> a;
  std::vector<const Phrase*> b;
  root.visit_postorder_mut([&](Phrase& p) { a.push_back(&p); });
  derived.visit_postorder([&](const Phrase& p) { b.push_back(&p); });
  for (size_t k = 0; k < a.size(); ++k) {
    if (s && !a[k]->rules_override) a[k]->rules = b[k]->rules;
    a[k]->rules_override = false;
  }
}

// A set is a set: its members in world order (schema.h), whatever order the file listed them in. A member
// that is not in the world is left for validation to report with the constituent's line.
void canonicalise_sets(const std::string& path, Example& ex) {
  std::unordered_map<std::string, int> at;
  for (size_t e = 0; e < ex.world.entities.size(); ++e) at.emplace(ex.world.entities[e].id, static_cast<int>(e));
  ex.tree.visit_postorder_mut([&](Phrase& p) {
    for (Constituent& c : p.groundings) {
      if (c.kind != "container" && c.kind != "region_container") continue;
      std::string& v = c.args.back();
      std::vector<std::string> ids = split_members(v);
      std::stable_sort(ids.begin(), ids.end(), [&](const std::string& a, const std::string& b) {
        auto ia = at.find(a), ib = at.find(b);
        return (ia == at.end() ? INT32_MAX : ia->second) < (ib == at.end() ? INT32_MAX : ib->second);
      });
      for (size_t i = 1; i < ids.size(); ++i)
        if (ids[i] == ids[i - 1]) throw InputError(path, c.line, "<container> lists object '" + ids[i] + "' twice in object_ids");
      v = join_members(ids);
    }
  });
}

// libxml2 checks an element's attributes for duplicates pairwise, so a start tag with 100,000
// attributes takes minutes whatever the size cap. H2SL elements have at most a dozen: this O(n)
// scan refuses a tag with more than kMaxXmlAttributes before libxml2 sees it. It skips comments,
// CDATA, processing instructions and quoted values; anything it misreads libxml2 still checks.
constexpr int kMaxXmlAttributes = 256;

void check_attribute_counts(const std::string& path, const std::string& text) {
  const size_t n = text.size();
  int line = 1;
  auto skip_to = [&](size_t from, const char* end) {
    size_t e = text.find(end, from);
    size_t stop = e == std::string::npos ? n : e + std::strlen(end);
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(from),
                                        text.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    return stop;
  };
  for (size_t i = 0; i < n;) {
    char ch = text[i];
    if (ch == '\n') ++line;
    if (ch != '<') { ++i; continue; }
    if (text.compare(i, 4, "<!--") == 0) { i = skip_to(i + 4, "-->"); continue; }
    if (text.compare(i, 9, "<![CDATA[") == 0) { i = skip_to(i + 9, "]]>"); continue; }
    if (text.compare(i, 2, "<?") == 0) { i = skip_to(i + 2, "?>"); continue; }
    if (i + 1 < n && (text[i + 1] == '!' || text[i + 1] == '/')) { ++i; continue; }
    int tag_line = line, attributes = 0;
    char quote = 0;
    size_t j = i + 1;
    for (; j < n; ++j) {
      char c = text[j];
      if (c == '\n') ++line;
      if (quote) { if (c == quote) quote = 0; continue; }
      if (c == '"' || c == '\'') quote = c;
      else if (c == '=') {
        if (++attributes > kMaxXmlAttributes)
          throw InputError(path, tag_line, "an element has more than " + std::to_string(kMaxXmlAttributes) +
                                               " attributes (the limit; H2SL elements have a few)");
      } else if (c == '>' || c == '<') break;
    }
    i = j < n && text[j] == '>' ? j + 1 : j;
  }
}

void init_libxml() {
  static std::once_flag once;
  std::call_once(once, [] { xmlInitParser(); });
}

}  // namespace

bool looks_like_h2sl(const std::string& text) { return text.find("<root") != std::string::npos; }
bool looks_like_h2sl_master(const std::string& text) {
  return looks_like_h2sl(text) && (text.find("<grounding>") != std::string::npos || text.find("<object name=") != std::string::npos);
}

World world_from_h2sl_xml(const std::string& path, const std::string& text) {
  init_libxml();
  std::unique_ptr<xmlParserCtxt, CtxtDeleter> ctxt(xmlNewParserCtxt());
  if (!ctxt) throw IoError("out of memory creating the XML parser");
  record_lines(ctxt.get());
  check_attribute_counts(path, text);
  std::unique_ptr<xmlDoc, DocDeleter> doc(xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()),
                                                            path.c_str(), nullptr,
                                                            XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES));
  if (!doc || !ctxt->wellFormed) {
    const xmlError* e = xmlCtxtGetLastError(ctxt.get());
    std::string msg = e && e->message ? e->message : "unknown error";
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    throw InputError(path, e ? e->line : 0, "malformed XML: " + msg);
  }
  if (doc->intSubset || doc->extSubset) throw InputError(path, 1, "DOCTYPE declarations are refused");
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  XmlReader r{path};
  if (root && name_of(root) == "world") return r.world(root);
  if (root && name_of(root) == "root")
    for (const xmlNode* c : XmlReader::elements(root))
      if (name_of(c) == "world") return r.world(c);
  r.fail(root, "no <world> here: expected a <world> of objects, or an H2SL example");
}

Example example_from_h2sl(const std::string& path, const std::string& text, const SchemaLibrary& lib) {
  init_libxml();
  std::unique_ptr<xmlParserCtxt, CtxtDeleter> ctxt(xmlNewParserCtxt());
  if (!ctxt) throw IoError("out of memory creating the XML parser");
  record_lines(ctxt.get());
  int opts = XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES;  // lines past 65,535 kept
  check_attribute_counts(path, text);
  std::unique_ptr<xmlDoc, DocDeleter> doc(
      xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()), path.c_str(), nullptr, opts));
  if (!doc || !ctxt->wellFormed) {
    const xmlError* e = xmlCtxtGetLastError(ctxt.get());
    std::string msg = e && e->message ? e->message : "unknown error";
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    throw InputError(path, e ? e->line : 0, "malformed XML: " + msg);
  }
  if (doc->intSubset || doc->extSubset) {
    const xmlNode* dtd = reinterpret_cast<const xmlNode*>(doc->intSubset ? doc->intSubset : doc->extSubset);
    throw InputError(path, static_cast<int>(xmlGetLineNo(dtd)) > 0 ? static_cast<int>(xmlGetLineNo(dtd)) : 1,
                     "DOCTYPE declarations are refused (no DTDs or entities in corpus files)");
  }
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  XmlReader r{path};
  if (!root || name_of(root) != "root")
    r.fail(root, "the top element must be <root>, found <" + (root ? name_of(root) : std::string("nothing")) + ">");
  r.master = looks_like_h2sl_master(text);
  Example ex;
  ex.id = file_stem(path);
  ex.source_path = path;
  ex.schema = "h2sl";
  bool have_world = false, have_tree = false;
  std::vector<int> word_orders;
  bool had_rules = false;
  for (const xmlNode* c : XmlReader::elements(root)) {
    std::string t = name_of(c);
    if (t == "instruction") ex.instruction = r.attr(c, "text");
    else if (t == "world") {
      if (have_world) r.fail(c, "a second <world>");
      ex.world = r.world(c);
      have_world = true;
    } else if (phrase_labels().count(t)) {
      if (have_tree) r.fail(c, "a second parse tree <" + t + "> (one per file)");
      ex.tree = r.phrase(c, 0, word_orders, had_rules);
      have_tree = true;
    } else {
      r.fail(c, "unknown tag <" + t + "> in <root>");
    }
  }
  if (!have_tree) r.fail(root, "no parse tree: <root> holds no phrase element");
  // Order attributes: informative when every word has a distinct one.
  std::set<int> distinct(word_orders.begin(), word_orders.end());
  if (word_orders.size() > 1 && distinct.size() == word_orders.size()) {
    size_t next = 0;
    // word_orders is in document order, which is the order the layout visits words.
    apply_order(ex.tree, word_orders, next);
  } else {
    ex.tree.visit_postorder_mut([](Phrase& p) { p.normalise_layout(); });
    // No usable order attributes: recover the interleaving from the instruction
    // ("walk to the chair and the crate" stores NP -> CC NP NP).
    auto tokens = tokenize(ex.instruction);
    std::vector<std::string> leaves;
    for (const Word* w : ex.tree.yield())
      for (auto& t : tokenize(w->text)) leaves.push_back(t);
    if (!tokens.empty() && tokens != leaves) fit_layout(ex.tree, tokens);
  }
  ex.source_format = r.master ? "h2sl-master" : "h2sl-adcg";
  canonicalise_sets(path, ex);
  derive_missing(lib, ex, ex.tree);
  return ex;
}

namespace {

// Text that XML 1.0 can carry: valid UTF-8 without control characters other than tab, newline and return.
std::string xml_text_problem(const std::string& v) {
  if (!xmlCheckUTF8(reinterpret_cast<const xmlChar*>(v.c_str())) || v.find('\0') != std::string::npos) return "is not valid UTF-8";
  for (unsigned char c : v)
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "U+%04X", c);
      return std::string("holds a control character (") + buf + ")";
    }
  return "";
}

// libxml2's writer: it escapes attribute values; element and attribute names and text are checked
// here first (the writer writes any name it is given). Throws InputError naming what cannot be written.
class Xml {
 public:
  explicit Xml(std::string source) : source_(std::move(source)), buf_(xmlBufferCreate()) {
    if (!buf_) throw IoError("out of memory creating the XML writer");
    w_ = xmlNewTextWriterMemory(buf_, 0);
    if (!w_) {
      xmlBufferFree(buf_);
      throw IoError("out of memory creating the XML writer");
    }
    xmlTextWriterSetIndent(w_, 1);
    xmlTextWriterSetIndentString(w_, reinterpret_cast<const xmlChar*>("  "));
    ok(xmlTextWriterStartDocument(w_, "1.0", "UTF-8", nullptr));
  }
  ~Xml() {
    if (w_) xmlFreeTextWriter(w_);
    xmlBufferFree(buf_);
  }
  Xml(const Xml&) = delete;
  Xml& operator=(const Xml&) = delete;

  void start(const std::string& name, int line = 0) {
    name_ok(name, "element", line);
    ok(xmlTextWriterStartElement(w_, reinterpret_cast<const xmlChar*>(name.c_str())));
  }
  void attr(const std::string& key, const std::string& value, int line = 0) {
    name_ok(key, "attribute", line);
    if (std::string why = xml_text_problem(value); !why.empty())
      throw InputError(source_, line, "cannot be written as XML: the value of " + key + " " + why);
    ok(xmlTextWriterWriteAttribute(w_, reinterpret_cast<const xmlChar*>(key.c_str()), reinterpret_cast<const xmlChar*>(value.c_str())));
  }
  void end() { ok(xmlTextWriterEndElement(w_)); }
  void full_end() { ok(xmlTextWriterFullEndElement(w_)); }
  std::string finish() {
    ok(xmlTextWriterEndDocument(w_));
    xmlFreeTextWriter(w_);  // flushes into buf_
    w_ = nullptr;
    return std::string(reinterpret_cast<const char*>(xmlBufferContent(buf_)), static_cast<size_t>(xmlBufferLength(buf_)));
  }

 private:
  void ok(int rc) const {
    if (rc < 0) throw IoError("the XML writer failed");
  }
  void name_ok(const std::string& name, const char* what, int line) const {
    if (name.empty() || xmlValidateName(reinterpret_cast<const xmlChar*>(name.c_str()), 0) != 0 || name.find(':') != std::string::npos)
      throw InputError(source_, line, std::string("cannot be written as XML: '") + name + "' is not a valid " + what + " name");
  }
  std::string source_;
  xmlBufferPtr buf_;
  xmlTextWriterPtr w_ = nullptr;
};

std::string num3(const Vec3& v) {
  return json_number(v.x) + "," + json_number(v.y) + "," + json_number(v.z);
}

struct XmlWriter {
  const Example& ex;
  const Schema* schema;
  H2slDialect dialect;
  Xml& x;
  int word_index = 0;
  Phrase derived;  // for deciding which phrases' rules need writing

  void object_attrs(const Entity& e) {
    x.attr(dialect == H2slDialect::Master ? "name" : "id", e.id, e.line);
    x.attr("object_type", e.type, e.line);
    if (dialect == H2slDialect::Adcg) x.attr("object_color", e.color, e.line);
    x.attr("position", num3(e.position), e.line);
    x.attr("orientation", json_number(e.orientation.x) + "," + json_number(e.orientation.y) + "," + json_number(e.orientation.z) +
                              "," + json_number(e.orientation.w),
           e.line);
    for (const auto& [k, v] : e.extra) x.attr(k, v, e.line);
  }

  void object(const Entity& e) {
    x.start("object", e.line);
    object_attrs(e);
    x.end();
  }

  const Entity& entity(const std::string& id) {
    const Entity* e = ex.world.find(id);
    if (!e) throw InputError(ex.source_path, 0, "object '" + id + "' is not in the world");
    return *e;
  }

  void master_region(const std::string& rel, const std::string& obj) {
    x.start("region");
    x.attr("region_type", rel);
    if (obj == "na") {
      x.start("object");
      for (const auto& [k, v] : std::vector<std::pair<const char*, const char*>>{{"name", "na"},
                                                                                 {"object_type", "na"},
                                                                                 {"position", "0,0,0"},
                                                                                 {"orientation", "0,0,0,1"},
                                                                                 {"linear_velocity", "0,0,0"},
                                                                                 {"angular_velocity", "0,0,0"}})
        x.attr(k, v);
      x.end();
    } else {
      object(entity(obj));
    }
    x.end();
  }

  // A set value "a+b" as H2SL's object_ids="a,b".
  static std::string ids(const std::string& members) {
    std::string out = members;
    std::replace(out.begin(), out.end(), kMemberSeparator, ',');
    return out;
  }

  void element(const char* tag, std::initializer_list<std::pair<const char*, std::string>> attrs, int line) {
    x.start(tag, line);
    for (const auto& [k, v] : attrs) x.attr(k, v, line);
    x.end();
  }

  void grounding(const Constituent& c) {
    const auto& a = c.args;
    auto need = [&](size_t n) {
      if (a.size() != n) throw InputError(ex.source_path, c.line, "constituent " + c.str() + " has the wrong number of arguments");
    };
    if (dialect == H2slDialect::Master) {
      if (c.kind == "object") need(1), master_region("na", a[0]);
      else if (c.kind == "spatial_relation") need(1), master_region(a[0], "na");
      else if (c.kind == "region") need(2), master_region(a[0], a[1]);
      else if (c.kind == "constraint") {
        need(4);
        x.start("constraint", c.line);
        x.attr("constraint_type", a[0], c.line);
        x.start("parent");
        master_region("na", a[1]);
        x.end();
        x.start("child");
        master_region(a[3], a[2]);
        x.end();
        x.end();
      } else {
        throw InputError(ex.source_path, c.line,
                         "constituent " + c.str() + " cannot be written in H2SL master format (it has object, region, "
                         "spatial relation and constraint only); use --to h2sl");
      }
      return;
    }
    const int l = c.line;
    if (c.kind == "object") need(1), element("object", {{"id", a[0]}}, l);
    else if (c.kind == "region") need(2), element("region", {{"spatial_relation_type", a[0]}, {"object_id", a[1]}}, l);
    else if (c.kind == "constraint")
      need(4), element("constraint", {{"constraint_type", a[0]}, {"payload", a[1]}, {"reference", a[2]}, {"reference_relation", a[3]}}, l);
    else if (c.kind == "spatial_relation") need(1), element("spatial_relation", {{"spatial_relation_type", a[0]}}, l);
    else if (c.kind == "object_type") need(1), element("object_type", {{"object_type", a[0]}}, l);
    else if (c.kind == "object_color") need(1), element("object_color", {{"object_color_type", a[0]}}, l);
    else if (c.kind == "index") need(1), element("index", {{"value", a[0]}}, l);
    else if (c.kind == "number") need(1), element("number", {{"value", a[0]}}, l);
    else if (c.kind == "object_property")
      need(3), element("object_property", {{"object_type", a[0]}, {"spatial_relation_type", a[1]}, {"index", a[2]}}, l);
    else if (c.kind == "container_type") need(1), element("container_type", {{"container_type", a[0]}}, l);
    else if (c.kind == "container") need(2), element("container", {{"container_type", a[0]}, {"object_ids", ids(a[1])}}, l);
    else if (c.kind == "region_container") {
      need(3);
      x.start("region_container", l);
      x.attr("spatial_relation_type", a[0], l);
      element("container", {{"container_type", a[1]}, {"object_ids", ids(a[2])}}, l);
      x.end();
    } else if (c.kind == "abstract_container")
      need(4), element("abstract_container", {{"object_type", a[0]}, {"number", a[1]}, {"index", a[2]}, {"object_color", a[3]}}, l);
    else if (c.kind == "region_abstract_container")
      need(5), element("region_abstract_container",
                       {{"spatial_relation_type", a[0]}, {"object_type", a[1]}, {"number", a[2]}, {"index", a[3]}, {"object_color", a[4]}}, l);
    else
      throw InputError(ex.source_path, c.line,
                       "constituent " + c.str() + " (schema '" + ex.schema + "') has no H2SL XML form; use --to json");
  }

  void rule(const Rule& r, int line) {
    static const std::map<std::string, std::pair<std::string, std::string>> tags = {
        {"object_type", {"rule_object_type", "object_type"}},
        {"object_color", {"rule_object_color", "object_color"}},
        {"spatial_relation", {"rule_spatial_relation", "spatial_relation_type"}},
        {"index", {"rule_index", "index"}},
        {"number", {"rule_number", "number_value"}},
        {"constraint_type", {"rule_constraint_type", "constraint_type"}},
        {"constraint_payload_type", {"rule_constraint_payload_type", "constraint_payload_type"}},
        {"constraint_reference_type", {"rule_constraint_reference_type", "constraint_reference_type"}},
        {"container_type", {"rule_container_type", "container_type"}},
    };
    auto it = tags.find(r.category);
    if (it == tags.end()) throw InputError(ex.source_path, line, "rule " + r.str() + " has no H2SL XML form; use --to json");
    x.start(it->second.first, line);
    x.attr(it->second.second, r.value, line);
    x.end();
  }

  void phrase(const Phrase& p, const Phrase& dp) {
    if (!phrase_labels().count(p.label))
      throw InputError(ex.source_path, p.line, "phrase label '" + p.label + "' has no H2SL XML form (H2SL reads " +
                                                   std::to_string(phrase_labels().size()) + " Penn Treebank labels); use --to json");
    x.start(p.label, p.line);
    bool write_rules = p.rules != dp.rules;
    if (dialect == H2slDialect::Master) {
      if (write_rules) throw InputError(ex.source_path, p.line, "edited rules cannot be written in H2SL master format; use --to h2sl");
      x.start("grounding");
      x.start("grounding_set");
      for (const auto& g : p.groundings) grounding(g);
      x.full_end();
      x.full_end();
    } else {
      x.start("grounding_set");
      for (const auto& g : p.groundings) grounding(g);
      if (write_rules)
        for (const auto& r : p.rules) rule(r, p.line);
      x.full_end();
    }
    size_t wi = 0, ci = 0;
    for (bool is_word : p.effective_layout()) {
      if (is_word) {
        const Word& w = p.words[wi++];
        std::string tag = pos_to_xml(w.pos);
        if (!pos_tags().count(tag))
          throw InputError(ex.source_path, w.line, "part of speech '" + w.pos + "' of \"" + w.text + "\" has no H2SL XML form; use --to json");
        x.start(tag, w.line);
        x.attr("text", w.text, w.line);
        x.attr("order", std::to_string(word_index++), w.line);
        x.end();
      } else {
        phrase(p.children[ci], dp.children[ci]);
        ++ci;
      }
    }
    x.full_end();
  }
};

}  // namespace

std::string world_xml(const World& w) {
  for (const auto& e : w.entities)
    if (e.cls != EntityClass::Object)
      throw InputError(w.name, e.line, "region '" + e.id + "': H2SL XML worlds hold objects only; save as JSON");
  Example ex;
  Xml x(w.name);
  XmlWriter wr{ex, nullptr, H2slDialect::Adcg, x};
  x.start("world", w.line);
  x.attr("time", json_number(w.time), w.line);
  for (const auto& e : w.entities) wr.object(e);
  x.full_end();
  return x.finish();
}

std::string example_to_h2sl(const Example& ex, const SchemaLibrary& lib, H2slDialect dialect) {
  if (ex.schema != "h2sl")
    throw InputError(ex.source_path, 0,
                     "example uses schema '" + ex.schema + "'; H2SL XML expresses the h2sl schema only (use --to json)");
  for (const auto& e : ex.world.entities)
    if (e.cls != EntityClass::Object)
      throw InputError(ex.source_path, e.line, "region '" + e.id + "': H2SL XML worlds hold objects only");
  if (!std::isfinite(ex.world.time)) throw InputError(ex.source_path, ex.world.line, "the world's time is not a finite number");
  Xml x(ex.source_path);
  XmlWriter w{ex, lib.find(ex.schema), dialect, x};
  w.derived = ex.tree;
  if (w.schema) derive_rules(*w.schema, ex.world, w.derived, DeriveOptions{true});
  x.start("root");
  x.start("instruction");
  x.attr("text", ex.instruction);
  x.end();
  x.start("world", ex.world.line);
  x.attr("time", json_number(ex.world.time), ex.world.line);
  for (const auto& e : ex.world.entities) w.object(e);
  x.full_end();
  w.phrase(ex.tree, w.derived);
  x.full_end();
  std::string out = x.finish();
  // Every file written reads back: a last guard against anything the checks above missed.
  try {
    example_from_h2sl(ex.source_path, out, lib);
  } catch (const InputError& e) {
    throw InputError(ex.source_path, 0, "cannot be written as H2SL XML: the written file would not read back (" + e.message + ")");
  }
  return out;
}

}  // namespace hdcg::detail
