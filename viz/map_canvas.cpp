#include "viz/map_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cfloat>
#include <cstring>
#include <limits>
#include <optional>

#include "core/symbols.h"

namespace hdcg::viz {

namespace {
constexpr double kMinTurnPixels = 6;  // a Robot-tool drag shorter than this is a click: it places, it does not turn
}  // namespace

std::optional<ImU32> named_colour(const std::string& colour) {
  static const std::pair<const char*, ImU32> names[] = {
      {"red", IM_COL32(220, 50, 47, 255)},     {"orange", IM_COL32(240, 140, 30, 255)}, {"yellow", IM_COL32(235, 215, 50, 255)},
      {"green", IM_COL32(60, 170, 70, 255)},   {"blue", IM_COL32(50, 110, 220, 255)},   {"purple", IM_COL32(140, 80, 200, 255)},
      {"white", IM_COL32(240, 240, 240, 255)}, {"black", IM_COL32(20, 20, 20, 255)},    {"grey", IM_COL32(140, 140, 140, 255)},
      {"gray", IM_COL32(140, 140, 140, 255)},  {"brown", IM_COL32(130, 85, 50, 255)},   {"pink", IM_COL32(235, 130, 180, 255)}};
  for (const auto& [n, c] : names)
    if (colour == n) return c;
  return std::nullopt;
}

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

std::vector<std::string> MapCanvas::outlined(const Session& s) {
  const Phrase* p = s.selection.phrase_selected ? phrase_at(s.doc.tree(), s.selection.phrase) : &s.doc.tree();
  std::vector<std::string> out;
  if (!p) return out;
  for (const auto& g : p->groundings)
    for (const auto& a : ids_named(g))  // a container's members too
      if (s.doc.world().find(a) && std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
  return out;
}

std::vector<std::string> MapCanvas::suggested(const Session& s) {
  std::vector<std::string> out;
  const Suggestions* sg = s.suggestions();
  PhrasePath path = s.selection.phrase_selected ? s.selection.phrase : PhrasePath{};
  const Phrase* p = phrase_at(s.doc.tree(), path);
  const PhraseSuggestion* ps = sg && p ? suggestion_for(*sg, s.doc.tree(), path) : nullptr;
  if (!ps || !is_pending(*ps, *p)) return out;
  for (const auto& sc : ps->on) {
    if (std::find(p->groundings.begin(), p->groundings.end(), sc.constituent) != p->groundings.end()) continue;
    for (const auto& a : ids_named(sc.constituent))
      if (s.doc.world().find(a) && std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
  }
  return out;
}

std::vector<MapCanvas::SetOutline> MapCanvas::sets(const Session& s) {
  const Phrase* p = s.selection.phrase_selected ? phrase_at(s.doc.tree(), s.selection.phrase) : &s.doc.tree();
  std::vector<SetOutline> out;
  if (!p) return out;
  for (const auto& g : p->groundings) {
    SetOutline o;
    std::string rest;
    for (const auto& a : g.args) {
      if (a.find(kMemberSeparator) == std::string::npos) {
        rest += (rest.empty() ? "" : ",") + a;
        continue;
      }
      for (const auto& id : split_members(a))
        if (s.doc.world().find(id)) o.members.push_back(id);
    }
    if (o.members.empty()) continue;
    o.label = g.kind + "(" + rest + "): " + std::to_string(o.members.size());
    o.type = g.args.empty() ? g.kind : g.args[g.kind == "region_container" && g.args.size() > 1 ? 1 : 0];
    out.push_back(std::move(o));
  }
  return out;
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
  user_view_ = false;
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
                 {Tool::Robot, "Robot", "Place the robot: click where it stands; drag from there towards where it should face"}};
  // Buttons flow left to right and wrap to the next row when the panel is narrow.
  const ImGuiStyle& st = ImGui::GetStyle();
  float right_edge = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  auto flow = [&](const char* label, bool first) {
    float w = ImGui::CalcTextSize(label).x + st.FramePadding.x * 2;
    if (!first) {
      float last = ImGui::GetItemRectMax().x;
      if (last + st.ItemSpacing.x + w <= right_edge) ImGui::SameLine();
    }
  };
  bool first = true;
  for (const auto& b : buttons) {
    flow(b.label, first);
    first = false;
    bool on = tool == b.t;
    if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(b.label)) tool = b.t, polygon_.clear();
    if (on) ImGui::PopStyleColor();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", b.tip);
  }
  flow("Fit", false);
  if (ImGui::Button("Fit")) fit_pending = true;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Fit the whole world in view");
  flow("snap 0.1 m__", false);
  ImGui::Checkbox("snap 0.1 m", &snap);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("New regions, objects and the robot, and drags, land on a 0.1 m grid, and on a neighbouring region's\n"
                      "side when one is within 8 px (a cyan line shows it); hold Alt to place freely");
}

Vec2 MapCanvas::on_grid(Vec2 p) { return {std::round(p.x * 10) / 10, std::round(p.y * 10) / 10}; }

void MapCanvas::draw_world(const Session& s, ImDrawList* dl) {
  const World& world = s.doc.world();
  auto selected = [&](const std::string& id) { return s.selection.has(id); };
  const auto& selection = s.selection.entities;
  std::vector<std::string> highlight = outlined(s), proposed = suggested(s);
  auto is_proposed = [&](const std::string& id) { return std::find(proposed.begin(), proposed.end(), id) != proposed.end(); };
  const ImU32 kProposed = IM_COL32(200, 153, 255, 255);  // the model's colour, as in the Annotation panel
  // Labels are placed after the shapes, highlighted and selected ones first; a label that would overlap one
  // already placed shrinks to the id, then is left out.
  struct Label { ImVec2 at; std::string full, id; ImU32 col; int prio; bool centred; };
  std::vector<Label> labels;
  ImVec2 a = origin_, b(origin_.x + size_.x, origin_.y + size_.y);
  dl->AddRectFilled(a, b, IM_COL32(28, 30, 34, 255));
  // Grid: 1 m, or coarser when zoomed out.
  double step = 1;
  while (step * scale > 140) step /= 10;  // a table top: 10 cm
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
  for (const auto& e : world.entities) {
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
    if (is_proposed(e.id) && pts.size() >= 3) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), kProposed, ImDrawFlags_Closed, 2.5f);
    // The constituent under the pointer in the Annotation panel: a thin cyan outline inside.
    if (std::find(s.selection.hovered.begin(), s.selection.hovered.end(), e.id) != s.selection.hovered.end() && pts.size() >= 3)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(90, 230, 255, 255), ImDrawFlags_Closed, 2.5f);
    Vec2 c = e.centre();
    if (sel) c.x += offset.x, c.y += offset.y;
    bool lit = std::find(highlight.begin(), highlight.end(), e.id) != highlight.end();
    labels.push_back({to_screen(c), e.id + "  " + e.type, e.id, IM_COL32(240, 240, 240, 255), sel ? 0 : lit ? 1 : 2, true});
    if (sel && e.shape == Shape::Rect && selection.size() == 1)
      for (const auto& p : pts) dl->AddRectFilled(ImVec2(p.x - 4, p.y - 4), ImVec2(p.x + 4, p.y + 4), IM_COL32(255, 255, 255, 255));
  }
  // A robot given as parts (H2SL's Baxter: two hands, in its base's frame) stands at the frame's origin
  // facing +x, as the features judge it (core/features.h): its base is drawn there, joined to its parts.
  {
    std::vector<ImVec2> parts;
    for (const auto& e : world.entities)
      if (e.shape == Shape::None && e.type == "robot") parts.push_back(to_screen({e.position.x, e.position.y}));
    const Schema* schema = s.doc.schema();
    if (parts.size() >= 2 && schema && schema->world_frame) {
      const ImVec2 base = to_screen({0, 0});
      for (const ImVec2& p : parts) dl->AddLine(base, p, IM_COL32(250, 210, 60, 110), 2);
      dl->AddCircleFilled(base, 13, IM_COL32(90, 84, 60, 255), 24);
      dl->AddCircle(base, 13, IM_COL32(250, 210, 60, 255), 24, 2);
      dl->AddTriangleFilled(ImVec2(base.x + 20, base.y), ImVec2(base.x + 9, base.y - 7), ImVec2(base.x + 9, base.y + 7), IM_COL32(250, 210, 60, 255));
      labels.push_back({ImVec2(base.x - 20, base.y + 16), "robot (base, facing +x)", "robot", IM_COL32(250, 210, 60, 255), 1, false});
    }
  }
  // Objects are grounded only when some kind of the schema takes one as an argument.
  bool objects_grounded = !s.doc.schema();
  if (const Schema* sc = s.doc.schema())
    for (const auto& k : sc->kinds)
      for (const auto& arg : k.args) objects_grounded |= arg.entity_like() && arg.entity_class == EntityClass::Object;
  objects_greyed = 0;
  for (const auto& e : world.entities) {
    if (e.shape != Shape::None) continue;
    bool sel = selected(e.id);
    Vec2 p{e.position.x, e.position.y};
    if (sel) p.x += offset.x, p.y += offset.y;
    ImVec2 sp = to_screen(p);
    if (e.type == "robot") {
      double yaw = yaw_of(e.orientation);
      if (drag_ == Drag::Rotate && &e == world.robot()) {  // placed where the press was, turned towards the pointer
        sp = to_screen(drag_start_);
        if (std::hypot(drag_now_.x - drag_start_.x, drag_now_.y - drag_start_.y) * scale > kMinTurnPixels)
          yaw = std::atan2(drag_now_.y - drag_start_.y, drag_now_.x - drag_start_.x);
      }
      float r = 11;
      auto at = [&](double ang, float len) {
        return ImVec2(sp.x + len * static_cast<float>(std::cos(ang)), sp.y - len * static_cast<float>(std::sin(ang)));
      };
      dl->AddTriangleFilled(at(yaw, r * 1.4f), at(yaw + 2.5, r), at(yaw - 2.5, r), IM_COL32(250, 210, 60, 255));
      if (sel) dl->AddCircle(sp, r + 5, IM_COL32(255, 255, 255, 255), 24, 2);
      labels.push_back({ImVec2(sp.x + 12, sp.y + 4), e.id == "robot" ? "robot" : e.id + " (robot)", e.id, IM_COL32(250, 210, 60, 255), 0, false});
    } else if (!objects_grounded) {
      // The schema has no kind over objects (navigation): drawn greyed, and said so on hover.
      dl->AddCircle(sp, 6, IM_COL32(140, 140, 140, 170), 16, 1.5f);
      if (sel) dl->AddCircle(sp, 9, IM_COL32(255, 255, 255, 255), 20, 2);
      labels.push_back({ImVec2(sp.x + 9, sp.y - 7), e.id + " " + e.type, e.id, IM_COL32(140, 140, 140, 255), sel ? 0 : 2, false});
      const ImVec2 mp = ImGui::GetIO().MousePos;
      if (ImGui::IsItemHovered() && std::hypot(mp.x - sp.x, mp.y - sp.y) < 9)
        ImGui::SetTooltip("%s: schema '%s' has no kind over objects, so nothing grounds to it (greyed)", e.id.c_str(),
                          s.doc.schema()->name.c_str());
      ++objects_greyed;
    } else {
      // Filled with the object's own colour when it has one ("red"), ringed with its type's colour.
      if (auto c = named_colour(e.color)) {
        dl->AddCircleFilled(sp, 6, *c);
        dl->AddCircle(sp, 6, type_colour(e.type), 16, 2);
      } else {
        dl->AddCircleFilled(sp, 6, type_colour(e.type));
      }
      if (sel) dl->AddCircle(sp, 9, IM_COL32(255, 255, 255, 255), 20, 2);
      if (std::find(highlight.begin(), highlight.end(), e.id) != highlight.end()) dl->AddCircle(sp, 11, IM_COL32(255, 220, 70, 255), 20, 2.5f);
      if (is_proposed(e.id)) dl->AddCircle(sp, 14, kProposed, 20, 2);
      labels.push_back({ImVec2(sp.x + 9, sp.y - 7), e.id + " " + e.type, e.id, IM_COL32(230, 230, 230, 255), sel ? 0 : 2, false});
    }
  }
  // Containers the selected phrase (or the root) grounds to: their members outlined together, a hull
  // around them in the container type's colour, labelled with the constituent and its member count.
  for (const SetOutline& o : sets(s)) {
    std::vector<ImVec2> ring;
    for (const auto& id : o.members) {
      const Entity* e = world.find(id);
      ImVec2 c = to_screen(e->centre());
      const float r = 14;
      for (int k = 0; k < 12; ++k) ring.emplace_back(c.x + r * std::cos(k * 0.5236f), c.y + r * std::sin(k * 0.5236f));
      dl->AddCircle(c, 9, IM_COL32(255, 220, 70, 255), 20, 2.5f);
    }
    // Convex hull (monotone chain) of the members' rings.
    std::sort(ring.begin(), ring.end(), [](const ImVec2& u, const ImVec2& v) { return u.x < v.x || (u.x == v.x && u.y < v.y); });
    auto cross = [](const ImVec2& o2, const ImVec2& u, const ImVec2& v) { return (u.x - o2.x) * (v.y - o2.y) - (u.y - o2.y) * (v.x - o2.x); };
    std::vector<ImVec2> hull(2 * ring.size());
    size_t k = 0;
    for (size_t i = 0; i < ring.size(); ++i) {
      while (k >= 2 && cross(hull[k - 2], hull[k - 1], ring[i]) <= 0) --k;
      hull[k++] = ring[i];
    }
    for (size_t i = ring.size() - 1, t = k + 1; i > 0; --i) {
      while (k >= t && cross(hull[k - 2], hull[k - 1], ring[i - 1]) <= 0) --k;
      hull[k++] = ring[i - 1];
    }
    hull.resize(k > 1 ? k - 1 : k);
    const ImU32 col = type_colour(o.type);
    if (hull.size() >= 3) dl->AddPolyline(hull.data(), static_cast<int>(hull.size()), col, ImDrawFlags_Closed, 2.5f);
    ImVec2 top = hull.empty() ? ImVec2(0, 0) : hull.front();
    for (const auto& q : hull)
      if (q.y < top.y) top = q;
    labels.push_back({ImVec2(top.x - 10, top.y - 18), o.label, o.label, col, 1, false});
  }
  // Labels: scale with the zoom (smaller when zoomed out), highlighted and selected first, none overlapping.
  std::stable_sort(labels.begin(), labels.end(), [](const Label& x, const Label& y) { return x.prio < y.prio; });
  ImFont* font = ImGui::GetFont();
  float fs = ImGui::GetFontSize() * static_cast<float>(std::clamp(scale / 30.0, 0.75, 1.0));
  std::vector<ImVec4> placed;
  labels_hidden = 0;
  auto fits = [&](ImVec2 p0, ImVec2 sz) {
    for (const auto& r : placed)
      if (p0.x < r.z && p0.x + sz.x > r.x && p0.y < r.w && p0.y + sz.y > r.y) return false;
    return true;
  };
  for (const auto& l : labels) {
    bool done = false;
    for (const std::string* text : {&l.full, &l.id}) {
      ImVec2 sz = font->CalcTextSizeA(fs, FLT_MAX, 0, text->c_str());
      ImVec2 p0 = l.centred ? ImVec2(l.at.x - sz.x / 2, l.at.y - sz.y / 2) : l.at;
      if (!fits(p0, sz)) continue;
      dl->AddText(font, fs, p0, l.col, text->c_str());
      placed.push_back(ImVec4(p0.x - 2, p0.y, p0.x + sz.x + 2, p0.y + sz.y));
      done = true;
      break;
    }
    if (!done) ++labels_hidden;
  }
  if (drag_ == Drag::Create) {
    ImVec2 p = to_screen(drag_start_), q = to_screen(drag_now_);
    dl->AddRectFilled(ImVec2(std::min(p.x, q.x), std::min(p.y, q.y)), ImVec2(std::max(p.x, q.x), std::max(p.y, q.y)),
                      IM_COL32(120, 180, 255, 70));
    dl->AddRect(ImVec2(std::min(p.x, q.x), std::min(p.y, q.y)), ImVec2(std::max(p.x, q.x), std::max(p.y, q.y)),
                IM_COL32(120, 180, 255, 255));
  }
  if (drag_ == Drag::Resize && s.selection.entities.size() == 1)
    if (const Entity* e = world.find(s.selection.entities[0]); e && e->shape == Shape::Rect) {
      Entity r = resized(*e);
      ImVec2 p = to_screen({r.rect[0], r.rect[1]}), q = to_screen({r.rect[2], r.rect[3]});
      dl->AddRect(ImVec2(std::min(p.x, q.x), std::min(p.y, q.y)), ImVec2(std::max(p.x, q.x), std::max(p.y, q.y)),
                  IM_COL32(120, 180, 255, 255), 0, 0, 2);
    }
  // The edges a drag snapped to: a line across the canvas.
  if (guide_x) dl->AddLine(ImVec2(to_screen({*guide_x, 0}).x, a.y), ImVec2(to_screen({*guide_x, 0}).x, b.y), IM_COL32(90, 220, 230, 200));
  if (guide_y) dl->AddLine(ImVec2(a.x, to_screen({0, *guide_y}).y), ImVec2(b.x, to_screen({0, *guide_y}).y), IM_COL32(90, 220, 230, 200));
  for (size_t i = 0; i < polygon_.size(); ++i) {
    ImVec2 p = to_screen(polygon_[i]);
    dl->AddCircleFilled(p, 4, IM_COL32(120, 180, 255, 255));
    if (i) dl->AddLine(to_screen(polygon_[i - 1]), p, IM_COL32(120, 180, 255, 255), 2);
  }
}

