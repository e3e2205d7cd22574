#include "viz/map_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/symbols.h"

namespace hdcg::viz {

ImU32 type_colour(const std::string& type, float alpha) {
  static const float palette[][3] = {{0.35f, 0.60f, 0.90f}, {0.90f, 0.55f, 0.25f}, {0.40f, 0.75f, 0.40f},
                                     {0.85f, 0.35f, 0.40f}, {0.65f, 0.50f, 0.85f}, {0.60f, 0.45f, 0.35f},
                                     {0.90f, 0.50f, 0.75f}, {0.55f, 0.55f, 0.55f}, {0.75f, 0.75f, 0.30f},
                                     {0.30f, 0.75f, 0.80f}};
  static const char* known[] = {"kitchen", "hallway", "lobby", "office", "stairs", "bathroom", "bedroom", "lab", "elevator", "closet"};
  size_t idx = 0;
  bool found = false;
  for (size_t i = 0; i < 10; ++i)
    if (type == known[i]) idx = i, found = true;
  if (!found) {
    unsigned h = 2166136261u;
    for (char c : type) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    idx = h % 10;
  }
  return ImGui::ColorConvertFloat4ToU32(ImVec4(palette[idx][0], palette[idx][1], palette[idx][2], alpha));
}

Vec2 MapCanvas::to_world(ImVec2 s) const {
  double cx = origin_.x + size_.x / 2, cy = origin_.y + size_.y / 2;
  return {centre.x + (s.x - cx) / scale, centre.y - (s.y - cy) / scale};
}

ImVec2 MapCanvas::to_screen(Vec2 w) const {
  double cx = origin_.x + size_.x / 2, cy = origin_.y + size_.y / 2;
  return ImVec2(static_cast<float>(cx + (w.x - centre.x) * scale), static_cast<float>(cy - (w.y - centre.y) * scale));
}

bool MapCanvas::selected(const std::string& id) const {
  return std::find(selection.begin(), selection.end(), id) != selection.end();
}

void MapCanvas::fit(const World& w) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& e : w.entities) {
    auto pts = e.outline();
    if (pts.empty()) pts.push_back({e.position.x, e.position.y});
    for (const auto& p : pts) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  if (x0 > x1) x0 = -5, y0 = -5, x1 = 5, y1 = 5;
  centre = {(x0 + x1) / 2, (y0 + y1) / 2};
  double sw = std::max(size_.x, 100.0f), sh = std::max(size_.y, 100.0f);
  scale = std::min(sw / std::max(x1 - x0 + 2, 1.0), sh / std::max(y1 - y0 + 2, 1.0));
  fit_pending = false;
}

static bool inside(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  return in;
}

int MapCanvas::pick(const World& w, Vec2 p) const {
  double r = std::max(0.4, 8.0 / scale);
  for (int i = static_cast<int>(w.entities.size()) - 1; i >= 0; --i) {
    const Entity& e = w.entities[static_cast<size_t>(i)];
    if (e.shape == Shape::None && std::hypot(e.position.x - p.x, e.position.y - p.y) <= r) return i;
  }
  for (int i = static_cast<int>(w.entities.size()) - 1; i >= 0; --i) {
    const Entity& e = w.entities[static_cast<size_t>(i)];
    if (e.shape != Shape::None && inside(e.outline(), p)) return i;
  }
  return -1;
}

void MapCanvas::toolbar() {
  struct B {
    Tool t;
    const char* label;
    const char* tip;
  } buttons[] = {{Tool::Select, "Select", "Select, move (drag) and resize (drag a corner); shift adds to the selection"},
                 {Tool::AddRegion, "Region", "Add a rectangular region: drag on the map"},
                 {Tool::AddPolygon, "Polygon", "Add a polygon region: click its corners, click the first one to close"},
                 {Tool::AddObject, "Object", "Add an object: click on the map"},
                 {Tool::Robot, "Robot", "Turn the robot: drag towards where it should face"}};
  for (const auto& b : buttons) {
    bool on = tool == b.t;
    if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(b.label)) tool = b.t, polygon_.clear();
    if (on) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", b.tip);
    ImGui::SameLine();
  }
  if (ImGui::Button("Fit")) fit_pending = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Fit the whole world in view");
}

