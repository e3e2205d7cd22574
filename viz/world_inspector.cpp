#include "viz/world_inspector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/symbols.h"
#include "viz/map_canvas.h"

namespace hdcg::viz {

void WorldInspector::entity_list(Session& s) {
  const World& w = s.doc.world();
  const float row = ImGui::GetFrameHeight();
  // A fixed height, whatever is selected, so rows never move under the cursor.
  float h = std::clamp(row * static_cast<float>(w.entities.size()) + 8, row * 3, row * 9);
  list_top = ImGui::GetCursorScreenPos();
  if (ImGui::BeginChild("entities", ImVec2(0, h), true)) {
    // An entity selected elsewhere (on the map, or just added) is scrolled into view.
    std::string sel = s.selection.entities.empty() ? "" : s.selection.entities.back();
    if (sel != scrolled_to_) {
      scrolled_to_ = sel;
      int k = sel.empty() ? -1 : w.index_of(sel);
      if (k >= 0 && !list_clicked_) {
        float y = static_cast<float>(k) * ImGui::GetTextLineHeightWithSpacing();
        if (y < ImGui::GetScrollY() || y > ImGui::GetScrollY() + ImGui::GetWindowHeight() - row * 1.5f)
          ImGui::SetScrollY(std::max(0.0f, y - ImGui::GetWindowHeight() / 2));
      }
    }
    list_clicked_ = false;
    ImGuiListClipper clip;
    clip.Begin(static_cast<int>(w.entities.size()));
    while (clip.Step())
      for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
        const Entity& e = w.entities[static_cast<size_t>(k)];
        ImGui::PushID(k);
        ImVec4 col = ImGui::ColorConvertU32ToFloat4(e.type == "robot" ? IM_COL32(250, 210, 60, 255) : type_colour(e.type));
        ImGui::ColorButton("##c", col, ImGuiColorEditFlags_NoTooltip, ImVec2(row * 0.7f, row * 0.7f));
        ImGui::SameLine();
        std::string label = e.id + "  " + e.type;
        if (ImGui::Selectable(label.c_str(), s.selection.has(e.id))) {
          std::string id = e.id;
          if (ImGui::GetIO().KeyShift) s.selection.toggle(id);
          else s.selection.set(id);
          list_clicked_ = true;  // the row is where the user clicked: no scrolling
        }
        ImGui::PopID();
      }
    if (w.entities.empty()) ImGui::TextDisabled("no entities yet");
  }
  ImGui::EndChild();
}