Entity MapCanvas::resized(Entity e) const {
  // The dragged corner moves; the opposite one stays, at least kMinRegionSize away.
  double* r = e.rect;
  const Vec2 b = drag_now_;
  bool left = corner_ == 0 || corner_ == 3, bottom = corner_ == 0 || corner_ == 1;
  if (left) r[0] = std::min(b.x, r[2] - kMinRegionSize);
  else r[2] = std::max(b.x, r[0] + kMinRegionSize);
  if (bottom) r[1] = std::min(b.y, r[3] - kMinRegionSize);
  else r[3] = std::max(b.y, r[1] + kMinRegionSize);
  return e;
}

MapCanvas::Edges MapCanvas::edges(const World& w, const std::vector<std::string>& except) {
  Edges e;
  for (const auto& x : w.entities) {
    if (x.cls != EntityClass::Region || std::find(except.begin(), except.end(), x.id) != except.end()) continue;
    if (x.shape == Shape::Rect) {
      e.xs.insert(e.xs.end(), {x.rect[0], x.rect[2]});
      e.ys.insert(e.ys.end(), {x.rect[1], x.rect[3]});
    } else if (x.shape == Shape::Polygon) {
      for (const Vec2& p : x.polygon) e.xs.push_back(p.x), e.ys.push_back(p.y);
    }
  }
  std::sort(e.xs.begin(), e.xs.end());
  std::sort(e.ys.begin(), e.ys.end());
  return e;
}

