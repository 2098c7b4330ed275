// Edit logs read from files (edit/edit_log.h): values a session cannot take are errors
// naming the log and the key, never a number made up by a conversion.
#include "pipeline/edit/edit_log.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pipeline/model/error.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

std::string logWithTranslateCenter(const std::string& center) {
  return R"({"format": "tvm-edit-log", "version": 1,
    "session": {"affinity": {"distanceScale": 4.0, "motionScale": 0.5},
                "binding": {"autoMaximum": 32, "autoReach": 0.75, "neighbors": 8,
                            "softminShape": 2.0, "weights": "published"},
                "blending": "linear"},
    "strokes": [{"frame": 0,
      "brush": {"affinityAware": false, "anisotropy": [1, 0, 0, 0, 1, 0, 0, 0, 1],
                "falloff": "gaussian", "locked": [], "negligible": 1e-6, "paint": [],
                "radius": 0.5, "strength": 1.0},
      "carry": {"halfWidth": 0.0, "method": "published", "neighbors": 8, "window": "all"},
      "operation": {"type": "translate", "center": )" +
         center + R"(, "translation": [0.1, 0, 0]}}]})";
}

std::string parseError(const std::string& text) {
  try {
    parseEditLog(text, "edits.json");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a tvm::Error";
  return {};
}

TEST(EditEditLog, AWellFormedLogReads) {
  const EditLog log = parseEditLog(logWithTranslateCenter("3"), "edits.json");
  ASSERT_EQ(log.strokes.size(), 1u);
  EXPECT_EQ(std::get<TranslateCenter>(log.strokes[0].operation).center, 3);
}

// Seen with fuzz_edit_log under UBSan: 1e30 reached nlohmann's float-to-int conversion, undefined
// behaviour; 4294967296 wrapped to center 0 and the stroke moved a center nobody chose.
TEST(EditEditLog, ACenterThatIsNoInt32IsAnErrorNamingTheKey) {
  for (const char* center : {"1e30", "4294967296", "0.5", "\"3\""}) {
    SCOPED_TRACE(center);
    const std::string message = parseError(logWithTranslateCenter(center));
    EXPECT_THAT(message, HasSubstr("edits.json"));
    EXPECT_THAT(message, HasSubstr("stroke 0"));
    EXPECT_THAT(message, HasSubstr("center"));
  }
  EXPECT_THAT(parseError(logWithTranslateCenter("1e30")),
              HasSubstr("center: expected an integer in [-2147483648, 2147483647], got 1e+30"));
}

}  // namespace
}  // namespace tvm
