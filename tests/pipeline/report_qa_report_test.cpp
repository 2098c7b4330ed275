// The QA report's own pieces: PNG bytes any reader takes (signature, chunk CRCs, a stored
// zlib stream with its Adler-32), base64, the SVG plots' ticks and escaping, a thumbnail's
// marks where the projection puts the centers, and the HTML's review section showing the
// file as it is or saying there is none.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/report/png_image.h"
#include "pipeline/report/qa_report.h"
#include "pipeline/report/svg_plot.h"
#include "pipeline/report/thumbnail_render.h"

namespace tvm::qareport {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

uint32_t big32(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) |
         (uint32_t(uint8_t(s[at + 2])) << 8) | uint32_t(uint8_t(s[at + 3]));
}

TEST(ReportQaReport, PngIsWellFormed) {
  RgbImage image(3, 2);
  image.set(1, 0, 10, 20, 30);
  const std::string png = encodePng(image);
  ASSERT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n"));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(big32(png, 16), 3u);
  EXPECT_EQ(big32(png, 20), 2u);
  // The IHDR chunk's CRC of "IHDR" + data, as zlib's crc32 computes it (independent
  // bitwise implementation here).
  const auto crc = [](const std::string& bytes) {
    uint32_t c = 0xffffffffu;
    for (char ch : bytes) {
      c ^= uint8_t(ch);
      for (int k = 0; k < 8; ++k)
        c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1)));
    }
    return ~c;
  };
  EXPECT_EQ(big32(png, 29), crc(png.substr(12, 17)));
  // The IDAT's stored block holds the raw rows: filter 0 then RGB.
  const size_t idat = png.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  const std::string z = png.substr(idat + 4, big32(png, idat - 4));
  EXPECT_EQ(uint8_t(z[0]), 0x78);
  EXPECT_EQ(z[2], 1);  // final stored block
  const std::string raw = z.substr(7, 2 * (1 + 9));
  EXPECT_EQ(uint8_t(raw[0]), 0);
  EXPECT_EQ(uint8_t(raw[4]), 10);
  EXPECT_EQ(uint8_t(raw[6]), 30);
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
  EXPECT_EQ(base64("Man"), "TWFu");
  EXPECT_EQ(base64("Ma"), "TWE=");
  EXPECT_EQ(base64("M"), "TQ==");
}

TEST(ReportQaReport, PlotsHaveNiceTicksAndEscapedText) {
  EXPECT_THAT(niceTicks(0, 1, 5),
              testing::Pointwise(testing::DoubleNear(1e-12), {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  EXPECT_EQ(niceTicks(0, 49, 8).back(), 40);
  EXPECT_EQ(escapeXml("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
  EXPECT_EQ(formatNumber(0.0000125), "1.250e-05");
  EXPECT_EQ(formatNumber(12.3456), "12.35");
  const std::string svg =
      svgLinePlot({"t <1>", "frame", "y", {{"s", {0, 1, 2}}}, 1.5, {1}, 300, 100});
  EXPECT_THAT(svg, HasSubstr("t &lt;1&gt;"));
  EXPECT_THAT(svg, HasSubstr("class=\"threshold\""));
  EXPECT_THAT(svg, HasSubstr("class=\"mark\""));
  const std::string h = svgHistogram({"h", "x", "centers", {0, 0, 1, 5}, 5, 2.0});
  EXPECT_THAT(h, HasSubstr("data-count=\"2\""));  // the two zeros share the first bin
  EXPECT_THAT(h, HasSubstr("data-count=\"1\""));
}

TEST(ReportQaReport, ThumbnailMarksTheCentersWhereTheyProject) {
  Mesh square;
  square.vertices.resize(4, 3);
  square.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  square.triangles.resize(2, 3);
  square.triangles << 0, 1, 2, 0, 2, 3;
  Points centers(2, 3);
  centers << 0.25f, 0.75f, 0, 0.75f, 0.25f, 0;
  const ThumbnailView view = viewOf({&square.vertices}, 100);
  const RgbImage plain = renderThumbnail(square, centers, {}, view);
  const RgbImage marked = renderThumbnail(square, centers, {0}, view);
  // The square faces the viewer: its middle is shaded, the margin is background.
  const auto pixel = [](const RgbImage& im, int x, int y) {
    return &im.rgb[(static_cast<size_t>(y) * im.width + x) * 3];
  };
  EXPECT_EQ(pixel(plain, 1, 1)[0], 250);
  EXPECT_EQ(pixel(plain, 50, 50)[0], 220);
  // Center 0 at (0.25, 0.75): x = 6 + 22, y = 6 + 22 pixels from the top left (margin 6).
  EXPECT_EQ(pixel(marked, 28, 28)[0], 230);
  EXPECT_EQ(pixel(marked, 28, 28)[1], 20);
  EXPECT_EQ(pixel(marked, 72, 72)[1], pixel(plain, 72, 72)[1]);  // center 1 is not marked
}

TEST(ReportQaReport, ReviewSectionIsTheFilesOrSaysThereIsNone) {
  QaReportInput in;
  in.title = "seq";
  in.reviewNote = "No review yet: /x/review.json does not exist.";
  const std::string none = qaReportHtml(in);
  EXPECT_THAT(none, HasSubstr("No review yet"));
  EXPECT_THAT(none, Not(HasSubstr("data-verdict")));
  Review r;
  ReviewNote n;
  n.firstFrame = 3;
  n.lastFrame = 5;
  n.comment = "<b>hands</b>";
  n.severity = NoteSeverity::Critical;
  r.notes = {n};
  r.verdict = Verdict{ReviewVerdict::Rejected, "bo", "2025-02-01T10:00:00Z", ""};
  in.review = r;
  const std::string html = qaReportHtml(in);
  EXPECT_THAT(html, HasSubstr("data-verdict=\"rejected\""));
  EXPECT_THAT(html, HasSubstr("&lt;b&gt;hands&lt;/b&gt;"));
  EXPECT_THAT(html, HasSubstr("3–5"));
  EXPECT_THAT(html, HasSubstr("critical"));
  EXPECT_THAT(html, Not(HasSubstr("<script")));
}

}  // namespace
}  // namespace tvm::qareport