void MapCanvas::draw_world(const WorldDocument& doc, ImDrawList* dl) const {
  ImVec2 a = origin_, b(origin_.x + size_.x, origin_.y + size_.y);
  dl->AddRectFilled(a, b, IM_COL32(28, 30, 34, 255));
  // Grid: 1 m, or coarser when zoomed out.
  double step = 1;
  while (step * scale < 14) step *= 5;
  Vec2 w0 = to_world(a), w1 = to_world(b);
  for (double x = std::floor(w0.x / step) * step; x <= w1.x; x += step) {
    float sx = to_screen({x, 0}).x;
    bool major = std::fmod(std::fabs(x), step * 5) < 1e-9;
    dl->AddLine(ImVec2(sx, a.y), ImVec2(sx, b.y), major ? IM_COL32(70, 74, 82, 255) : IM_COL32(44, 47, 53, 255));
  }
  for (double y = std::floor(w1.y / step) * step; y <= w0.y; y += step) {
    float sy = to_screen({0, y}).y;
    bool major = std::fmod(std::fabs(y), step * 5) < 1e-9;
    dl->AddLine(ImVec2(a.x, sy), ImVec2(b.x, sy), major ? IM_COL32(70, 74, 82, 255) : IM_COL32(44, 47, 53, 255));
  }
  Vec2 offset{0, 0};
  if (drag_ == Drag::Move) offset = {drag_now_.x - drag_start_.x, drag_now_.y - drag_start_.y};
  for (const auto& e : doc.world.entities) {
    if (e.shape == Shape::None) continue;
    bool sel = selected(e.id);
    std::vector<ImVec2> pts;
    for (auto p : e.outline()) {
      if (sel) p.x += offset.x, p.y += offset.y;
      pts.push_back(to_screen(p));
    }
    if (pts.size() >= 3) {
      dl->AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()), type_colour(e.type, 0.45f));
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), sel ? IM_COL32(255, 255, 255, 255) : type_colour(e.type),
                      ImDrawFlags_Closed, sel ? 3.0f : 1.5f);
    }
    if (std::find(highlight.begin(), highlight.end(), e.id) != highlight.end() && pts.size() >= 3)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(255, 220, 70, 255), ImDrawFlags_Closed, 4.0f);
    Vec2 c = e.centre();
    if (sel) c.x += offset.x, c.y += offset.y;
    ImVec2 sc = to_screen(c);
    std::string label = e.id + "  " + e.type;
    ImVec2 ts = ImGui::CalcTextSize(label.c_str());
    dl->AddText(ImVec2(sc.x - ts.x / 2, sc.y - ts.y / 2), IM_COL32(240, 240, 240, 255), label.c_str());
    if (sel && e.shape == Shape::Rect && selection.size() == 1)
      for (const auto& p : pts) dl->AddRectFilled(ImVec2(p.x - 4, p.y - 4), ImVec2(p.x + 4, p.y + 4), IM_COL32(255, 255, 255, 255));
  }
  for (const auto& e : doc.world.entities) {
    if (e.shape != Shape::None) continue;
    bool sel = selected(e.id);
    Vec2 p{e.position.x, e.position.y};
    if (sel) p.x += offset.x, p.y += offset.y;
    ImVec2 s = to_screen(p);
    if (e.type == "robot") {
      double yaw = yaw_of(e.orientation);
      if (drag_ == Drag::Rotate) yaw = std::atan2(drag_now_.y - e.position.y, drag_now_.x - e.position.x);
      float r = 11;
      auto at = [&](double ang, float len) {
        return ImVec2(s.x + len * static_cast<float>(std::cos(ang)), s.y - len * static_cast<float>(std::sin(ang)));
      };
      dl->AddTriangleFilled(at(yaw, r * 1.4f), at(yaw + 2.5, r), at(yaw - 2.5, r), IM_COL32(250, 210, 60, 255));
      if (sel) dl->AddCircle(s, r + 5, IM_COL32(255, 255, 255, 255), 24, 2);
      dl->AddText(ImVec2(s.x + 12, s.y + 4), IM_COL32(250, 210, 60, 255), "robot");
    } else {
      dl->AddCircleFilled(s, 6, type_colour(e.type));
      if (sel) dl->AddCircle(s, 9, IM_COL32(255, 255, 255, 255), 20, 2);
      std::string label = e.id + " " + e.type;
      dl->AddText(ImVec2(s.x + 9, s.y - 7), IM_COL32(230, 230, 230, 255), label.c_str());
    }
  }
  if (drag_ == Drag::Create) {
    ImVec2 p = to_screen(drag_start_), q = to_screen(drag_now_);
    dl->AddRectFilled(ImVec2(std::min(p.x, q.x), std::min(p.y, q.y)), ImVec2(std::max(p.x, q.x), std::max(p.y, q.y)),
                      IM_COL32(120, 180, 255, 70));
    dl->AddRect(ImVec2(std::min(p.x, q.x), std::min(p.y, q.y)), ImVec2(std::max(p.x, q.x), std::max(p.y, q.y)),
                IM_COL32(120, 180, 255, 255));
  }
  for (size_t i = 0; i < polygon_.size(); ++i) {
    ImVec2 p = to_screen(polygon_[i]);
    dl->AddCircleFilled(p, 4, IM_COL32(120, 180, 255, 255));
    if (i) dl->AddLine(to_screen(polygon_[i - 1]), p, IM_COL32(120, 180, 255, 255), 2);
  }
}

