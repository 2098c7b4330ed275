#pragma once
// The report's plots as inline SVG text, drawn here rather than by a plotting library so the
// HTML needs nothing from the network and nothing is installed for it: line plots over frames
// (several series, an optional threshold line, marked frames) and histograms with a
// threshold line. Axes get "nice" ticks (1, 2, 5 × 10^k).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tvm::qareport {

struct PlotSeries {
  std::string label;
  std::vector<double> y;  // one value per x = 0, 1, 2, …
  std::string colour = "#1f77b4";
  bool dashed = false;
};

struct LinePlot {
  std::string title, xLabel = "frame", yLabel;
  std::vector<PlotSeries> series;
  std::optional<double> threshold;
  std::vector<int> marked;  // x positions drawn as vertical marks (the worst frames)
  int width = 640, height = 220;
};

struct Histogram {
  std::string title, xLabel, yLabel = "centers";
  std::vector<double> values = {};
  int bins = 30;
  std::optional<double> threshold = {};
  int width = 640, height = 220;
};

std::string svgLinePlot(const LinePlot& plot);
std::string svgHistogram(const Histogram& histogram);

// Text with &, <, >, " and ' escaped, for element content and attribute values.
std::string escapeXml(std::string_view text);
// `value` with `significant` digits, "-" for NaN; no exponent between 1e-4 and 1e6.
std::string formatNumber(double value, int significant = 4);

// Ticks covering [lo, hi], about `count` of them.
std::vector<double> niceTicks(double lo, double hi, int count = 5);

}  // namespace tvm::qareport
