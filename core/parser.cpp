#include "core/parser.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <set>

namespace hdcg {

namespace {
std::string lower(const std::string& s) {
  std::string o = s;
  for (char& c : o) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return o;
}
}  // namespace

std::string Pcfg::signature(const std::string& w) {
  bool digit = std::any_of(w.begin(), w.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  if (digit) return "UNK-num";
  if (!w.empty() && std::isupper(static_cast<unsigned char>(w[0]))) return "UNK-Cap";
  std::string l = lower(w);
  for (const char* suf : {"ing", "est", "ed", "ly", "er", "ion", "s"}) {
    size_t n = std::strlen(suf);
    if (l.size() > n + 2 && l.compare(l.size() - n, n, suf) == 0) return std::string("UNK-") + suf;
  }
  return "UNK";
}

int Pcfg::symbol(const std::string& s) const {
  auto it = symbol_index_.find(s);
  return it == symbol_index_.end() ? -1 : it->second;
}

void Pcfg::index() {
  symbol_index_.clear();
  for (size_t i = 0; i < symbols.size(); ++i) symbol_index_[symbols[i]] = static_cast<int>(i);
}

Pcfg Pcfg::estimate(const std::vector<const Phrase*>& trees) {
  Pcfg g;
  auto sym = [&](const std::string& s, bool tag) {
    auto it = g.symbol_index_.find(s);
    if (it != g.symbol_index_.end()) return it->second;
    int id = static_cast<int>(g.symbols.size());
    g.symbols.push_back(s);
    g.is_tag.push_back(tag);
    g.symbol_index_[s] = id;
    return id;
  };
  std::map<std::tuple<int, int, int>, double> bin;
  std::map<std::pair<int, int>, double> un;
  std::map<int, double> parent_total;
  std::map<std::pair<std::string, int>, double> lex;
  std::map<int, double> tag_total;
  std::map<std::string, double> word_count;
  std::map<int, double> root_count;
  std::function<void(const Phrase&)> walk = [&](const Phrase& p) {
    int a = sym(p.label, false);
    std::vector<int> items;
    size_t wi = 0, ci = 0;
    for (bool is_word : p.effective_layout()) {
      if (is_word) {
        const Word& w = p.words[wi++];
        int t = sym(w.pos, true);
        lex[{lower(w.text), t}] += 1;
        tag_total[t] += 1;
        word_count[lower(w.text)] += 1;
        items.push_back(t);
      } else {
        const Phrase& c = p.children[ci++];
        walk(c);
        items.push_back(sym(c.label, false));
      }
    }
    if (items.size() == 1 && items[0] == a) {
      // A -> A (a phrase whose one item is a phrase of its own label) adds nothing: not a rule.
    } else if (items.size() == 1) {
      un[{a, items[0]}] += 1;
      parent_total[a] += 1;
    } else if (items.size() >= 2) {
      int parent = a;
      int at = sym("@" + p.label, false);
      for (size_t k = 0; k + 2 < items.size(); ++k) {
        bin[{parent, items[k], at}] += 1;
        parent_total[parent] += 1;
        parent = at;
      }
      bin[{parent, items[items.size() - 2], items.back()}] += 1;
      parent_total[parent] += 1;
    }
  };
  for (const Phrase* t : trees) {
    walk(*t);
    root_count[sym(t->label, false)] += 1;
  }
  for (const auto& [k, c] : bin)
    g.binary.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), std::log(c / parent_total[std::get<0>(k)])});
  for (const auto& [k, c] : un) g.unary.push_back({k.first, k.second, std::log(c / parent_total[k.first])});
  for (const auto& [k, c] : lex) g.lexicon[k.first].push_back({k.second, std::log(c / tag_total[k.second])});
  // Unknown words: the tags of words seen once, by signature, add-one smoothed over open-class tags.
  std::map<std::string, std::map<int, double>> sig;
  std::map<int, double> hapax_by_tag;
  for (const auto& [k, c] : lex)
    if (word_count[k.first] == 1) sig[signature(k.first)][k.second] += 1, hapax_by_tag[k.second] += 1;
  std::set<int> open;
  for (const auto& [t, c] : hapax_by_tag) open.insert(t);
  for (const char* t : {"NN", "NNS", "JJ", "VB", "RB"})
    if (g.symbol_index_.count(t)) open.insert(g.symbol_index_[t]);
  std::set<std::string> sigs = {"UNK", "UNK-num", "UNK-Cap", "UNK-ing", "UNK-est", "UNK-ed", "UNK-ly", "UNK-er", "UNK-ion", "UNK-s"};
  for (const auto& s : sigs) {
    double total = 0;
    for (int t : open) total += sig[s][t] + 1;
    for (int t : open) {
      // P(sig | tag) ∝ P(tag | sig) / P(tag): use the tag's share of the smoothed hapax mass.
      double p_tag_sig = (sig[s][t] + 1) / total;
      double p_unk_tag = (hapax_by_tag[t] + 1) / (tag_total[t] + 2);
      g.signatures[s].push_back({t, std::log(p_tag_sig * p_unk_tag)});
    }
  }
  double roots = 0;
  for (const auto& [a, c] : root_count) roots += c;
  for (const auto& [a, c] : root_count) g.roots.push_back({a, std::log(c / roots)});
  return g;
}