void MapCanvas::finish_drag(WorldDocument& doc) {
  Vec2 a = drag_start_, b = drag_now_;
  switch (drag_) {
    case Drag::Create: {
      double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x), y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
      if (x1 - x0 < 0.1 || y1 - y0 < 0.1) {
        status = "drag farther to make a region";
        break;
      }
      Entity e;
      e.cls = EntityClass::Region;
      e.id = doc.unique_id("r");
      auto types = doc.region_types();
      e.type = types.empty() ? "room" : types.front();
      e.shape = Shape::Rect;
      e.rect[0] = x0, e.rect[1] = y0, e.rect[2] = x1, e.rect[3] = y1;
      status = "added region " + e.id;
      selection = {e.id};
      doc.execute(add_entity(e));
      break;
    }
    case Drag::Move:
      if (std::hypot(b.x - a.x, b.y - a.y) > 1e-9 && !selection.empty()) {
        doc.execute(move_entities(selection, b.x - a.x, b.y - a.y));
        status = "moved " + std::to_string(selection.size()) + " entit" + (selection.size() == 1 ? "y" : "ies");
      }
      break;
    case Drag::Resize: {
      int i = selection.size() == 1 ? doc.world.index_of(selection[0]) : -1;
      if (i < 0) break;
      Entity e = doc.world.entities[static_cast<size_t>(i)];
      double* r = e.rect;
      if (corner_ == 0 || corner_ == 3) r[0] = b.x; else r[2] = b.x;
      if (corner_ == 0 || corner_ == 1) r[1] = b.y; else r[3] = b.y;
      if (r[0] > r[2]) std::swap(r[0], r[2]);
      if (r[1] > r[3]) std::swap(r[1], r[3]);
      doc.execute(replace_entity(i, e, "resize " + e.id));
      break;
    }
    case Drag::Rotate: {
      for (size_t i = 0; i < doc.world.entities.size(); ++i) {
        Entity e = doc.world.entities[i];
        if (e.type != "robot") continue;
        e.orientation = quat_from_yaw(std::atan2(b.y - e.position.y, b.x - e.position.x));
        doc.execute(replace_entity(static_cast<int>(i), e, "turn the robot"));
        break;
      }
      break;
    }
    default: break;
  }
  drag_ = Drag::None;
}

