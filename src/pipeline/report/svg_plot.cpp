#include "pipeline/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace tvm::qareport {

namespace {

constexpr double kLeft = 58, kRight = 12, kTop = 24, kBottom = 36;

struct Frame {
  double x0, x1, y0, y1;  // data range
  double width, height;   // pixels
  double px(double x) const {
    return kLeft + (x1 > x0 ? (x - x0) / (x1 - x0) : 0.5) * (width - kLeft - kRight);
  }
  double py(double y) const {
    return height - kBottom - (y1 > y0 ? (y - y0) / (y1 - y0) : 0.5) * (height - kTop - kBottom);
  }
};

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

// Frame, grid, ticks and labels.
std::string axes(const Frame& f, const std::string& title, const std::string& xLabel,
                 const std::string& yLabel, bool integerX) {
  std::string s;
  s += "<text x=\"" + num(kLeft) + "\" y=\"15\" class=\"plot-title\">" + escapeXml(title) +
       "</text>";
  for (double t : niceTicks(f.y0, f.y1)) {
    const std::string y = num(f.py(t));
    s += "<line x1=\"" + num(kLeft) + "\" x2=\"" + num(f.width - kRight) + "\" y1=\"" + y +
         "\" y2=\"" + y + "\" class=\"grid\"/>";
    s += "<text x=\"" + num(kLeft - 4) + "\" y=\"" + y + "\" class=\"tick-y\">" +
         formatNumber(t, 3) + "</text>";
  }
  for (double t : niceTicks(f.x0, f.x1, 8)) {
    if (integerX && t != std::round(t)) continue;
    const std::string x = num(f.px(t));
    s += "<text x=\"" + x + "\" y=\"" + num(f.height - kBottom + 14) + "\" class=\"tick-x\">" +
         formatNumber(t, 4) + "</text>";
  }
  s += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" +
       num(f.width - kLeft - kRight) + "\" height=\"" + num(f.height - kTop - kBottom) +
       "\" class=\"frame\"/>";
  s += "<text x=\"" + num((kLeft + f.width - kRight) / 2) + "\" y=\"" + num(f.height - 4) +
       "\" class=\"axis-label\">" + escapeXml(xLabel) + "</text>";
  s += "<text x=\"12\" y=\"" + num((kTop + f.height - kBottom) / 2) +
       "\" class=\"axis-label\" transform=\"rotate(-90 12 " + num((kTop + f.height - kBottom) / 2) +
       ")\">" + escapeXml(yLabel) + "</text>";
  return s;
}

std::string open(int width, int height, const std::string& title) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
         std::to_string(width) + "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
         std::to_string(width) + " " + std::to_string(height) + "\" role=\"img\" aria-label=\"" +
         escapeXml(title) + "\">";
}

std::string thresholdLine(const Frame& f, double t, bool vertical) {
  if (vertical)
    return "<line x1=\"" + num(f.px(t)) + "\" x2=\"" + num(f.px(t)) + "\" y1=\"" + num(kTop) +
           "\" y2=\"" + num(f.height - kBottom) + "\" class=\"threshold\"/>";
  return "<line x1=\"" + num(kLeft) + "\" x2=\"" + num(f.width - kRight) + "\" y1=\"" +
         num(f.py(t)) + "\" y2=\"" + num(f.py(t)) + "\" class=\"threshold\"/>";
}

}  // namespace

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text)
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  return out;
}

std::string formatNumber(double value, int significant) {
  if (std::isnan(value)) return "-";
  char text[48];
  const double a = std::abs(value);
  if (a != 0 && (a < 1e-4 || a >= 1e6))
    std::snprintf(text, sizeof text, "%.*e", std::max(0, significant - 1), value);
  else
    std::snprintf(text, sizeof text, "%.*g", significant, value);
  return text;
}

std::vector<double> niceTicks(double lo, double hi, int count) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

std::string svgLinePlot(const LinePlot& plot) {
  double lo = plot.threshold.value_or(std::numeric_limits<double>::infinity());
  double hi = plot.threshold.value_or(-std::numeric_limits<double>::infinity());
  size_t n = 0;
  for (const PlotSeries& s : plot.series) {
    n = std::max(n, s.y.size());
    for (double v : s.y)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  lo = std::min(lo, 0.0);
  if (hi <= lo) hi = lo + 1;
  hi += 0.05 * (hi - lo);
  const Frame f{0,
                static_cast<double>(std::max<size_t>(n, 2) - 1),
                lo,
                hi,
                static_cast<double>(plot.width),
                static_cast<double>(plot.height)};
  std::string s = open(plot.width, plot.height, plot.title);
  s += axes(f, plot.title, plot.xLabel, plot.yLabel, true);
  for (int x : plot.marked)
    s += "<line x1=\"" + num(f.px(x)) + "\" x2=\"" + num(f.px(x)) + "\" y1=\"" + num(kTop) +
         "\" y2=\"" + num(plot.height - kBottom) + "\" class=\"mark\"/>";
  if (plot.threshold) s += thresholdLine(f, *plot.threshold, false);
  double legendX = kLeft + 8;
  for (const PlotSeries& series : plot.series) {
    std::string points;
    for (size_t x = 0; x < series.y.size(); ++x)
      if (std::isfinite(series.y[x]))
        points += num(f.px(static_cast<double>(x))) + "," + num(f.py(series.y[x])) + " ";
    s += "<polyline fill=\"none\" stroke=\"" + series.colour + "\" stroke-width=\"1.5\"" +
         (series.dashed ? " stroke-dasharray=\"5 3\"" : "") + " points=\"" + points + "\"/>";
    s += "<text x=\"" + num(legendX) + "\" y=\"" + num(kTop + 12) + "\" fill=\"" + series.colour +
         "\" class=\"legend\">" + escapeXml(series.label) + "</text>";
    legendX += 9.0 + 6.5 * static_cast<double>(series.label.size());
  }
  return s + "</svg>";
}

std::string svgHistogram(const Histogram& h) {
  double lo = h.threshold.value_or(std::numeric_limits<double>::infinity());
  double hi = h.threshold.value_or(-std::numeric_limits<double>::infinity());
  for (double v : h.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi <= lo) hi = lo + 1;
  const int bins = std::max(1, h.bins);
  std::vector<int> counts(static_cast<size_t>(bins), 0);
  for (double v : h.values)
    if (std::isfinite(v))
      ++counts[static_cast<size_t>(
          std::clamp(static_cast<int>(std::clamp((v - lo) / (hi - lo) * bins, 0.0, bins - 1.0)), 0,
                     bins - 1))];
  const int top = std::max(1, *std::max_element(counts.begin(), counts.end()));
  const Frame f{lo, hi, 0, top * 1.05, static_cast<double>(h.width), static_cast<double>(h.height)};
  std::string s = open(h.width, h.height, h.title);
  s += axes(f, h.title, h.xLabel, h.yLabel, false);
  for (int b = 0; b < bins; ++b) {
    const double a = lo + (hi - lo) * b / bins, z = lo + (hi - lo) * (b + 1) / bins;
    s += "<rect class=\"bar\" x=\"" + num(f.px(a)) + "\" y=\"" + num(f.py(counts[b])) +
         "\" width=\"" + num(std::max(0.5, f.px(z) - f.px(a) - 1)) + "\" height=\"" +
         num(f.py(0) - f.py(counts[b])) + "\" data-count=\"" + std::to_string(counts[b]) + "\"/>";
  }
  if (h.threshold) s += thresholdLine(f, *h.threshold, true);
  return s + "</svg>";
}

}  // namespace tvm::qareport
