#include "pipeline/report/qa_report.h"

#include <algorithm>
#include <cmath>

#include "pipeline/report/svg_plot.h"

namespace tvm::qareport {

namespace {

constexpr std::string_view kStyle = R"(
body{font:14px/1.45 system-ui,sans-serif;margin:24px auto;max-width:1000px;color:#222}
h1{font-size:22px}h2{font-size:18px;border-bottom:1px solid #ccc;margin-top:32px}
table{border-collapse:collapse;margin:8px 0}td,th{border:1px solid #ddd;padding:2px 8px;
text-align:left}td.n{text-align:right;font-variant-numeric:tabular-nums}
.explain{color:#555;font-size:12px}dl.legend dt{font-weight:600}dl.legend dd{margin:0 0 6px 16px}
svg.plot{display:block;margin:8px 0;background:#fff}.grid{stroke:#eee}.frame{fill:none;stroke:#999}
.threshold{stroke:#9467bd;stroke-width:1.5;stroke-dasharray:8 3 2 3}.mark{stroke:#ff7f0e;stroke-opacity:.5}
.bar{fill:#1f77b4}.plot-title{font-weight:600;font-size:13px}.tick-y{text-anchor:end;
dominant-baseline:middle;font-size:11px}.tick-x{text-anchor:middle;font-size:11px}
.axis-label{text-anchor:middle;font-size:12px}.legend{font-size:12px}
.review{border:2px solid #888;padding:8px 16px;background:#fafafa}
.note{color:#666;font-style:italic}figure{display:inline-block;vertical-align:top;margin:8px;
max-width:340px}.tables{display:flex;flex-wrap:wrap;gap:0 24px}h3{font-size:15px}
)";

// A number cell pointing into --json.
std::string cell(double value, const std::string& pointer, double scale = 1) {
  char full[40];
  std::snprintf(full, sizeof full, "%.17g", value);
  return "<td class=\"n\" data-json=\"" + escapeXml(pointer) + "\" data-value=\"" + full +
         "\" data-scale=\"" + formatNumber(scale, 17) + "\">" + formatNumber(value * scale) +
         "</td>";
}

double scaleOf(const QaReportInput& in, CenterMetric m) {
  return info(m).unit == MetricUnit::Distance ? in.distanceScale : 1.0;
}

std::string unitSuffix(const QaReportInput& in, CenterMetric m) {
  return info(m).unit == MetricUnit::Distance && in.distanceScale != 1 ? " (mean spacings)" : "";
}

std::string header(const QaReportInput& in) {
  std::string s = "<h1>Tracking quality: " + escapeXml(in.title) + "</h1><table>";
  for (const auto& [k, v] : in.facts)
    s += "<tr><th>" + escapeXml(k) + "</th><td>" + escapeXml(v) + "</td></tr>";
  s += "<tr><th>folder</th><td>" + escapeXml(in.folder) + "</td></tr>";
  s += "<tr><th>report</th><td>" + escapeXml(in.generatedAt) + ", tvm " + escapeXml(in.version) +
       "</td></tr></table>";
  return s;
}

std::string overall(const QaReportInput& in) {
  std::string s =
      "<h2 id=\"overall\">Overall</h2><table><tr><th>figure</th><th>value</th>"
      "<th>what it means</th></tr>";
  for (const Figure& f : in.overall)
    s += "<tr><td>" + escapeXml(f.label) +
         (f.displayUnit.empty() ? "" : " (" + f.displayUnit + ")") + "</td>" +
         cell(f.value, f.jsonPointer, f.displayScale) + "<td class=\"explain\">" +
         escapeXml(f.explanation) + "</td></tr>";
  return s + "</table>";
}

std::string legend(const QaReportInput& in) {
  std::string s = "<h2 id=\"legend\">What the per-center metrics mean</h2><dl class=\"legend\">";
  s += "<dt data-metric=\"dfu\">DFU (deviation from uniformity)</dt><dd>per frame, the standard "
       "deviation of the cells' voxel counts over their mean (0: every cell the same size)</dd>";
  for (CenterMetric m : in.table->available())
    s += "<dt data-metric=\"" + std::string(info(m).key) + "\">" +
         escapeXml(std::string(info(m).label)) + " <code>" + std::string(info(m).key) +
         "</code></dt><dd>" + escapeXml(std::string(info(m).explanation)) + unitSuffix(in, m) +
         "</dd>";
  s += "</dl><p class=\"explain\">Per frame, \"mean\" and \"max\" are of the magnitudes over the "
       "centers; distances are shown in mean center spacings of frame 0.</p>";
  return s;
}

std::vector<int> worstFrames(const std::vector<FrameSummary>& frames, CenterMetric m, size_t n) {
  std::vector<int> order(frames.size());
  for (size_t f = 0; f < frames.size(); ++f)
    order[f] = static_cast<int>(f);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return frames[a][m].max > frames[b][m].max; });
  order.resize(std::min(n, order.size()));
  return order;
}

std::string plots(const QaReportInput& in) {
  std::string s = "<h2 id=\"per-frame\">Per frame</h2>";
  const auto series = [&](auto&& value) {
    std::vector<double> y;
    for (const FrameSummary& f : in.frames)
      y.push_back(value(f));
    return y;
  };
  s += svgLinePlot({"DFU per frame",
                    "frame",
                    "DFU",
                    {{"DFU", series([](const FrameSummary& f) { return f.dfu; })}},
                    std::nullopt,
                    {},
                    640,
                    200});
  s += svgLinePlot(
      {"centers outside the volume",
       "frame",
       "centers",
       {{"outside", series([](const FrameSummary& f) { return double(f.outside); }), "#d62728"}},
       std::nullopt,
       {},
       640,
       200});
  for (CenterMetric m : in.table->available()) {
    if (m == CenterMetric::Outside) continue;
    const double k = scaleOf(in, m);
    LinePlot p{
        std::string(info(m).label) + " per frame",
        "frame",
        std::string(info(m).key) + unitSuffix(in, m),
        {{"mean", series([&](const FrameSummary& f) { return f[m].mean * k; })},
         {"max", series([&](const FrameSummary& f) { return f[m].max * k; }), "#d62728", true}},
        std::nullopt,
        worstFrames(in.frames, m, 3),
        640,
        200};
    if (m == in.histogramMetric) p.threshold = in.threshold * k;
    s += "<div data-plot=\"" + std::string(info(m).key) + "\">" + svgLinePlot(p) + "</div>";
  }
  return s;
}

std::string histogram(const QaReportInput& in) {
  const CenterMetric m = in.histogramMetric;
  if (!in.table->has(m)) return "";
  const double k = scaleOf(in, m);
  Histogram h{"per-center worst " + std::string(info(m).label),
              std::string(info(m).key) + unitSuffix(in, m)};
  int above = 0;
  for (const WorstCenter& w : centerWorst(*in.table, m)) {
    h.values.push_back(w.magnitude * k);
    above += w.magnitude > in.threshold;
  }
  h.threshold = in.threshold * k;
  return "<h2 id=\"histogram\">Centers by their worst " + escapeXml(std::string(info(m).label)) +
         "</h2>" + svgHistogram(h) + "<p>threshold " + formatNumber(in.threshold * k) + ": " +
         std::to_string(above) + " of " + std::to_string(in.table->centers()) +
         " centers exceed it in some frame.</p>";
}

std::string worstTables(const QaReportInput& in) {
  std::string s =
      "<h2 id=\"worst\">Worst centers</h2><p class=\"explain\">Per metric, the "
      "centers with the largest magnitude in any frame, and that frame.</p>"
      "<div class=\"tables\">";
  for (CenterMetric m : in.table->available()) {
    const std::string key(info(m).key);
    s += "<div><h3>" + escapeXml(std::string(info(m).label)) + unitSuffix(in, m) + "</h3>";
    const auto rows = worstCenters(*in.table, m, in.worstCount);
    if (rows.empty() || rows[0].magnitude == 0) {
      s += "<p class=\"note\" data-worst=\"" + key + "\">none: 0 everywhere</p></div>";
      continue;
    }
    s += "<table data-worst=\"" + key +
         "\"><tr><th>#</th><th>center</th><th>frame</th><th>value</th></tr>";
    for (size_t r = 0; r < rows.size() && rows[r].magnitude > 0; ++r) {
      const std::string p = in.metricsPointer + "/worst_centers/" + key + "/" + std::to_string(r);
      s += "<tr><td>" + std::to_string(r + 1) + "</td>" + cell(rows[r].center, p + "/center") +
           cell(rows[r].frame, p + "/frame") + cell(rows[r].value, p + "/value", scaleOf(in, m)) +
           "</tr>";
    }
    s += "</table></div>";
  }
  return s + "</div>";
}

std::string frameTable(const QaReportInput& in) {
  std::string s =
      "<h2 id=\"frames\">Per-frame figures</h2><details><summary>every frame (mean "
      "and max magnitude of each metric)</summary><table><tr><th>frame</th>"
      "<th>DFU</th><th>outside</th>";
  const auto metrics = in.table->available();
  for (CenterMetric m : metrics)
    if (m != CenterMetric::Outside)
      s += "<th>" + escapeXml(std::string(info(m).label)) + " mean</th><th>max</th>";
  s += "</tr>";
  for (size_t f = 0; f < in.frames.size(); ++f) {
    const std::string p = in.metricsPointer + "/per_frame/" + std::to_string(f);
    s += "<tr><td>" + std::to_string(f) + "</td>" + cell(in.frames[f].dfu, p + "/dfu") +
         cell(in.frames[f].outside, p + "/centers_outside");
    for (CenterMetric m : metrics)
      if (m != CenterMetric::Outside) {
        const std::string q = p + "/" + std::string(info(m).key);
        s += cell(in.frames[f][m].mean, q + "/mean", scaleOf(in, m)) +
             cell(in.frames[f][m].max, q + "/max", scaleOf(in, m));
      }
    s += "</tr>";
  }
  return s + "</table></details>";
}

void flatten(const nlohmann::json& j, const std::string& path, std::string& rows) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items())
      flatten(v, path.empty() ? k : path + "." + k, rows);
    return;
  }
  rows +=
      "<tr><td><code>" + escapeXml(path) + "</code></td><td>" + escapeXml(j.dump()) + "</td></tr>";
}

std::string tracking(const QaReportInput& in) {
  std::string s = "<h2 id=\"tracking\">Tracking parameters</h2>";
  if (in.tracking.is_null() || !in.tracking.contains("settings"))
    return s +
           "<p class=\"note\">No tracking.json in the folder: the tracker's parameters are "
           "not known.</p>";
  std::string rows;
  flatten(in.tracking["settings"], "", rows);
  for (const char* key : {"seed", "complete", "mean_center_spacing"})
    if (in.tracking.contains(key)) flatten(in.tracking[key], key, rows);
  return s + "<p class=\"explain\">From tracking.json.</p><table>" + rows + "</table>";
}

std::string thumbnails(const QaReportInput& in) {
  std::string s = "<h2 id=\"thumbnails\">Worst frames</h2>";
  if (!in.thumbnailsNote.empty()) s += "<p class=\"note\">" + escapeXml(in.thumbnailsNote) + "</p>";
  for (const Thumbnail& t : in.thumbnails)
    s += "<figure data-frame=\"" + std::to_string(t.frame) + "\"><img alt=\"frame " +
         std::to_string(t.frame) + "\" src=\"data:image/png;base64," + base64(t.png) +
         "\"><figcaption>" + escapeXml(t.caption) + "</figcaption></figure>";
  return s;
}

std::string review(const QaReportInput& in) {
  std::string s = "<h2 id=\"review\">Review</h2><div class=\"review\">";
  if (!in.review) return s + "<p class=\"note\">" + escapeXml(in.reviewNote) + "</p></div>";
  const Review& r = *in.review;
  if (r.verdict)
    s += "<p data-verdict=\"" + std::string(reviewVerdictNames().name(r.verdict->value)) +
         "\"><b>Verdict: " + escapeXml(reviewVerdictNames().name(r.verdict->value)) + "</b> by " +
         escapeXml(r.verdict->by.empty() ? "(not named)" : r.verdict->by) + ", " +
         escapeXml(r.verdict->at.empty() ? "(no time)" : r.verdict->at) +
         (r.verdict->comment.empty() ? "" : ": " + escapeXml(r.verdict->comment)) + "</p>";
  else
    s += "<p class=\"note\">No verdict yet.</p>";
  if (r.notes.empty()) return s + "<p class=\"note\">No notes.</p></div>";
  s += "<table><tr><th>frames</th><th>centers</th><th>severity</th><th>comment</th><th>by</th>"
       "</tr>";
  for (const ReviewNote& n : r.notes) {
    std::string centers;
    for (int c : n.centers)
      centers += (centers.empty() ? "" : ", ") + std::to_string(c);
    s += "<tr><td>" +
         (n.firstFrame ? std::to_string(*n.firstFrame) + "–" + std::to_string(*n.lastFrame)
                       : std::string("all")) +
         "</td><td>" + centers + "</td><td>" + std::string(noteSeverityNames().name(n.severity)) +
         "</td><td>" + escapeXml(n.comment) + "</td><td>" + escapeXml(n.author) + " " +
         escapeXml(n.created) + "</td></tr>";
  }
  return s + "</table></div>";
}

std::string comparison(const QaReportInput& in) {
  if (!in.comparison) return "";
  const MetricsComparison& c = *in.comparison;
  const std::string p = in.comparisonPointer + "/overall/";
  std::string s = "<h2 id=\"compare\">Compared with " + escapeXml(in.comparedName) +
                  "</h2><p class=\"explain\">A is this folder, B the other; per frame the same "
                  "figures, B dashed.</p><table><tr><th>figure</th><th>A</th><th>B</th></tr>";
  s += "<tr><td>DFU mean</td>" + cell(c.a.meanDfu, p + "dfu/mean/0") +
       cell(c.b.meanDfu, p + "dfu/mean/1") + "</tr>";
  s += "<tr><td>center-frames outside</td>" +
       cell(static_cast<double>(c.a.totalOutside), p + "centers_outside/total/0") +
       cell(static_cast<double>(c.b.totalOutside), p + "centers_outside/total/1") + "</tr>";
  for (CenterMetric m : c.metrics) {
    const std::string q = p + std::string(info(m).key) + "/mean/";
    s += "<tr><td>" + escapeXml(std::string(info(m).label)) + " mean" + unitSuffix(in, m) +
         "</td>" + cell(c.a[m].mean, q + "0", scaleOf(in, m)) +
         cell(c.b[m].mean, q + "1", scaleOf(in, m)) + "</tr>";
  }
  s += "</table>";
  const auto series = [](const std::vector<FrameSummary>& frames, auto&& value) {
    std::vector<double> y;
    for (const FrameSummary& f : frames)
      y.push_back(value(f));
    return y;
  };
  const auto dfu = [](const FrameSummary& f) { return f.dfu; };
  s += svgLinePlot({"DFU, A and B",
                    "frame",
                    "DFU",
                    {{"A", series(c.framesA, dfu)}, {"B", series(c.framesB, dfu), "#d62728", true}},
                    std::nullopt,
                    {},
                    640,
                    200});
  for (CenterMetric m : c.metrics) {
    if (m == CenterMetric::Outside) continue;
    const double k = scaleOf(in, m);
    const auto mean = [&](const FrameSummary& f) { return f[m].mean * k; };
    s += svgLinePlot(
        {std::string(info(m).label) + " mean, A and B",
         "frame",
         std::string(info(m).key),
         {{"A", series(c.framesA, mean)}, {"B", series(c.framesB, mean), "#d62728", true}},
         std::nullopt,
         {},
         640,
         180});
  }
  if (!c.perCenter)
    return s + "<p class=\"note\">The center counts differ: no per-center difference.</p>";
  s += "<h3>Centers that changed most</h3><p class=\"explain\">Per metric, the centers whose "
       "mean magnitude over the frames changed most from A to B.</p><div class=\"tables\">";
  for (CenterMetric m : c.metrics) {
    const std::string key(info(m).key);
    s += "<div><h3>" + escapeXml(std::string(info(m).label)) + unitSuffix(in, m) +
         "</h3><table><tr><th>center</th><th>A</th><th>B</th></tr>";
    const std::vector<int> rows = mostChangedCenters(c, m, 5);
    for (size_t r = 0; r < rows.size(); ++r) {
      const std::string p =
          in.comparisonPointer + "/centers/" + key + "/most_changed/" + std::to_string(r);
      s += "<tr>" + cell(rows[r], p + "/center") +
           cell(c.centerMeanA[index(m)][rows[r]], p + "/a", scaleOf(in, m)) +
           cell(c.centerMeanB[index(m)][rows[r]], p + "/b", scaleOf(in, m)) + "</tr>";
    }
    s += "</table></div>";
  }
  return s + "</div>";
}

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t a = static_cast<unsigned char>(bytes[i]);
    const uint32_t b = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const uint32_t c = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const uint32_t v = (a << 16) | (b << 8) | c;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::string qaReportHtml(const QaReportInput& in) {
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
      "Tracking quality: " +
      escapeXml(in.title) + "</title><style>" + std::string(kStyle) + "</style></head><body>";
  s += header(in) + overall(in);
  if (in.table) s += legend(in) + plots(in) + histogram(in) + worstTables(in) + frameTable(in);
  s += thumbnails(in) + comparison(in) + tracking(in) + review(in);
  return s + "</body></html>\n";
}

}  // namespace tvm::qareport
