// world_inspector.h — the world's entities as a list, the selected entity's
// fields (editable), the world's problems and the symbol space it implies.
//
// Contract
// - The entity list comes first and keeps its place: selecting an entity
//   never moves the list under the cursor (the editor is drawn below it).
// - A field commits when it loses focus (Tab, click elsewhere) or on Enter;
//   Escape restores it. Every commit is one undoable command.
// - Ids are checked (entity_id_problem) before a rename; a rename also
//   renames the open example's groundings, in the same command.
// - The symbol-space counts are cached by (document revision, schema).
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "viz/panel.h"

namespace hdcg::viz {

struct WorldInspector : Panel {
  char name_buf[96] = "";
  double fields[4] = {0, 0, 0, 0};  // x0 y0 x1 y1 of a rectangle, or x y z of an object
  float heading_deg = 0;            // the robot's heading while the slider is held
  std::string editing;              // id whose fields the buffers hold
  ImVec2 name_min{0, 0}, name_max{0, 0};   // where the name field was drawn (tests click it)
  ImVec2 field_min[4] = {}, field_max[4] = {};  // the coordinate fields
  ImVec2 heading_min{0, 0}, heading_max{0, 0};  // the robot's heading slider
  ImVec2 list_top{0, 0};                        // where the entity list starts
  char world_name_buf[96] = "";                 // the world's name field (Enter or leaving it renames)
  ImVec2 world_name_min{0, 0}, world_name_max{0, 0};

  void draw(Session& s, PanelHost& host) override;
  int constituents() const { return constituents_; }  // of the symbol space last shown
  int rules() const { return rules_; }

 private:
  bool field_active_ = false, heading_active_ = false;
  long editing_revision_ = -1;
  long counted_revision_ = -1, checked_revision_ = -1;
  std::vector<Problem> problems_, example_problems_;
  std::vector<std::string> warnings_;
  std::string scrolled_to_;
  bool list_clicked_ = false;
  long world_name_revision_ = -1;
  const Schema* counted_schema_ = nullptr;
  std::vector<int> per_kind_;
  int constituents_ = 0, rules_ = 0;
  void entity_list(Session& s);
  void editor(Session& s, int index);
};

}  // namespace hdcg::viz
