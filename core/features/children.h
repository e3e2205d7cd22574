// children.h — the children's context: what the child phrases expressed, as the paper's Φc.
//
// Features: a child expressed this very constituent (child_expressed, and any:child_expressed, one
// feature for every kind: "in a row" passes up what "a row" expressed as "near the box" does); the phrase has children and
// none expressed anything (children_empty); an argument appears in a constituent a child expressed
// (referenced) and the pattern of those arguments as one feature (refmask); each kind the children
// expressed (child_kind, always the item's last features, after every family's: kinds_last);
// a value some entity has together with a value a child referenced (cooccurs: a cone's orange).
// Per world: the values that occur together on one entity (a type's colours). Per context: epoch
// marks of the children's items, entities and values (read by the other families too).
#pragma once

#include <vector>

#include "core/features/family.h"

namespace hdcg::family {

struct Children {
  struct Ids {
    int child_expressed = -1, children_empty = -1;
    int any_child_expressed = -1;  // the same id for every kind
    std::vector<int> refmask;     // by bitmask of referenced arguments
    std::vector<int> child_kind;  // by kind a child expressed
    ArgIds referenced = {-1, -1, -1, -1, -1, -1};
    ArgIds cooccurs = {-1, -1, -1, -1, -1, -1};  // values only
  };
  struct Tables {
    std::vector<std::vector<int>> cooccurring;  // per value: the values one entity has with it (its type with its colour)
  };
  struct Phrase {
    bool has_children = false;
  };
  struct Context {
    Phrase phrase;
    std::vector<uint32_t> item_mark;    // == epoch: expressed by a child
    std::vector<uint32_t> entity_mark;  // == epoch: an entity some child's item references
    std::vector<uint32_t> value_mark;   // == epoch: a value some child's item references (an entity's type too)
    std::vector<int> child_kinds;       // distinct kinds of the children's items
    uint32_t epoch = 0;
    bool children_empty = true;
  };

  static void templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>& ground);
  static void intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf);
  static void finish(CompiledSpace& cs, const Schema& s, const World& w);
  static void read_phrase(const PhraseReading& r, const CompiledSpace& cs, PhraseFeatures& pf);
  static void begin_phrase(const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws);
  static void begin_context(const CompiledSpace& cs, Workspace& ws);  // sizes the marks, new epoch
  static void child_item(const CompiledSpace& cs, int id, Workspace& ws);
  static void end_context(const CompiledSpace&, const std::vector<const std::vector<int>*>&, Workspace&) {}

  template <class Space, class K, class Ws, class F>
  static void item(const Space&, const K& kf, int i, const Item&, const Ws& ws, F&& f) {
    const Ids& k = kf.children;
    if (ws.children.item_mark[static_cast<size_t>(i)] == ws.children.epoch) f(k.child_expressed), f(k.any_child_expressed);
    if (ws.children.phrase.has_children && ws.children.children_empty) f(k.children_empty);
  }
  template <class Space, class K, class Ws, class F>
  static void arg(const Space& cs, const K& kf, const Item&, const Arg& x, const Ws& ws, ItemScratch& sc, F&& f) {
    const Ids& k = kf.children;
    const Context& c = ws.children;
    const bool ref = x.ent ? c.entity_mark[static_cast<size_t>(x.e)] == c.epoch : c.value_mark[static_cast<size_t>(x.v)] == c.epoch;
    if (ref) f(k.referenced[x.a]), sc.referenced |= 1u << x.a;
    if (!x.ent && k.cooccurs[x.a] >= 0)
      for (int other : cs.children_tables().cooccurring[static_cast<size_t>(x.v)])
        if (c.value_mark[static_cast<size_t>(other)] == c.epoch) {
          f(k.cooccurs[x.a]);
          break;
        }
  }
  template <class Space, class K, class Ws, class F>
  static void item_end(const Space&, const K& kf, const Item&, const Ws& ws, const ItemScratch& sc, F&& f) {
    if (ws.children.phrase.has_children) f(kf.children.refmask[sc.referenced]);
  }
  // The kinds the children expressed: the item's last features, after every family's item_end (the
  // flat loop calls this last): core/train.cpp keeps them once per kind, cut off each item's end.
  template <class Space, class K, class Ws, class F>
  static void kinds_last(const Space&, const K& kf, const Ws& ws, F&& f) {
    if (!ws.children.phrase.has_children) return;
    const Ids& k = kf.children;
    for (int ck : ws.children.child_kinds) f(k.child_kind[static_cast<size_t>(ck)]);
  }
};

}  // namespace hdcg::family
