// Brush presets: the shipped file reads without a problem; saving writes the settings a
// separate JSON parse finds in the user's file; rename and delete; built-in names are
// refused; a file that is not JSON is reported with its name, line and column and kept
// aside on the next save; a bad entry is reported by file, entry, key and expectation while
// the others load, and it survives the next save unchanged; the dock's buttons do the same.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QSpinBox>
#include <QToolButton>
#include <fstream>

#include "pipeline/model/error.h"
#include "support/test_paths.h"
#include "widgets/brush_panel.h"
#include "widgets/brush_preset_store.h"

namespace tvm {
namespace {

QString qpath(const std::filesystem::path& path) {
  return QString::fromStdString(path.string());
}

QByteArray readBytes(const std::filesystem::path& file) {
  QFile in(qpath(file));
  EXPECT_TRUE(in.open(QIODevice::ReadOnly)) << file;
  return in.readAll();
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

BrushSettings someSettings() {
  BrushSettings s;
  s.brush.falloff = Falloff::wendland(0.3);
  s.brush.strength = 0.7f;
  s.brush.affinityAware = true;
  s.carry.method = CarryMethod::Rigid;
  s.carry.neighbors = 12;
  s.carry.window = {WindowShape::Linear, 6.0};
  return s;
}

class BrushPresetsTest : public ::testing::Test {
 protected:
  std::filesystem::path userFile() const { return scratch_ / "config" / "brush_presets.json"; }
  BrushPresetStore store() const {
    return BrushPresetStore(BrushPresetStore::builtInPath(), qpath(userFile()));
  }
  test::ScratchDir scratch_;
};

TEST_F(BrushPresetsTest, ShippedPresetsReadWithoutProblems) {
  BrushPresetStore presets = store();
  presets.load();
  EXPECT_TRUE(presets.problems().isEmpty()) << presets.problems().join("\n").toStdString();
  const auto all = presets.presets();
  ASSERT_GE(all.size(), 4u);
  for (const BrushPreset& preset : all)
    EXPECT_TRUE(preset.builtIn) << preset.name.toStdString();
  // A shipped preset leaves the radius (scene units) as it is and sets the rest.
  const BrushPreset* wendland = presets.find(QStringLiteral("Compact (Wendland)"));
  ASSERT_NE(wendland, nullptr);
  BrushSettings base;
  base.brush.falloff.radius = 0.42;
  const BrushSettings applied = presets.apply(*wendland, base);
  EXPECT_EQ(applied.brush.falloff.shape, FalloffShape::Wendland);
  EXPECT_DOUBLE_EQ(applied.brush.falloff.radius, 0.42);
}

// Presets carry the surface weighting and neighbours (0: automatic, the default): the
// shipped limb preset asks for softmin weights with automatic neighbours, a preset without
// them keeps the current ones, and a bad count is named by its key.
TEST_F(BrushPresetsTest, PresetsCarryTheSurfaceWeightingAndNeighbours) {
  EXPECT_EQ(BrushSettings{}.surface.neighbors, 0);
  EXPECT_EQ(BrushSettings{}.surface.weights, BindingWeights::LinearDistance);
  BrushPresetStore presets = store();
  presets.load();
  BrushSettings base;
  base.surface.neighbors = 5;
  const BrushPreset* limb = presets.find(QStringLiteral("Limb (affinity-aware, rigid carry)"));
  ASSERT_NE(limb, nullptr);
  const BrushSettings applied = presets.apply(*limb, base);
  EXPECT_EQ(applied.surface.weights, BindingWeights::Softmin);
  EXPECT_EQ(applied.surface.neighbors, 0);
  const BrushPreset* gentle = presets.find(QStringLiteral("Gentle (half strength)"));
  ASSERT_NE(gentle, nullptr);
  EXPECT_EQ(presets.apply(*gentle, base).surface.neighbors, 5);

  BrushSettings some = someSettings();
  some.surface = {BindingWeights::Softmin, 6};
  const BrushSettings back = presetSettings(presetJson(some), BrushSettings{});
  EXPECT_EQ(back.surface.weights, BindingWeights::Softmin);
  EXPECT_EQ(back.surface.neighbors, 6);
  const nlohmann::json bad = {{"surface", {{"neighbors", 2.5}}}};
  try {
    presetSettings(bad, BrushSettings{});
    ADD_FAILURE() << "a fractional neighbour count was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("surface.neighbors"), std::string::npos) << e.what();
  }
}

TEST_F(BrushPresetsTest, SaveWritesTheSettingsRenameAndDeleteEditTheFile) {
  BrushPresetStore presets = store();
  presets.load();
  QString error;
  ASSERT_TRUE(presets.save(QStringLiteral("Mine"), someSettings(), &error)) << error.toStdString();

  // The file as an independent reader sees it.
  const QJsonDocument document = QJsonDocument::fromJson(readBytes(userFile()));
  const QJsonArray entries = document.object().value("presets").toArray();
  ASSERT_EQ(entries.size(), 1);
  const QJsonObject mine = entries[0].toObject();
  EXPECT_EQ(mine.value("name").toString(), QStringLiteral("Mine"));
  EXPECT_EQ(mine.value("falloff").toObject().value("shape").toString(), QStringLiteral("wendland"));
  EXPECT_DOUBLE_EQ(mine.value("falloff").toObject().value("radius").toDouble(), 0.3);
  EXPECT_NEAR(mine.value("strength").toDouble(), 0.7, 1e-6);
  EXPECT_TRUE(mine.value("affinityAware").toBool());
  const QJsonObject carry = mine.value("carry").toObject();
  EXPECT_EQ(carry.value("method").toString(), QStringLiteral("rigid"));
  EXPECT_EQ(carry.value("neighbors").toInt(), 12);
  EXPECT_EQ(carry.value("window").toObject().value("shape").toString(), QStringLiteral("linear"));
  EXPECT_DOUBLE_EQ(carry.value("window").toObject().value("halfWidth").toDouble(), 6.0);

  // A new store reads it back over any base.
  BrushPresetStore again = store();
  again.load();
  ASSERT_NE(again.find(QStringLiteral("Mine")), nullptr);
  EXPECT_TRUE(samePresetSettings(again.apply(*again.find(QStringLiteral("Mine")), BrushSettings{}),
                                 someSettings()));

  EXPECT_FALSE(presets.save(QStringLiteral("Hard edge"), someSettings(), &error));
  EXPECT_TRUE(error.contains(QStringLiteral("built-in"))) << error.toStdString();
  EXPECT_FALSE(presets.rename(QStringLiteral("Hard edge"), QStringLiteral("X"), &error));
  EXPECT_FALSE(presets.remove(QStringLiteral("Hard edge"), &error));
  ASSERT_TRUE(presets.save(QStringLiteral("Other"), BrushSettings{}, &error));
  EXPECT_FALSE(presets.rename(QStringLiteral("Mine"), QStringLiteral("Other"), &error));
  EXPECT_TRUE(error.contains(QStringLiteral("exists"))) << error.toStdString();

  ASSERT_TRUE(presets.rename(QStringLiteral("Mine"), QStringLiteral("Renamed"), &error));
  ASSERT_TRUE(presets.remove(QStringLiteral("Other"), &error));
  const QJsonArray after =
      QJsonDocument::fromJson(readBytes(userFile())).object().value("presets").toArray();
  ASSERT_EQ(after.size(), 1);
  EXPECT_EQ(after[0].toObject().value("name").toString(), QStringLiteral("Renamed"));
  EXPECT_EQ(after[0].toObject().value("carry").toObject().value("neighbors").toInt(), 12);
}

TEST_F(BrushPresetsTest, AFileThatIsNotJsonIsNamedAndKeptAside) {
  const std::string broken =
      "{\n  \"format\": \"tvm-brush-presets\",\n  \"presets\": [ {\"name\": \"A\",, } ]\n}\n";
  writeText(userFile(), broken);
  BrushPresetStore presets = store();
  presets.load();
  ASSERT_EQ(presets.problems().size(), 1);
  const QString problem = presets.problems().front();
  EXPECT_TRUE(problem.contains(QStringLiteral("brush_presets.json"))) << problem.toStdString();
  EXPECT_TRUE(problem.contains(QStringLiteral("not valid JSON at line 3")))
      << problem.toStdString();
  EXPECT_FALSE(presets.presets().empty());  // the built-in ones are still there

  QString error;
  ASSERT_TRUE(presets.save(QStringLiteral("New"), BrushSettings{}, &error)) << error.toStdString();
  std::filesystem::path aside = userFile();
  aside += ".unreadable";
  EXPECT_EQ(readBytes(aside).toStdString(), broken) << "the unreadable file is kept as it was";
  BrushPresetStore again = store();
  again.load();
  EXPECT_TRUE(again.problems().isEmpty());
  EXPECT_NE(again.find(QStringLiteral("New")), nullptr);
}

TEST_F(BrushPresetsTest, ABadEntryIsReportedTheOthersLoadAndItSurvivesTheNextSave) {
  writeText(userFile(), R"({"format": "tvm-brush-presets", "version": 1, "presets": [
    {"name": "Good", "strength": 0.25},
    {"name": "Bad", "falloff": {"shape": "fuzzy"}},
    {"name": "Also good", "carry": {"neighbors": 20}},
    {"name": "Too strong", "strength": 3}
  ]})");
  BrushPresetStore presets = store();
  presets.load();
  ASSERT_EQ(presets.problems().size(), 2) << presets.problems().join("\n").toStdString();
  const QString bad = presets.problems()[0];
  EXPECT_TRUE(bad.contains(QStringLiteral("brush_presets.json"))) << bad.toStdString();
  EXPECT_TRUE(bad.contains(QStringLiteral("preset 2 (\"Bad\")"))) << bad.toStdString();
  EXPECT_TRUE(bad.contains(QStringLiteral("falloff.shape: expected one of gaussian, wendland")))
      << bad.toStdString();
  EXPECT_TRUE(bad.contains(QStringLiteral("\"fuzzy\""))) << bad.toStdString();
  EXPECT_TRUE(presets.problems()[1].contains(
      QStringLiteral("strength: expected a number in [0, 1], got 3")))
      << presets.problems()[1].toStdString();
  ASSERT_NE(presets.find(QStringLiteral("Good")), nullptr);
  ASSERT_NE(presets.find(QStringLiteral("Also good")), nullptr);
  EXPECT_EQ(presets.find(QStringLiteral("Bad")), nullptr);
  EXPECT_FLOAT_EQ(
      presets.apply(*presets.find(QStringLiteral("Good")), BrushSettings{}).brush.strength, 0.25f);

