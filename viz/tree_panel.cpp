#include "viz/tree_panel.h"

#include <algorithm>

namespace hdcg::viz {

void TreePanel::draw(Session& s, PanelHost&) {
  const ExampleDocument& doc = s.doc;
  if (!doc.has_tree()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("No instruction on this world yet: type one and press Enter to parse it, or open an example from the corpus.");
    ImGui::PopTextWrapPos();
    ImGui::SetNextItemWidth(-1);
    bool go = ImGui::InputTextWithHint("##instruction", "go to the kitchen that is down the hall", instruction, sizeof instruction,
                                       ImGuiInputTextFlags_EnterReturnsTrue);
    field_min = ImGui::GetItemRectMin(), field_max = ImGui::GetItemRectMax();
    bool parsing = false;
    for (const auto& t : s.tasks()) parsing |= t.name == "parsing";
    if (parsing) ImGui::TextDisabled("parsing...");
    else if (go) s.parse_instruction(instruction);
    return;
  }
  ImGui::PushTextWrapPos(0);
  ImGui::Text("\"%s\"", doc.example().instruction.c_str());
  ImGui::PopTextWrapPos();
  const PhrasePath* sel = s.selection.phrase_selected ? &s.selection.phrase : nullptr;
  if (ImGui::BeginTabBar("tree tabs")) {
    if (ImGui::BeginTabItem("Drawn")) {
      ImVec2 avail = ImGui::GetContentRegionAvail();
      if (auto clicked = view.draw(doc.tree(), ImVec2(avail.x, std::max(avail.y, 80.0f)), sel)) s.selection.select_phrase(*clicked);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Outline")) {
      if (ImGui::BeginChild("outline")) tree_outline(doc.tree());
      ImGui::EndChild();
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  if (ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows) && !ImGui::GetIO().WantTextInput &&
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    s.selection.phrase_selected = false;
}

}  // namespace hdcg::viz