std::optional<double> MapCanvas::nearest(double v, const std::vector<double>& at, double tol) {
  auto it = std::lower_bound(at.begin(), at.end(), v);
  std::optional<double> best;
  for (auto j : {it, it == at.begin() ? at.end() : std::prev(it)})
    if (j != at.end() && std::fabs(*j - v) <= tol && (!best || std::fabs(*j - v) < std::fabs(*best - v))) best = *j;
  return best;
}

Vec2 MapCanvas::place(Vec2 m, const Edges& e) {
  Vec2 p = on_grid(m);
  const double tol = kEdgeSnapPixels / scale;
  if ((guide_x = nearest(m.x, e.xs, tol))) p.x = *guide_x;
  if ((guide_y = nearest(m.y, e.ys, tol))) p.y = *guide_y;
  return p;
}

Vec2 MapCanvas::move_by(Vec2 d, const Edges& e) {
  // Of the box's two sides each way, the one nearer an edge decides.
  const double tol = kEdgeSnapPixels / scale;
  guide_x.reset(), guide_y.reset();
  auto axis = [&](double lo, double hi, double& delta, const std::vector<double>& at, std::optional<double>& guide) {
    std::optional<double> a = nearest(lo + delta, at, tol), b = nearest(hi + delta, at, tol);
    if (a && (!b || std::fabs(*a - lo - delta) <= std::fabs(*b - hi - delta))) delta = *a - lo, guide = a;
    else if (b) delta = *b - hi, guide = b;
  };
  axis(box_[0], box_[2], d.x, e.xs, guide_x);
  axis(box_[1], box_[3], d.y, e.ys, guide_y);
  return d;
}