  QString error;
  ASSERT_TRUE(presets.save(QStringLiteral("Third"), BrushSettings{}, &error));
  const QJsonArray entries =
      QJsonDocument::fromJson(readBytes(userFile())).object().value("presets").toArray();
  QStringList names;
  for (const QJsonValue& entry : entries)
    names << entry.toObject().value("name").toString();
  EXPECT_EQ(names.size(), 5) << names.join(", ").toStdString();
  for (const char* name : {"Good", "Bad", "Also good", "Too strong", "Third"})
    EXPECT_TRUE(names.contains(QString::fromUtf8(name))) << name;
  for (const QJsonValue& entry : entries) {
    if (entry.toObject().value("name").toString() == QStringLiteral("Bad")) {
      EXPECT_EQ(entry.toObject().value("falloff").toObject().value("shape").toString(),
                QStringLiteral("fuzzy"));
    }
  }
}

// A user's file from before the methods were named by what they do still loads; saving
// writes the current names. A key a preset does not hold (a sequence's paint) is not applied.
TEST_F(BrushPresetsTest, AnOldFileWithPublishedNamesLoadsAndIsRewrittenWithTheNewOnes) {
  writeText(userFile(), R"({"format": "tvm-brush-presets", "version": 1, "presets": [
    {"name": "Old", "falloff": {"shape": "wendland", "radius": 0.2}, "strength": 0.5,
     "carry": {"method": "published", "neighbors": 9, "window": {"shape": "all"}},
     "surface": {"weights": "published", "neighbors": 8}, "paint": [0.5]}
  ]})");
  BrushPresetStore presets = store();
  presets.load();
  EXPECT_TRUE(presets.problems().isEmpty()) << presets.problems().join("\n").toStdString();
  const BrushPreset* old = presets.find(QStringLiteral("Old"));
  ASSERT_NE(old, nullptr);
  BrushSettings base;
  base.carry.method = CarryMethod::Rigid;
  base.surface.weights = BindingWeights::Softmin;
  const BrushSettings applied = presets.apply(*old, base);
  EXPECT_EQ(applied.carry.method, CarryMethod::ChainedKabsch);
  EXPECT_EQ(applied.carry.neighbors, 9);
  EXPECT_EQ(applied.surface.weights, BindingWeights::LinearDistance);
  EXPECT_EQ(applied.surface.neighbors, 8);
  EXPECT_TRUE(applied.brush.paint.empty()) << "paint belongs to a sequence, not a preset";

  QString error;
  ASSERT_TRUE(presets.save(QStringLiteral("Old"), applied, &error)) << error.toStdString();
  const QJsonObject saved = QJsonDocument::fromJson(readBytes(userFile()))
                                .object()
                                .value("presets")
                                .toArray()[0]
                                .toObject();
  EXPECT_EQ(saved.value("carry").toObject().value("method").toString(),
            QStringLiteral("chained-kabsch"));
  EXPECT_EQ(saved.value("surface").toObject().value("weights").toString(),
            QStringLiteral("linear-distance"));
  EXPECT_FALSE(saved.contains("paint"));
}

