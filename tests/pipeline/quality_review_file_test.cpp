// review.json: the reviewer's notes and verdict written (atomically) and read back, with the
// schema's errors naming the file and the note.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "pipeline/quality/review_file.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

Review sample() {
  Review r;
  ReviewNote a;
  a.firstFrame = 12;
  a.lastFrame = 30;
  a.centers = {17, 204};
  a.comment = "left hand slides off the ball";
  a.severity = NoteSeverity::Major;
  a.author = "ana";
  a.created = "2025-01-31T14:05:00Z";
  ReviewNote b;
  b.comment = "feet jitter a little throughout";
  r.notes = {a, b};
  r.verdict = Verdict{ReviewVerdict::NeedsRetracking, "ana", "2025-01-31T14:20:00Z", "hands"};
  return r;
}

TEST(QualityReviewFile, RoundTripsThroughTheDocumentedSchema) {
  test::ScratchDir dir;
  const auto file = dir / "review.json";
  writeReviewFile(file, sample());
  EXPECT_EQ(readReviewFile(file), sample());
  std::ifstream in(file);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["format"], "tvm-review");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["notes"][0]["frames"], nlohmann::json::parse("[12, 30]"));
  EXPECT_EQ(j["notes"][0]["severity"], "major");
  EXPECT_FALSE(j["notes"][1].contains("frames"));  // every frame
  EXPECT_EQ(j["verdict"]["value"], "needs-retracking");
  EXPECT_EQ(readReviewFile(file).verdict->by, "ana");
  // Without a verdict, and the spelling with a space.
  Review none = sample();
  none.verdict.reset();
  EXPECT_EQ(reviewFromJsonText(toJsonText(none), "x"), none);
  const Review spaced = reviewFromJsonText(
      R"({"format": "tvm-review", "version": 1, "verdict": {"value": "needs retracking"}})", "x");
  EXPECT_EQ(spaced.verdict->value, ReviewVerdict::NeedsRetracking);
  EXPECT_EQ(utcTimestamp().size(), 20u);
}

TEST(QualityReviewFile, ErrorsNameTheFileAndTheNote) {
  const auto error = [](const std::string& text) {
    try {
      reviewFromJsonText(text, "/seq/review.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("[1]"), HasSubstr("/seq/review.json: not a JSON object"));
  EXPECT_THAT(error(R"({"version": 1})"), HasSubstr("tvm-review"));
  // Found by fuzz_review_json: a format that is not a string threw nlohmann's type_error.
  EXPECT_THAT(error(R"({"format": ["tvm-review"], "version": 1})"), HasSubstr("tvm-review"));
  EXPECT_THAT(error(R"({"format": "tvm-review", "version": "1"})"), HasSubstr("version"));
  const std::string head = R"({"format": "tvm-review", "version": 1, )";
  EXPECT_THAT(error(head + R"("notes": [{"comment": "a"}, {"severity": "awful"}]})"),
              HasSubstr("note 1: unknown note severity 'awful'"));
  EXPECT_THAT(error(head + R"("notes": [{"frames": [5, 2]}]})"), HasSubstr("note 0"));
  EXPECT_THAT(error(head + R"("notes": [{"centers": [-1]}]})"), HasSubstr("center"));
  EXPECT_THAT(error(head + R"("verdict": {"value": "maybe"}})"), HasSubstr("maybe"));
  EXPECT_THAT(error(R"({"format": "tvm-review", "version": 2})"), HasSubstr("version 2"));
  EXPECT_THROW(readReviewFile("/nonexistent/review.json"), Error);
}

}  // namespace
}  // namespace tvm
