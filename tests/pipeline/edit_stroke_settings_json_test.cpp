// The JSON form of brush, carry and binding settings: every field reads back to the same bits,
// the names written are the enums' current ones and the old ones still read, a reader over a
// base keeps what a file leaves out, and every rejection names the key and what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "pipeline/edit/stroke_settings_json.h"
#include "pipeline/model/error.h"

namespace tvm {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

bool sameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Through text, as a file holds it.
json throughText(const json& j) {
  return json::parse(j.dump(2));
}

std::string messageOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing was rejected";
  return {};
}

SettingsReading required(std::string path = {}) {
  SettingsReading how;
  how.path = std::move(path);
  return how;
}

SettingsReading overBase() {
  SettingsReading how;
  how.keysRequired = false;
  return how;
}

TEST(EditStrokeSettingsJson, EveryBrushFieldReadsBackToTheSameBits) {
  Brush b;
  b.falloff = Falloff::wendland(0.1234567);
  b.anisotropy = elongatedAlong(Eigen::Vector3f(0.3f, 1.0f, -0.2f), 2.7f);
  b.strength = 0.7f;
  b.paint = {0.0f, 0.1f, 1.0f / 3.0f, 1.0f};
  b.locked = {2, 7};
  b.affinityAware = true;
  b.negligible = 3e-7f;
  const Brush back = brushFromJson(throughText(toJson(b)), Brush{}, required());
  EXPECT_EQ(back.falloff.shape, FalloffShape::Wendland);
  EXPECT_EQ(back.falloff.radius, b.falloff.radius);
  for (int i = 0; i < 9; ++i)
    EXPECT_TRUE(sameBits(back.anisotropy(i / 3, i % 3), b.anisotropy(i / 3, i % 3))) << i;
  EXPECT_TRUE(sameBits(back.strength, b.strength));
  ASSERT_EQ(back.paint.size(), b.paint.size());
  for (size_t i = 0; i < b.paint.size(); ++i)
    EXPECT_TRUE(sameBits(back.paint[i], b.paint[i])) << i;
  EXPECT_EQ(back.locked, b.locked);
  EXPECT_TRUE(back.affinityAware);
  EXPECT_TRUE(sameBits(back.negligible, b.negligible));
  // Nested as the structs are.
  EXPECT_EQ(toJson(b).at("falloff"), json({{"shape", "wendland"}, {"radius", b.falloff.radius}}));
}

TEST(EditStrokeSettingsJson, CarryAndBindingReadBackAndWriteTheCurrentNames) {
  CarrySettings c;
  c.method = CarryMethod::Rigid;
  c.neighbors = 12;
  c.window = {WindowShape::SmoothBump, 7.5};
  const CarrySettings carry = carryFromJson(throughText(toJson(c)), CarrySettings{}, required());
  EXPECT_EQ(carry.method, CarryMethod::Rigid);
  EXPECT_EQ(carry.neighbors, 12);
  EXPECT_EQ(carry.window.shape, WindowShape::SmoothBump);
  EXPECT_EQ(carry.window.halfWidth, 7.5);
  EXPECT_EQ(toJson(CarrySettings{}).at("method"), "chained-kabsch");

  BindingSettings b;
  b.weights = BindingWeights::Softmin;
  b.neighbors = 0;
  b.softminShape = 1.0f / 7.0f;
  b.autoReach = 0.6f;
  b.autoMaximum = 20;
  const BindingSettings binding =
      bindingFromJson(throughText(toJson(b)), BindingSettings{}, required());
  EXPECT_EQ(binding.weights, BindingWeights::Softmin);
  EXPECT_EQ(binding.neighbors, 0);
  EXPECT_TRUE(sameBits(binding.softminShape, b.softminShape));
  EXPECT_TRUE(sameBits(binding.autoReach, b.autoReach));
  EXPECT_EQ(binding.autoMaximum, 20);
  EXPECT_EQ(toJson(BindingSettings{}).at("weights"), "linear-distance");
}

// Files written before the methods were named by what they do.
TEST(EditStrokeSettingsJson, PublishedStillReadsAsTheMethodItNamed) {
  const json carry = {
      {"method", "published"}, {"neighbors", 8}, {"window", {{"shape", "all"}, {"halfWidth", 0}}}};
  EXPECT_EQ(carryFromJson(carry, CarrySettings{}, required()).method, CarryMethod::ChainedKabsch);
  EXPECT_EQ(bindingFromJson({{"weights", "published"}}, BindingSettings{}, overBase()).weights,
            BindingWeights::LinearDistance);
}