TEST_F(BrushPresetsTest, TheDockSavesChoosesRenamesAndDeletesPresets) {
  BrushPanel panel;
  panel.loadPresets(
      std::make_unique<BrushPresetStore>(BrushPresetStore::builtInPath(), qpath(userFile())));
  EXPECT_FALSE(panel.findChild<QLabel*>("presetMessage")->isVisibleTo(&panel));
  QString answer = QStringLiteral("Wide rigid");
  panel.setNameAsker([&answer](const QString&, const QString&) { return answer; });
  panel.setConfirmer([](const QString&) { return true; });

  panel.setSettings(someSettings());
  panel.findChild<QToolButton*>("savePreset")->click();
  EXPECT_EQ(panel.findChild<QComboBox*>("preset")->currentText(), QStringLiteral("Wide rigid"));
  EXPECT_TRUE(panel.findChild<QToolButton*>("renamePreset")->isEnabled());
  EXPECT_TRUE(QFile::exists(qpath(userFile())));

  // Editing a value leaves the preset ("Custom"); choosing it again brings its values back.
  std::vector<BrushSettings> edited;
  QObject::connect(&panel, &BrushPanel::settingsEdited, &panel,
                   [&edited](const BrushSettings& settings) { edited.push_back(settings); });
  panel.findChild<QSpinBox*>("carryNeighbors")->setValue(30);
  EXPECT_EQ(panel.findChild<QComboBox*>("preset")->currentIndex(), -1);
  const int index = panel.findChild<QComboBox*>("preset")->findText(QStringLiteral("Wide rigid"));
  ASSERT_GE(index, 0);
  emit panel.findChild<QComboBox*>("preset")->activated(index);  // as a user's choice in the list
  EXPECT_EQ(panel.findChild<QSpinBox*>("carryNeighbors")->value(), 12);
  ASSERT_FALSE(edited.empty());
  EXPECT_EQ(edited.back().carry.neighbors, 12);

  // A built-in preset cannot be renamed or deleted; the buttons say so by being off.
  ASSERT_TRUE(panel.choosePreset(QStringLiteral("Hard edge")));
  EXPECT_EQ(panel.findChild<QComboBox*>("falloff")->currentText(), QStringLiteral("hard"));
  EXPECT_FALSE(panel.findChild<QToolButton*>("renamePreset")->isEnabled());
  EXPECT_FALSE(panel.findChild<QToolButton*>("deletePreset")->isEnabled());
  // Saving under a built-in name is refused with the reason shown.
  answer = QStringLiteral("Hard edge");
  EXPECT_FALSE(panel.savePresetAs());
  EXPECT_TRUE(
      panel.findChild<QLabel*>("presetMessage")->text().contains(QStringLiteral("built-in")));

  ASSERT_TRUE(panel.choosePreset(QStringLiteral("Wide rigid")));
  answer = QStringLiteral("Narrow rigid");
  ASSERT_TRUE(panel.renamePreset());
  EXPECT_NE(panel.findChild<QComboBox*>("preset")->findText(QStringLiteral("Narrow rigid")), -1);
  EXPECT_EQ(panel.findChild<QComboBox*>("preset")->findText(QStringLiteral("Wide rigid")), -1);
  ASSERT_TRUE(panel.deletePreset());
  EXPECT_EQ(panel.findChild<QComboBox*>("preset")->findText(QStringLiteral("Narrow rigid")), -1);
  const QJsonArray entries =
      QJsonDocument::fromJson(readBytes(userFile())).object().value("presets").toArray();
  EXPECT_TRUE(entries.isEmpty());

  // A broken user file shows in the dock, naming it.
  writeText(userFile(), "not json");
  panel.loadPresets(
      std::make_unique<BrushPresetStore>(BrushPresetStore::builtInPath(), qpath(userFile())));
  EXPECT_TRUE(panel.findChild<QLabel*>("presetMessage")->isVisibleTo(&panel));
  EXPECT_TRUE(panel.findChild<QLabel*>("presetMessage")
                  ->text()
                  .contains(QStringLiteral("brush_presets.json")));
  EXPECT_TRUE(panel.findChild<QLabel*>("presetMessage")
                  ->text()
                  .contains(QStringLiteral("not valid JSON at line 1")))
      << panel.findChild<QLabel*>("presetMessage")->text().toStdString();
}

}  // namespace
}  // namespace tvm
