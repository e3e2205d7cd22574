// map_canvas.h — the world map builder's canvas and inspector (Dear ImGui).
//
// [SECTION] MapCanvas
// [SECTION] WorldInspector
//
// Contract
// - Panels keep only their own UI state (tool, selection, view, drags); the
//   world lives in a WorldDocument and changes only through its commands.
// - World coordinates are metres, y up; the view maps them to pixels.
// - Mouse: left button acts with the current tool; middle button, or space
//   with the left, pans; the wheel zooms about the cursor. Shift adds to the
//   selection. Delete removes the selection, Escape clears it or cancels a
//   drag.
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "annotator/world_document.h"

namespace hdcg::viz {

ImU32 type_colour(const std::string& type, float alpha = 1.0f);  // stable per type name

// [SECTION] MapCanvas
struct MapCanvas {
  enum class Tool { Select, AddRegion, AddPolygon, AddObject, Robot };
  Tool tool = Tool::Select;
  std::vector<std::string> selection;
  Vec2 centre{8, 2};   // world point at the canvas centre
  double scale = 30;   // pixels per metre
  bool fit_pending = true;
  std::string status;  // last message ("added region r8", "select a region to resize", ...)
  std::vector<std::string> highlight;  // entities the shown example's root grounds to (drawn outlined)

  void fit(const World& w);                         // frames every entity
  void draw(WorldDocument& doc, ImVec2 size);       // the canvas, as one ImGui item
  void toolbar();                                   // tool buttons with tooltips
  Vec2 to_world(ImVec2 screen) const;
  ImVec2 to_screen(Vec2 world) const;
  bool selected(const std::string& id) const;

 private:
  enum class Drag { None, Create, Move, Pan, Resize, Rotate };
  Drag drag_ = Drag::None;
  Vec2 drag_start_{0, 0}, drag_now_{0, 0};
  int corner_ = -1;
  std::vector<Vec2> polygon_;  // points placed so far (AddPolygon)
  ImVec2 origin_{0, 0}, size_{0, 0};
  void draw_world(const WorldDocument& doc, ImDrawList* dl) const;
  int pick(const World& w, Vec2 p) const;            // topmost entity index at p, -1 if none
  void finish_drag(WorldDocument& doc);
};

// [SECTION] WorldInspector
// The selected entity's name, type and coordinates, editable; the world's
// problems; the symbol space the world implies, live.
struct WorldInspector {
  char name_buf[64] = "";
  std::string editing;            // id whose fields the buffers hold
  ImVec2 name_min{0, 0}, name_max{0, 0};  // where the name field was drawn (tests click it)
  void draw(WorldDocument& doc, MapCanvas& canvas);

 private:
  long counted_state_ = -1;       // the symbol-space counts are rebuilt only after an edit
  const World* counted_world_ = nullptr;
  std::vector<int> per_kind_;
  int constituents_ = 0, rules_ = 0;
};

}  // namespace hdcg::viz