void MapCanvas::draw(WorldDocument& doc, ImVec2 size) {
  ImGuiIO& io = ImGui::GetIO();
  size.x = std::max(size.x, 50.0f), size.y = std::max(size.y, 50.0f);
  ImGui::InvisibleButton("##map", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle | ImGuiButtonFlags_MouseButtonRight);
  origin_ = ImGui::GetItemRectMin();
  size_ = ImGui::GetItemRectSize();
  if (fit_pending) fit(doc.world);
  bool hovered = ImGui::IsItemHovered();
  Vec2 m = to_world(io.MousePos);
  if (hovered && io.MouseWheel != 0) {
    scale = std::clamp(scale * std::pow(1.15, io.MouseWheel), 0.01, 2000.0);
    Vec2 after = to_world(io.MousePos);
    centre.x += m.x - after.x, centre.y += m.y - after.y;
  }
  bool space = ImGui::IsKeyDown(ImGui::GetKeyIndex(ImGuiKey_Space));
  if (hovered && drag_ == Drag::None && (ImGui::IsMouseClicked(2) || (space && ImGui::IsMouseClicked(0)))) drag_ = Drag::Pan;
  if (drag_ == Drag::Pan) {
    centre.x -= io.MouseDelta.x / scale, centre.y += io.MouseDelta.y / scale;
    if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(2)) drag_ = Drag::None;
  } else if (hovered && drag_ == Drag::None && ImGui::IsMouseClicked(0)) {
    drag_start_ = drag_now_ = m;
    switch (tool) {
      case Tool::Select: {
        // A corner handle of the one selected rectangle?
        if (selection.size() == 1) {
          int i = doc.world.index_of(selection[0]);
          if (i >= 0 && doc.world.entities[static_cast<size_t>(i)].shape == Shape::Rect) {
            auto pts = doc.world.entities[static_cast<size_t>(i)].outline();
            for (int c = 0; c < 4; ++c) {
              ImVec2 s = to_screen(pts[static_cast<size_t>(c)]);
              if (std::fabs(s.x - io.MousePos.x) <= 6 && std::fabs(s.y - io.MousePos.y) <= 6) corner_ = c, drag_ = Drag::Resize;
            }
          }
        }
        if (drag_ == Drag::Resize) break;
        int i = pick(doc.world, m);
        if (i < 0) {
          if (!io.KeyShift) selection.clear();
          break;
        }
        const std::string& id = doc.world.entities[static_cast<size_t>(i)].id;
        if (io.KeyShift) {
          auto it = std::find(selection.begin(), selection.end(), id);
          if (it != selection.end()) selection.erase(it);
          else selection.push_back(id);
        } else if (!selected(id)) {
          selection = {id};
        }
        if (selected(id)) drag_ = Drag::Move;
        break;
      }
      case Tool::AddRegion: drag_ = Drag::Create; break;
      case Tool::AddPolygon: {
        if (polygon_.size() >= 3) {
          ImVec2 first = to_screen(polygon_[0]);
          if (std::hypot(first.x - io.MousePos.x, first.y - io.MousePos.y) <= 8) {
            Entity e;
            e.cls = EntityClass::Region;
            e.id = doc.unique_id("r");
            auto types = doc.region_types();
            e.type = types.empty() ? "room" : types.front();
            e.shape = Shape::Polygon;
            e.polygon = polygon_;
            polygon_.clear();
            selection = {e.id};
            status = "added region " + e.id;
            doc.execute(add_entity(e));
            break;
          }
        }
        polygon_.push_back(m);
        break;
      }
      case Tool::AddObject: {
        Entity e;
        e.cls = EntityClass::Object;
        e.id = doc.unique_id("o");
        auto types = doc.object_types();
        e.type = types.empty() ? "box" : types.front() == "robot" && types.size() > 1 ? types[1] : types.front();
        e.position = {m.x, m.y, 0};
        selection = {e.id};
        status = "added object " + e.id;
        doc.execute(add_entity(e));
        break;
      }
      case Tool::Robot:
        if (doc.world.robot()) drag_ = Drag::Rotate;
        else status = "this world has no robot";
        break;
    }
  }
  if (drag_ != Drag::None && drag_ != Drag::Pan) drag_now_ = m;
  if (drag_ != Drag::None && drag_ != Drag::Pan && ImGui::IsMouseReleased(0)) finish_drag(doc);
  bool focus = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) || hovered;
  if (focus && !io.WantTextInput) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete)) && !selection.empty()) {
      status = "deleted " + std::to_string(selection.size());
      doc.execute(remove_entities(selection));
      selection.clear();
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      if (drag_ != Drag::None) drag_ = Drag::None;
      else if (!polygon_.empty()) polygon_.clear();
      else selection.clear();
    }
  }
  // Selection may name entities an undo removed.
  selection.erase(std::remove_if(selection.begin(), selection.end(), [&](const std::string& id) { return !doc.world.find(id); }),
                  selection.end());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin_, ImVec2(origin_.x + size_.x, origin_.y + size_.y), true);
  draw_world(doc, dl);
  char coords[96];
  if (hovered) std::snprintf(coords, sizeof coords, "%.2f, %.2f m   %.0f px/m", m.x, m.y, scale);
  else std::snprintf(coords, sizeof coords, "%zu entities   %.0f px/m", doc.world.entities.size(), scale);
  dl->AddText(ImVec2(origin_.x + 6, origin_.y + size_.y - 20), IM_COL32(170, 170, 170, 255), coords);
  dl->PopClipRect();
}

