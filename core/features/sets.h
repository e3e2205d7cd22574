// sets.h — sets and containers (H2SL's containers: rows, columns and groups of objects).
//
// A set-valued argument is compiled once per world into an entity of its own, numbered after the
// world's: its centre and radius (so geometry applies to it), its members' type (so "cones" names it),
// its members' ranks within it, and static features for its shape and size: shape=line (spread along
// one axis, each member within a fifth of the span of it, gaps within 40% of their mean), shape=pair,
// shape=spread; line=lateral (across the robot's view: a row) or line=depth; closed (a line: no other
// object of the type continues it, within half a gap of its axis or the line's thickness if wider,
// between 1.5 gaps before one end and 1.5 gaps past the other; a pair or another set: no other object of
// the type nearer than 1.5 times the widest gap between members); all_of_type; count=N; a shared
// colour; the shape conjoined with each enumerated argument before it ("row" prefers lines). In
// context (the sets the children expressed, not as a reference: "in front of the robot" places
// something relative to the hands): a set is the objects of its type the children expressed
// (members_expressed), a proper part of a child's set (within_child_set), its members the first that
// many on the axis named (extreme_named: "the two closest"; "the two middle"); an entity is a member of
// a child's set (in_child_set) and the n-th of it on the axis named (set_rank_named: "the second cone
// from the left (in the row)"), or, when a child names an index and no child chose a set, the n-th of
// its type.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/features/family.h"

namespace hdcg::family {

struct Sets {
  struct Ids {
    ArgIds members_expressed = {-1, -1, -1, -1, -1, -1};  // sets
    ArgIds within_child_set = {-1, -1, -1, -1, -1, -1};
    ArgIds extreme_named = {-1, -1, -1, -1, -1, -1};
    ArgIds extreme_other = {-1, -1, -1, -1, -1, -1};
    ArgIds in_child_set = {-1, -1, -1, -1, -1, -1};       // entities
    ArgIds set_rank_named = {-1, -1, -1, -1, -1, -1};
    ArgIds set_rank_other = {-1, -1, -1, -1, -1, -1};
  };
  // A set, computed once per world.
  struct SetInfo {
    std::vector<int> members;     // world entity indices, in world order
    uint64_t mask = 0;            // the members' bits in their type's group (entity_bit); 0 for groups over 64 or mixed types
    int group_value = -1;         // the members' type, as a value id
    int count_value = -1;         // the member count as a value id ("4")
    std::vector<std::array<uint8_t, 5>> member_rank;  // per member: ranks nearest, farthest, leftmost, rightmost; middle (1/0)
    bool closed = false;          // closed and of one type (counts' containers)
    uint8_t line = 0;             // a line: 1 across the robot's view, 2 along it; 0 not a line
  };
  struct Tables {
    std::vector<SetInfo> sets;                        // by entity index less the world's entity count
    std::unordered_map<std::string, int> set_index;   // set value "a+b" -> its entity index
    std::vector<std::vector<std::string>> set_strings;  // per set: its static features' suffixes
    std::vector<uint64_t> entity_bit;                 // per world entity: its bit in its (class, type) group
    std::vector<uint8_t> line_dir;                    // per value: 1 row, 2 column, 4 group; 0 none
  };
  struct Phrase {};
  struct Context {
    std::vector<uint32_t> member_mark;  // == children's epoch: a member of a child's set
    std::vector<std::array<uint8_t, 5>> member_rank;
    std::vector<uint16_t> member_size;  // the size of the set member_rank is from (the largest child set holding it)
    uint16_t largest_child_set = 0;     // the largest set the children expressed (not as a reference)
    std::vector<uint32_t> group_mark;   // per value (a type): == epoch when the two masks below are current
    std::vector<uint64_t> group_objects, group_set_members;
    bool child_sets = false;            // some child expressed a set (the member features are looked at only then; ranks_dropped() reads it)
    unsigned child_dirs = 0;            // the container types' directions the children named (line_dir bits)
  };

  static void templates(std::vector<FeatureTemplate>& lang, std::vector<FeatureTemplate>& ground);
  static void intern(const KindShape& k, const FeatureIdFn& g, KindFeatures& kf);
  static void finish(CompiledSpace& cs, const Schema& s, const World& w);  // line directions
  static void read_phrase(const PhraseReading&, const CompiledSpace&, PhraseFeatures&) {}
  static void begin_phrase(const CompiledSpace&, const PhraseFeatures&, Workspace&) {}
  static void begin_context(const CompiledSpace& cs, Workspace& ws);
  static void child_item(const CompiledSpace& cs, int id, Workspace& ws);
  static void end_context(const CompiledSpace&, const std::vector<const std::vector<int>*>&, Workspace&) {}

  // Each world entity's bit in its (class, type) group (none in a group over 64).
  static void build(Tables& t, const World& w);
  // The entity index of a set value, compiling the set the first time; its static strings into out.
  static int compile(CompiledSpace& cs, const World& w, const std::string& value,
                     const std::unordered_map<std::string, int>& entity_index, std::vector<std::string>& out);

