// svg_plot.h — line plots with error bars and log axes, written as SVG.
// No GL, no ImGui: the headless CLI draws the experiments' figures with it.
//
// Contract
// - Points with a non-positive coordinate on a log axis are left out (and
//   error bars are clipped at the axis), never drawn at -inf.
// - Output is deterministic (fixed number formatting).
#pragma once

#include <string>
#include <vector>

namespace hdcg::viz {

struct Series {
  std::string name;
  std::string color;            // "#1f77b4"
  std::vector<double> x, y;
  std::vector<double> error;    // ± standard error per point (may be empty)
  bool line = true;             // connect the points
  bool dashed = false;
};

struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  int width = 720, height = 480;
  std::vector<Series> series;
  std::vector<std::string> notes;  // lines printed under the legend
};

std::string render_svg(const PlotSpec& p);

}  // namespace hdcg::viz
