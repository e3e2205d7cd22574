#include "viz/tree_view.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace hdcg::viz {

void tree_outline(const Phrase& p) {
  std::string label = p.label + "  \"" + p.text() + "\"";
  if (ImGui::TreeNodeEx(&p, ImGuiTreeNodeFlags_DefaultOpen | ImGuiTreeNodeFlags_SpanAvailWidth, "%s", label.c_str())) {
    for (const auto& g : p.groundings) ImGui::BulletText("%s", g.str().c_str());
    if (!p.rules.empty()) {
      std::string rs;
      for (const auto& r : p.rules) rs += (rs.empty() ? "" : "  ") + r.str();
      ImGui::TextDisabled("rules: %s", rs.c_str());
    }
    for (const auto& c : p.children) tree_outline(c);
    ImGui::TreePop();
  }
}

namespace {

struct Laid {
  const Phrase* p;
  const Word* w;
  float x;  // in leaf units
  int depth;
  int parent;
};

float lay(const Phrase& p, int depth, int parent, float& next_leaf, std::vector<Laid>& out, int& max_depth) {
  int me = static_cast<int>(out.size());
  out.push_back({&p, nullptr, 0, depth, parent});
  max_depth = std::max(max_depth, depth);
  std::vector<float> xs;
  size_t wi = 0, ci = 0;
  for (bool is_word : p.effective_layout()) {
    if (is_word) {
      out.push_back({nullptr, &p.words[wi++], next_leaf, depth + 1, me});
      max_depth = std::max(max_depth, depth + 1);
      xs.push_back(next_leaf);
      next_leaf += 1;
    } else {
      xs.push_back(lay(p.children[ci++], depth + 1, me, next_leaf, out, max_depth));
    }
  }
  float x = xs.empty() ? next_leaf : (xs.front() + xs.back()) / 2;
  out[static_cast<size_t>(me)].x = x;
  return x;
}

}  // namespace

void tree_drawing(const Phrase& root, ImVec2 size) {
  std::vector<Laid> nodes;
  float leaves = 0;
  int depth = 0;
  lay(root, 0, -1, leaves, nodes, depth);
  ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##tree", size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // Rows leave room under the deepest one for the words' POS tags.
  float cw = size.x / std::max(leaves, 1.0f), rh = size.y / (static_cast<float>(depth) + 1.6f);
  auto pos = [&](const Laid& n) { return ImVec2(o.x + (n.x + 0.5f) * cw, o.y + (static_cast<float>(n.depth) + 0.5f) * rh); };
  for (const auto& n : nodes)
    if (n.parent >= 0) dl->AddLine(pos(nodes[static_cast<size_t>(n.parent)]), pos(n), IM_COL32(120, 125, 135, 255), 1.5f);
  for (const auto& n : nodes) {
    ImVec2 c = pos(n);
    std::string text = n.p ? n.p->label : n.w->text;
    ImVec2 ts = ImGui::CalcTextSize(text.c_str());
    ImU32 fill = n.p ? (n.p->groundings.empty() ? IM_COL32(60, 64, 72, 255) : IM_COL32(46, 98, 150, 255))
                     : IM_COL32(34, 36, 40, 255);
    dl->AddRectFilled(ImVec2(c.x - ts.x / 2 - 5, c.y - ts.y / 2 - 3), ImVec2(c.x + ts.x / 2 + 5, c.y + ts.y / 2 + 3), fill, 4);
    dl->AddText(ImVec2(c.x - ts.x / 2, c.y - ts.y / 2), n.p ? IM_COL32(240, 240, 240, 255) : IM_COL32(250, 215, 120, 255),
                text.c_str());
    if (n.p && !n.p->groundings.empty()) {
      std::string g = n.p->groundings[0].str();
      if (n.p->groundings.size() > 1) g += " +" + std::to_string(n.p->groundings.size() - 1);
      ImVec2 gs = ImGui::CalcTextSize(g.c_str());
      // Under the node when the rows leave room and the columns are wide
      // enough; otherwise a count, with the groundings in a tooltip.
      if (rh >= 3.2f * ts.y && gs.x <= 1.9f * cw) {
        dl->AddText(ImVec2(c.x - gs.x / 2, c.y + ts.y / 2 + 4), IM_COL32(130, 190, 255, 255), g.c_str());
      } else {
        std::string count = std::to_string(n.p->groundings.size());
        dl->AddText(ImVec2(c.x + ts.x / 2 + 7, c.y - ts.y / 2), IM_COL32(130, 190, 255, 255), count.c_str());
      }
      ImVec2 m = ImGui::GetIO().MousePos;
      if (ImGui::IsItemHovered() && std::fabs(m.x - c.x) <= ts.x / 2 + 6 && std::fabs(m.y - c.y) <= ts.y / 2 + 4) {
        std::string tip = n.p->label + " \"" + n.p->text() + "\"";
        for (const auto& x : n.p->groundings) tip += "\n  " + x.str();
        ImGui::SetTooltip("%s", tip.c_str());
      }
    }
    if (n.w) {
      ImVec2 ps = ImGui::CalcTextSize(n.w->pos.c_str());
      dl->AddText(ImVec2(c.x - ps.x / 2, c.y + ts.y / 2 + 4), IM_COL32(150, 150, 150, 255), n.w->pos.c_str());
    }
  }
}

}  // namespace hdcg::viz
