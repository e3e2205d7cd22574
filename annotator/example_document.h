// example_document.h — one example being edited (its world, instruction,
// parse tree and per-phrase annotations): commands, unbounded undo/redo, a
// revision counter, validation, and saving that never leaves a half-written
// file.
//
// [SECTION] Commands
// [SECTION] History
// [SECTION] ExampleDocument
//
// Contract
// - Every edit is a Command on the whole Example: apply() then revert()
//   restores the example exactly. A world edit carries the annotation edits
//   that depend on it (deleting r5 also drops spatial_relation(back,r5) from
//   the phrases that ground to it; renaming r5 renames it there), so both
//   undo together. Their rules are re-derived (unless set by hand): a
//   deleted or retyped entity leaves no stale rule behind.
// - Nothing but commands changes a document: the example is read through
//   const accessors; execute()/undo()/redo() are the only writers, and
//   reset() replaces the whole document (open, new).
// - revision() grows by one on every execute, undo, redo and reset; it is
//   never reset, so views cache by it (with the model generation).
// - History is unbounded; a new command after undo() drops the redo branch.
// - dirty() is true when the example differs from the last save or load
//   (undoing back to the saved state makes it clean again).
// - save_world() refuses an invalid world (duplicate or malformed ids,
//   unknown type, degenerate geometry, ...) with the reason, writes a
//   temporary file beside the target and renames it; on any failure the old
//   file is left intact.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/example.h"
#include "core/schema.h"
#include "core/world.h"

namespace hdcg {

// [SECTION] Commands
class Command {
 public:
  virtual ~Command() = default;
  virtual std::string name() const = 0;  // "add region r8", for Edit > Undo ...
  // schema: what world edits re-derive the rules with (the phrases whose groundings they change; nullptr: none).
  virtual void apply(Example& ex, const Schema* schema) = 0;
  virtual void revert(Example& ex) = 0;
};

std::unique_ptr<Command> add_entity(Entity e);                                  // appended
std::unique_ptr<Command> remove_entities(const std::vector<std::string>& ids);  // and the groundings that name them
std::unique_ptr<Command> move_entities(const std::vector<std::string>& ids, double dx, double dy);
std::unique_ptr<Command> replace_entity(int index, Entity after, std::string what);  // retype, resize, rotate; a new id renames groundings
std::unique_ptr<Command> set_tree(Phrase tree, std::string instruction, std::string what);  // the whole annotation at once
std::unique_ptr<Command> rename_world(std::string name);                                    // the world's name (Save world as names the file from it)

// [SECTION] History
class History {
 public:
  void execute(std::unique_ptr<Command> c, Example& ex, const Schema* s);  // applies c and records it
  bool undo(Example& ex);                                 // false when nothing to undo
  bool redo(Example& ex, const Schema* s);
  bool can_undo() const { return done_ > 0; }
  bool can_redo() const { return done_ < stack_.size(); }
  std::string undo_name() const;  // "" when nothing to undo
  std::string redo_name() const;
  size_t size() const { return stack_.size(); }
  long state() const;             // identifies the current point in the history (0: the start)
  void clear();                   // state() ids are never reused after a clear

 private:
  std::vector<std::unique_ptr<Command>> stack_;
  std::vector<long> ids_;
  size_t done_ = 0;
  long next_id_ = 1;
};

// [SECTION] ExampleDocument
class ExampleDocument {
 public:
  ExampleDocument();  // an untitled, empty navigation world with no tree

  // Reading
  const Example& example() const { return ex_; }
  const World& world() const { return ex_.world; }
  const Phrase& tree() const { return ex_.tree; }
  bool has_tree() const { return !ex_.tree.label.empty() || !ex_.tree.words.empty() || !ex_.tree.children.empty(); }
  const Schema* schema() const { return schema_; }
  const std::string& path() const { return path_; }              // the example's file; "" for a world opened alone
  const std::string& world_path() const { return world_path_; }  // where save_world() writes; "" until saved or loaded
  std::string title() const;                                     // path, world_path, the world's name or "untitled world"
  long revision() const { return revision_; }
  long opened() const { return opened_; }  // grows by one on every reset(): a view refits when it changes
  bool dirty() const { return history_.state() != saved_state_; }
  // The world differs from its file as last read or written (true when unknown: a restored journal).
  // Saving an example writes its world file only then.
  bool world_changed() const { return !world_on_disk_ || ex_.world != *world_on_disk_; }
  // The instruction or the tree differs from the example file as last read or written (true for a new
  // example with a tree, or a restored journal); a world alone has no example to change.
  bool example_changed() const;
  // What has unsaved changes, as a person reads it: "the new example (not saved yet)", "the world
  // worlds/fig2.json", "the example a.json and its world worlds/fig2.json"; "" when nothing has.
  std::string unsaved_what() const;
  const History& history() const { return history_; }

  // Editing
  void execute(std::unique_ptr<Command> c);
  bool undo();
  bool redo();
  // Replaces the whole document (open, new): a new history, clean, revision + 1.
  void reset(Example ex, const Schema* schema, std::string path, std::string world_path);
  void reset_world(World w, const Schema* schema, std::string world_path);  // a world alone: an example with an empty tree
  // As reset(), but the document is dirty: what a crash journal gives back (it differs from the files).
  void restore(Example ex, const Schema* schema, std::string path, std::string world_path);

  // What the schema allows
  std::vector<Problem> problems() const;                   // validate_world + types the schema does not know (block saving)
  std::vector<std::string> warnings() const;               // an empty world, a missing robot (saving is allowed)
  std::vector<std::string> region_types() const;           // the schema's "region_type" domain (or the world's)
  std::vector<std::string> object_types() const;           // the schema's "object_type" domain (or the world's), always with "robot"
  std::string unique_id(const std::string& prefix) const;  // "r8": not yet used in the world
  std::vector<std::string> ids_in_tree(const std::string& entity) const;  // constituents of the tree that name `entity`

  // Files. Each returns "" or the reason it refused/failed; a refusal writes nothing.
  // save(): the world to world_path() (when the example has a world file) and the example to path() (when
  // it has one), in its own format; clean afterwards. With neither path: refused ("choose a file").
  // draft: an example whose annotation has problems is written anyway (the corpus browser marks it); a world
  // with problems is never written.
  std::string save(bool draft = false);
  std::string save_world(const std::string& to);    // the world alone: JSON, or H2SL XML (".xml": objects only); clean if no tree
  // The example (".json": native, its world by reference when it has a world file; ".xml": H2SL); needs a tree.
  std::string save_example(const std::string& to, bool draft = false);
  std::vector<Problem> example_problems() const;    // validate_example against the schema (empty without a tree)
  static std::string load_world(const std::string& from, World& out);  // JSON or H2SL XML world, or an example's world

 private:
  Example ex_;
  const Schema* schema_ = nullptr;
  std::string path_, world_path_;
  History history_;
  std::optional<World> world_on_disk_;
  std::optional<std::pair<std::string, Phrase>> example_on_disk_;  // instruction and tree as in the file
  long saved_state_ = 0;
  long revision_ = 0;
  long opened_ = 0;
};

}  // namespace hdcg
