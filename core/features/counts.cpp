#include "core/features/counts.h"

#include <algorithm>

#include "core/features.h"

namespace hdcg::family {

void Counts::templates(std::vector<FeatureTemplate>&, std::vector<FeatureTemplate>& ground) {
  ground.insert(ground.end(), {
      {"count", "a set's member count against the numbers said: named by the subtree's words (count_named), another number "
                "said (count_other), expressed by a child as a value (count_referenced)"},
      {"counted_member", "an entity is a member of a closed row, column or group of as many of its type as a child's number says, in the "
                         "direction a child's container type names (\"the column of four blocks\"), or is not"},
  });
}

void Counts::intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf) {
  Ids& f = kf.counts;
  for (int a = 0; a < k.nargs; ++a) {
    const std::string an = k.arg_prefix(a);
    if (k.set_args & (1u << a)) {
      f.count_named[a] = g(an + ":count_named");
      f.count_other[a] = g(an + ":count_other");
      f.count_referenced[a] = g(an + ":count_referenced");
    } else if (k.entity_args & (1u << a)) {
      f.counted_member_named[a] = g(an + ":counted_member_named");
      f.counted_member_other[a] = g(an + ":counted_member_other");
    }
  }
}

void Counts::finish(CompiledSpace& cs, const Schema&, const World& w) {
  // Each member of a closed set of one type records its size, by shape: a line across the robot's view
  // (a row), along it (a column), or any (a group): "the column of four blocks" names its members too.
  auto& mc = cs.counts_.member_counts;
  mc.assign(w.entities.size(), {0, 0, 0});
  for (const auto& si : cs.sets_tables().sets) {
    if (!si.closed) continue;
    const uint64_t bit = uint64_t{1} << std::min<size_t>(si.members.size(), 63);
    for (int m : si.members) {
      auto& c = mc[static_cast<size_t>(m)];
      if (si.line) c[si.line == 1 ? 0 : 1] |= bit;
      c[2] |= bit;
    }
  }
}

void Counts::read_phrase(const PhraseReading& r, const CompiledSpace& cs, PhraseFeatures& pf) {
  Phrase& out = pf.counts;
  // The count said with the phrase's head, outside its PPs: "the two closest (chairs) in the row of four"
  // is two. A count is a number word or numeral greater than one, not an ordinal; a value it names may
  // also be an index ("2"), but must be of some other domain too.
  std::vector<int> named;
  for (const Word* w : r.head) {
    if (ordinal_of(lower(w->text)) > 0) continue;
    named.clear();
    Words::values_of(cs, *w, named);
    for (int v : named)
      if (cs.value_int(v) > 1 && (cs.value_domains(v) & ~cs.index_domains())) out.head_count = std::max(out.head_count, cs.value_int(v));
  }
  // "The farthest block (in the column of four)": one block, whatever sets its words could describe.
  bool singular = false, plural = false;
  for (const Word* w : r.head) {
    if (w->pos == "NNS" || w->pos == "NNPS") plural = true;
    if (w->pos != "NN" || singular) continue;
    named.clear();
    Words::values_of(cs, *w, named);
    for (int v : named)
      for (int e = 0; e < cs.entity_count() && !singular; ++e) singular = cs.entity_type_value(e) == v;
  }
  out.head_singular = singular && !plural && out.head_count == 0;
}

void Counts::begin_phrase(const CompiledSpace&, const PhraseFeatures& pf, Workspace& ws) { ws.counts.phrase = pf.counts; }

void Counts::begin_context(const CompiledSpace&, Workspace& ws) { ws.counts.child_counts = 0; }

void Counts::child_item(const CompiledSpace& cs, int id, Workspace& ws) {
  const Item& it = cs.item(id);
  const KindFeatures& kf = cs.kind_features(it.kind);
  bool index_taken = ws.ranks.child_index != 0;
  for (int a = 0; a < it.nargs; ++a) {
    if (it.entity_mask & (1u << a)) continue;
    const int n = cs.value_int(it.arg[a]);
    // The first index the children name is the index (ranks' child_item takes it, after this one), not a count.
    if ((kf.arg_domains[a] & cs.index_domains()) && n > 0 && !index_taken) {
      index_taken = true;
      continue;
    }
    if (n > 1) ws.counts.child_counts |= uint64_t{1} << std::min(n, 63);
  }
}

}  // namespace hdcg::family
