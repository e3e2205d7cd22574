#include "annotator/example_document.h"

#include <algorithm>
#include <filesystem>

#include "annotator/annotation.h"
#include "corpus/formats.h"

namespace hdcg {

namespace {

bool names_any(const Constituent& c, const std::vector<std::string>& ids) {
  for (const auto& a : ids_named(c))  // a container's members too
    if (std::find(ids.begin(), ids.end(), a) != ids.end()) return true;
  return false;
}

// Drops every grounding that names one of `ids`; true when something changed.
bool drop_groundings(Phrase& root, const std::vector<std::string>& ids) {
  bool changed = false;
  root.visit_postorder_mut([&](Phrase& p) {
    auto end = std::remove_if(p.groundings.begin(), p.groundings.end(), [&](const Constituent& c) { return names_any(c, ids); });
    changed |= end != p.groundings.end();
    p.groundings.erase(end, p.groundings.end());
  });
  return changed;
}

// Re-derives (derive_rules) the rules of every phrase whose groundings differ between `before` and
// `after` (same shape), and the root's; rules set by hand are kept (the checker flags those that no
// longer admit the groundings).
void rederive_changed(const Schema& s, const World& w, const Phrase& before, Phrase& after) {
  for (const PhrasePath& p : phrase_paths(after)) {
    const Phrase* b = phrase_at(before, p);
    if (!b || b->groundings != phrase_at_mut(after, p)->groundings) rederive(s, w, after, p);
  }
}

// Re-derives the rules of every phrase with a grounding that names `id`, and the root's.
void rederive_naming(const Schema& s, const World& w, Phrase& root, const std::string& id) {
  for (const PhrasePath& p : phrase_paths(root)) {
    const Phrase* q = phrase_at_mut(root, p);
    bool names = false;
    for (const auto& c : q->groundings) names |= names_any(c, {id});
    if (names && std::none_of(q->groundings.begin(), q->groundings.end(),
                              [&](const Constituent& c) { return check_constituent(s, w, c).has_value(); }))
      rederive(s, w, root, p);
  }
}

void rename_groundings(Phrase& root, const std::string& from, const std::string& to) {
  root.visit_postorder_mut([&](Phrase& p) {
    for (auto& c : p.groundings)
      for (auto& a : c.args) {
        if (a == from) a = to;
        if (a.find(kMemberSeparator) == std::string::npos) continue;
        std::vector<std::string> members = split_members(a);  // a container's member (its place in world order stays)
        std::replace(members.begin(), members.end(), from, to);
        a = join_members(members);
      }
  });
}

class AddEntity : public Command {
 public:
  explicit AddEntity(Entity e) : e_(std::move(e)) {}
  std::string name() const override { return std::string("add ") + to_string(e_.cls) + " " + e_.id; }
  void apply(Example& ex, const Schema*) override { ex.world.entities.push_back(e_); }
  void revert(Example& ex) override {
    int i = ex.world.index_of(e_.id);
    if (i >= 0) ex.world.entities.erase(ex.world.entities.begin() + i);
  }

 private:
  Entity e_;
};

class RemoveEntities : public Command {
 public:
  explicit RemoveEntities(std::vector<std::string> ids) : ids_(std::move(ids)) {
    std::sort(ids_.begin(), ids_.end());
    ids_.erase(std::unique(ids_.begin(), ids_.end()), ids_.end());
  }
  std::string name() const override {
    return ids_.size() == 1 ? "delete " + ids_[0] : "delete " + std::to_string(ids_.size()) + " entities";
  }
  void apply(Example& ex, const Schema* s) override {
    removed_.clear();
    auto& es = ex.world.entities;
    for (int i = static_cast<int>(es.size()) - 1; i >= 0; --i)
      if (std::binary_search(ids_.begin(), ids_.end(), es[static_cast<size_t>(i)].id)) {
        removed_.push_back({i, es[static_cast<size_t>(i)]});
        es.erase(es.begin() + i);
      }
    tree_before_ = ex.tree;
    tree_changed_ = drop_groundings(ex.tree, ids_);
    if (tree_changed_ && s) rederive_changed(*s, ex.world, tree_before_, ex.tree);
  }
  void revert(Example& ex) override {
    for (auto it = removed_.rbegin(); it != removed_.rend(); ++it)
      ex.world.entities.insert(ex.world.entities.begin() + it->first, it->second);
    if (tree_changed_) ex.tree = tree_before_;
  }

