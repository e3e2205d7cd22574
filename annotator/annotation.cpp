#include "annotator/annotation.h"

#include <algorithm>
#include <tuple>

namespace hdcg {

namespace {

void collect(const Phrase& p, PhrasePath& path, std::vector<PhrasePath>& out, bool post) {
  if (!post) out.push_back(path);
  for (size_t i = 0; i < p.children.size(); ++i) {
    path.push_back(static_cast<int>(i));
    collect(p.children[i], path, out, post);
    path.pop_back();
  }
  if (post) out.push_back(path);
}

// One item of a phrase: a word or a child phrase.
struct TreeItem {
  bool is_word = true;
  Word word;
  Phrase phrase;
};

std::vector<TreeItem> items_of(const Phrase& p) {
  std::vector<TreeItem> out;
  size_t wi = 0, ci = 0;
  for (bool w : p.effective_layout()) {
    TreeItem it;
    it.is_word = w;
    if (w) it.word = p.words[wi++];
    else it.phrase = p.children[ci++];
    out.push_back(std::move(it));
  }
  return out;
}

void set_items(Phrase& p, std::vector<TreeItem> items) {
  p.words.clear(), p.children.clear(), p.layout.clear();
  for (auto& it : items) {
    p.layout.push_back(it.is_word);
    if (it.is_word) p.words.push_back(std::move(it.word));
    else p.children.push_back(std::move(it.phrase));
  }
  p.normalise_layout();
}

// The child index of the phrase at item position `item` (counting the child phrases before it).
int child_index(const std::vector<TreeItem>& items, size_t item) {
  int n = 0;
  for (size_t i = 0; i < item; ++i) n += !items[i].is_word;
  return n;
}

// The item position of child `k` in its parent's items.
size_t item_of_child(const std::vector<TreeItem>& items, int k) {
  int n = -1;
  for (size_t i = 0; i < items.size(); ++i)
    if (!items[i].is_word && ++n == k) return i;
  throw TreeEditError("no such child phrase");
}

Phrase& at(Phrase& root, const PhrasePath& p) {
  Phrase* q = phrase_at_mut(root, p);
  if (!q) throw TreeEditError("no phrase at " + path_str(p) + " (the tree changed)");
  return *q;
}

using SpanKey = std::tuple<std::string, size_t, size_t>;  // label, first word, one past the last

// Every phrase with its label and word span, children first (P is Phrase or const Phrase).
template <class P>
void spans(P& p, size_t& pos, std::vector<std::pair<SpanKey, P*>>& out) {
  size_t start = pos;
  size_t ci = 0;
  for (bool w : p.effective_layout()) {
    if (w) ++pos;
    else spans(p.children[ci++], pos, out);
  }
  out.push_back({{p.label, start, pos}, &p});
}

}  // namespace

// [SECTION] Navigating a tree
std::vector<PhrasePath> phrase_paths(const Phrase& root) {
  std::vector<PhrasePath> out;
  PhrasePath p;
  collect(root, p, out, false);
  return out;
}

std::vector<PhrasePath> phrase_paths_postorder(const Phrase& root) {
  std::vector<PhrasePath> out;
  PhrasePath p;
  collect(root, p, out, true);
  return out;
}

std::optional<PhrasePath> parent_path(const PhrasePath& p) {
  if (p.empty()) return std::nullopt;
  return PhrasePath(p.begin(), p.end() - 1);
}

std::optional<PhrasePath> first_child_path(const Phrase& root, const PhrasePath& p) {
  const Phrase* q = phrase_at(root, p);
  if (!q || q->children.empty()) return std::nullopt;
  PhrasePath c = p;
  c.push_back(0);
  return c;
}

std::optional<PhrasePath> sibling_path(const Phrase& root, const PhrasePath& p, int step) {
  if (p.empty()) return std::nullopt;
  const Phrase* parent = phrase_at(root, *parent_path(p));
  if (!parent) return std::nullopt;
  int k = p.back() + step;
  if (k < 0 || static_cast<size_t>(k) >= parent->children.size()) return std::nullopt;
  PhrasePath s = p;
  s.back() = k;
  return s;
}

Phrase* phrase_at_mut(Phrase& root, const PhrasePath& path) { return const_cast<Phrase*>(phrase_at(root, path)); }

std::string path_str(const PhrasePath& p) {
  if (p.empty()) return "root";
  std::string s;
  for (int i : p) s += (s.empty() ? "" : ".") + std::to_string(i);
  return s;
}

// [SECTION] Tree edits
Phrase retag_word(const Phrase& root, const PhrasePath& p, int word, const std::string& pos) {
  if (pos.empty()) throw TreeEditError("a part-of-speech tag cannot be empty");
  if (pos.find_first_of(" ()") != std::string::npos) throw TreeEditError("a tag cannot contain spaces or brackets: '" + pos + "'");
  Phrase out = root;
  Phrase& q = at(out, p);
  if (word < 0 || static_cast<size_t>(word) >= q.words.size()) throw TreeEditError("no word " + std::to_string(word) + " in this phrase");
  q.words[static_cast<size_t>(word)].pos = pos;
  return out;
}

Phrase relabel_phrase(const Phrase& root, const PhrasePath& p, const std::string& label) {
  if (label.empty()) throw TreeEditError("a phrase label cannot be empty");
  if (label.find_first_of(" ()") != std::string::npos) throw TreeEditError("a label cannot contain spaces or brackets: '" + label + "'");
  Phrase out = root;
  at(out, p).label = label;
  return out;
}

Phrase group_items(const Phrase& root, const PhrasePath& p, int first, int last, const std::string& label, PhrasePath* made) {
  if (label.empty()) throw TreeEditError("the new phrase needs a label");
  Phrase out = root;
  Phrase& q = at(out, p);
  std::vector<TreeItem> items = items_of(q);
  if (first < 0 || last < first || static_cast<size_t>(last) >= items.size())
    throw TreeEditError("choose adjacent items of the phrase to group (" + std::to_string(items.size()) + " items)");
  TreeItem g;
  g.is_word = false;
  g.phrase.label = label;
  std::vector<TreeItem> inner(std::make_move_iterator(items.begin() + first), std::make_move_iterator(items.begin() + last + 1));
  set_items(g.phrase, std::move(inner));
  items.erase(items.begin() + first, items.begin() + last + 1);
  items.insert(items.begin() + first, std::move(g));
  int k = child_index(items, static_cast<size_t>(first));
  set_items(q, std::move(items));
  if (made) *made = p, made->push_back(k);
  return out;
}

Phrase dissolve_phrase(const Phrase& root, const PhrasePath& p) {
  if (p.empty()) throw TreeEditError("the root cannot be dissolved: it has no parent");
  Phrase out = root;
  Phrase& parent = at(out, *parent_path(p));
  std::vector<TreeItem> items = items_of(parent);
  size_t i = item_of_child(items, p.back());
  std::vector<TreeItem> inner = items_of(items[i].phrase);
  items.erase(items.begin() + static_cast<long>(i));
  items.insert(items.begin() + static_cast<long>(i), std::make_move_iterator(inner.begin()), std::make_move_iterator(inner.end()));
  set_items(parent, std::move(items));
  return out;
}

Phrase move_boundary(const Phrase& root, const PhrasePath& p, int side, bool grow, PhrasePath* moved) {
  if (p.empty()) throw TreeEditError("the root's edges are the sentence's: select a phrase inside it");
  if (side != -1 && side != 1) throw TreeEditError("side is -1 (left) or +1 (right)");
  Phrase out = root;
  PhrasePath pp = *parent_path(p);
  Phrase& parent = at(out, pp);
  std::vector<TreeItem> items = items_of(parent);
  size_t i = item_of_child(items, p.back());
  std::vector<TreeItem> inner = items_of(items[i].phrase);
  const char* edge = side < 0 ? "left" : "right";
  if (grow) {
    long j = static_cast<long>(i) + side;
    if (j < 0 || static_cast<size_t>(j) >= items.size())
      throw TreeEditError(std::string("nothing to the ") + edge + " of this phrase inside its parent");
    TreeItem taken = std::move(items[static_cast<size_t>(j)]);
    items.erase(items.begin() + j);
    if (side < 0) inner.insert(inner.begin(), std::move(taken)), --i;
    else inner.push_back(std::move(taken));
  } else {
    if (inner.size() < 2) throw TreeEditError("a phrase keeps at least one item: dissolve it instead");
    TreeItem given = side < 0 ? std::move(inner.front()) : std::move(inner.back());
    if (side < 0) inner.erase(inner.begin());
    else inner.pop_back();
    if (side < 0) items.insert(items.begin() + static_cast<long>(i), std::move(given)), ++i;
    else items.insert(items.begin() + static_cast<long>(i) + 1, std::move(given));
  }
  set_items(items[i].phrase, std::move(inner));
  int k = child_index(items, i);
  set_items(parent, std::move(items));
  if (moved) *moved = pp, moved->push_back(k);
  return out;
}

void transfer_annotation(const Phrase& from, Phrase& to) {
  std::vector<std::pair<SpanKey, const Phrase*>> old;
  size_t pos = 0;
  spans(from, pos, old);
  std::vector<std::pair<SpanKey, Phrase*>> now;
  pos = 0;
  spans(to, pos, now);
  auto copy = [](const Phrase& a, Phrase& b) {
    b.groundings = a.groundings;
    b.rules = a.rules;
    b.rules_override = a.rules_override;
    b.reviewed = a.reviewed;
  };
  // First the phrases with the same label and span; then a relabelled phrase (same span, the old one
  // unmatched) keeps its annotation too. Each old phrase gives its annotation once.
  std::vector<bool> used(old.size(), false), done(now.size(), false);
  for (int pass = 0; pass < 2; ++pass)
    for (size_t i = 0; i < now.size(); ++i) {
      if (done[i]) continue;
      for (size_t j = 0; j < old.size(); ++j) {
        if (used[j]) continue;
        const auto& [a, b] = std::pair{now[i].first, old[j].first};
        bool same_span = std::get<1>(a) == std::get<1>(b) && std::get<2>(a) == std::get<2>(b);
        if (!same_span || (pass == 0 && std::get<0>(a) != std::get<0>(b))) continue;
        copy(*old[j].second, *now[i].second);
        used[j] = done[i] = true;
        break;
      }
    }
}

Phrase tree_from_ptb(const Phrase& old, const std::string& text) {
  Phrase t = parse_ptb(text);
  transfer_annotation(old, t);
  return t;
}

// [SECTION] Annotation edits
void rederive(const Schema& s, const World& w, Phrase& root, const PhrasePath& p) {
  Phrase& q = at(root, p);
  if (!q.rules_override) q.rules = derived_rules(s, w, q);
  if (root.rules_override) return;
  std::vector<Rule> merged = derived_rules(s, w, root);
  root.visit_postorder([&](const Phrase& x) {
    if (&x == &root) return;
    for (const auto& r : x.rules)
      if (std::find(merged.begin(), merged.end(), r) == merged.end()) merged.push_back(r);
  });
  root.rules = std::move(merged);
}

Phrase set_grounding(const Schema& s, const World& w, const Phrase& root, const PhrasePath& p, const Constituent& c, bool on) {
  Phrase out = root;
  Phrase& q = at(out, p);
  auto it = std::find(q.groundings.begin(), q.groundings.end(), c);
  if (on && it == q.groundings.end()) {
    if (auto why = check_constituent(s, w, c)) throw TreeEditError(c.str() + ": " + *why);
    Constituent clean = c;
    clean.line = 0;
    q.groundings.push_back(std::move(clean));
  } else if (!on && it != q.groundings.end()) {
    q.groundings.erase(it);
  }
  q.reviewed = true;
  rederive(s, w, out, p);
  return out;
}

Phrase set_groundings(const Schema& s, const World& w, const Phrase& root, const PhrasePath& p, std::vector<Constituent> on) {
  for (const auto& c : on)
    if (auto why = check_constituent(s, w, c)) throw TreeEditError(c.str() + ": " + *why);
  Phrase out = root;
  Phrase& q = at(out, p);
  q.groundings.clear();
  for (auto& c : on) {
    c.line = 0;
    if (std::find(q.groundings.begin(), q.groundings.end(), c) == q.groundings.end()) q.groundings.push_back(std::move(c));
  }
  q.reviewed = true;
  rederive(s, w, out, p);
  return out;
}

Phrase override_rules(const Phrase& root, const PhrasePath& p, std::vector<Rule> rules) {
  Phrase out = root;
  Phrase& q = at(out, p);
  std::vector<Rule> unique;
  for (auto& r : rules)
    if (std::find(unique.begin(), unique.end(), r) == unique.end()) unique.push_back(std::move(r));
  q.rules = std::move(unique);
  q.rules_override = true;
  q.reviewed = true;
  return out;
}

Phrase clear_rules_override(const Schema& s, const World& w, const Phrase& root, const PhrasePath& p) {
  Phrase out = root;
  at(out, p).rules_override = false;
  rederive(s, w, out, p);
  return out;
}

Phrase mark_reviewed(const Phrase& root, const PhrasePath& p, bool reviewed) {
  Phrase out = root;
  at(out, p).reviewed = reviewed;
  return out;
}

}  // namespace hdcg
