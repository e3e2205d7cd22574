// probe.h — test helpers shared by the feature families' tests: a phrase's features for one constituent.
#pragma once

#include <stdexcept>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "core/features.h"

namespace hdcg::test {

// The grounding feature names of `constituent` in the phrase `ptb`, with no children.
struct FeatureProbe {
  const SymbolSpace& sp;
  const CompiledSpace& cs;
  Vocab& lang;
  const Vocab& ground;
  FactorModel m;
  Workspace ws;
  std::set<std::string> operator()(const char* ptb, const char* constituent) {
    Phrase p = parse_ptb(ptb);
    PhraseFeatures pf = phrase_features(p, growing(lang), cs);
    begin_phrase(m, cs, pf, ws);
    begin_context(cs, {}, ws);
    item_features(cs, sp.find(parse_constituent(constituent)), ws);
    std::set<std::string> out;
    for (int g : ws.feats) out.insert(ground[g]);
    return out;
  }
};

// A world's set-valued space and its features, probed phrase by phrase: `phrase` sets up a phrase and
// the constituents its children expressed, `has` tells whether a constituent gets a feature there.
struct SetProbe {
  SymbolSpace sp;
  Vocab lang, ground;
  CompiledSpace cs;
  FactorModel m;
  Workspace ws;
  SetProbe(const Schema& s, const World& w) : sp(SymbolSpace::build(s, w)), cs(CompiledSpace::symbols(s, w, sp, growing(ground))) {}
  int id(const char* c) const { return sp.find(parse_constituent(c)); }
  void phrase(const char* ptb, const std::vector<std::vector<const char*>>& children) {
    begin_phrase(m, cs, phrase_features(parse_ptb(ptb), growing(lang), cs), ws);
    std::vector<std::vector<int>> sets;
    for (const auto& c : children) {
      sets.emplace_back();
      for (const char* k : c) {
        const int i = id(k);
        if (i < 0) throw std::invalid_argument(std::string("SetProbe: ") + k + " is not in the space");  // not a child to index with
        sets.back().push_back(i);
      }
    }
    std::vector<const std::vector<int>*> ptrs;
    for (const auto& v : sets) ptrs.push_back(&v);
    begin_context(cs, ptrs, ws);
  }
  bool has(const char* c, const std::string& f) {
    const int i = id(c);
    if (i < 0) throw std::invalid_argument(std::string("SetProbe: ") + c + " is not in the space");
    item_features(cs, i, ws);
    int g = ground.find(f);
    return g >= 0 && std::find(ws.feats.begin(), ws.feats.end(), g) != ws.feats.end();
  }
};

}  // namespace hdcg::test
