// line_plot.h — a small line plot drawn with ImDrawList (Debian packages no
// ImPlot): several series over a shared x axis, optional log-scale y, axis
// ranges with their values at the corners, the last point labelled.
//
// Contract
// - One ImGui item of `size`; hovering shows the nearest x and every
//   series' value there in a tooltip.
// - Non-finite points are skipped; an empty plot says "no data yet".
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

namespace hdcg::viz {

struct PlotSeries {
  std::string name;
  ImU32 colour;
  std::vector<double> x, y;
};

struct LinePlot {
  bool log_y = true;
  std::string title;               // drawn at the top left, before the legend
  std::string x_label = "iteration";
  void draw(const char* id, const std::vector<PlotSeries>& series, ImVec2 size);
};

}  // namespace hdcg::viz