void MapCanvas::finish_drag(Session& s) {
  const ExampleDocument& doc = s.doc;
  auto& selection = s.selection.entities;
  Vec2 a = drag_start_, b = drag_now_;
  switch (drag_) {
    case Drag::Create: {
      double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x), y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
      if (x1 - x0 < kMinRegionSize || y1 - y0 < kMinRegionSize) {
        s.status.warn("drag farther to make a region (at least 0.1 m each way)");
        break;
      }
      Entity e;
      e.cls = EntityClass::Region;
      e.id = doc.unique_id("r");
      auto types = doc.region_types();
      e.type = types.empty() ? "room" : types.front();
      e.shape = Shape::Rect;
      e.rect[0] = x0, e.rect[1] = y0, e.rect[2] = x1, e.rect[3] = y1;
      s.status.info("added region " + e.id);
      selection = {e.id};
      s.doc.execute(add_entity(e));
      break;
    }
    case Drag::Move:
      if (std::hypot(b.x - a.x, b.y - a.y) > 1e-9 && !selection.empty()) {
        s.doc.execute(move_entities(selection, b.x - a.x, b.y - a.y));
        s.status.info("moved " + std::to_string(selection.size()) + " entit" + (selection.size() == 1 ? "y" : "ies"));
      }
      break;
    case Drag::Resize: {
      int i = selection.size() == 1 ? doc.world().index_of(selection[0]) : -1;
      if (i < 0) break;
      Entity e = resized(doc.world().entities[static_cast<size_t>(i)]);
      s.doc.execute(replace_entity(i, e, "resize " + e.id));
      s.status.info("resized " + e.id);
      break;
    }
    case Drag::Rotate: {
      // The Robot tool: the robot goes where the press was; a drag from there turns it towards the release.
      // One command (one undo) for both.
      const Entity* robot = doc.world().robot();
      if (!robot) break;
      int i = doc.world().index_of(robot->id);
      Entity e = *robot;
      const bool turned = std::hypot(b.x - a.x, b.y - a.y) * scale > kMinTurnPixels;
      const bool moved = std::hypot(a.x - e.position.x, a.y - e.position.y) > 1e-9;
      if (!turned && !moved) break;
      e.position.x = a.x, e.position.y = a.y;
      if (turned) e.orientation = quat_from_yaw(std::atan2(b.y - a.y, b.x - a.x));
      const char* what = turned && moved ? "place and turn the robot" : turned ? "turn the robot" : "place the robot";
      s.doc.execute(replace_entity(i, e, what));
      s.status.info(std::string(what == std::string("turn the robot") ? "turned" : "placed") + " the robot" +
                    (turned ? "" : "; drag with the Robot tool to turn it"));
      break;
    }
    default: break;
  }
  drag_ = Drag::None;
}

