// H2SL rule examples (rule_examples/rule_example_*.xml): read as rules-compare
// reads them, then the example's own derived rules compared phrase by phrase.
#include <set>

#include "core/example.h"
#include "tests/fuzz/fuzz_common.h"

namespace hdcg::fuzz {

int fuzz_h2sl_rules(const uint8_t* data, size_t size) {
  auto text = input_text(data, size);
  if (!text) return 0;
  const SchemaLibrary& lib = SchemaLibrary::builtin();
  const std::string path = input_path("rule_examples/rule_example_0001.xml");
  accepted([&] {
    Example rx = find_format("h2sl")->read(path, *text, lib);
    const Schema* s = lib.find(rx.schema);
    if (!s) return;
    Phrase derived = rx.tree;
    derive_rules(*s, rx.world, derived, DeriveOptions{false});
    std::vector<const Phrase*> a, b;
    derived.visit_postorder([&](const Phrase& p) { a.push_back(&p); });
    rx.tree.visit_postorder([&](const Phrase& p) { b.push_back(&p); });
    if (a.size() != b.size())
      fail_roundtrip("fuzz_h2sl_rules", "derive_rules changed the tree's shape", to_ptb(rx.tree),
                     to_ptb(derived));
    size_t agree = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      std::set<Rule> x(a[i]->rules.begin(), a[i]->rules.end()),
          y(b[i]->rules.begin(), b[i]->rules.end());
      agree += x == y;
      a[i]->text();
    }
    (void)agree;
  });
  return 0;
}

}  // namespace hdcg::fuzz
