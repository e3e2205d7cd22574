// ranks.h — ranks and superlatives: from the robot, from a reference, and ordinals.
//
// Static: an entity's rank among the entities of its class and type, nearest/farthest from the robot
// and leftmost/rightmost as it faces, scale-free ("=1" the extreme, "=other" any other; 2 and 3 only
// nearer their own end), and "nearest the robot" of its class. Per phrase: the superlative its own
// words say (one axis per group of words: nearest/closest, farthest/furthest/last, leftmost,
// rightmost; "far"/"near" before a noun; an ordinal alone counts from the robot), its ordinal, the
// superlatives and ordinal said with the head outside its PPs, nearest/farthest said so (a
// superlative a reference may measure) and its to/from complement. In context: the axis the children's
// relations name (a side or the centre wins over a distance), the index a child names, and what a
// superlative is measured from. Features: the entity is the extreme (the n-th; any of the first n with
// a count) on the axis named, or another of its type (superlative); the same from a reference
// (ref_superlative: "the office closest to the lab", from a table of |E|² ranks); an index value
// against the phrase's ordinal (ordinal: "fourth" names 4). In a superlative phrase, one measured from
// a reference, with a child naming a rank, or with the head's superlative beside a child's set, the
// static ranks are off (dropped(): training too).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/features/family.h"
#include "core/world.h"

namespace hdcg::family {

struct Ranks {
  struct Ids {
    ArgIds superlative_named = {-1, -1, -1, -1, -1, -1};  // the extreme the phrase's superlative names
    ArgIds superlative_other = {-1, -1, -1, -1, -1, -1};  // another entity of its type, in a superlative phrase
    ArgIds ordinal_named = {-1, -1, -1, -1, -1, -1};      // values: the phrase's ordinal names this index
    ArgIds ordinal_other = {-1, -1, -1, -1, -1, -1};
    ArgIds ref_superlative_named = {-1, -1, -1, -1, -1, -1};  // entities: nearest/farthest to a reference
    ArgIds ref_superlative_other = {-1, -1, -1, -1, -1, -1};
  };
  static constexpr int kMaxReferenceRanked = 512;  // the reference table's limit (|E|² cells)
  struct Tables {
    std::vector<std::array<uint8_t, 4>> axis_rank;  // per entity, 1-based rank on each axis (0: no peers; sets 0)
    std::vector<uint8_t> peers, central;
    std::vector<std::array<uint8_t, 2>> ref_rank;   // reference ranks, ref_n x ref_n, row a (empty over kMaxReferenceRanked)
    int ref_n = 0;
    std::vector<int> peer_group;                    // per world entity: its (class, type) group in peer_members, -1 for the robot
    std::vector<std::vector<int>> peer_members;
    std::vector<uint8_t> relation_axis;             // per value: 1 near/front, 2 far/back, 4 left, 8 right, 16 center; 0 none
    std::vector<std::pair<int, unsigned>> axis_values;  // (value, relation_axis) of each value naming an axis
    // For compiling the static features: per world entity its rank strings ("near=1"), and the nearest
    // entity of each class to the robot.
    std::vector<std::vector<std::string>> rank_strings;
    int nearest[2] = {-1, -1};
  };
  struct Phrase {
    unsigned superlative_axes = 0;  // superlative_axis() of the phrase's own words, or-ed
    int superlative_rank = 1;       // "the second nearest": 2 (an ordinal alone counts from the robot: the near axis)
    int ordinal = 0;                // the rank the phrase's own ordinal word names ("the fourth block": 4), 0 none
    unsigned head_axes = 0;         // the superlatives said outside PPs, below the phrase too
    int head_rank = 1;              // the ordinal said outside PPs with them
    unsigned reference_words = 0;   // nearest/closest (1), farthest/furthest (2) said outside PPs
    int complement_child = -1;      // with such a word of the phrase's own, its child PP led by to/from
  };
  struct Context {
    Phrase phrase;
    unsigned word_axis = 0;         // the axes the relations the phrase's own words name
    unsigned child_axis = 0;        // the axes the children's relations name (a side or the centre over distance)
    int child_index = 1;            // the index a child's constituent names (1 when none does)
    bool child_named_index = false;
    std::vector<int> reference_entities;  // what a superlative is measured from
    unsigned reference_axes = 0;    // reference_words when reference_entities is not empty
  };

