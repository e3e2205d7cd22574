// counts.h — counts: the numbers said, and the sizes of sets and of the containers an object is in.
//
// Per phrase: the count said with the head, outside its PPs ("the two closest (chairs) in the row of
// four" is two: a number word or numeral greater than one, not an ordinal, of some domain besides
// "index"), and whether the head is a singular noun naming an entity type with no count ("the
// farthest block": one entity, read by sets' extreme_named). Per world: the sizes of the closed sets
// of one type each object is in, by shape (a row across the robot's view, a column along it, any
// group), from the sets the space compiled. In context: the numbers the children expressed (not an
// index), with the container directions they named (sets' context: child_dirs). Features: a set's member count named by the subtree's words or another number said
// (count_named, count_other) or expressed by a child as a value (count_referenced); an object in a
// closed line or group of as many of its type as a child's number says, in the direction a child's
// container type names (counted_member_named: "the column of four blocks"), or not (_other).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/features/family.h"

namespace hdcg::family {

struct Counts {
  struct Ids {
    ArgIds count_named = {-1, -1, -1, -1, -1, -1};     // sets
    ArgIds count_other = {-1, -1, -1, -1, -1, -1};
    ArgIds count_referenced = {-1, -1, -1, -1, -1, -1};
    ArgIds counted_member_named = {-1, -1, -1, -1, -1, -1};  // entities
    ArgIds counted_member_other = {-1, -1, -1, -1, -1, -1};
  };
  struct Tables {
    // Per world entity, the sizes (bit k: k members; 63: more) of the closed sets of one type it belongs
    // to, by shape: [0] a line across the robot's view, [1] a line along it, [2] any shape.
    std::vector<std::array<uint64_t, 3>> member_counts;
  };
  struct Phrase {
    int head_count = 0;          // the largest count said outside PPs, 0 none
    bool head_singular = false;  // outside PPs a singular noun names an entity type, no plural and no count
  };
  struct Context {
    Phrase phrase;
    uint64_t child_counts = 0;   // bit k: a child's constituent names the number k (> 1, not as an index)
  };

  static void templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>& ground);
  static void intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf);
  static void finish(CompiledSpace& cs, const Schema& s, const World& w);  // member_counts, from the compiled sets
  static void read_phrase(const PhraseReading& r, const CompiledSpace& cs, PhraseFeatures& pf);
  static void begin_phrase(const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws);
  static void begin_context(const CompiledSpace& cs, Workspace& ws);
  static void child_item(const CompiledSpace& cs, int id, Workspace& ws);  // before ranks' (which takes the index)
  static void end_context(const CompiledSpace&, const std::vector<const std::vector<int>*>&, Workspace&) {}

  template <class Space, class K, class Ws, class F>
  static void item(const Space&, const K&, int, const Item&, const Ws&, F&&) {}
  template <class Space, class K, class Ws, class F>
  static void arg(const Space& cs, const K& kf, const Item&, const Arg& x, const Ws& ws, ItemScratch&, F&& f) {
    if (!x.ent) return;
    const Ids& k = kf.counts;
    if (!cs.is_set(x.e)) {
      if (!ws.counts.child_counts) return;
      // "The column of four blocks" said below, with no set of it expressed: a member of a closed line (or
      // group) of that many of its type, in the direction the children's container type names.
      const auto& mc = cs.counts_tables().member_counts[static_cast<size_t>(x.e)];
      const unsigned dirs = ws.sets.child_dirs;
      const uint64_t lines = (dirs & 1u ? mc[0] : 0) | (dirs & 2u ? mc[1] : 0) | (dirs & 3u ? 0 : mc[2]);
      f(lines & ws.counts.child_counts ? k.counted_member_named[x.a] : k.counted_member_other[x.a]);
      return;
    }
    const size_t cv = static_cast<size_t>(cs.set_info(x.e).count_value);
    if (ws.words.yield_mark[cv] == ws.words.word_epoch) f(k.count_named[x.a]);
    else if (ws.words.yield_domains & cs.value_domains(static_cast<int>(cv))) f(k.count_other[x.a]);
    if (ws.children.value_mark[cv] == ws.children.epoch) f(k.count_referenced[x.a]);
  }
  template <class Space, class K, class Ws, class F>
  static void item_end(const Space&, const K&, const Item&, const Ws&, const ItemScratch&, F&&) {}
};

}  // namespace hdcg::family
