// map_canvas.h — the world map builder's canvas (Dear ImGui): the world
// drawn to scale, and the tools that edit it.
//
// Contract
// - The canvas keeps only its own UI state (tool, view, drags); the world
//   lives in the session's document and changes only through its commands;
//   the selection is the session's.
// - World coordinates are metres, y up; the view maps them to pixels.
// - Mouse: left button acts with the current tool; middle button, or space
//   with the left, pans; the wheel zooms about the cursor. Shift adds to the
//   selection. Delete removes the selection, Escape clears it or cancels a
//   drag.
// - The view fits the world when a document is opened, and refits on resize
//   until the user pans or zooms.
// - Outlined in yellow: the entities the selected phrase's groundings name
//   (the root's when no phrase is selected); a container's members also get
//   a hull around them in the container type's colour, with its label.
// - Labels shrink to the id, then hide, where they would overlap another.
#pragma once

#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "viz/panel.h"

namespace hdcg::viz {

ImU32 type_colour(const std::string& type, float alpha = 1.0f);  // stable per type name
std::optional<ImU32> named_colour(const std::string& colour);    // "red" -> red; nullopt for "na" and unknown names

struct MapCanvas : Panel {
  enum class Tool { Select, AddRegion, AddPolygon, AddObject, Robot };
  Tool tool = Tool::Select;
  Vec2 centre{8, 2};   // world point at the canvas centre
  double scale = 30;   // pixels per metre
  bool fit_pending = true;
  bool snap = true;       // new and dragged positions on a 0.1 m grid and onto neighbouring regions' edges (hold Alt: free)
  int labels_hidden = 0;  // labels left out last frame because they would overlap (tests)
  int objects_greyed = 0;  // objects drawn greyed last frame: the schema grounds no object (tests)

  void draw(Session& s, PanelHost& host) override;  // toolbar, then the canvas filling the rest
  void toolbar();                                   // tool buttons with tooltips; wraps to a second row when narrow
  void canvas(Session& s, ImVec2 size);             // the canvas alone, as one ImGui item
  void fit(const World& w);                         // frames every entity
  Vec2 to_world(ImVec2 screen) const;
  static Vec2 on_grid(Vec2 p);  // p rounded to the 0.1 m grid
  // Edge snapping (with the grid's toggle): a corner drawn or dragged, a polygon's point, or a moved
  // selection's bounding box within kEdgeSnapPixels of a neighbouring region's side or vertex takes its
  // x or y (the edge wins over the grid); a guide line shows the edge while dragging.
  static constexpr double kEdgeSnapPixels = 8;
  struct Edges {
    std::vector<double> xs, ys;  // sorted
  };
  static Edges edges(const World& w, const std::vector<std::string>& except);  // every region's sides and vertices but those
  static std::optional<double> nearest(double v, const std::vector<double>& at, double tol);  // the closest within tol
  Vec2 place(Vec2 pointer, const Edges& e);               // on the grid, then onto an edge within reach
  Vec2 move_by(Vec2 grid_delta, const Edges& e);          // the move's delta with the selection's box onto an edge
  std::optional<double> guide_x, guide_y;                 // the edges snapped to in the last frame (drawn; tests)
  ImVec2 to_screen(Vec2 world) const;
  static std::vector<std::string> outlined(const Session& s);  // entities the selected phrase (or the root) grounds to
  // Entities the selected phrase's pending suggestion names and it does not ground to yet (drawn in the suggestion colour).
  static std::vector<std::string> suggested(const Session& s);
  // Containers (constituents with a set argument) the selected phrase (or the root) grounds to, drawn as
  // their members outlined together in a hull of the container type's colour.
  struct SetOutline {
    std::vector<std::string> members;
    std::string label;  // "container(row): 3"
    std::string type;   // the container type (the hull's colour)
  };
  static std::vector<SetOutline> sets(const Session& s);

 private:
  enum class Drag { None, Create, Move, Pan, Resize, Rotate };
  Drag drag_ = Drag::None;
  Vec2 drag_start_{0, 0}, drag_now_{0, 0};
  int corner_ = -1;
  double box_[4] = {0, 0, 0, 0};  // the moved selection's bounding box at the press (x0, y0, x1, y1)
  std::vector<Vec2> polygon_;  // points placed so far (AddPolygon)
  ImVec2 origin_{0, 0}, size_{0, 0};
  long fitted_document_ = -1;  // doc.opened() the view was fitted for
  bool user_view_ = false;     // panned or zoomed since the last fit
  void draw_world(const Session& s, ImDrawList* dl);
  int pick(const World& w, Vec2 p) const;  // topmost entity index at p, -1 if none
  void finish_drag(Session& s);
  Entity resized(Entity e) const;  // the selected rectangle with the dragged corner at drag_now_
};

}  // namespace hdcg::viz
