#pragma once
// Named brush presets: the built-in ones shipped with the program (a JSON file compiled into
// it as a Qt resource, resources/brush_presets.json) and the user's own in their config
// folder (QStandardPaths::AppConfigLocation/brush_presets.json), which save, rename and
// delete edit. Built-in names cannot be taken, changed or deleted.
//
// File format: {"format": "tvm-brush-presets", "version": 1,
//               "presets": [{"name": "Soft", <brush_settings_json.h keys>}, …]}
//
// A bad file never costs the user presets: each entry that does not read is reported (file,
// entry, key, what was expected) and written back unchanged on the next save; a user file
// that is not JSON at all is reported with its line and column and copied aside
// (`<file>.unreadable`) before the first save replaces it. Writes are atomic (QSaveFile).
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <vector>

#include "widgets/brush_panel.h"

namespace tvm {

struct BrushPreset {
  QString name;
  QJsonObject json;  // the preset's keys, applied over the current settings
  bool builtIn = false;
};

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
  void read(const QString& file, bool builtIn, std::vector<BrushPreset>& out, QJsonArray* kept);
  bool checkName(const QString& name, const QString& except, QString* error) const;
  bool write(const std::vector<BrushPreset>& user, QString* error);

  QString builtInFile_, userFile_;
  std::vector<BrushPreset> builtIn_, user_;
  QJsonArray unreadEntries_;  // user entries that did not read, kept for the next write
  bool userFileUnparsable_ = false;
  QStringList problems_;
};

}  // namespace tvm
