#include "core/parser.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>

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

namespace {

// The grammar's label of a phrase: a PP led by "to" is a category of its own, "PP|to" (a goal or a
// superlative's complement, "to the lab"), so that where it attaches is learnt apart from other PPs (a
// verb takes one to-PP, "go (down the hall) (to the kitchen)"; "the nearest stairs (to the lab)" keeps
// its own in the NP). Parses give the phrase its label back (tree_label).
std::string grammar_label(const Phrase& p) {
  if (p.label != "PP") return p.label;
  const std::vector<bool> layout = p.effective_layout();
  if (layout.empty() || !layout.front() || p.words.empty()) return p.label;
  return lower(p.words.front().text) == "to" ? "PP|to" : p.label;
}

std::string tree_label(const std::string& symbol) { return symbol.substr(0, symbol.find('|')); }

}  // namespace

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
    int a = sym(grammar_label(p), false);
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
        items.push_back(sym(grammar_label(c), false));
      }
    }
    if (items.size() == 1 && items[0] == a) {
      // A -> A (a phrase whose one item is a phrase of its own label) adds nothing: not a rule.
    } else if (items.size() == 1) {
      un[{a, items[0]}] += 1;
      parent_total[a] += 1;
    } else if (items.size() >= 2) {
      int parent = a;
      int at = sym("@" + grammar_label(p), false);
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

std::vector<Pcfg::Parse> Pcfg::parse(const std::vector<std::string>& raw, int n, size_t memory_budget) const {
  return chart_parse(raw, n, nullptr, memory_budget);
}

std::vector<Pcfg::Parse> Pcfg::chart_parse(const std::vector<std::string>& raw, int n, const Backoff* backoff,
                                           size_t memory_budget) const {
  if (std::string why = length_problem(raw.size()); !why.empty()) throw std::length_error(why);
  const size_t N = raw.size(), S = symbols.size(), K = static_cast<size_t>(std::max(n, 1));
  std::vector<Parse> out;
  if (N == 0 || S == 0) return out;
  // Binary rules: the grammar's, then the backoff's (index binary.size() + k).
  const size_t n_binary = binary.size() + (backoff ? backoff->binary.size() : 0);
  auto rule_binary = [&](int r) -> const Binary& {
    return static_cast<size_t>(r) < binary.size() ? binary[static_cast<size_t>(r)] : backoff->binary[static_cast<size_t>(r) - binary.size()];
  };
  auto rule_unary = [&](int r) -> const Unary& { return unary[static_cast<size_t>(r)]; };
  std::vector<std::vector<int>> by_left(S);  // binary rules by their left child
  for (size_t r = 0; r < n_binary; ++r) {
    const Binary& b = rule_binary(static_cast<int>(r));
    if (b.left >= 0 && static_cast<size_t>(b.left) < S) by_left[static_cast<size_t>(b.left)].push_back(static_cast<int>(r));
  }
  // chart[(i * (N + 1) + j) * S + a]: k best of symbol a over words i..j-1. Its lists and their
  // entries are counted against the budget as they grow (in chunks, not per entry).
  MemoryMeter meter(memory_budget);
  auto what = [&] {
    return "parse: the chart of " + std::to_string(N) + " words x " + std::to_string(S) + " symbols with the " + std::to_string(K) +
           " best parses";
  };
  meter.need((N + 1) * (N + 1) * S * sizeof(std::vector<Entry>), what);
  size_t entries = 0, counted = 0;
  auto push = [&](std::vector<Entry>& list, const Entry& e) {
    size_t before = list.size();
    push_k(list, e, K);
    if (list.size() > before && ++entries > counted) {
      meter.need(65536 * sizeof(Entry), what);
      counted += 65536;
    }
  };
  std::vector<std::vector<Entry>> chart((N + 1) * (N + 1) * S);
  auto cell = [&](size_t i, size_t j, int a) -> std::vector<Entry>& { return chart[(i * (N + 1) + j) * S + static_cast<size_t>(a)]; };
  // Whether the unary chain below entry k of `sym` over i..j passes through `target`: a derivation
  // X -> Y -> X over one span is the same tree padded by a cycle, and is not added.
  auto unary_chain_has = [&](size_t i, size_t j, int sym, int k, int target) {
    for (size_t steps = 0; steps <= S; ++steps) {
      if (sym == target) return true;
      const auto& list = cell(i, j, sym);
      if (static_cast<size_t>(k) >= list.size() || list[static_cast<size_t>(k)].kind != 1) return false;
      const Entry& e = list[static_cast<size_t>(k)];
      sym = unary[static_cast<size_t>(e.rule)].child;
      k = e.kl;
    }
    return true;
  };
  auto unary_closure = [&](size_t i, size_t j) {
    for (int round = 0; round < 3; ++round) {
      bool changed = false;
      for (size_t r = 0; r < unary.size(); ++r) {
        const Unary& u = unary[r];
        auto& child = cell(i, j, u.child);
        auto& parent = cell(i, j, u.parent);
        for (size_t k = 0; k < child.size(); ++k) {
          if (unary_chain_has(i, j, u.child, static_cast<int>(k), u.parent)) continue;
          Entry e{child[k].lp + u.log_p, 1, static_cast<int>(r), 0, static_cast<int>(k), 0};
          // Skip entries already derived through this very rule and child entry.
          bool dup = false;
          for (const auto& x : parent) dup |= x.kind == 1 && x.rule == e.rule && x.kl == e.kl;
          if (dup) continue;
          size_t before = parent.size();
          double worst = parent.empty() ? 0 : parent.back().lp;
          push(parent, e);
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
      for (const auto& [t, lp] : *tags) push(cell(i, i + 1, t), Entry{lp, 0, t, 0, 0, 0});
    if (backoff)
      for (const auto& [t, lp] : backoff->word_tags[i]) push(cell(i, i + 1, t), Entry{lp, 0, t, 0, 0, 0});
    unary_closure(i, i + 1);
  }
  for (size_t len = 2; len <= N; ++len) {
    for (size_t i = 0; i + len <= N; ++i) {
      size_t j = i + len;
      for (size_t m = i + 1; m < j; ++m)
        for (size_t left = 0; left < S; ++left) {
          const auto& L = cell(i, m, static_cast<int>(left));
          if (L.empty()) continue;
          for (int r : by_left[left]) {
          const Binary& b = rule_binary(r);
          const auto& R = cell(m, j, b.right);
          if (R.empty()) continue;
          auto& P = cell(i, j, b.parent);
          // L and R are sorted best first: once a pair cannot enter a full list, nor can any after it
          // (so n-best costs about K log K pairs a rule, not K^2).
          for (size_t kl = 0; kl < L.size(); ++kl) {
            if (P.size() >= K && b.log_p + L[kl].lp + R[0].lp <= P.back().lp) break;
            for (size_t kr = 0; kr < R.size(); ++kr) {
              double lp = b.log_p + L[kl].lp + R[kr].lp;
              if (P.size() >= K && lp <= P.back().lp) break;
              push(P, Entry{lp, 2, static_cast<int>(r), static_cast<int>(m), static_cast<int>(kl), static_cast<int>(kr)});
            }
          }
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
  std::function<void(size_t, size_t, int, int, Phrase&)> build;
  // Adds the item (symbol `sym`, entry kk over words ii..jj-1) to `into`: a word, a child phrase, or an
  // @-symbol's items spliced in.
  std::function<void(size_t, size_t, int, int, Phrase&)> add_item = [&](size_t ii, size_t jj, int sym, int kk, Phrase& into) {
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
    child.label = tree_label(symbols[static_cast<size_t>(sym)]);
    build(ii, jj, sym, kk, child);
    child.normalise_layout();
    into.children.push_back(std::move(child));
    into.layout.push_back(false);
  };
  build = [&](size_t i, size_t j, int a, int k, Phrase& into) {
    if (++depth > max_depth) throw std::runtime_error("parse: a cycle of unary rules in the grammar (a derivation deeper than " +
                                                       std::to_string(max_depth) + " steps)");
    struct Leave {
      size_t& d;
      ~Leave() { --d; }
    } leave{depth};
    const Entry& e = cell(i, j, a)[static_cast<size_t>(k)];
    if (e.kind == 0) {
      into.words.push_back({raw[i], symbols[static_cast<size_t>(a)]});
      into.layout.push_back(true);
    } else if (e.kind == 1) {
      add_item(i, j, rule_unary(e.rule).child, e.kl, into);
    } else {
      const Binary& b = rule_binary(e.rule);
      add_item(i, static_cast<size_t>(e.split), b.left, e.kl, into);
      add_item(static_cast<size_t>(e.split), j, b.right, e.kr, into);
    }
  };
  // Fragments: when no root spans the sentence, the most probable cover by chart items (phrases or
  // tagged words), each paying backoff->fragment_log_p, joined under the most probable root label.
  if (tops.empty() && backoff && !roots.empty()) {
    std::vector<double> best(N + 1, -std::numeric_limits<double>::infinity());
    std::vector<std::pair<size_t, int>> from(N + 1, {0, -1});  // (start, symbol) of the last fragment
    best[0] = 0;
    for (size_t j = 1; j <= N; ++j)
      for (size_t i = 0; i < j; ++i) {
        if (!std::isfinite(best[i])) continue;
        for (size_t a = 0; a < S; ++a) {
          const auto& c = cell(i, j, static_cast<int>(a));
          if (c.empty() || symbols[a][0] == '@') continue;
          double v = best[i] + c[0].lp + backoff->fragment_log_p;
          if (v > best[j]) best[j] = v, from[j] = {i, static_cast<int>(a)};
        }
      }
    if (std::isfinite(best[N])) {
      auto root = std::max_element(roots.begin(), roots.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
      Parse p;
      p.tree.label = tree_label(symbols[static_cast<size_t>(root->first)]);
      std::vector<std::pair<size_t, int>> pieces;
      for (size_t j = N; j > 0; j = from[j].first) pieces.push_back({j, from[j].second});
      std::reverse(pieces.begin(), pieces.end());
      size_t start = 0;
      for (const auto& [end, a] : pieces) {
        add_item(start, end, a, 0, p.tree);
        start = end;
      }
      p.tree.normalise_layout();
      p.log_prob = best[N] + root->second;
      p.fallback = "fragments";
      out.push_back(std::move(p));
    }
    return out;
  }
  std::set<std::string> seen;
  for (const auto& t : tops) {
    if (out.size() >= K) break;
    Parse p;
    p.tree.label = tree_label(symbols[static_cast<size_t>(t.a)]);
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

namespace hdcg {

const char* Pcfg::filler_tag(const std::string& w) {
  static const std::map<std::string, const char*> fillers = {
      {"please", "UH"}, {"kindly", "UH"}, {"okay", "UH"}, {"ok", "UH"}, {"hey", "UH"},
      {"now", "RB"},    {"then", "RB"},   {"just", "RB"}, {"also", "RB"}, {"quickly", "RB"}, {"carefully", "RB"}};
  auto it = fillers.find(w);
  return it == fillers.end() ? nullptr : it->second;
}

namespace {

// A request opening the sentence ("could you", "i want you to", ...): its words with their tags; empty when none.
std::vector<std::pair<std::string, std::string>> request_opening(const std::vector<std::string>& w) {
  static const std::vector<std::vector<std::pair<std::string, std::string>>> openings = {
      {{"i", "PRP"}, {"would", "MD"}, {"like", "VB"}, {"you", "PRP"}, {"to", "TO"}},
      {{"i", "PRP"}, {"want", "VBP"}, {"you", "PRP"}, {"to", "TO"}},
      {{"i", "PRP"}, {"need", "VBP"}, {"you", "PRP"}, {"to", "TO"}},
      {{"i", "PRP"}, {"would", "MD"}, {"like", "VB"}, {"to", "TO"}},
      {{"i", "PRP"}, {"want", "VBP"}, {"to", "TO"}},
      {{"could", "MD"}, {"you", "PRP"}}, {{"can", "MD"}, {"you", "PRP"}}, {{"would", "MD"}, {"you", "PRP"}},
      {{"will", "MD"}, {"you", "PRP"}}};
  for (const auto& o : openings) {
    if (w.size() <= o.size()) continue;
    bool same = true;
    for (size_t i = 0; i < o.size() && same; ++i) same = w[i] == o[i].first;
    if (same) return o;
  }
  return {};
}

// Puts `w` into the tree at word position `at`: into the shallowest phrase that has a boundary there.
void insert_word(Phrase& p, size_t at, const Word& w) {
  std::vector<bool> layout = p.effective_layout();
  size_t pos = 0, wi = 0, ci = 0, idx = 0;
  for (; idx < layout.size() && pos < at; ++idx) {
    if (layout[idx]) {
      ++pos, ++wi;
      continue;
    }
    size_t len = p.children[ci].word_count();
    if (at < pos + len) {
      insert_word(p.children[ci], at - pos, w);
      return;
    }
    pos += len, ++ci;
  }
  layout.insert(layout.begin() + static_cast<long>(idx), true);
  p.words.insert(p.words.begin() + static_cast<long>(wi), w);
  p.layout = std::move(layout);
  p.normalise_layout();
}

}  // namespace

Pcfg::Backoff Pcfg::backoff(const std::vector<std::string>& words) const {
  Backoff b;
  b.fragment_log_p = std::log(kFragment);
  // Rules: for each phrase label A, the items seen under it (A's and @A's rules); any unseen
  // A -> X Y, A -> X @A, @A -> X @A, @A -> X Y among them is allowed at kBackoffRule.
  std::map<int, std::set<int>> items;
  std::set<std::tuple<int, int, int>> have;
  auto base = [&](int sym) {
    const std::string& s = symbols[static_cast<size_t>(sym)];
    return s[0] == '@' ? symbol(s.substr(1)) : sym;
  };
  for (const auto& r : binary) {
    have.insert({r.parent, r.left, r.right});
    int a = base(r.parent);
    if (a < 0) continue;
    items[a].insert(r.left);
    if (symbols[static_cast<size_t>(r.right)][0] != '@') items[a].insert(r.right);
  }
  for (const auto& u : unary) items[base(u.parent)].insert(u.child);
  const double lp = std::log(kBackoffRule);
  for (const auto& [a, xs] : items) {
    if (a < 0) continue;
    int at = symbol("@" + symbols[static_cast<size_t>(a)]);
    for (int x : xs)
      for (int y : xs) {
        auto add = [&](int parent, int left, int right) {
          if (parent >= 0 && right >= 0 && !have.count({parent, left, right})) b.binary.push_back({parent, left, right, lp});
        };
        add(a, x, y);
        add(at, x, y);
      }
    if (at >= 0)
      for (int x : xs) {
        if (!have.count({a, x, at})) b.binary.push_back({a, x, at, lp});
        if (!have.count({at, x, at})) b.binary.push_back({at, x, at, lp});
      }
  }
  // Words: the tags of known words with the same stem, and the open-class tags of the signature.
  std::map<std::string, std::vector<const std::vector<std::pair<int, double>>*>> by_stem;
  for (const auto& [w, tags] : lexicon) by_stem[snowball_stem(w)].push_back(&tags);
  const double tag_lp = std::log(kBackoffTag);
  static const std::set<std::string> open = {"NN", "NNS", "NNP", "JJ", "JJR", "JJS", "VB", "VBD", "VBG", "VBN", "VBP", "VBZ", "RB", "RBR", "RBS", "RP"};
  b.word_tags.resize(words.size());
  for (size_t i = 0; i < words.size(); ++i) {
    std::string w = lower(words[i]);
    if (auto it = by_stem.find(snowball_stem(w)); it != by_stem.end())
      for (const auto* tags : it->second)
        for (const auto& [t, l] : *tags) b.word_tags[i].push_back({t, l + tag_lp});
    // Open-class tags only for a word the lexicon does not know or knows in open classes only ("far"
    // as RB may be JJ; "the" stays DT).
    auto known = lexicon.find(w);
    bool open_word = known == lexicon.end() || std::all_of(known->second.begin(), known->second.end(), [&](const auto& t) {
                       return open.count(symbols[static_cast<size_t>(t.first)]) > 0;
                     });
    auto s = signatures.find(signature(words[i]));
    if (s == signatures.end()) s = signatures.find("UNK");
    if (open_word && s != signatures.end())
      for (const auto& [t, l] : s->second) b.word_tags[i].push_back({t, l + 2 * tag_lp});
  }
  // One entry per tag (the best), and none the lexicon or the signature already gives the word: duplicates
  // would fill the k-best lists with copies of one tree.
  for (size_t i = 0; i < words.size(); ++i) {
    std::map<int, double> best;
    for (const auto& [t, l] : b.word_tags[i]) {
      auto it = best.find(t);
      if (it == best.end() || l > it->second) best[t] = l;
    }
    std::string w = lower(words[i]);
    const std::vector<std::pair<int, double>>* given = nullptr;
    if (auto it = lexicon.find(w); it != lexicon.end()) given = &it->second;
    else if (auto s = signatures.find(signature(words[i])); s != signatures.end()) given = &s->second;
    else if (auto u = signatures.find("UNK"); u != signatures.end()) given = &u->second;
    if (given)
      for (const auto& [t, l] : *given) best.erase(t);
    b.word_tags[i].assign(best.begin(), best.end());
  }
  // Bounded: at most kMaxBackoffRules unseen rules (in the order of the labels' symbol ids).
  if (b.binary.size() > kMaxBackoffRules) b.binary.resize(kMaxBackoffRules);
  return b;
}

std::vector<Pcfg::Parse> Pcfg::parse_robust(const std::vector<std::string>& words, int n, size_t memory_budget) const {
  std::vector<Parse> exact = parse(words, n, memory_budget);
  if (!exact.empty() || words.empty()) return exact;
  // Fillers set aside (their positions in the sentence kept), the rest parsed.
  std::vector<std::string> kept;
  std::vector<std::pair<size_t, Word>> fillers;
  auto tag_of = [&](const std::string& w, const char* fallback) {  // the lexicon's tag, else the filler's own
    return lexicon.count(w) ? most_likely_tag(w) : std::string(fallback);
  };
  std::vector<std::string> lowered;
  for (const auto& w : words) lowered.push_back(lower(w));
  const auto opening = request_opening(lowered);
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& w = lowered[i];
    if (i < opening.size()) {
      fillers.push_back({i, Word{words[i], opening[i].second, 0}});
    } else if (const char* t = filler_tag(w); t && words.size() > 1) {
      fillers.push_back({i, Word{words[i], tag_of(w, t), 0}});
    } else {
      kept.push_back(words[i]);
    }
  }
  if (kept.empty()) {  // nothing but fillers: parse them as words
    kept = words;
    fillers.clear();
  }
  auto put_back = [&](std::vector<Parse>& ps) {
    for (auto& p : ps)
      for (const auto& [at, w] : fillers) insert_word(p.tree, at, w);
  };
  if (!fillers.empty()) {
    std::vector<Parse> ps = parse(kept, n, memory_budget);
    if (!ps.empty()) {
      put_back(ps);
      for (auto& p : ps) p.fallback = "filler words set aside";
      return ps;
    }
  }
  Backoff b = backoff(kept);
  // The smoothed chart is dense: its n best are kept to at most kBackoffBest (the cost grows with its square).
  std::vector<Parse> ps = chart_parse(kept, std::min(n, kBackoffBest), &b, memory_budget);
  put_back(ps);
  for (auto& p : ps)
    if (p.fallback.empty()) p.fallback = "smoothed grammar";
  if (ps.empty()) {  // a grammar with no root label at all (estimated from no trees): the flat tree
    Parse p{flat_tree(words), -std::numeric_limits<double>::infinity(), "flat tree"};
    ps.push_back(std::move(p));
  }
  return ps;
}

}  // namespace hdcg