void WorldInspector::editor(Session& s, int i) {
  const Entity& cur = s.doc.world().entities[static_cast<size_t>(i)];
  const Entity e = cur;  // a copy: commands below replace the world's entity
  // Buffers follow the entity unless the user is typing in them.
  if (editing != e.id || (editing_revision_ != s.doc.revision() && !field_active_ && !ImGui::IsAnyItemActive())) {
    std::snprintf(name_buf, sizeof name_buf, "%s", e.id.c_str());
    if (e.shape == Shape::Rect) std::copy(e.rect, e.rect + 4, fields);
    else fields[0] = e.position.x, fields[1] = e.position.y, fields[2] = e.position.z, fields[3] = 0;
    heading_deg = static_cast<float>(yaw_of(e.orientation) * 180 / M_PI);
    editing = e.id;
    editing_revision_ = s.doc.revision();
  }
  ImGui::Text("%s %s", to_string(e.cls), e.id.c_str());
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("type").x - ImGui::GetStyle().ItemInnerSpacing.x * 2);
  bool enter = ImGui::InputText("name", name_buf, sizeof name_buf, ImGuiInputTextFlags_EnterReturnsTrue);
  name_min = ImGui::GetItemRectMin(), name_max = ImGui::GetItemRectMax();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Letters, digits, '_', '-', '.'; Enter or Tab renames (the example's groundings follow)");
  if (enter || ImGui::IsItemDeactivatedAfterEdit()) {
    std::string to = name_buf;
    std::string why = entity_id_problem(to);
    if (to == e.id) {
    } else if (!why.empty() || s.doc.world().find(to)) {
      s.status.error("not renamed: " + (why.empty() ? "'" + to + "' is taken" : why));
      std::snprintf(name_buf, sizeof name_buf, "%s", e.id.c_str());
    } else {
      Entity after = e;
      after.id = to;
      size_t follow = s.doc.ids_in_tree(e.id).size();
      s.doc.execute(replace_entity(i, after, "rename " + e.id + " to " + to));
      std::replace(s.selection.entities.begin(), s.selection.entities.end(), e.id, to);
      editing = to;
      s.status.info("renamed " + e.id + " to " + to +
                    (follow ? " (" + std::to_string(follow) + " grounding" + (follow == 1 ? "" : "s") + " of the example follow)" : ""));
      return;
    }
  }
  auto types = e.cls == EntityClass::Region ? s.doc.region_types() : s.doc.object_types();
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("type").x - ImGui::GetStyle().ItemInnerSpacing.x * 2);
  if (ImGui::BeginCombo("type", e.type.c_str())) {
    for (const auto& t : types)
      if (ImGui::Selectable(t.c_str(), t == e.type) && t != e.type) {
        Entity after = e;
        after.type = t;
        s.doc.execute(replace_entity(i, after, "set " + e.id + " to " + t));
        s.status.info(e.id + " is now a " + t);
      }
    ImGui::EndCombo();
  }
  // Coordinates: one field each, committed when it loses focus (Tab) or on Enter.
  static const char* rect_names[] = {"x0", "y0", "x1", "y1"};
  static const char* pos_names[] = {"x", "y", "z"};
  int n = e.shape == Shape::Rect ? 4 : e.shape == Shape::None ? 3 : 0;
  bool any_active = false;
  int committed = -1;
  const float w = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) / 2;
  for (int k = 0; k < n; ++k) {
    if (k % 2) ImGui::SameLine();
    ImGui::PushID(k);
    ImGui::SetNextItemWidth(std::max(40.0f, w - ImGui::CalcTextSize("x0").x - ImGui::GetStyle().ItemInnerSpacing.x));
    ImGui::InputDouble(n == 4 ? rect_names[k] : pos_names[k], &fields[k], 0, 0, "%.2f");
    field_min[k] = ImGui::GetItemRectMin(), field_max[k] = ImGui::GetItemRectMax();
    any_active |= ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) committed = k;
    ImGui::PopID();
  }
  field_active_ = any_active;
  if (committed >= 0) {
    Entity after = e;
    if (n == 4) {
      std::copy(fields, fields + 4, after.rect);
      if (!std::all_of(fields, fields + 4, [](double v) { return std::isfinite(v); })) {
        s.status.error("not changed: coordinates must be numbers");
      } else if (after.rect[2] - after.rect[0] < kMinRegionSize || after.rect[3] - after.rect[1] < kMinRegionSize) {
        s.status.error("not changed: x0 must stay below x1 and y0 below y1 by at least 0.1 m (" + e.id + " would be " +
                       std::to_string(after.rect[2] - after.rect[0]).substr(0, 5) + " x " +
                       std::to_string(after.rect[3] - after.rect[1]).substr(0, 5) + " m)");
        std::copy(e.rect, e.rect + 4, fields);
      } else if (!(after == e)) {
        s.doc.execute(replace_entity(i, after, "edit " + e.id));
        s.status.info("edited " + e.id);
      }
    } else {
      after.position = {fields[0], fields[1], fields[2]};
      if (!(after == e)) {
        s.doc.execute(replace_entity(i, after, "move " + e.id));
        s.status.info("moved " + e.id);
      }
    }
    editing_revision_ = s.doc.revision();
  }
  if (e.type == "robot") {
    // The slider holds its own value while dragged; the heading commits on release.
    if (!heading_active_) heading_deg = static_cast<float>(yaw_of(e.orientation) * 180 / M_PI);
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("heading").x - ImGui::GetStyle().ItemInnerSpacing.x * 2);
    ImGui::SliderFloat("heading", &heading_deg, -180, 180, "%.0f deg");
    heading_min = ImGui::GetItemRectMin(), heading_max = ImGui::GetItemRectMax();
    heading_active_ = ImGui::IsItemActive();
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      Entity after = e;
      after.orientation = quat_from_yaw(heading_deg * M_PI / 180);
      s.doc.execute(replace_entity(i, after, "turn the robot"));
      s.status.info("the robot faces " + std::to_string(static_cast<int>(std::lround(heading_deg))) + " deg");
    }
  }
}

