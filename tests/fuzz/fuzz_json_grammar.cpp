// Native JSON grammars (hdcg-grammar): read, write, and parse a short sentence
// with the grammar read.
//
// Bound: the parse runs only for grammars whose log probabilities are all
// finite and at most 0 (as estimate() writes them). A unary cycle with
// log p > 0 makes the parser's unary closure grow without end (a known open
// finding: stack overflow in Pcfg::parse); with the bound, the target keeps
// finding other things.
#include <cmath>

#include "core/parser.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

namespace {
bool probabilities(const Pcfg& g) {
  auto ok = [](double lp) { return std::isfinite(lp) && lp <= 0; };
  for (const auto& r : g.binary)
    if (!ok(r.log_p)) return false;
  for (const auto& r : g.unary)
    if (!ok(r.log_p)) return false;
  for (const auto* table : {&g.lexicon, &g.signatures})
    for (const auto& [w, list] : *table)
      for (const auto& [t, lp] : list)
        if (!ok(lp)) return false;
  for (const auto& [a, lp] : g.roots)
    if (!ok(lp)) return false;
  return true;
}
}  // namespace

int fuzz_json_grammar(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  accepted([&] {
    Pcfg g = grammar_from_json_text(input_path("fuzz_grammar.json"), *text);
    grammar_to_json_text(g);
    if (!probabilities(g)) return;
    std::vector<std::string> words = {"go", "to", "the", "kitchen"};
    auto parses = g.parse(words, 2);
    for (const auto& p : parses) to_ptb(p.tree);
    if (parses.empty()) g.flat_tree(words);
  });
  return 0;
}

}  // namespace hdcg::fuzz
