#include "viz/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hdcg::viz {

namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string tick_label(double v) {
  char b[32];
  double a = std::fabs(v);
  if (a != 0 && (a >= 1e5 || a < 1e-3)) std::snprintf(b, sizeof b, "%.0e", v);
  else std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Axis {
  bool log;
  double lo, hi;
  double map(double v, double a, double b) const {
    double t = log ? (std::log10(v) - lo) / (hi - lo) : (v - lo) / (hi - lo);
    return a + t * (b - a);
  }
  std::vector<double> ticks() const {
    std::vector<double> t;
    if (log) {
      for (int e = static_cast<int>(std::floor(lo)); e <= static_cast<int>(std::ceil(hi)); ++e) {
        double v = std::pow(10.0, e);
        if (std::log10(v) >= lo - 1e-9 && std::log10(v) <= hi + 1e-9) t.push_back(v);
      }
    } else {
      double span = hi - lo, step = std::pow(10.0, std::floor(std::log10(span / 5)));
      if (span / step > 10) step *= 2;
      if (span / step > 10) step *= 2.5;
      for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9; v += step) t.push_back(std::fabs(v) < 1e-12 ? 0 : v);
    }
    return t;
  }
};

Axis make_axis(bool log, std::vector<double> vals) {
  Axis a{log, 0, 1};
  std::vector<double> v;
  for (double x : vals)
    if (std::isfinite(x) && (!log || x > 0)) v.push_back(log ? std::log10(x) : x);
  if (v.empty()) return a;
  a.lo = *std::min_element(v.begin(), v.end());
  a.hi = *std::max_element(v.begin(), v.end());
  if (log) {
    a.lo = std::floor(a.lo * 2) / 2, a.hi = std::ceil(a.hi * 2) / 2;
    if (a.hi - a.lo < 1) a.hi = a.lo + 1;
  } else {
    double pad = (a.hi - a.lo) * 0.05;
    if (pad == 0) pad = std::max(1.0, std::fabs(a.hi) * 0.1);
    a.lo -= pad, a.hi += pad;
  }
  return a;
}

}  // namespace

std::string render_svg(const PlotSpec& p) {
  const double L = 80, R = 190, T = 44, B = 60;
  const double W = p.width, H = p.height, x0 = L, x1 = W - R, y0 = H - B, y1 = T;
  std::vector<double> xs, ys;
  for (const auto& s : p.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      xs.push_back(s.x[i]);
      double e = i < s.error.size() ? s.error[i] : 0;
      ys.push_back(s.y[i] + e);
      ys.push_back(p.log_y ? std::max(s.y[i] - e, s.y[i] * 0.5) : s.y[i] - e);
    }
  Axis ax = make_axis(p.log_x, xs), ay = make_axis(p.log_y, ys);
  std::string o;
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(p.width) + "\" height=\"" +
       std::to_string(p.height) + "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"12\">\n";
  o += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o += "<text x=\"" + num((x0 + x1) / 2) + "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" +
       esc(p.title) + "</text>\n";
  // Grid and ticks.
  for (double t : ax.ticks()) {
    double x = ax.map(t, x0, x1);
    o += "<line x1=\"" + num(x) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x) + "\" y2=\"" + num(y1) +
         "\" stroke=\"#e4e4e4\"/>\n";
    o += "<text x=\"" + num(x) + "\" y=\"" + num(y0 + 16) + "\" text-anchor=\"middle\">" + tick_label(t) + "</text>\n";
  }
  for (double t : ay.ticks()) {
    double y = ay.map(t, y0, y1);
    o += "<line x1=\"" + num(x0) + "\" y1=\"" + num(y) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y) +
         "\" stroke=\"#e4e4e4\"/>\n";
    o += "<text x=\"" + num(x0 - 6) + "\" y=\"" + num(y + 4) + "\" text-anchor=\"end\">" + tick_label(t) + "</text>\n";
  }
  o += "<rect x=\"" + num(x0) + "\" y=\"" + num(y1) + "\" width=\"" + num(x1 - x0) + "\" height=\"" + num(y0 - y1) +
       "\" fill=\"none\" stroke=\"#333\"/>\n";
  o += "<text x=\"" + num((x0 + x1) / 2) + "\" y=\"" + num(H - 18) + "\" text-anchor=\"middle\">" + esc(p.x_label) +
       (p.log_x ? " (log)" : "") + "</text>\n";
  o += "<text transform=\"translate(20," + num((y0 + y1) / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
       esc(p.y_label) + (p.log_y ? " (log)" : "") + "</text>\n";
  auto ok = [&](double x, double y) { return std::isfinite(x) && std::isfinite(y) && (!p.log_x || x > 0) && (!p.log_y || y > 0); };
  // Series.
  for (const auto& s : p.series) {
    std::string path;
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!ok(s.x[i], s.y[i])) continue;
      double x = ax.map(s.x[i], x0, x1), y = ay.map(s.y[i], y0, y1);
      path += (path.empty() ? "M" : " L") + num(x) + " " + num(y);
      double e = i < s.error.size() ? s.error[i] : 0;
      if (e > 0) {
        double hi = s.y[i] + e, lo = s.y[i] - e;
        double yh = ay.map(hi, y0, y1);
        double yl = p.log_y && lo <= 0 ? y0 : ay.map(std::max(lo, 1e-300), y0, y1);
        yl = std::min(yl, y0);
        o += "<path d=\"M" + num(x) + " " + num(yh) + " L" + num(x) + " " + num(yl) + " M" + num(x - 4) + " " + num(yh) +
             " L" + num(x + 4) + " " + num(yh) + " M" + num(x - 4) + " " + num(yl) + " L" + num(x + 4) + " " + num(yl) +
             "\" stroke=\"" + s.color + "\" fill=\"none\"/>\n";
      }
      o += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"3.5\" fill=\"" + s.color + "\"/>\n";
    }
    if (s.line && !path.empty())
      o += "<path d=\"" + path + "\" stroke=\"" + s.color + "\" stroke-width=\"1.8\" fill=\"none\"" +
           (s.dashed ? " stroke-dasharray=\"6,4\"" : "") + "/>\n";
  }
  // Legend.
  double ly = y1 + 8;
  for (const auto& s : p.series) {
    o += "<line x1=\"" + num(x1 + 14) + "\" y1=\"" + num(ly + 6) + "\" x2=\"" + num(x1 + 38) + "\" y2=\"" + num(ly + 6) +
         "\" stroke=\"" + s.color + "\" stroke-width=\"2\"" + (s.dashed ? " stroke-dasharray=\"6,4\"" : "") + "/>\n";
    o += "<circle cx=\"" + num(x1 + 26) + "\" cy=\"" + num(ly + 6) + "\" r=\"3.5\" fill=\"" + s.color + "\"/>\n";
    o += "<text x=\"" + num(x1 + 44) + "\" y=\"" + num(ly + 10) + "\">" + esc(s.name) + "</text>\n";
    ly += 20;
  }
  ly += 8;
  for (const auto& n : p.notes) {
    o += "<text x=\"" + num(x1 + 14) + "\" y=\"" + num(ly + 10) + "\" font-size=\"10\" fill=\"#444\">" + esc(n) + "</text>\n";
    ly += 14;
  }
  o += "</svg>\n";
  return o;
}

}  // namespace hdcg::viz
