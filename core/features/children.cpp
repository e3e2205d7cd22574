#include "core/features/children.h"

#include <algorithm>

#include "core/features.h"

namespace hdcg::family {

void Children::templates(std::vector<FeatureTemplate>&, std::vector<FeatureTemplate>& ground) {
  ground.insert(ground.end(), {
      {"child_expressed", "a child phrase expressed this very constituent"},
      {"any_child_expressed", "the same, whatever the kind: any:child_expressed"},
      {"children_empty", "the phrase has children and none expressed anything"},
      {"referenced", "an argument (entity or value) appears in a constituent a child expressed"},
      {"refmask", "which arguments appear in the children's constituents, as one pattern"},
      {"child_kind", "a kind of constituent the children expressed"},
      {"cooccurs", "a value some entity of the world has together with a value a child referenced (a cone's orange)"},
  });
}

void Children::intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf) {
  Ids& f = kf.children;
  f.child_expressed = g(k.name + ":child_expressed");
  f.any_child_expressed = g("any:child_expressed");
  f.children_empty = g(k.name + ":children_empty");
  for (int mask = 0; mask < (1 << k.nargs); ++mask) {
    std::string bits;
    for (int a = 0; a < k.nargs; ++a) bits += (mask >> a) & 1 ? '1' : '0';
    f.refmask.push_back(g(k.name + ":refmask=" + bits));
  }
  for (const auto& other : k.all_kinds) f.child_kind.push_back(g(k.name + ":child_kind=" + other));
  for (int a = 0; a < k.nargs; ++a) {
    f.referenced[a] = g(k.arg_prefix(a) + ":referenced");
    if (k.is_value(a)) f.cooccurs[a] = g(k.arg_prefix(a) + ":cooccurs");
  }
}

void Children::finish(CompiledSpace& cs, const Schema&, const World& w) {
  auto& co = cs.children_.cooccurring;
  co.assign(static_cast<size_t>(cs.value_count()), {});
  for (const auto& e : w.entities) {
    const int t = cs.value_id(e.type), c = cs.value_id(e.color);
    if (t < 0 || c < 0 || e.color == "na") continue;
    auto add = [&](int a, int b) {
      auto& v = co[static_cast<size_t>(a)];
      if (std::find(v.begin(), v.end(), b) == v.end()) v.push_back(b);
    };
    add(t, c), add(c, t);
  }
}

void Children::read_phrase(const PhraseReading& r, const CompiledSpace&, PhraseFeatures& pf) {
  pf.children.has_children = !r.p.children.empty();
}

void Children::begin_phrase(const CompiledSpace&, const PhraseFeatures& pf, Workspace& ws) { ws.children.phrase = pf.children; }

void Children::begin_context(const CompiledSpace& cs, Workspace& ws) {
  Context& c = ws.children;
  if (c.item_mark.size() < static_cast<size_t>(cs.size()) || c.entity_mark.size() < static_cast<size_t>(cs.entity_count()) ||
      c.value_mark.size() < static_cast<size_t>(cs.value_count())) {
    c.item_mark.assign(std::max<size_t>(c.item_mark.size(), static_cast<size_t>(cs.size())), 0);
    c.entity_mark.assign(std::max<size_t>(c.entity_mark.size(), static_cast<size_t>(cs.entity_count())), 0);
    c.value_mark.assign(std::max<size_t>(c.value_mark.size(), static_cast<size_t>(cs.value_count())), 0);
    c.epoch = 0;  // the other families' marks compared with this epoch are reset with it (epoch 1)
  }
  ++c.epoch;
  c.child_kinds.clear();
  c.children_empty = true;
}

void Children::child_item(const CompiledSpace& cs, int id, Workspace& ws) {
  Context& c = ws.children;
  c.children_empty = false;
  c.item_mark[static_cast<size_t>(id)] = c.epoch;
  const Item& it = cs.item(id);
  if (std::find(c.child_kinds.begin(), c.child_kinds.end(), it.kind) == c.child_kinds.end()) c.child_kinds.push_back(it.kind);
  for (int a = 0; a < it.nargs; ++a)
    if (it.entity_mask & (1u << a)) {
      c.entity_mark[static_cast<size_t>(it.arg[a])] = c.epoch;
      c.value_mark[static_cast<size_t>(cs.entity_type_value(it.arg[a]))] = c.epoch;
    } else {
      c.value_mark[static_cast<size_t>(it.arg[a])] = c.epoch;
    }
}

}  // namespace hdcg::family
