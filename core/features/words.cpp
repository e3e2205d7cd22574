#include "core/features/words.h"

#include <algorithm>
#include <cctype>
#include <cstring>

#include "core/features.h"

namespace hdcg::family {

std::string lower(const std::string& s) {
  std::string o = s;
  for (char& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}

// Snowball's stem, kept only where it takes off an inflection of the word's own ("offices", "office"
// -> "offic"; "lobbies", "lobby" -> "lobbi"), not a derivation ("officer" is not an office, "nearly"
// is not near: Snowball stems both to their base). Else the word itself, less a plural -s.
std::string stem(const std::string& w) {
  const std::string s = snowball_stem(w);
  if (s == w) return s;
  auto ends = [](const std::string& a, const char* b) {
    size_t n = std::strlen(b);
    return a.size() >= n && a.compare(a.size() - n, n, b) == 0;
  };
  if (w.compare(0, s.size(), s) == 0) {
    const std::string rest = w.substr(s.size());
    if (rest == "s" || rest == "e" || rest == "es") return s;
  }
  if (!s.empty() && s.back() == 'i' && w.size() >= s.size()) {  // y -> i: "lobby", "lobbies" -> "lobbi"
    const std::string base = s.substr(0, s.size() - 1);
    if (w == base + "y" || w == base + "ies" || w == base + "ys") return s;
  }
  if (ends(w, "s") && !ends(w, "ss") && w.size() > 3) return stem(w.substr(0, w.size() - 1));
  return w;
}

void Words::templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>& ground) {
  lang.insert(lang.end(), {
      {"bias", "always on: lets every grounding feature carry a weight of its own"},
      {"label", "the phrase's label (NP, PP, VP, ...)"},
      {"word", "a word of the phrase, lower-cased"},
      {"stem", "a word with a plural -s removed"},
      {"word_pos", "a word with its POS tag"},
      {"pos", "a POS tag of the phrase's words"},
      {"nwords", "the number of the phrase's own words (0, 1, 2, 3+)"},
      {"nchildren", "the number of child phrases (0, 1, 2+)"},
      {"child_label", "the label of a child phrase"},
      {"label_children", "the phrase's label with its children's labels (NP>NP+PP)"},
  });
  ground.insert(ground.end(), {
      {"kind", "the constituent's kind (or the rule's category)"},
      {"arg_value", "an enumerated argument's value: spatial_relation.relation=back"},
      {"arg_type", "an entity argument's type: region.region.type=kitchen"},
      {"arg_color", "an entity argument's colour, when it has one"},
      {"word_is", "one of the phrase's own words names the argument's value or type"},
      {"any_word_is", "the same, whatever the kind: any.value:word_is (a value), any.entity:word_is (an entity's type)"},
      {"yield_is", "a word of the phrase's subtree names the argument's value or type"},
      {"head_is", "a word said with the phrase's head, outside its PPs, names the argument's value or type (\"the group (of four blocks)\"; the leading superlative of a PP counts with them: \"(the two blocks) nearest (the robot)\")"},
      {"yield_other", "the subtree's words name a value of an argument's domain, but not the argument's value (\"behind\": not na)"},
  });
}

void Words::intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf) {
  Ids& f = kf.words;
  f.any_value_word_is = g("any.value:word_is");
  f.any_entity_word_is = g("any.entity:word_is");
  for (int a = 0; a < k.nargs; ++a) {
    const std::string an = k.arg_prefix(a);
    f.word_is[a] = g(an + ":word_is");
    f.yield_is[a] = g(an + ":yield_is");
    f.head_is[a] = g(an + ":head_is");
    f.yield_other[a] = g(an + ":yield_other");
  }
}

void Words::values_of(const CompiledSpace& cs, const Word& w, std::vector<int>& dst) {
  const std::string lw = lower(w.text);
  auto put = [&](int v) {
    if (v >= 0 && std::find(dst.begin(), dst.end(), v) == dst.end()) dst.push_back(v);
  };
  int v = cs.value_id(lw);
  if (v < 0) v = cs.value_of_stem(stem(lw));
  put(v);
  for (int named : cs.values_of_word(lw, w.pos)) put(named);
}