// Version 1 edit logs wrote the falloff and the window flat, beside their numbers.
TEST(EditStrokeSettingsJson, TheFlatFormOfVersionOneLogsStillReads) {
  const json brush = {{"falloff", "hard"},
                      {"radius", 0.25},
                      {"anisotropy", {1, 0, 0, 0, 1, 0, 0, 0, 1}},
                      {"strength", 0.5}};
  const Brush b = brushFromJson(brush, Brush{}, required());
  EXPECT_EQ(b.falloff.shape, FalloffShape::Hard);
  EXPECT_EQ(b.falloff.radius, 0.25);
  EXPECT_EQ(b.strength, 0.5f);
  EXPECT_TRUE(b.paint.empty()) << "keys added later may be left out";
  const json carry = {
      {"method", "rigid"}, {"neighbors", 9}, {"window", "gaussian"}, {"halfWidth", 4}};
  const CarrySettings c = carryFromJson(carry, CarrySettings{}, required());
  EXPECT_EQ(c.window.shape, WindowShape::Gaussian);
  EXPECT_EQ(c.window.halfWidth, 4.0);
}

TEST(EditStrokeSettingsJson, OverABaseAKeyLeftOutKeepsItsValue) {
  Brush base;
  base.falloff.radius = 0.42;
  base.strength = 0.3f;
  const Brush b = brushFromJson({{"falloff", {{"shape", "wendland"}}}}, base, overBase());
  EXPECT_EQ(b.falloff.shape, FalloffShape::Wendland);
  EXPECT_EQ(b.falloff.radius, 0.42);
  EXPECT_EQ(b.strength, 0.3f);
  CarrySettings carryBase;
  carryBase.window = {WindowShape::Linear, 3};
  const CarrySettings c = carryFromJson({{"neighbors", 20}}, carryBase, overBase());
  EXPECT_EQ(c.neighbors, 20);
  EXPECT_EQ(c.window.shape, WindowShape::Linear);
  EXPECT_EQ(c.window.halfWidth, 3.0);
}

TEST(EditStrokeSettingsJson, RejectionsNameTheKeyAndWhatWasExpected) {
  EXPECT_EQ(messageOf([] {
              brushFromJson({{"falloff", {{"shape", "fuzzy"}}}}, Brush{}, overBase());
            }),
            "falloff.shape: expected one of gaussian, wendland, hard or constant, got \"fuzzy\"");
  EXPECT_EQ(messageOf([] {
              json brush = toJson(Brush{});
              brush["falloff"].erase("radius");
              brushFromJson(brush, Brush{}, required("stroke 2: brush"));
            }),
            "stroke 2: brush.falloff.radius: missing");
  EXPECT_EQ(messageOf([] {
              brushFromJson({{"affinityAware", 1}}, Brush{}, overBase());
            }),
            "affinityAware: expected true or false, got 1");
  EXPECT_EQ(messageOf([] {
              brushFromJson({{"anisotropy", {1, 2}}}, Brush{}, overBase());
            }),
            "anisotropy: expected 9 numbers (a 3 × 3 matrix), got an array");
  EXPECT_EQ(messageOf([] { carryFromJson(json::array(), CarrySettings{}, required("carry")); }),
            "carry: expected an object, got an array");
  SettingsReading dock = overBase();
  dock.strength = {0, 1};
  dock.carryNeighbors = {3, 256};
  dock.path = "carry";
  EXPECT_EQ(messageOf([&] {
              brushFromJson({{"strength", 3}}, Brush{}, dock);
            }),
            "carry.strength: expected a number in [0, 1], got 3");
  EXPECT_EQ(messageOf([&] {
              carryFromJson({{"neighbors", 2.5}}, CarrySettings{}, dock);
            }),
            "carry.neighbors: expected a whole number in [3, 256], got 2.5");
  EXPECT_EQ(messageOf([&] {
              carryFromJson({{"neighbors", 2}}, CarrySettings{}, dock);
            }),
            "carry.neighbors: expected a whole number in [3, 256], got 2");
  EXPECT_NO_THROW(carryFromJson({{"neighbors", 3}}, CarrySettings{}, dock));
}

}  // namespace
}  // namespace tvm