namespace {

struct Entry {
  double lp;
  int kind;  // 0 word, 1 unary, 2 binary
  int rule;  // index into unary/binary; for words the tag
  int split, kl, kr;
};

void push_k(std::vector<Entry>& list, const Entry& e, size_t k) {
  if (list.size() < k) {
    list.push_back(e);
  } else if (e.lp > list.back().lp) {
    list.back() = e;
  } else {
    return;
  }
  for (size_t i = list.size() - 1; i > 0 && list[i].lp > list[i - 1].lp; --i) std::swap(list[i], list[i - 1]);
}

}  // namespace

std::string Pcfg::length_problem(size_t words) {
  if (words <= kMaxWords) return "";
  return "the sentence has " + std::to_string(words) + " words; the parser takes at most " + std::to_string(kMaxWords) +
         " (Pcfg::kMaxWords): split it, or give the tree in PTB brackets";
}

std::vector<Pcfg::Parse> Pcfg::parse(const std::vector<std::string>& raw, int n) const {
  if (std::string why = length_problem(raw.size()); !why.empty()) throw std::length_error(why);
  const size_t N = raw.size(), S = symbols.size(), K = static_cast<size_t>(std::max(n, 1));
  std::vector<Parse> out;
  if (N == 0 || S == 0) return out;
  // chart[(i * (N + 1) + j) * S + a]: k best of symbol a over words i..j-1.
  std::vector<std::vector<Entry>> chart((N + 1) * (N + 1) * S);
  auto cell = [&](size_t i, size_t j, int a) -> std::vector<Entry>& { return chart[(i * (N + 1) + j) * S + static_cast<size_t>(a)]; };
  auto unary_closure = [&](size_t i, size_t j) {
    for (int round = 0; round < 3; ++round) {
      bool changed = false;
      for (size_t r = 0; r < unary.size(); ++r) {
        const Unary& u = unary[r];
        auto& child = cell(i, j, u.child);
        auto& parent = cell(i, j, u.parent);
        for (size_t k = 0; k < child.size(); ++k) {
          Entry e{child[k].lp + u.log_p, 1, static_cast<int>(r), 0, static_cast<int>(k), 0};
          // Skip entries already derived through this very rule and child entry.
          bool dup = false;
          for (const auto& x : parent) dup |= x.kind == 1 && x.rule == e.rule && x.kl == e.kl;
          if (dup) continue;
          size_t before = parent.size();
          double worst = parent.empty() ? 0 : parent.back().lp;
          push_k(parent, e, K);
          changed |= parent.size() != before || e.lp > worst;
        }
      }
      if (!changed) break;
    }
  };
  for (size_t i = 0; i < N; ++i) {
    std::string w = lower(raw[i]);
    auto it = lexicon.find(w);
    const auto* tags = it != lexicon.end() ? &it->second : nullptr;
    if (!tags) {
      auto s = signatures.find(signature(raw[i]));
      if (s == signatures.end()) s = signatures.find("UNK");
      if (s != signatures.end()) tags = &s->second;
    }
    if (tags)
      for (const auto& [t, lp] : *tags) push_k(cell(i, i + 1, t), Entry{lp, 0, t, 0, 0, 0}, K);
    unary_closure(i, i + 1);
  }
  for (size_t len = 2; len <= N; ++len) {
    for (size_t i = 0; i + len <= N; ++i) {
      size_t j = i + len;
      for (size_t r = 0; r < binary.size(); ++r) {
        const Binary& b = binary[r];
        for (size_t m = i + 1; m < j; ++m) {
          const auto& L = cell(i, m, b.left);
          if (L.empty()) continue;
          const auto& R = cell(m, j, b.right);
          if (R.empty()) continue;
          auto& P = cell(i, j, b.parent);
          for (size_t kl = 0; kl < L.size(); ++kl)
            for (size_t kr = 0; kr < R.size(); ++kr)
              push_k(P, Entry{b.log_p + L[kl].lp + R[kr].lp, 2, static_cast<int>(r), static_cast<int>(m),
                              static_cast<int>(kl), static_cast<int>(kr)},
                     K);
        }
      }
      unary_closure(i, j);
    }
  }
  // Roots, with their prior.
  struct Top {
    double lp;
    int a, k;
  };
  std::vector<Top> tops;
  for (const auto& [a, lp] : roots) {
    const auto& c = cell(0, N, a);
    for (size_t k = 0; k < c.size(); ++k) tops.push_back({c[k].lp + lp, a, static_cast<int>(k)});
  }
  std::sort(tops.begin(), tops.end(), [](const Top& x, const Top& y) { return x.lp > y.lp; });
  // Rebuild: items of a phrase in order; @-symbols spliced into their parent.
  // A derivation has at most 2N - 1 binary/word steps and, per span, fewer unary steps than symbols;
  // deeper means a cycle of back-pointers through unary rules: refused, never a stack overflow.
  const size_t max_depth = 2 * N * (S + 1) + 2;
  size_t depth = 0;
  std::function<void(size_t, size_t, int, int, Phrase&)> build = [&](size_t i, size_t j, int a, int k, Phrase& into) {
    if (++depth > max_depth) throw std::runtime_error("parse: a cycle of unary rules in the grammar (a derivation deeper than " +
                                                       std::to_string(max_depth) + " steps)");
    struct Leave {
      size_t& d;
      ~Leave() { --d; }
    } leave{depth};
    const Entry& e = cell(i, j, a)[static_cast<size_t>(k)];
    auto add_item = [&](size_t ii, size_t jj, int sym, int kk) {
      if (is_tag[static_cast<size_t>(sym)]) {
        const Entry& we = cell(ii, jj, sym)[static_cast<size_t>(kk)];
        if (we.kind == 0) {
          into.words.push_back({raw[ii], symbols[static_cast<size_t>(sym)]});
          into.layout.push_back(true);
          return;
        }
      }
      if (symbols[static_cast<size_t>(sym)][0] == '@') {
        build(ii, jj, sym, kk, into);
        return;
      }
      Phrase child;
      child.label = symbols[static_cast<size_t>(sym)];
      build(ii, jj, sym, kk, child);
      child.normalise_layout();
      into.children.push_back(std::move(child));
      into.layout.push_back(false);
    };
    if (e.kind == 0) {
      into.words.push_back({raw[i], symbols[static_cast<size_t>(a)]});
      into.layout.push_back(true);
    } else if (e.kind == 1) {
      add_item(i, j, unary[static_cast<size_t>(e.rule)].child, e.kl);
    } else {
      const Binary& b = binary[static_cast<size_t>(e.rule)];
      add_item(i, static_cast<size_t>(e.split), b.left, e.kl);
      add_item(static_cast<size_t>(e.split), j, b.right, e.kr);
    }
  };
  std::set<std::string> seen;
  for (const auto& t : tops) {
    if (out.size() >= K) break;
    Parse p;
    p.tree.label = symbols[static_cast<size_t>(t.a)];
    build(0, N, t.a, t.k, p.tree);
    p.tree.normalise_layout();
    p.log_prob = t.lp;
    std::string key = to_ptb(p.tree);
    if (!seen.insert(key).second) continue;  // the same tree by another derivation
    out.push_back(std::move(p));
  }
  return out;
}