void MapCanvas::draw(Session& s, PanelHost&) {
  toolbar();
  canvas(s, ImGui::GetContentRegionAvail());
}

void MapCanvas::canvas(Session& s, ImVec2 size) {
  ImGuiIO& io = ImGui::GetIO();
  const World& world = s.doc.world();
  auto& selection = s.selection.entities;
  size.x = std::max(size.x, 50.0f), size.y = std::max(size.y, 50.0f);
  ImGui::InvisibleButton("##map", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle | ImGuiButtonFlags_MouseButtonRight);
  ImVec2 old_size = size_;
  origin_ = ImGui::GetItemRectMin();
  size_ = ImGui::GetItemRectSize();
  if (fitted_document_ != s.doc.opened()) fit_pending = true, fitted_document_ = s.doc.opened();
  if (!user_view_ && (old_size.x != size_.x || old_size.y != size_.y)) fit_pending = true;  // refit on resize
  if (fit_pending) fit(world);
  bool hovered = ImGui::IsItemHovered();
  Vec2 m = to_world(io.MousePos);
  const bool snapping = snap && !io.KeyAlt;
  const Vec2 g = snapping ? on_grid(m) : m;  // where things are put (m: what the pointer is over)
  if (hovered && io.MouseWheel != 0) {
    scale = std::clamp(scale * std::pow(1.15, io.MouseWheel), 0.01, 2000.0);
    Vec2 after = to_world(io.MousePos);
    centre.x += m.x - after.x, centre.y += m.y - after.y;
    user_view_ = true;
  }
  bool space = ImGui::IsKeyDown(ImGui::GetKeyIndex(ImGuiKey_Space));
  if (hovered && drag_ == Drag::None && (ImGui::IsMouseClicked(2) || (space && ImGui::IsMouseClicked(0)))) drag_ = Drag::Pan;
  if (drag_ == Drag::Pan) {
    centre.x -= io.MouseDelta.x / scale, centre.y += io.MouseDelta.y / scale;
    if (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) user_view_ = true;
    if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(2)) drag_ = Drag::None;
  } else if (hovered && drag_ == Drag::None && ImGui::IsMouseClicked(0)) {
    drag_start_ = drag_now_ = g;
    if (snapping && (tool == Tool::AddRegion || tool == Tool::AddPolygon)) {
      Edges e = edges(world, {});
      for (const Vec2& p : polygon_) e.xs.push_back(p.x), e.ys.push_back(p.y);  // a polygon closes square on its own points
      std::sort(e.xs.begin(), e.xs.end()), std::sort(e.ys.begin(), e.ys.end());
      drag_start_ = drag_now_ = place(m, e);
    }
    switch (tool) {
      case Tool::Select: {
        // A corner handle of the one selected rectangle?
        if (selection.size() == 1) {
          int i = world.index_of(selection[0]);
          if (i >= 0 && world.entities[static_cast<size_t>(i)].shape == Shape::Rect) {
            auto pts = world.entities[static_cast<size_t>(i)].outline();
            for (int c = 0; c < 4; ++c) {
              ImVec2 sp = to_screen(pts[static_cast<size_t>(c)]);
              if (std::fabs(sp.x - io.MousePos.x) <= 6 && std::fabs(sp.y - io.MousePos.y) <= 6) corner_ = c, drag_ = Drag::Resize;
            }
          }
        }
        if (drag_ == Drag::Resize) break;
        int i = pick(world, m);
        if (i < 0) {
          if (!io.KeyShift) selection.clear();
          break;
        }
        const std::string id = world.entities[static_cast<size_t>(i)].id;
        if (io.KeyShift) s.selection.toggle(id);
        else if (!s.selection.has(id)) s.selection.set(id);
        if (s.selection.has(id)) {
          drag_ = Drag::Move;
          box_[0] = box_[1] = std::numeric_limits<double>::infinity();
          box_[2] = box_[3] = -std::numeric_limits<double>::infinity();
          auto add = [&](Vec2 p) {
            box_[0] = std::min(box_[0], p.x), box_[1] = std::min(box_[1], p.y);
            box_[2] = std::max(box_[2], p.x), box_[3] = std::max(box_[3], p.y);
          };
          for (const auto& x : world.entities)
            if (s.selection.has(x.id)) {
              if (x.shape == Shape::Rect) add({x.rect[0], x.rect[1]}), add({x.rect[2], x.rect[3]});
              else if (x.shape == Shape::Polygon) for (const Vec2& p : x.polygon) add(p);
              else add({x.position.x, x.position.y});
            }
        }
        break;
      }
      case Tool::AddRegion: drag_ = Drag::Create; break;
      case Tool::AddPolygon: {
        if (polygon_.size() >= 3) {
          ImVec2 first = to_screen(polygon_[0]);
          if (std::hypot(first.x - io.MousePos.x, first.y - io.MousePos.y) <= 8) {
            Entity e;
            e.cls = EntityClass::Region;
            e.id = s.doc.unique_id("r");
            auto types = s.doc.region_types();
            e.type = types.empty() ? "room" : types.front();
            e.shape = Shape::Polygon;
            e.polygon = polygon_;
            polygon_.clear();
            selection = {e.id};
            s.status.info("added region " + e.id);
            s.doc.execute(add_entity(e));
            break;
          }
        }
        polygon_.push_back(drag_start_);
        break;
      }
      case Tool::AddObject: {
        Entity e;
        e.cls = EntityClass::Object;
        e.id = s.doc.unique_id("o");
        auto types = s.doc.object_types();
        types.erase(std::remove(types.begin(), types.end(), "robot"), types.end());
        e.type = types.empty() ? "box" : types.front();
        e.position = {g.x, g.y, 0};
        selection = {e.id};
        s.status.info("added object " + e.id);
        s.doc.execute(add_entity(e));
        break;
      }
      case Tool::Robot:
        if (world.robot()) {
          drag_ = Drag::Rotate;
        } else {
          // No robot yet: a click places one here, facing +x.
          Entity e;
          e.cls = EntityClass::Object;
          e.id = world.find("robot") ? s.doc.unique_id("robot") : "robot";
          e.type = "robot";
          e.position = {g.x, g.y, 0};
          selection = {e.id};
          s.status.info("placed the robot; drag with the Robot tool to turn it");
          s.doc.execute(add_entity(e));
        }
        break;
    }
  }
  if (drag_ == Drag::None || drag_ == Drag::Pan) guide_x.reset(), guide_y.reset();
  if (drag_ != Drag::None && drag_ != Drag::Pan) {
    if (!snapping || drag_ == Drag::Rotate) {
      drag_now_ = g;
      guide_x.reset(), guide_y.reset();
    } else if (drag_ == Drag::Move) {
      Vec2 d = move_by({g.x - drag_start_.x, g.y - drag_start_.y}, edges(world, selection));
      drag_now_ = {drag_start_.x + d.x, drag_start_.y + d.y};
    } else {
      drag_now_ = place(m, edges(world, drag_ == Drag::Resize ? selection : std::vector<std::string>{}));
    }
  }
  if (drag_ != Drag::None && drag_ != Drag::Pan && ImGui::IsMouseReleased(0)) finish_drag(s);
  bool focus = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows) || hovered;
  if (focus && !io.WantTextInput) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete)) && !selection.empty()) {
      auto cmd = remove_entities(selection);
      s.status.info(cmd->name());
      s.doc.execute(std::move(cmd));
      selection.clear();
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      if (drag_ != Drag::None) drag_ = Drag::None;
      else if (!polygon_.empty()) polygon_.clear();
      else selection.clear();
    }
  }
  // Selection may name entities an undo removed.
  selection.erase(std::remove_if(selection.begin(), selection.end(), [&](const std::string& id) { return !world.find(id); }),
                  selection.end());
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin_, ImVec2(origin_.x + size_.x, origin_.y + size_.y), true);
  draw_world(s, dl);
  char coords[96];
  // The scale with one decimal below 100 px/m: a rounded "22 px/m" (22.2) misled a user's drags by a pixel.
  const char* sf = scale < 100 ? "%.1f px/m" : "%.0f px/m";
  char sc[32];
  std::snprintf(sc, sizeof sc, sf, scale);
  if (hovered) std::snprintf(coords, sizeof coords, "%.2f, %.2f m   %s", m.x, m.y, sc);
  else std::snprintf(coords, sizeof coords, "%zu entities   %s", world.entities.size(), sc);
  ImVec2 cs = ImGui::CalcTextSize(coords), cp(origin_.x + 6, origin_.y + size_.y - ImGui::GetFontSize() - 6);
  dl->AddRectFilled(ImVec2(cp.x - 3, cp.y - 2), ImVec2(cp.x + cs.x + 3, cp.y + cs.y + 2), IM_COL32(28, 30, 34, 210), 3);
  dl->AddText(cp, IM_COL32(170, 170, 170, 255), coords);
  if (world.entities.empty()) {
    const char* hint = "An empty world: pick the Region, Polygon, Object or Robot tool above and click or drag here.";
    float wrap = std::max(100.0f, size_.x - 24);
    ImVec2 ts = ImGui::CalcTextSize(hint, nullptr, false, wrap);
    dl->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(origin_.x + std::max(12.0f, (size_.x - ts.x) / 2), origin_.y + size_.y / 2),
                IM_COL32(170, 170, 170, 255), hint, nullptr, wrap);
  }
  dl->PopClipRect();
}

}  // namespace hdcg::viz