  template <class Space, class K, class Ws, class F>
  static void item(const Space&, const K&, int, const Item&, const Ws&, F&&) {}
  template <class Space, class K, class Ws, class F>
  static void arg(const Space& cs, const K& kf, const Item&, const Arg& x, const Ws& ws, ItemScratch&, F&& f) {
    if (!x.ent) return;
    const Ids& k = kf.sets;
    const Context& c = ws.sets;
    const auto& r = ws.ranks;
    const uint32_t epoch = ws.children.epoch;
    const auto& rt = cs.ranks_tables();
    if (cs.is_set(x.e)) {
      // A set against the children's objects and sets.
      const SetInfo& si = cs.set_info(x.e);
      const size_t t = static_cast<size_t>(si.group_value);
      if (si.mask && c.group_mark[t] == epoch) {
        if (c.group_objects[t] == si.mask) f(k.members_expressed[x.a]);
        if (c.group_set_members[t] && (si.mask & ~c.group_set_members[t]) == 0 && ws.children.entity_mark[static_cast<size_t>(x.e)] != epoch)
          f(k.within_child_set[x.a]);
      }
      // "The two closest (chairs of the row)": every member among the first that many on the axis named,
      // in the child's set when they belong to one, else among their type; "the two middle": all central.
      const unsigned axis = r.phrase.superlative_axes ? r.phrase.superlative_axes : r.child_axis ? r.child_axis : r.word_axis ? r.word_axis : r.phrase.head_axes;
      if (!axis) return;
      const int n = static_cast<int>(si.members.size());
      bool named = false;
      for (int b = 0; b < 4 && !named; ++b) {
        if (!((axis >> b) & 1u)) continue;
        bool all = true;
        for (int m : si.members) {
          // Its rank in the child's set when it belongs to one, else among its type; members of a child's
          // set all from the largest the children named (not the column's nearest with the pair's second).
          const size_t mm = static_cast<size_t>(m);
          const bool in_set = c.member_mark[mm] == epoch;
          const int rank = in_set ? c.member_rank[mm][static_cast<size_t>(b)] : rt.axis_rank[mm][static_cast<size_t>(b)];
          all &= rank >= 1 && rank <= n && (!in_set || c.member_size[mm] == c.largest_child_set);
        }
        named = all;
      }
      if (axis & 16u) {
        // Central in the child's set, or, when no child expressed a set of its type, among its type.
        const bool type_set = c.group_mark[t] == epoch && c.group_set_members[t] != 0;
        bool all = true;
        for (int m : si.members) {
          const size_t mm = static_cast<size_t>(m);
          all &= c.member_mark[mm] == epoch ? c.member_rank[mm][4] != 0 : !type_set && rt.central[mm];
        }
        named |= all;
      }
      // A singular head with no count names one entity, not a set at the extreme ("the farthest block (from
      // the robot in the column of four)" is not the column, though the column is the four farthest).
      if (ws.counts.phrase.head_singular) named = false;
      f(named ? k.extreme_named[x.a] : k.extreme_other[x.a]);
      return;
    }
    if (!c.child_sets && !r.child_named_index) return;
    // A member of a child's set, and its rank there (or, when a child names an index and no child chose a
    // set, among its type) on the axis the phrase or a child names: "the second cone from the left (in the row)".
    const size_t e = static_cast<size_t>(x.e);
    const bool member = c.member_mark[e] == epoch;
    if (member) f(k.in_child_set[x.a]);
    // Outside the children's sets no rank is named when they chose one ("the farthest block (of the column
    // of three)": the column's farthest, not the table's); with none, a child's index ranks among the type.
    if (!member && !(r.child_named_index && rt.peers[e] && !c.child_sets)) return;
    unsigned axis = r.phrase.superlative_axes;
    int n = r.phrase.superlative_rank;
    if (!axis) axis = r.child_axis, n = r.child_index;
    if (!axis) axis = r.word_axis, n = 1;
    if (!axis) axis = r.phrase.head_axes, n = 1;
    if (!axis) return;
    // A count said with the superlative ("the two closest") takes the first that many.
    const int head_count = ws.counts.phrase.head_count;
    const int upto = n == 1 && head_count > 1 ? std::min(head_count, 255) : n;
    bool named = false;
    for (int b = 0; b < 4; ++b)
      if ((axis >> b) & 1u)
        for (int rank = upto == n ? n : 1; rank <= upto && !named; ++rank)
          named = (member ? c.member_rank[e][static_cast<size_t>(b)] : rt.axis_rank[e][static_cast<size_t>(b)]) == rank;
    // Outside the largest set the children named, the first that many of a set of no more than that
    // many is no choice ("the two nearest" pair beside "the column of four"): not what a rank names.
    if (member && upto > 1 && c.member_size[e] <= upto && c.largest_child_set > c.member_size[e]) named = false;
    // The centre: the middle member of the child's set, else the middle one of its type ("the middle block").
    if (axis & 16u) named |= member ? c.member_rank[e][4] != 0 : rt.central[e] != 0;
    f(named ? k.set_rank_named[x.a] : k.set_rank_other[x.a]);
  }
  template <class Space, class K, class Ws, class F>
  static void item_end(const Space&, const K&, const Item&, const Ws&, const ItemScratch&, F&&) {}
};

}  // namespace hdcg::family