namespace {
void brackets(const Phrase& p, size_t& pos, std::multiset<std::tuple<std::string, size_t, size_t>>& out) {
  size_t start = pos, ci = 0;
  for (bool w : p.effective_layout()) {
    if (w) ++pos;
    else brackets(p.children[ci++], pos, out);
  }
  out.insert({p.label, start, pos});
}
}  // namespace

BracketScore score_brackets(const Phrase& predicted, const Phrase& gold) {
  std::multiset<std::tuple<std::string, size_t, size_t>> a, b;
  size_t pa = 0, pb = 0;
  brackets(predicted, pa, a);
  brackets(gold, pb, b);
  BracketScore s;
  s.predicted = static_cast<int>(a.size());
  s.gold = static_cast<int>(b.size());
  for (const auto& x : a) {
    auto it = b.find(x);
    if (it != b.end()) ++s.matched, b.erase(it);
  }
  return s;
}

std::string Pcfg::most_likely_tag(const std::string& w) const {
  auto pick = [&](const std::vector<std::pair<int, double>>& v) {
    auto it = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    return symbols[static_cast<size_t>(it->first)];
  };
  if (auto it = lexicon.find(w); it != lexicon.end() && !it->second.empty()) return pick(it->second);
  if (auto it = signatures.find(signature(w)); it != signatures.end() && !it->second.empty()) return pick(it->second);
  return "NN";
}

Phrase Pcfg::flat_tree(const std::vector<std::string>& words) const {
  Phrase t;
  t.label = "VP";
  for (const auto& w : words) t.words.push_back({w, most_likely_tag(w), 0});
  return t;
}

}  // namespace hdcg