 private:
  std::vector<std::string> ids_;
  std::vector<std::pair<int, Entity>> removed_;  // descending index order
  Phrase tree_before_;
  bool tree_changed_ = false;
};

void shift(Entity& e, double dx, double dy) {
  if (e.shape == Shape::None) e.position.x += dx, e.position.y += dy;  // a region's position is only its height
  if (e.shape == Shape::Rect) e.rect[0] += dx, e.rect[2] += dx, e.rect[1] += dy, e.rect[3] += dy;
  for (auto& p : e.polygon) p.x += dx, p.y += dy;
}

class MoveEntities : public Command {
 public:
  MoveEntities(std::vector<std::string> ids, double dx, double dy) : ids_(std::move(ids)), dx_(dx), dy_(dy) {}
  std::string name() const override { return ids_.size() == 1 ? "move " + ids_[0] : "move " + std::to_string(ids_.size()) + " entities"; }
  void apply(Example& ex, const Schema*) override { run(ex.world, dx_, dy_); }
  void revert(Example& ex) override { run(ex.world, -dx_, -dy_); }

 private:
  void run(World& w, double dx, double dy) {
    for (auto& e : w.entities)
      if (std::find(ids_.begin(), ids_.end(), e.id) != ids_.end()) shift(e, dx, dy);
  }
  std::vector<std::string> ids_;
  double dx_, dy_;
};

class ReplaceEntity : public Command {
 public:
  ReplaceEntity(int index, Entity after, std::string what) : index_(index), after_(std::move(after)), what_(std::move(what)) {}
  std::string name() const override { return what_; }
  void apply(Example& ex, const Schema* s) override {
    Entity& slot = ex.world.entities.at(static_cast<size_t>(index_));
    before_ = slot;
    slot = after_;
    tree_before_ = ex.tree;
    if (before_.id != after_.id) rename_groundings(ex.tree, before_.id, after_.id);
    // A retyped entity (a lobby made a kitchen, a block recoloured) changes the rules its groundings require.
    if (s) rederive_naming(*s, ex.world, ex.tree, after_.id);
  }
  void revert(Example& ex) override {
    ex.world.entities.at(static_cast<size_t>(index_)) = before_;
    ex.tree = tree_before_;
  }

 private:
  int index_;
  Entity after_, before_;
  Phrase tree_before_;
  std::string what_;
};

class SetTree : public Command {
 public:
  SetTree(Phrase tree, std::string instruction, std::string what)
      : tree_(std::move(tree)), instruction_(std::move(instruction)), what_(std::move(what)) {}
  std::string name() const override { return what_; }
  void apply(Example& ex, const Schema*) override {
    std::swap(ex.tree, tree_);
    std::swap(ex.instruction, instruction_);
  }
  void revert(Example& ex) override { apply(ex, nullptr); }  // a swap undoes itself

 private:
  Phrase tree_;
  std::string instruction_, what_;
};

class RenameWorld : public Command {
 public:
  explicit RenameWorld(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return "name the world"; }
  void apply(Example& ex, const Schema*) override { std::swap(ex.world.name, name_); }
  void revert(Example& ex) override { apply(ex, nullptr); }  // a swap undoes itself

