// annotation.h — the annotator's edits of a parse tree and of its per-phrase
// annotation (groundings, rules, the reviewed mark), as pure functions on
// trees; the document applies each as one undoable set_tree command.
//
// [SECTION] Navigating a tree
// [SECTION] Tree edits
// [SECTION] Annotation edits
//
// Contract
// - Every edit takes the whole tree and returns the edited copy; a refused
//   edit throws TreeEditError with the reason ("the root has no parent"), and
//   the caller's tree is untouched. Trees are small: copying is the undo.
// - Items of a phrase are its words and child phrases in sentence order (its
//   effective layout); edits that move items keep the sentence's word order.
// - Structure edits keep every phrase's annotation; a phrase that disappears
//   (dissolve) takes its annotation with it. Retyping the tree (PTB text,
//   another parse) keeps the annotation of every phrase whose word span is
//   unchanged (transfer_annotation).
// - Ticking or unticking a grounding re-derives that phrase's rules and the
//   root's (the union over the tree, paper Fig. 8) unless they are
//   overridden; it marks the phrase reviewed.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/language.h"
#include "core/schema.h"
#include "core/world.h"

namespace hdcg {

struct TreeEditError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// [SECTION] Navigating a tree
std::vector<PhrasePath> phrase_paths(const Phrase& root);            // pre-order (reading order), the root first
std::vector<PhrasePath> phrase_paths_postorder(const Phrase& root);  // the engines' order, the root last
std::optional<PhrasePath> parent_path(const PhrasePath& p);          // nullopt for the root
std::optional<PhrasePath> first_child_path(const Phrase& root, const PhrasePath& p);
std::optional<PhrasePath> sibling_path(const Phrase& root, const PhrasePath& p, int step);  // -1 previous, +1 next
Phrase* phrase_at_mut(Phrase& root, const PhrasePath& p);            // nullptr when the path leaves the tree
std::string path_str(const PhrasePath& p);                           // "root", "0.1.2"

// [SECTION] Tree edits
Phrase retag_word(const Phrase& root, const PhrasePath& p, int word, const std::string& pos);  // word: index into p's words
Phrase relabel_phrase(const Phrase& root, const PhrasePath& p, const std::string& label);
// Items [first, last] of p become one new child phrase `label`; *made receives its path.
Phrase group_items(const Phrase& root, const PhrasePath& p, int first, int last, const std::string& label, PhrasePath* made);
// p's words and children take its place in its parent (not the root); its annotation goes with it.
Phrase dissolve_phrase(const Phrase& root, const PhrasePath& p);
// Moves one of p's edges by one item: side -1 the left edge, +1 the right; grow takes the neighbouring
// item of the parent into p, !grow gives p's edge item back to the parent. *moved receives p's new path.
Phrase move_boundary(const Phrase& root, const PhrasePath& p, int side, bool grow, PhrasePath* moved);
// Copies the annotation (groundings, rules, override, reviewed) of each phrase of `from` to the phrase of
// `to` with the same label and word span, or, failing that, the same span (a relabelled phrase).
void transfer_annotation(const Phrase& from, Phrase& to);
// The tree of a PTB text, with the annotation of `old` transferred; throws PtbError (with the offset).
Phrase tree_from_ptb(const Phrase& old, const std::string& text);

// [SECTION] Annotation edits
Phrase set_grounding(const Schema& s, const World& w, const Phrase& root, const PhrasePath& p, const Constituent& c, bool on);
Phrase set_groundings(const Schema& s, const World& w, const Phrase& root, const PhrasePath& p, std::vector<Constituent> on);
Phrase override_rules(const Phrase& root, const PhrasePath& p, std::vector<Rule> rules);  // marked as overridden
Phrase clear_rules_override(const Schema& s, const World& w, const Phrase& root, const PhrasePath& p);  // derived again
Phrase mark_reviewed(const Phrase& root, const PhrasePath& p, bool reviewed);
// Re-derives p's rules and the root's (each unless overridden), as derive_rules would.
void rederive(const Schema& s, const World& w, Phrase& root, const PhrasePath& p);

}  // namespace hdcg