  static void templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>& ground);
  static void intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf);
  static void finish(CompiledSpace& cs, const Schema& s, const World& w);  // relation axes; sets' rows (no peers)
  static void read_phrase(const PhraseReading& r, const CompiledSpace& cs, PhraseFeatures& pf);
  static void begin_phrase(const CompiledSpace& cs, const PhraseFeatures& pf, Workspace& ws);  // after words'
  static void begin_context(const CompiledSpace& cs, Workspace& ws);
  static void child_item(const CompiledSpace& cs, int id, Workspace& ws);
  static void end_context(const CompiledSpace& cs, const std::vector<const std::vector<int>*>& child_sets, Workspace& ws);

  // The rank tables of the world's entities (after geometry's).
  static void build(CompiledSpace& cs, const World& w);
  // a's ranks among its peers by distance to b: [0] nearest first, [1] farthest first; {0, 0} when unranked.
  static std::array<uint8_t, 2> reference_rank(const Tables& t, const std::vector<Vec2>& centres, int a, int b) {
    if (a >= t.ref_n || b >= t.ref_n || a == b || t.peer_group[static_cast<size_t>(a)] < 0) return {0, 0};
    if (!t.ref_rank.empty()) return t.ref_rank[static_cast<size_t>(a) * static_cast<size_t>(t.ref_n) + static_cast<size_t>(b)];
    return counted_reference_rank(t, centres, a, b);
  }
  // The same beyond the table: a's place among its peers (b left out), counted.
  static std::array<uint8_t, 2> counted_reference_rank(const Tables& t, const std::vector<Vec2>& centres, int a, int b);
  static unsigned axes_at_rank(const Tables& t, int e, int n) {
    unsigned bits = 0;
    for (int b = 0; b < 4; ++b)
      if (t.axis_rank[static_cast<size_t>(e)][static_cast<size_t>(b)] == n) bits |= 1u << b;
    return bits;
  }
  // The static ranks are off: a superlative phrase, one measured from a reference, a child naming a
  // rank (an index past the first, or one on an axis: "the fourth block from the left"), or a
  // superlative said with the head beside a set a child chose ("the two blocks nearest the robot (in the
  // column of four)": the two nearest of the column, not of the table; child_set is sets' child_sets).
  static bool dropped(const Context& c, bool child_set) {
    return c.phrase.superlative_axes != 0 || c.reference_axes != 0 || (c.child_named_index && (c.child_index > 1 || c.child_axis != 0)) ||
           (c.phrase.head_axes != 0 && child_set);
  }

  template <class Space, class K, class Ws, class F>
  static void item(const Space&, const K&, int, const Item&, const Ws&, F&&) {}
  template <class Space, class K, class Ws, class F>
  static void arg(const Space& cs, const K& kf, const Item&, const Arg& x, const Ws& ws, ItemScratch&, F&& f) {
    const Ids& k = kf.ranks;
    const Context& c = ws.ranks;
    const Tables& t = cs.ranks_tables();
    if (!x.ent) {
      // An index against the phrase's ordinal, whatever the number: "the fourth block" is index 4 as "the
      // second block" is index 2, so a rank seen rarely in training is named as the common ones are.
      if (c.phrase.ordinal && (kf.arg_domains[x.a] & cs.index_domains()))
        f(cs.value_int(x.v) == c.phrase.ordinal ? k.ordinal_named[x.a] : k.ordinal_other[x.a]);
      return;
    }
    const int head_count = ws.counts.phrase.head_count;
    // From the robot, unless the superlative is measured from a reference ("the office closest (to the lab)").
    if (const unsigned robot_axes = c.phrase.superlative_axes & ~c.reference_axes; robot_axes && t.peers[static_cast<size_t>(x.e)]) {
      // "The two leftmost barrels": any of the first that many when a count goes with the superlative.
      bool named = axes_at_rank(t, x.e, c.phrase.superlative_rank) & robot_axes;
      if (c.phrase.superlative_rank == 1)
        for (int n = 2; n <= std::min(head_count, 255) && !named; ++n) named = axes_at_rank(t, x.e, n) & robot_axes;
      f(named ? k.superlative_named[x.a] : k.superlative_other[x.a]);
    }
    if (c.reference_axes) {
      // Nearest (farthest) of its type to a reference: the n-th with an ordinal ("the second closest to"),
      // any of the first that many with a count ("the two offices closest to the lab").
      const int n = c.phrase.superlative_axes ? c.phrase.superlative_rank : c.phrase.head_rank;
      const int upto = n == 1 && head_count > 1 ? std::min(head_count, 255) : n;
      const int from = upto == n ? n : 1;
      bool ranked = false, named = false;
      for (int other : c.reference_entities) {
        const std::array<uint8_t, 2> r = reference_rank(t, cs.geometry_tables().centres, x.e, other);
        ranked |= r[0] != 0;
        named |= ((c.reference_axes & 1u) && r[0] >= from && r[0] <= upto) || ((c.reference_axes & 2u) && r[1] >= from && r[1] <= upto);
      }
      if (ranked) {
        f(named ? k.ref_superlative_named[x.a] : k.ref_superlative_other[x.a]);
        // Said with the phrase's own words ("the second nearest office (to the elevator)"): the superlative
        // feature too, measured from the reference instead of the robot, so that what "the nearest office"
        // taught serves it.
        if (c.phrase.superlative_axes & c.reference_axes) f(named ? k.superlative_named[x.a] : k.superlative_other[x.a]);
      }
    }
  }
  template <class Space, class K, class Ws, class F>
  static void item_end(const Space&, const K&, const Item&, const Ws&, const ItemScratch&, F&&) {}
};

}  // namespace hdcg::family