void WorldInspector::draw(WorldDocument& doc, MapCanvas& canvas) {
  ImGui::TextDisabled("%s", doc.path.empty() ? "(unsaved world)" : doc.path.c_str());
  ImGui::Separator();
  if (canvas.selection.size() == 1) {
    int i = doc.world.index_of(canvas.selection[0]);
    if (i >= 0) {
      Entity e = doc.world.entities[static_cast<size_t>(i)];
      if (editing != e.id) {
        std::snprintf(name_buf, sizeof name_buf, "%s", e.id.c_str());
        editing = e.id;
      }
      ImGui::Text("%s", to_string(e.cls));
      if (ImGui::InputText("name", name_buf, sizeof name_buf, ImGuiInputTextFlags_EnterReturnsTrue)) {
        std::string to = name_buf;
        if (to.empty() || (to != e.id && doc.world.find(to))) {
          canvas.status = to.empty() ? "a name cannot be empty" : "'" + to + "' is taken";
          std::snprintf(name_buf, sizeof name_buf, "%s", e.id.c_str());
        } else if (to != e.id) {
          Entity after = e;
          after.id = to;
          doc.execute(replace_entity(i, after, "rename " + e.id + " to " + to));
          canvas.selection = {to};
          editing = to;
          canvas.status = "renamed to " + to;
        }
      }
      name_min = ImGui::GetItemRectMin(), name_max = ImGui::GetItemRectMax();
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Type a new name and press Enter");
      auto types = e.cls == EntityClass::Region ? doc.region_types() : doc.object_types();
      if (ImGui::BeginCombo("type", e.type.c_str())) {
        for (const auto& t : types)
          if (ImGui::Selectable(t.c_str(), t == e.type) && t != e.type) {
            Entity after = e;
            after.type = t;
            doc.execute(replace_entity(i, after, "set " + e.id + " to " + t));
          }
        ImGui::EndCombo();
      }
      if (e.shape == Shape::Rect) {
        float r[4] = {static_cast<float>(e.rect[0]), static_cast<float>(e.rect[1]), static_cast<float>(e.rect[2]),
                      static_cast<float>(e.rect[3])};
        if (ImGui::InputFloat4("x0 y0 x1 y1", r, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue)) {
          Entity after = e;
          for (int k = 0; k < 4; ++k) after.rect[k] = r[k];
          doc.execute(replace_entity(i, after, "edit " + e.id));
        }
      } else if (e.shape == Shape::None) {
        float p[3] = {static_cast<float>(e.position.x), static_cast<float>(e.position.y), static_cast<float>(e.position.z)};
        if (ImGui::InputFloat3("x y z", p, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue)) {
          Entity after = e;
          after.position = {p[0], p[1], p[2]};
          doc.execute(replace_entity(i, after, "move " + e.id));
        }
        if (e.type == "robot") {
          float deg = static_cast<float>(yaw_of(e.orientation) * 180 / M_PI);
          if (ImGui::SliderFloat("heading", &deg, -180, 180, "%.0f deg") && ImGui::IsItemDeactivatedAfterEdit()) {
            Entity after = e;
            after.orientation = quat_from_yaw(deg * M_PI / 180);
            doc.execute(replace_entity(i, after, "turn the robot"));
          }
        }
      }
    }
  } else if (canvas.selection.size() > 1) {
    ImGui::Text("%zu entities selected", canvas.selection.size());
  } else {
    ImGui::TextDisabled("Click an entity to inspect it.");
  }
  ImGui::Separator();
  // Every entity, coloured by type; a click selects it (shift adds).
  if (ImGui::BeginChild("entities", ImVec2(0, std::min(220.0f, 22.0f * static_cast<float>(doc.world.entities.size()) + 8)), true)) {
    ImGuiListClipper clip;
    clip.Begin(static_cast<int>(doc.world.entities.size()));
    while (clip.Step())
      for (int k = clip.DisplayStart; k < clip.DisplayEnd; ++k) {
        const Entity& e = doc.world.entities[static_cast<size_t>(k)];
        ImGui::PushID(k);
        ImVec4 col = ImGui::ColorConvertU32ToFloat4(e.type == "robot" ? IM_COL32(250, 210, 60, 255) : type_colour(e.type));
        ImGui::ColorButton("##c", col, ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
        ImGui::SameLine();
        std::string label = e.id + "  " + e.type;
        if (ImGui::Selectable(label.c_str(), canvas.selected(e.id))) {
          if (ImGui::GetIO().KeyShift) canvas.selection.push_back(e.id);
          else canvas.selection = {e.id};
        }
        ImGui::PopID();
      }
  }
  ImGui::EndChild();
  auto problems = doc.problems();
  if (problems.empty()) ImGui::TextColored(ImVec4(0.5f, 0.85f, 0.5f, 1), "world is valid");
  for (const auto& p : problems) ImGui::TextColored(ImVec4(1, 0.45f, 0.4f, 1), "%s", p.message.c_str());
  if (doc.schema) {
    if (counted_state_ != doc.history.state() || counted_world_ != &doc.world || per_kind_.size() != doc.schema->kinds.size()) {
      SymbolSpace sp = SymbolSpace::build(*doc.schema, doc.world);
      per_kind_ = sp.count_per_kind();
      constituents_ = sp.size();
      rules_ = sp.rules().size();
      counted_state_ = doc.history.state();
      counted_world_ = &doc.world;
    }
    ImGui::Text("symbol space (%s): %d constituents", doc.schema->name.c_str(), constituents_);
    for (size_t k = 0; k < doc.schema->kinds.size() && k < per_kind_.size(); ++k)
      ImGui::BulletText("%s: %d", doc.schema->kinds[k].name.c_str(), per_kind_[k]);
    ImGui::Text("rules: %d", rules_);
  }
}

}  // namespace hdcg::viz
