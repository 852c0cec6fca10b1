#include "reports/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/text_format.hpp"

namespace afsmc::reports {
namespace {

constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#17becf"};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);
constexpr int kLeft = 74, kRight = 170, kTop = 34, kPanelGap = 34, kBottom = 44;

std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  // Pads flat or empty ranges so that a scale exists.
  void settle(double pad_fraction) {
    if (empty()) {
      lo = 0.0;
      hi = 1.0;
      return;
    }
    double span = hi - lo;
    if (span <= 0.0 || span < 1e-12 * std::max(std::abs(lo), std::abs(hi))) {
      const double w = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
      lo -= w;
      hi += w;
      return;
    }
    lo -= pad_fraction * span;
    hi += pad_fraction * span;
  }
};

double transform_y(double y, bool log_y) {
  if (!std::isfinite(y)) return std::numeric_limits<double>::quiet_NaN();
  if (log_y) return y > 0.0 ? std::log10(y) : std::numeric_limits<double>::quiet_NaN();
  return y;
}

// On a log axis the tick position is log10 of the value shown.
std::string tick_label(double v, bool log_y) {
  if (log_y) return fmt_num(std::pow(10.0, v), 3);
  return fmt_num(std::abs(v) < 1e-12 ? 0.0 : v, 4);
}

// Log axes: whole decades when the range spans two or more, else the linear ticks of the exponent.
std::vector<double> y_ticks(double lo, double hi, bool log_y) {
  if (!log_y || hi - lo < 2.0) return nice_ticks(lo, hi, 4);
  const double step = std::max(1.0, std::ceil((hi - lo) / 5.0));
  std::vector<double> t;
  for (double k = std::ceil(lo / step) * step; k <= hi; k += step) t.push_back(k);
  return t;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + 1e-9 * step && ticks.size() < 50; k += 1.0) ticks.push_back(k * step);
  return ticks;
}

std::vector<std::size_t> thin_indices(const std::vector<double>& y, std::size_t max_points) {
  std::vector<std::size_t> keep;
  const std::size_t n = y.size();
  if (n <= std::max<std::size_t>(max_points, 4)) {
    for (std::size_t i = 0; i < n; ++i) keep.push_back(i);
    return keep;
  }
  const std::size_t buckets = std::max<std::size_t>(max_points / 2, 1);
  keep.push_back(0);
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t begin = 1 + b * (n - 2) / buckets, end = 1 + (b + 1) * (n - 2) / buckets;
    std::size_t imin = n, imax = n;
    for (std::size_t i = begin; i < end; ++i) {
      if (!std::isfinite(y[i])) {
        keep.push_back(i);
        continue;
      }
      if (imin == n || y[i] < y[imin]) imin = i;
      if (imax == n || y[i] > y[imax]) imax = i;
    }
    if (imin != n) keep.push_back(imin);
    if (imax != n && imax != imin) keep.push_back(imax);
  }
  keep.push_back(n - 1);
  std::sort(keep.begin(), keep.end());
  keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
  return keep;
}

