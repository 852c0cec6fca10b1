#pragma once
// Line plots as self-contained SVG, written by hand so that the bytes depend on nothing but the data
// (no plotting program, no fonts measured, no time stamps): the committed report can be compared byte for
// byte. One figure is a stack of panels sharing the x axis; each panel holds several series.
#include <string>
#include <vector>

namespace afsmc::reports {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;  // same length; non-finite points break the line
  bool dashed = false;
  int color = -1;            // index into the palette; -1: the series' position in its panel
  bool points_only = false;  // a dot at each point, no line (markers: a start, an entry)
};

struct PlotPanel {
  std::string title;  // drawn above the panel
  std::string ylabel;
  std::vector<PlotSeries> series;
  bool log_y = false;  // log10 axis; points ≤ 0 break the line
};

struct PlotFigure {
  std::string title;
  std::string xlabel;
  std::vector<PlotPanel> panels;
  bool log_x = false;  // log10 x axis (shared by the panels); points ≤ 0 break the line
  int width = 760;
  int panel_height = 170;
  std::size_t max_points = 1500;  // per series; longer series are thinned keeping each bucket's min and max
};

std::string render_svg(const PlotFigure& figure);

// Tick positions for [lo, hi]: multiples of 1, 2 or 5 × 10^k, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

// Indices of the points kept when thinning to at most ~max_points: the first and last points and, per
// bucket of consecutive points, the ones with the least and the largest finite y (the envelope, so that
// chattering stays visible). Non-finite points are kept (they break the line).
std::vector<std::size_t> thin_indices(const std::vector<double>& y, std::size_t max_points);

}  // namespace afsmc::reports
