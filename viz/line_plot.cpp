#include "viz/line_plot.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

namespace hdcg::viz {

void LinePlot::draw(const char* id, const std::vector<PlotSeries>& series, ImVec2 size) {
  size.x = std::max(size.x, 80.0f), size.y = std::max(size.y, 60.0f);
  ImGui::InvisibleButton(id, size);
  ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a, b, IM_COL32(24, 26, 30, 255), 3);
  dl->AddRect(a, b, IM_COL32(70, 74, 82, 255), 3);
  auto fy = [&](double v) { return log_y ? std::log10(std::max(v, 1e-300)) : v; };
  double x0 = DBL_MAX, x1 = -DBL_MAX, y0 = DBL_MAX, y1 = -DBL_MAX;
  for (const auto& s : series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (log_y && s.y[i] <= 0)) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, fy(s.y[i])), y1 = std::max(y1, fy(s.y[i]));
    }
  const float lh = ImGui::GetTextLineHeight();
  if (x0 > x1) {
    const char* t = "no data yet";
    ImVec2 ts = ImGui::CalcTextSize(t);
    dl->AddText(ImVec2((a.x + b.x - ts.x) / 2, (a.y + b.y - ts.y) / 2), IM_COL32(150, 150, 150, 255), t);
    return;
  }
  if (x1 == x0) x1 = x0 + 1;
  if (y1 == y0) y1 = y0 + 1;
  const float pad = 6, left = a.x + pad, right = b.x - pad, top = a.y + pad + lh, bottom = b.y - pad - lh;
  auto px = [&](double x) { return static_cast<float>(left + (x - x0) / (x1 - x0) * (right - left)); };
  auto py = [&](double y) { return static_cast<float>(bottom - (fy(y) - y0) / (y1 - y0) * (bottom - top)); };
  char buf[64];
  auto value = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.4g", log_y ? std::pow(10.0, v) : v);
    return buf;
  };
  dl->AddText(ImVec2(left, a.y + 2), IM_COL32(150, 150, 150, 255), value(y1));
  float title_x = left + ImGui::CalcTextSize(buf).x + 10;
  if (!title.empty()) dl->AddText(ImVec2(title_x, a.y + 2), IM_COL32(220, 220, 220, 255), title.c_str());
  dl->AddText(ImVec2(left, bottom + 2), IM_COL32(150, 150, 150, 255), value(y0));
  std::snprintf(buf, sizeof buf, "%s %.0f-%.0f%s", x_label.c_str(), x0, x1, log_y ? "  (log y)" : "");
  ImVec2 ts = ImGui::CalcTextSize(buf);
  dl->AddText(ImVec2(right - ts.x, bottom + 2), IM_COL32(150, 150, 150, 255), buf);
  dl->PushClipRect(a, b, true);
  float legend_x = title_x + (title.empty() ? 0 : ImGui::CalcTextSize(title.c_str()).x + 12);
  for (const auto& s : series) {
    std::vector<ImVec2> pts;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && !(log_y && s.y[i] <= 0)) pts.push_back(ImVec2(px(s.x[i]), py(s.y[i])));
    if (pts.size() >= 2) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), s.colour, 0, 2.0f);
    if (!pts.empty()) dl->AddCircleFilled(pts.back(), 3, s.colour);
    dl->AddText(ImVec2(legend_x, a.y + 2), s.colour, s.name.c_str());
    legend_x += ImGui::CalcTextSize(s.name.c_str()).x + 14;
  }
  dl->PopClipRect();
  if (ImGui::IsItemHovered()) {
    double mx = x0 + (ImGui::GetIO().MousePos.x - left) / (right - left) * (x1 - x0);
    std::string tip;
    for (const auto& s : series) {
      size_t best = 0;
      double d = DBL_MAX;
      for (size_t i = 0; i < s.x.size(); ++i)
        if (std::fabs(s.x[i] - mx) < d) d = std::fabs(s.x[i] - mx), best = i;
      if (best < s.y.size() && d < DBL_MAX) {
        std::snprintf(buf, sizeof buf, "%s at %.0f: %.6g\n", s.name.c_str(), s.x[best], s.y[best]);
        tip += buf;
      }
    }
    if (!tip.empty()) tip.pop_back(), ImGui::SetTooltip("%s", tip.c_str());
  }
}

}  // namespace hdcg::viz
