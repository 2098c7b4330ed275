#pragma once
// Named brush presets: the built-in ones shipped with the program (a JSON file compiled into
// it as a Qt resource, resources/brush_presets.json) and the user's own in their config
// folder (QStandardPaths::AppConfigLocation/brush_presets.json), which save, rename and
// delete edit. Built-in names cannot be taken, changed or deleted.
//
// File format: {"format": "tvm-brush-presets", "version": 1,
//               "presets": [{"name": "Soft", <a preset's keys>}, …]}
//
// A preset holds what the brush dock edits, in the pipeline's JSON forms
// (pipeline/edit/stroke_settings_json.h): the brush's "falloff", "strength" and
// "affinityAware", the "carry" and the "surface" binding's "weights" and "neighbors":
//
//   {"falloff": {"shape": "gaussian", "radius": 0.12}, "strength": 1, "affinityAware": false,
//    "carry": {"method": "chained-kabsch", "neighbors": 8,
//              "window": {"shape": "linear", "halfWidth": 10}},
//    "surface": {"weights": "linear-distance", "neighbors": 0}}
//
// Painted weights and locks belong to a sequence and are not part of a preset. A preset is
// applied over the current settings: a key left out keeps its value, so a shipped preset can
// leave the radius (in scene units, which depend on the sequence) alone.
//
// A bad file never costs the user presets: each entry that does not read is reported (file,
// entry, key, what was expected) and written back unchanged on the next save; a user file
// that is not JSON at all is reported with its line and column and copied aside
// (`<file>.unreadable`) before the first save replaces it. Writes are atomic (QSaveFile).
#include <QString>
#include <QStringList>
#include <nlohmann/json.hpp>
#include <vector>

#include "pipeline/edit/brush_settings.h"

namespace tvm {

struct BrushPreset {
  QString name;
  nlohmann::json json;  // the preset's keys, applied over the current settings
  bool builtIn = false;
};

nlohmann::json presetJson(const BrushSettings& settings);
// `base` with the preset's keys applied. Throws Error naming the key and what was expected
// ("falloff.shape: expected one of …"); numbers must be in the dock's ranges.
BrushSettings presetSettings(const nlohmann::json& preset, const BrushSettings& base);
// Equal as far as a preset can tell (its keys).
bool samePresetSettings(const BrushSettings& a, const BrushSettings& b);

class BrushPresetStore {
 public:
  BrushPresetStore(QString builtInFile, QString userFile);
  // The resource path of the shipped presets and the user's file.
  static QString builtInPath();
  static QString defaultUserPath();

  // (Re)reads both files; problems() says what could not be read.
  void load();
  const QStringList& problems() const { return problems_; }

  // Built-in presets first, then the user's, each in file order.
  std::vector<BrushPreset> presets() const;
  const BrushPreset* find(const QString& name) const;
  // `settings` with the preset applied (keys it leaves out keep their value).
  BrushSettings apply(const BrushPreset& preset, const BrushSettings& settings) const;

  // Each returns false with a message in `error` (and changes nothing) when refused or
  // when the file cannot be written.
  bool save(const QString& name, const BrushSettings& settings, QString* error);
  bool rename(const QString& from, const QString& to, QString* error);
  bool remove(const QString& name, QString* error);

  const QString& userFile() const { return userFile_; }

 private:
  // Reads `file`'s presets into `out`; entries that fail go to `kept` when given.
  void read(const QString& file, bool builtIn, std::vector<BrushPreset>& out, nlohmann::json* kept);
  bool checkName(const QString& name, const QString& except, QString* error) const;
  bool write(const std::vector<BrushPreset>& user, QString* error);

  QString builtInFile_, userFile_;
  std::vector<BrushPreset> builtIn_, user_;
  nlohmann::json unreadEntries_ = nlohmann::json::array();  // kept for the next write
  bool userFileUnparsable_ = false;
  QStringList problems_;
};

}  // namespace tvm
