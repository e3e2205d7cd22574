#include "viz/tree_panel.h"

#include <algorithm>

namespace hdcg::viz {

void TreePanel::draw(Session& s, PanelHost&) {
  const ExampleDocument& doc = s.doc;
  if (!doc.has_tree()) {
    ImGui::PushTextWrapPos(0);
    if (doc.example().instruction.empty())
      ImGui::TextDisabled("No instruction on this world yet. Open an example from the corpus, or File > New example.");
    else
      ImGui::TextDisabled("\"%s\" has no parse tree yet.", doc.example().instruction.c_str());
    ImGui::PopTextWrapPos();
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
