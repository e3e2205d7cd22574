#include "annotator/world_document.h"

#include <algorithm>
#include <filesystem>

#include "corpus/formats.h"

namespace hdcg {

namespace {

class AddEntity : public Command {
 public:
  explicit AddEntity(Entity e) : e_(std::move(e)) {}
  std::string name() const override { return std::string("add ") + to_string(e_.cls) + " " + e_.id; }
  void apply(World& w) override { w.entities.push_back(e_); }
  void revert(World& w) override {
    int i = w.index_of(e_.id);
    if (i >= 0) w.entities.erase(w.entities.begin() + i);
  }

 private:
  Entity e_;
};

class RemoveEntities : public Command {
 public:
  explicit RemoveEntities(std::vector<std::string> ids) : ids_(std::move(ids)) {}
  std::string name() const override {
    return ids_.size() == 1 ? "delete " + ids_[0] : "delete " + std::to_string(ids_.size()) + " entities";
  }
  void apply(World& w) override {
    removed_.clear();
    for (int i = static_cast<int>(w.entities.size()) - 1; i >= 0; --i)
      if (std::find(ids_.begin(), ids_.end(), w.entities[i].id) != ids_.end()) {
        removed_.push_back({i, w.entities[i]});
        w.entities.erase(w.entities.begin() + i);
      }
  }
  void revert(World& w) override {
    for (auto it = removed_.rbegin(); it != removed_.rend(); ++it) w.entities.insert(w.entities.begin() + it->first, it->second);
  }

 private:
  std::vector<std::string> ids_;
  std::vector<std::pair<int, Entity>> removed_;  // descending index order
};

void shift(Entity& e, double dx, double dy) {
  e.position.x += dx, e.position.y += dy;
  if (e.shape == Shape::Rect) e.rect[0] += dx, e.rect[2] += dx, e.rect[1] += dy, e.rect[3] += dy;
  for (auto& p : e.polygon) p.x += dx, p.y += dy;
}

class MoveEntities : public Command {
 public:
  MoveEntities(std::vector<std::string> ids, double dx, double dy) : ids_(std::move(ids)), dx_(dx), dy_(dy) {}
  std::string name() const override { return ids_.size() == 1 ? "move " + ids_[0] : "move " + std::to_string(ids_.size()) + " entities"; }
  void apply(World& w) override { run(w, dx_, dy_); }
  void revert(World& w) override { run(w, -dx_, -dy_); }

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
  void apply(World& w) override {
    before_ = w.entities.at(static_cast<size_t>(index_));
    w.entities[static_cast<size_t>(index_)] = after_;
  }
  void revert(World& w) override { w.entities.at(static_cast<size_t>(index_)) = before_; }

 private:
  int index_;
  Entity after_, before_;
  std::string what_;
};

}  // namespace

std::unique_ptr<Command> add_entity(Entity e) { return std::make_unique<AddEntity>(std::move(e)); }
std::unique_ptr<Command> remove_entities(const std::vector<std::string>& ids) { return std::make_unique<RemoveEntities>(ids); }
std::unique_ptr<Command> move_entities(const std::vector<std::string>& ids, double dx, double dy) {
  return std::make_unique<MoveEntities>(ids, dx, dy);
}
std::unique_ptr<Command> replace_entity(int index, Entity after, std::string what) {
  return std::make_unique<ReplaceEntity>(index, std::move(after), std::move(what));
}

void History::execute(std::unique_ptr<Command> c, World& w) {
  c->apply(w);
  stack_.resize(done_);
  ids_.resize(done_);
  stack_.push_back(std::move(c));
  ids_.push_back(next_id_++);
  ++done_;
}

bool History::undo(World& w) {
  if (!done_) return false;
  stack_[--done_]->revert(w);
  return true;
}

bool History::redo(World& w) {
  if (done_ >= stack_.size()) return false;
  stack_[done_++]->apply(w);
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

static std::vector<std::string> domain_or_world(const Schema* s, const char* domain, const World& w, EntityClass c) {
  std::vector<std::string> out;
  if (s)
    if (const Domain* d = s->find_domain(domain)) out = d->values;
  for (const auto& t : w.types(c))
    if (std::find(out.begin(), out.end(), t) == out.end() && (!s || !s->find_domain(domain))) out.push_back(t);
  return out;
}

std::vector<std::string> WorldDocument::region_types() const { return domain_or_world(schema, "region_type", world, EntityClass::Region); }
std::vector<std::string> WorldDocument::object_types() const { return domain_or_world(schema, "object_type", world, EntityClass::Object); }

std::vector<Problem> WorldDocument::problems() const {
  std::vector<Problem> out = validate_world(world);
  auto rt = region_types(), ot = object_types();
  for (const auto& e : world.entities) {
    const auto& known = e.cls == EntityClass::Region ? rt : ot;
    if (e.type == "robot" || known.empty()) continue;
    if (std::find(known.begin(), known.end(), e.type) == known.end())
      out.push_back({e.line, std::string(to_string(e.cls)) + " '" + e.id + "' has unknown type '" + e.type + "'"});
  }
  return out;
}

std::string WorldDocument::unique_id(const std::string& prefix) const {
  for (int i = 1;; ++i) {
    std::string id = prefix + std::to_string(i);
    if (!world.find(id)) return id;
  }
}

std::string WorldDocument::save(const std::string& to) {
  auto ps = problems();
  if (!ps.empty()) return "not saved: " + ps.front().message + (ps.size() > 1 ? " (and " + std::to_string(ps.size() - 1) + " more)" : "");
  try {
    std::string bytes;
    if (std::filesystem::path(to).extension() == ".xml") {
      Example ex;
      ex.world = world;
      bytes = world_to_h2sl_xml(ex.world);
    } else {
      bytes = world_to_json_text(world);
    }
    write_file_atomic(to, bytes);
  } catch (const std::exception& e) {
    return std::string("not saved: ") + e.what();
  }
  path = to;
  saved_state = history.state();
  return "";
}

std::string WorldDocument::load(const std::string& from) {
  try {
    World w = read_world_any(from);
    world = std::move(w);
    path = from;
    history.clear();
    saved_state = history.state();
    return "";
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return from + ": " + e.what();
  }
}

}  // namespace hdcg
