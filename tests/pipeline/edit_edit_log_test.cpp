// Edit logs written before the brush JSON was nested and the methods were renamed (version 1,
// "published") still read to the strokes they recorded; new logs are version 2 and name the
// methods by what they do.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/edit/edit_log.h"
#include "pipeline/model/error.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

// As the version 1 writer wrote it (the second stroke from before paint, locks, affinity and
// the negligible weight were logged).
constexpr const char* kVersionOneLog = R"({
  "format": "tvm-edit-log",
  "version": 1,
  "session": {
    "binding": {"weights": "published", "neighbors": 8, "softminShape": 2.0,
                "autoReach": 0.75, "autoMaximum": 32},
    "blending": "dual-quaternion",
    "affinity": {"distanceScale": 4.0, "motionScale": 0.5}
  },
  "strokes": [
    {"frame": 3,
     "operation": {"type": "translate", "center": 12, "translation": [0.1, 0.0, -0.25]},
     "brush": {"falloff": "wendland", "radius": 0.3, "anisotropy": [1, 0, 0, 0, 1, 0, 0, 0, 1],
               "strength": 0.75, "paint": [], "locked": [4, 5], "affinityAware": true,
               "negligible": 1e-06},
     "carry": {"method": "published", "neighbors": 8, "window": "linear", "halfWidth": 6.0}},
    {"frame": 0,
     "operation": {"type": "scale", "center": 2, "factor": 1.5},
     "brush": {"falloff": "gaussian", "radius": 0.5, "anisotropy": [1, 0, 0, 0, 1, 0, 0, 0, 1],
               "strength": 1.0},
     "carry": {"method": "rigid", "neighbors": 12, "window": "all", "halfWidth": 0.0}}
  ]
})";

void expectTheVersionOneStrokes(const EditLog& log) {
  EXPECT_EQ(log.settings.binding.weights, BindingWeights::LinearDistance);
  EXPECT_EQ(log.settings.blending, Blending::DualQuaternion);
  ASSERT_EQ(log.strokes.size(), 2u);
  const Stroke& a = log.strokes[0];
  EXPECT_EQ(a.frame, 3);
  EXPECT_EQ(std::get<TranslateCenter>(a.operation).center, 12);
  EXPECT_EQ(a.brush.falloff.shape, FalloffShape::Wendland);
  EXPECT_EQ(a.brush.falloff.radius, 0.3);
  EXPECT_EQ(a.brush.strength, 0.75f);
  EXPECT_EQ(a.brush.locked, (std::vector<int32_t>{4, 5}));
  EXPECT_TRUE(a.brush.affinityAware);
  EXPECT_EQ(a.carry.method, CarryMethod::ChainedKabsch);
  EXPECT_EQ(a.carry.neighbors, 8);
  EXPECT_EQ(a.carry.window.shape, WindowShape::Linear);
  EXPECT_EQ(a.carry.window.halfWidth, 6.0);
  const Stroke& b = log.strokes[1];
  EXPECT_EQ(std::get<ScaleAbout>(b.operation).factor, 1.5f);
  EXPECT_EQ(b.brush.falloff.shape, FalloffShape::Gaussian);
  EXPECT_FALSE(b.brush.affinityAware);
  EXPECT_EQ(b.brush.negligible, Brush{}.negligible);
  EXPECT_EQ(b.carry.method, CarryMethod::Rigid);
  EXPECT_EQ(b.carry.window.shape, WindowShape::All);
}

TEST(EditLog, AVersionOneLogWithPublishedNamesStillReads) {
  test::ScratchDir scratch;
  { std::ofstream(scratch / "edits.json") << kVersionOneLog; }
  expectTheVersionOneStrokes(readEditLog(scratch / "edits.json"));
}

TEST(EditLog, RewrittenItIsVersionTwoWithTheCurrentNamesAndTheSameStrokes) {
  test::ScratchDir scratch;
  const EditLog old = editLogFromJson(nlohmann::json::parse(kVersionOneLog));
  writeEditLog(scratch / "edits.json", old);
  std::ifstream in(scratch / "edits.json");
  const nlohmann::json written = nlohmann::json::parse(in);
  EXPECT_EQ(written.at("version"), 2);
  EXPECT_EQ(written.at("session").at("binding").at("weights"), "linear-distance");
  EXPECT_EQ(written.at("strokes")[0].at("carry").at("method"), "chained-kabsch");
  EXPECT_EQ(written.at("strokes")[0].at("carry").at("window").at("shape"), "linear");
  EXPECT_EQ(written.at("strokes")[0].at("brush").at("falloff").at("shape"), "wendland");
  expectTheVersionOneStrokes(readEditLog(scratch / "edits.json"));
}

TEST(EditLog, AnUnknownVersionOrMethodIsNamed) {
  nlohmann::json log = nlohmann::json::parse(kVersionOneLog);
  log["version"] = 3;
  try {
    editLogFromJson(log);
    FAIL() << "version 3 was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unsupported edit log version 3 (expected 1 or 2)"));
  }
  log["version"] = 1;
  log["strokes"][1]["carry"]["method"] = "sideways";
  try {
    editLogFromJson(log);
    FAIL() << "an unknown carry method was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("stroke 1: carry.method: expected one of chained-kabsch or "
                                    "rigid, got \"sideways\""));
  }
}

}  // namespace
}  // namespace tvm
