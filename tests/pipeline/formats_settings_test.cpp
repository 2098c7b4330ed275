#include "pipeline/formats/settings_xml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "formats_test_helpers.h"
#include "support/test_paths.h"

namespace tvm {
namespace {

using ::testing::HasSubstr;

TEST(FormatsSettings, RoundTrip) {
  test::ScratchDir dir;
  writeSettingsXml(dir / "settings.xml", 23.976);
  const SequenceSettings s = readSettingsXml(dir / "settings.xml");
  EXPECT_EQ(s.fps, 23.976);
  EXPECT_TRUE(s.warning.empty()) << s.warning;
}

TEST(FormatsSettings, FindsTheFirstFpsElementAnywhere) {
  test::ScratchDir dir;
  test::writeText(dir / "a.xml",
                  "<editor><view><frameRate> 12.5 </frameRate></view><fps>99</fps></editor>");
  EXPECT_EQ(readSettingsXml(dir / "a.xml").fps, 12.5);
  test::writeText(dir / "b.xml", "<settings><playback><FPS value=\"24\"/></playback></settings>");
  EXPECT_EQ(readSettingsXml(dir / "b.xml").fps, 24.0);
  test::writeText(dir / "c.xml", "<settings><framerate>60</framerate></settings>");
  EXPECT_EQ(readSettingsXml(dir / "c.xml").fps, 60.0);
}

TEST(FormatsSettings, MissingFileGivesDefaultWithWarning) {
  test::ScratchDir dir;
  const SequenceSettings s = readSettingsXml(dir / "settings.xml");
  EXPECT_EQ(s.fps, 30.0);
  EXPECT_THAT(s.warning, HasSubstr("settings.xml"));
  EXPECT_THAT(s.warning, HasSubstr("30 fps"));
}

TEST(FormatsSettings, NoFpsElementGivesDefaultWithWarning) {
  test::ScratchDir dir;
  test::writeText(dir / "settings.xml", "<settings><sigma>0.1</sigma></settings>");
  const SequenceSettings s = readSettingsXml(dir / "settings.xml");
  EXPECT_EQ(s.fps, 30.0);
  EXPECT_THAT(s.warning, HasSubstr("no fps element"));
}

TEST(FormatsSettings, UnparsableFpsGivesDefaultWithWarning) {
  test::ScratchDir dir;
  test::writeText(dir / "settings.xml", "<settings><fps>fast</fps></settings>");
  const SequenceSettings s = readSettingsXml(dir / "settings.xml");
  EXPECT_EQ(s.fps, 30.0);
  EXPECT_THAT(s.warning, HasSubstr("'fast'"));
  EXPECT_THAT(s.warning, HasSubstr("expected a positive number"));
  test::writeText(dir / "settings.xml", "<settings><fps>-5</fps></settings>");
  EXPECT_EQ(readSettingsXml(dir / "settings.xml").fps, 30.0);
}

TEST(FormatsSettings, MalformedXmlNamesFileAndOffset) {
  test::ScratchDir dir;
  test::writeText(dir / "settings.xml", "<settings><fps>25</fps>");
  const SequenceSettings s = readSettingsXml(dir / "settings.xml");
  EXPECT_EQ(s.fps, 30.0);
  EXPECT_THAT(s.warning, HasSubstr((dir / "settings.xml").string()));
  EXPECT_THAT(s.warning, HasSubstr("malformed XML at offset"));
}

}  // namespace
}  // namespace tvm
