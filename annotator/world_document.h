// world_document.h — a world being edited: commands, unbounded undo/redo,
// validation, and saving that never leaves a half-written file.
//
// [SECTION] Commands
// [SECTION] History
// [SECTION] WorldDocument
//
// Contract
// - Every edit is a Command: apply() then revert() restores the world exactly.
//   Panels change a document only through execute(); nothing else writes it.
// - History is unbounded; a new command after undo() drops the redo branch.
// - dirty() is true when the world differs from the last save or load
//   (undoing back to the saved state makes it clean again).
// - save() refuses an invalid world (duplicate ids, unknown type, degenerate
//   geometry, ...) with the reason, writes a temporary file beside the
//   target and renames it; on any failure the old file is left intact.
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
  virtual void apply(World& w) = 0;
  virtual void revert(World& w) = 0;
};

std::unique_ptr<Command> add_entity(Entity e);                                  // appended
std::unique_ptr<Command> remove_entities(const std::vector<std::string>& ids);  // in any order
std::unique_ptr<Command> move_entities(const std::vector<std::string>& ids, double dx, double dy);
std::unique_ptr<Command> replace_entity(int index, Entity after, std::string what);  // rename, retype, resize, rotate, ...

// [SECTION] History
class History {
 public:
  void execute(std::unique_ptr<Command> c, World& w);  // applies c and records it
  bool undo(World& w);                                 // false when nothing to undo
  bool redo(World& w);
  bool can_undo() const { return done_ > 0; }
  bool can_redo() const { return done_ < stack_.size(); }
  std::string undo_name() const;  // "" when nothing to undo
  std::string redo_name() const;
  size_t size() const { return stack_.size(); }
  long state() const;             // identifies the current point in the history
  void clear();

 private:
  std::vector<std::unique_ptr<Command>> stack_;
  std::vector<long> ids_;
  size_t done_ = 0;
  long next_id_ = 1;
};

// [SECTION] WorldDocument
struct WorldDocument {
  World world;
  std::string path;       // "" until saved or loaded
  History history;
  long saved_state = 0;
  const Schema* schema = nullptr;  // for type lists and validation (may be null)

  void execute(std::unique_ptr<Command> c) { history.execute(std::move(c), world); }
  bool undo() { return history.undo(world); }
  bool redo() { return history.redo(world); }
  bool dirty() const { return history.state() != saved_state; }

  std::vector<Problem> problems() const;                     // validate_world + types the schema does not know
  std::vector<std::string> region_types() const;             // the schema's "region_type" domain (or the world's)
  std::vector<std::string> object_types() const;             // the schema's "object_type" domain (or the world's)
  std::string unique_id(const std::string& prefix) const;    // "r8": not yet used in the world

  // Saves as native JSON, or H2SL XML (".xml": objects only). Returns "" or the reason it refused/failed.
  std::string save(const std::string& to);
  // Loads a world file (JSON, or H2SL XML: an example's <world> or a bare <world>). Returns "" or the error.
  std::string load(const std::string& from);
};

}  // namespace hdcg