namespace {

// The pixel mapping of one panel: x shared by all panels, y the panel's own (axis values: log10 on a log axis).
struct PanelScale {
  Range xr, yr;
  double left = 0, width = 0, top = 0, bottom = 0;
  double x(double v) const { return left + (v - xr.lo) / (xr.hi - xr.lo) * width; }
  double y(double v) const { return bottom - (v - yr.lo) / (yr.hi - yr.lo) * (bottom - top); }
};

// The panel's title, box, grid and tick labels (x labels on the last panel only) and its y label.
std::string panel_frame(const PlotPanel& p, const PanelScale& sc, const std::vector<double>& xticks, bool log_x,
                        bool x_labels) {
  std::string o;
  o += "<text x=\"" + px(sc.left) + "\" y=\"" + px(sc.top - 4) + "\" font-weight=\"bold\">" + xml_escape(p.title) +
       "</text>\n";
  o += "<rect x=\"" + px(sc.left) + "\" y=\"" + px(sc.top) + "\" width=\"" + px(sc.width) + "\" height=\"" +
       px(sc.bottom - sc.top) + "\" fill=\"none\" stroke=\"#444\" stroke-width=\"0.8\"/>\n";
  for (double t : y_ticks(sc.yr.lo, sc.yr.hi, p.log_y)) {
    const double y = sc.y(t);
    o += "<line x1=\"" + px(sc.left) + "\" y1=\"" + px(y) + "\" x2=\"" + px(sc.left + sc.width) + "\" y2=\"" + px(y) +
         "\" stroke=\"#ddd\" stroke-width=\"0.6\"/>\n";
    o += "<text x=\"" + px(sc.left - 4) + "\" y=\"" + px(y + 4) + "\" text-anchor=\"end\">" +
         xml_escape(tick_label(t, p.log_y)) + "</text>\n";
  }
  for (double t : xticks) {
    const double x = sc.x(t);
    o += "<line x1=\"" + px(x) + "\" y1=\"" + px(sc.top) + "\" x2=\"" + px(x) + "\" y2=\"" + px(sc.bottom) +
         "\" stroke=\"#eee\" stroke-width=\"0.6\"/>\n";
    if (x_labels)
      o += "<text x=\"" + px(x) + "\" y=\"" + px(sc.bottom + 14) + "\" text-anchor=\"middle\">" +
           xml_escape(tick_label(t, log_x)) + "</text>\n";
  }
  const double ymid = (sc.top + sc.bottom) / 2.0;
  o += "<text x=\"14\" y=\"" + px(ymid) + "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " + px(ymid) + ")\">" +
       xml_escape(p.ylabel) + "</text>\n";
  return o;
}

// One series, thinned to `max_points` (a gap where a value is not finite), and its legend entry `index`.
std::string series_svg(const PlotSeries& s, std::size_t index, const PanelScale& sc, bool log_x, bool log_y,
                       std::size_t max_points) {
  std::string o;
  const int ci = (s.color >= 0 ? s.color : static_cast<int>(index)) % kPaletteSize;
  const std::size_t n = std::min(s.x.size(), s.y.size());
  std::vector<double> ty(n), tx(n);
  for (std::size_t i = 0; i < n; ++i) {
    ty[i] = transform_y(s.y[i], log_y);
    tx[i] = transform_y(s.x[i], log_x);
  }
  std::string d;
  bool pen_down = false;
  for (std::size_t i : thin_indices(ty, max_points)) {
    if (i >= n || !std::isfinite(ty[i]) || !std::isfinite(tx[i])) {
      pen_down = false;
      continue;
    }
    if (s.points_only) {
      o += std::string("<circle cx=\"") + px(sc.x(tx[i])) + "\" cy=\"" + px(sc.y(ty[i])) + "\" r=\"3.5\" fill=\"" +
           kPalette[ci] + "\"/>\n";
      continue;
    }
    d += (pen_down ? " L" : (d.empty() ? "M" : " M")) + px(sc.x(tx[i])) + " " + px(sc.y(ty[i]));
    pen_down = true;
  }
  if (!d.empty())
    o += std::string("<path fill=\"none\" stroke=\"") + kPalette[ci] + "\" stroke-width=\"1.3\"" +
         (s.dashed ? " stroke-dasharray=\"6 3\"" : "") + " d=\"" + d + "\"/>\n";
  const double ly = sc.top + 10 + 16.0 * static_cast<double>(index);
  const double lx = sc.left + sc.width + 12;
  if (s.points_only)
    o += std::string("<circle cx=\"") + px(lx + 11) + "\" cy=\"" + px(ly) + "\" r=\"3.5\" fill=\"" + kPalette[ci] +
         "\"/>\n";
  else
    o += std::string("<line x1=\"") + px(lx) + "\" y1=\"" + px(ly) + "\" x2=\"" + px(lx + 22) + "\" y2=\"" + px(ly) +
         "\" stroke=\"" + kPalette[ci] + "\" stroke-width=\"1.6\"" + (s.dashed ? " stroke-dasharray=\"6 3\"" : "") +
         "/>\n";
  o += "<text x=\"" + px(lx + 28) + "\" y=\"" + px(ly + 4) + "\">" + xml_escape(s.label) + "</text>\n";
  return o;
}

}  // namespace

std::string render_svg(const PlotFigure& f) {
  const int w = f.width;
  const int plot_w = w - kLeft - kRight;
  const int n_panels = static_cast<int>(f.panels.size());
  const int h = kTop + n_panels * (f.panel_height + kPanelGap) + kBottom - kPanelGap / 2;

  PanelScale sc;
  sc.left = kLeft;
  sc.width = plot_w;
  for (const auto& p : f.panels)
    for (const auto& s : p.series)
      for (double x : s.x) sc.xr.add(transform_y(x, f.log_x));
  sc.xr.settle(0.0);

  std::string o;
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) +
       "\" viewBox=\"0 0 " + std::to_string(w) + " " + std::to_string(h) +
       "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  o += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) +
       "\" fill=\"white\"/>\n";
  o += "<text x=\"" + px(w / 2.0) + "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" +
       xml_escape(f.title) + "</text>\n";

  const auto xticks = f.log_x ? y_ticks(sc.xr.lo, sc.xr.hi, true) : nice_ticks(sc.xr.lo, sc.xr.hi, 8);
  for (int pi = 0; pi < n_panels; ++pi) {
    const PlotPanel& p = f.panels[static_cast<std::size_t>(pi)];
    sc.top = kTop + pi * (f.panel_height + kPanelGap) + 14;
    sc.bottom = sc.top + f.panel_height - 14;
    sc.yr = Range{};
    for (const auto& s : p.series)
      for (double y : s.y) sc.yr.add(transform_y(y, p.log_y));
    sc.yr.settle(0.05);
    o += "<g>\n" + panel_frame(p, sc, xticks, f.log_x, pi == n_panels - 1);
    for (std::size_t si = 0; si < p.series.size(); ++si)
      o += series_svg(p.series[si], si, sc, f.log_x, p.log_y, f.max_points);
    o += "</g>\n";
  }
  o += "<text x=\"" + px(kLeft + plot_w / 2.0) + "\" y=\"" + px(h - 8) + "\" text-anchor=\"middle\">" +
       xml_escape(f.xlabel) + "</text>\n";
  o += "</svg>\n";
  return o;
}

}  // namespace afsmc::reports