 private:
  std::string name_;
};

}  // namespace

std::unique_ptr<Command> rename_world(std::string name) { return std::make_unique<RenameWorld>(std::move(name)); }

std::unique_ptr<Command> add_entity(Entity e) { return std::make_unique<AddEntity>(std::move(e)); }
std::unique_ptr<Command> remove_entities(const std::vector<std::string>& ids) { return std::make_unique<RemoveEntities>(ids); }
std::unique_ptr<Command> move_entities(const std::vector<std::string>& ids, double dx, double dy) {
  return std::make_unique<MoveEntities>(ids, dx, dy);
}
std::unique_ptr<Command> replace_entity(int index, Entity after, std::string what) {
  return std::make_unique<ReplaceEntity>(index, std::move(after), std::move(what));
}
std::unique_ptr<Command> set_tree(Phrase tree, std::string instruction, std::string what) {
  return std::make_unique<SetTree>(std::move(tree), std::move(instruction), std::move(what));
}

void History::execute(std::unique_ptr<Command> c, Example& ex, const Schema* s) {
  c->apply(ex, s);
  stack_.resize(done_);
  ids_.resize(done_);
  stack_.push_back(std::move(c));
  ids_.push_back(next_id_++);
  ++done_;
}

bool History::undo(Example& ex) {
  if (!done_) return false;
  stack_[--done_]->revert(ex);
  return true;
}

bool History::redo(Example& ex, const Schema* s) {
  if (done_ >= stack_.size()) return false;
  stack_[done_++]->apply(ex, s);
  return true;
}

std::string History::undo_name() const { return done_ ? stack_[done_ - 1]->name() : ""; }
std::string History::redo_name() const { return done_ < stack_.size() ? stack_[done_]->name() : ""; }
long History::state() const { return done_ ? ids_[done_ - 1] : 0; }
void History::clear() {
  stack_.clear();
  ids_.clear();
  done_ = 0;
}

ExampleDocument::ExampleDocument() {
  schema_ = SchemaLibrary::builtin().find("navigation");
  ex_.schema = "navigation";
  ex_.world.name = "untitled";
}

std::string ExampleDocument::title() const {
  if (!path_.empty()) return path_;
  if (!world_path_.empty()) return world_path_;
  return ex_.world.name.empty() || ex_.world.name == "untitled" ? "untitled world" : ex_.world.name;
}

void ExampleDocument::execute(std::unique_ptr<Command> c) {
  history_.execute(std::move(c), ex_, schema_);
  ++revision_;
}

bool ExampleDocument::undo() {
  if (!history_.undo(ex_)) return false;
  ++revision_;
  return true;
}

bool ExampleDocument::redo() {
  if (!history_.redo(ex_, schema_)) return false;
  ++revision_;
  return true;
}

void ExampleDocument::reset(Example ex, const Schema* schema, std::string path, std::string world_path) {
  ex_ = std::move(ex);
  schema_ = schema;
  path_ = std::move(path);
  world_path_ = std::move(world_path);
  history_.clear();
  saved_state_ = history_.state();
  world_on_disk_ = ex_.world;
  if (!path_.empty()) example_on_disk_ = std::make_pair(ex_.instruction, ex_.tree);
  else example_on_disk_.reset();
  ++revision_;
  ++opened_;
}

bool ExampleDocument::example_changed() const {
  if (!has_tree()) return false;
  return !example_on_disk_ || example_on_disk_->first != ex_.instruction || !(example_on_disk_->second == ex_.tree);
}

std::string ExampleDocument::unsaved_what() const {
  if (!dirty()) return "";
  const bool inline_world = has_tree() && world_path_.empty();  // the example's file holds its world
  const bool ex = example_changed() || (inline_world && world_changed()), w = world_changed() && !inline_world;
  std::string example = path_.empty() ? "the new example (not saved yet)" : "the example " + path_;
  std::string world = world_path_.empty() ? "the world (not saved yet)" : "the world " + world_path_;
  if (ex && w) return example + " and its world " + (world_path_.empty() ? "(not saved yet)" : world_path_);
  if (ex) return example;
  if (w) return world;
  return title();  // an edit and its undo both in the history: the file may still differ in order
}

void ExampleDocument::restore(Example ex, const Schema* schema, std::string path, std::string world_path) {
  reset(std::move(ex), schema, std::move(path), std::move(world_path));
  saved_state_ = -1;  // no history state is -1: dirty until saved
  world_on_disk_.reset();
  example_on_disk_.reset();
}

void ExampleDocument::reset_world(World w, const Schema* schema, std::string world_path) {
  Example ex;
  ex.schema = schema ? schema->name : "navigation";
  ex.id = w.name;
  ex.world = std::move(w);
  reset(std::move(ex), schema, "", std::move(world_path));
}

// The types the schema's domain lists; the world's too when the domain takes them from the world (the h2sl
// schema's object types: "from_world": "object.type", so H2SL's "block" is a type) or is open, or when the
// schema has no such domain.
static std::vector<std::string> domain_or_world(const Schema* s, const char* domain, const World& w, EntityClass c) {
  std::vector<std::string> out;
  const Domain* d = s ? s->find_domain(domain) : nullptr;
  if (d) out = d->values;
  const bool from_world = !d || (d->world_attribute == "type" && d->world_class == c) || d->open != Domain::Open::Closed;
  for (const auto& t : w.types(c))
    if (std::find(out.begin(), out.end(), t) == out.end() && from_world) out.push_back(t);
  return out;
}

std::vector<std::string> ExampleDocument::region_types() const {
  return domain_or_world(schema_, "region_type", ex_.world, EntityClass::Region);
}

std::vector<std::string> ExampleDocument::object_types() const {
  auto out = domain_or_world(schema_, "object_type", ex_.world, EntityClass::Object);
  // Every schema's worlds may hold the robot (H2SL's convention: an object of type "robot").
  if (std::find(out.begin(), out.end(), "robot") == out.end()) out.push_back("robot");
  return out;
}

std::vector<Problem> ExampleDocument::problems() const {
  std::vector<Problem> out = validate_world(ex_.world);
  auto rt = region_types(), ot = object_types();
  for (const auto& e : ex_.world.entities) {
    const auto& known = e.cls == EntityClass::Region ? rt : ot;
    if (e.type == "robot" || known.empty()) continue;
    if (std::find(known.begin(), known.end(), e.type) == known.end())
      out.push_back({e.line, std::string(to_string(e.cls)) + " '" + e.id + "' has unknown type '" + e.type + "'"});
  }
  return out;
}

std::vector<std::string> ExampleDocument::warnings() const {
  std::vector<std::string> out;
  if (ex_.world.entities.empty()) out.push_back("the world is empty: add regions or objects");
  else if (!ex_.world.robot())
    out.push_back("the world has no robot (spatial relations are judged from its viewpoint): place one with the Robot tool");
  return out;
}

std::string ExampleDocument::unique_id(const std::string& prefix) const {
  for (int i = 1;; ++i) {
    std::string id = prefix + std::to_string(i);
    if (!ex_.world.find(id)) return id;
  }
}

std::vector<std::string> ExampleDocument::ids_in_tree(const std::string& entity) const {
  std::vector<std::string> out;
  ex_.tree.visit_postorder([&](const Phrase& p) {
    for (const auto& c : p.groundings)
      if (names_any(c, {entity})) out.push_back(c.str());
  });
  return out;
}

static std::string refusal(const std::vector<Problem>& ps) {
  return "not saved: " + ps.front().message + (ps.size() > 1 ? " (and " + std::to_string(ps.size() - 1) + " more)" : "");
}

std::vector<Problem> ExampleDocument::example_problems() const {
  if (!has_tree() || !schema_) return {};
  auto ps = validate_example(ex_, *schema_);
  // The world's own problems are listed by problems().
  auto ws = validate_world(ex_.world);
  ps.erase(ps.begin(), ps.begin() + static_cast<long>(std::min(ws.size(), ps.size())));
  return ps;
}

static std::string world_bytes(const World& w, const std::string& to) {
  return std::filesystem::path(to).extension() == ".xml" ? world_to_h2sl_xml(w) : world_to_json_text(w);
}

std::string ExampleDocument::save_world(const std::string& to) {
  auto ps = problems();
  if (!ps.empty()) return refusal(ps);
  try {
    write_file_atomic(to, world_bytes(ex_.world, to));
  } catch (const std::exception& e) {
    return std::string("not saved: ") + e.what();
  }
  world_path_ = to;
  world_on_disk_ = ex_.world;
  if (!has_tree() && path_.empty()) saved_state_ = history_.state();
  return "";
}

// The registry's writer for `to`: the example's own H2SL dialect for .xml, native JSON otherwise.
static const char* format_for(const Example& ex, const std::string& to) {
  if (std::filesystem::path(to).extension() != ".xml") return "json";
  return ex.source_format == "h2sl-master" ? "h2sl-master" : "h2sl";
}

std::string ExampleDocument::save_example(const std::string& to, bool draft) {
  namespace fs = std::filesystem;
  if (!has_tree()) return "not saved: the example has no instruction and tree yet";
  auto ps = problems();
  if (!draft)  // an example's warnings (the data's doubtful points) never block a save; its errors make it a draft
    for (auto& e : example_problems())
      if (!e.warning) ps.push_back(std::move(e));
  if (!ps.empty()) return refusal(ps);
  Example out = ex_;
  const char* format = format_for(ex_, to);
  // A native example refers to its world file (relative to where it is written); H2SL keeps the world inline.
  out.world_ref.clear();
  // A world outside the example's folder is written inline: readers follow references only inside it.
  if (std::string(format) == "json" && !world_path_.empty()) out.world_ref = world_reference(world_path_, to);
  try {
    std::string bytes = example_to(out, format, SchemaLibrary::builtin());
    if (!out.world_ref.empty() && world_changed()) write_file_atomic(world_path_, world_bytes(ex_.world, world_path_));
    write_file_atomic(to, bytes);
  } catch (const std::exception& e) {
    return std::string("not saved: ") + e.what();
  }
  ex_.world_ref = out.world_ref;
  path_ = to;
  saved_state_ = history_.state();
  if (!out.world_ref.empty()) world_on_disk_ = ex_.world;
  example_on_disk_ = std::make_pair(ex_.instruction, ex_.tree);
  return "";
}

std::string ExampleDocument::save(bool draft) {
  if (!path_.empty()) return save_example(path_, draft);
  if (has_tree()) return "not saved: the example has no file yet (File > Save example as)";
  if (!world_path_.empty()) return save_world(world_path_);
  return "not saved: choose a file (File > Save world as)";
}

std::string ExampleDocument::load_world(const std::string& from, World& out) {
  try {
    out = read_world_any(from);
    return "";
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return from + ": " + e.what();
  }
}

}  // namespace hdcg
