// families.h — the one table of feature families, in the order the compiled space visits them.
//
// Every hook of core/features/family.h is called family by family in this order: templates (so
// grounding_templates() lists them so), intern per kind, finish per space, read_phrase and
// begin_phrase per phrase, begin_context / child_item / end_context per context, and per factor
// item, arg (argument by argument) and item_end; then the children's kinds, always last
// (Children::kinds_last). The order matters where a family reads another's context while it is being
// built: counts' child_item runs before ranks' (ranks takes a child's first index, counts the other
// numbers), ranks' begin_phrase after words' (it reads the word marks), sets' begin_context after the
// children's (it resets with their epoch). Reads of a later family's context happen only once the
// context is complete, in end_context or per factor: ranks' end_context reads geometry's child
// relations; per factor, ranks_dropped() reads sets' child sets, geometry reads ranks' reference
// axes, counts read sets' container directions, ranks read counts' head count, sets read ranks' and
// counts'.
// A new family: its header and .cpp under core/features/, a line here, a member in KindFeatures,
// PhraseFeatures and Workspace (core/features.h), its test file and its paragraph in docs/engines.md.
#pragma once

#include "core/features/children.h"
#include "core/features/classes.h"
#include "core/features/counts.h"
#include "core/features/geometry.h"
#include "core/features/ranks.h"
#include "core/features/sets.h"
#include "core/features/words.h"

namespace hdcg::family {

template <class... F>
struct List {
  // fn(static_cast<Family*>(nullptr)) for each family, in order (a compile-time loop, inlined).
  template <class Fn>
  static void each(Fn&& fn) {
    (fn(static_cast<F*>(nullptr)), ...);
  }
};

using All = List<Children, Words, Classes, Geometry, Counts, Ranks, Sets>;

}  // namespace hdcg::family