void WorldInspector::draw(Session& s, PanelHost&) {
  const ExampleDocument& doc = s.doc;
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("%s", doc.title().c_str());
  ImGui::PopTextWrapPos();
  // The world's name: what Save world as names its file after (a world of several examples is found by it).
  if (world_name_revision_ != doc.revision() && !ImGui::IsAnyItemActive()) {
    std::snprintf(world_name_buf, sizeof world_name_buf, "%s", doc.world().name.c_str());
    world_name_revision_ = doc.revision();
  }
  ImGui::SetNextItemWidth(-ImGui::CalcTextSize("world name").x - ImGui::GetStyle().ItemInnerSpacing.x * 2);
  bool named = ImGui::InputTextWithHint("world name", "untitled", world_name_buf, sizeof world_name_buf, ImGuiInputTextFlags_EnterReturnsTrue);
  named |= ImGui::IsItemDeactivatedAfterEdit();
  world_name_min = ImGui::GetItemRectMin(), world_name_max = ImGui::GetItemRectMax();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The world's name; Save world as names the file after it (Enter renames, Escape keeps it)");
  if (named && doc.world().name != world_name_buf) {
    s.doc.execute(rename_world(world_name_buf));
    s.status.info(std::string("named the world '") + world_name_buf + "'");
  }
  entity_list(s);
  const auto& sel = s.selection.entities;
  int i = sel.size() == 1 ? doc.world().index_of(sel[0]) : -1;
  if (i >= 0) editor(s, i);
  else if (sel.size() > 1) ImGui::Text("%zu entities selected", sel.size());
  else ImGui::TextWrapped("Click an entity (here or on the map) to edit it.");
  ImGui::Separator();
  if (checked_revision_ != doc.revision()) {
    problems_ = doc.problems();
    warnings_ = doc.warnings();
    example_problems_ = doc.example_problems();
    checked_revision_ = doc.revision();
  }
  ImGui::PushTextWrapPos(0);
  if (problems_.empty() && warnings_.empty()) ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1), "world is valid");
  for (const auto& p : problems_) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", p.message.c_str());
  for (const auto& w : warnings_) ImGui::TextColored(ImVec4(0.95f, 0.8f, 0.4f, 1), "%s", w.c_str());
  if (doc.has_tree()) {
    if (example_problems_.empty()) ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1), "annotation is valid");
    for (const auto& p : example_problems_) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "example: %s", p.message.c_str());
  }
  ImGui::PopTextWrapPos();
  if (const Schema* schema = doc.schema()) {
    if (counted_revision_ != doc.revision() || counted_schema_ != schema) {
      SymbolSpace sp = SymbolSpace::build(with_open_values_of(*schema, doc.tree()), doc.world());
      per_kind_ = sp.count_per_kind();
      constituents_ = sp.size();
      rules_ = sp.rules().size();
      counted_revision_ = doc.revision();
      counted_schema_ = schema;
    }
    // The open domains' values as the annotation uses them: the Annotation panel's list holds more (the
    // model's values, and counts and indices up to the world's largest group), and says so.
    ImGui::TextWrapped("symbol space (%s, the counts and indices the annotation names): %d constituents", schema->name.c_str(), constituents_);
    for (size_t k = 0; k < schema->kinds.size() && k < per_kind_.size(); ++k)
      ImGui::BulletText("%s: %d", schema->kinds[k].name.c_str(), per_kind_[k]);
    ImGui::Text("rules: %d", rules_);
  }
  // The containers the annotation names (constituents with a set argument): hover one to outline its members
  // on the map, click to select them.
  if (doc.has_tree()) {
    std::vector<Constituent> sets;
    doc.tree().visit_postorder([&](const Phrase& p) {
      for (const auto& g : p.groundings)
        if (std::any_of(g.args.begin(), g.args.end(), [](const std::string& a) { return a.find(kMemberSeparator) != std::string::npos; }) &&
            std::find(sets.begin(), sets.end(), g) == sets.end())
          sets.push_back(g);
    });
    if (!sets.empty() && ImGui::CollapsingHeader(("containers in the annotation (" + std::to_string(sets.size()) + ")").c_str(),
                                                 ImGuiTreeNodeFlags_DefaultOpen)) {
      for (size_t n = 0; n < sets.size(); ++n) {
        std::vector<std::string> members;
        for (const auto& id : ids_named(sets[n]))
          if (doc.world().find(id)) members.push_back(id);
        ImGui::PushID(static_cast<int>(n));
        const std::string label = sets[n].str() + "  (" + std::to_string(members.size()) + " members)";
        ImGui::PushTextWrapPos(0);
        if (ImGui::Selectable(label.c_str(), false)) s.selection.entities = members;
        ImGui::PopTextWrapPos();
        if (ImGui::IsItemHovered()) s.selection.hovered = members;
        ImGui::PopID();
      }
    }
  }
}

}  // namespace hdcg::viz