// A noun before another noun of the same domain modifies it: "the hall closet" is a closet, not the
// hall (English compounds are headed on the right). Of different domains both count ("the block
// column": a column of blocks).
bool Words::is_modifier(const CompiledSpace& cs, const hdcg::Phrase& q, size_t i) {
  if (q.label != "NP" || i + 1 >= q.words.size() || q.words[i].pos.rfind("NN", 0) != 0 || q.words[i + 1].pos.rfind("NN", 0) != 0) return false;
  std::vector<int> a, b;
  values_of(cs, q.words[i], a);
  values_of(cs, q.words[i + 1], b);
  for (int x : a)
    for (int y : b)
      if (cs.value_domains(x) & cs.value_domains(y)) return true;
  return false;
}

void Words::read_phrase(const PhraseReading& r, const CompiledSpace& cs, PhraseFeatures& pf) {
  Phrase& out = pf.words;
  for (size_t i = 0; i < r.p.words.size(); ++i)
    if (!is_modifier(cs, r.p, i)) values_of(cs, r.p.words[i], out.word_values);
  auto subtree = [&](const hdcg::Phrase& q, auto&& self) -> void {
    for (size_t i = 0; i < q.words.size(); ++i)
      if (!is_modifier(cs, q, i)) values_of(cs, q.words[i], out.yield_values);
    for (const auto& c : q.children) self(c, self);
  };
  subtree(r.p, subtree);
  for (size_t i = 0; i < r.head.size(); ++i)
    if (!r.head_modifier[i]) values_of(cs, *r.head[i], out.head_values);
  for (int v : out.yield_values) out.yield_domains |= cs.value_domains(v);
}

void Words::begin_phrase(const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws) {
  Context& c = ws.words;
  if (c.word_mark.size() < static_cast<size_t>(cs.value_count())) {
    c.word_mark.assign(static_cast<size_t>(cs.value_count()), 0);
    c.yield_mark.assign(static_cast<size_t>(cs.value_count()), 0);
    c.head_mark.assign(static_cast<size_t>(cs.value_count()), 0);
    c.word_epoch = 0;
  }
  ++c.word_epoch;
  for (int v : pf.words.word_values) c.word_mark[static_cast<size_t>(v)] = c.word_epoch;
  for (int v : pf.words.yield_values) c.yield_mark[static_cast<size_t>(v)] = c.word_epoch;
  for (int v : pf.words.head_values) c.head_mark[static_cast<size_t>(v)] = c.word_epoch;
  c.yield_domains = pf.words.yield_domains;
}

void Words::phrase_strings(const hdcg::Phrase& p, std::vector<std::string>& out) {
  out.push_back("bias");
  out.push_back("label=" + p.label);
  out.push_back("nwords=" + std::to_string(std::min<size_t>(p.words.size(), 3)));
  out.push_back("nchildren=" + std::to_string(std::min<size_t>(p.children.size(), 2)));
  std::string lc = "label_children=" + p.label + ">";
  for (size_t i = 0; i < p.children.size(); ++i) {
    out.push_back("child_label=" + p.children[i].label);
    lc += (i ? "+" : "") + p.children[i].label;
  }
  if (!p.children.empty()) out.push_back(lc);
}

void Words::word_strings(const Word& w, std::vector<std::string>& out) {
  const std::string lw = lower(w.text);
  out.push_back("word=" + lw);
  out.push_back("stem=" + stem(lw));
  out.push_back("word_pos=" + lw + "/" + w.pos);
}

void Words::static_entity(const std::string& an, const std::string& type, const std::string& color, const Push& push) {
  push(an + ".type=" + type);
  if (color != "na") push(an + ".color=" + color);
}

void Words::static_value(const std::string& an, const std::string& value, const Push& push) { push(an + "=" + value); }

}  // namespace hdcg::family
