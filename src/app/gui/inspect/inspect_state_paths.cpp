#include "app/gui/inspect/inspect_state_paths.h"

#include <QFile>

#include "app/gui/edit_autosave.h"

namespace tvm {

namespace {

// autosavePath's name with `suffix` for its ".json".
std::filesystem::path besideAutosave(const QString& folder, const QString& suffix) {
  QString path = autosavePath(folder);
  path.chop(5);
  return QFile::encodeName(path + suffix).toStdString();
}

}  // namespace

std::filesystem::path metricsCachePath(const QString& folder) {
  return besideAutosave(folder, QStringLiteral(".metrics.bin"));
}

std::filesystem::path voxelCachePath(const QString& folder) {
  return besideAutosave(folder, QStringLiteral(".voxels.bin"));
}

std::filesystem::path reviewStatePath(const QString& folder) {
  return besideAutosave(folder, QStringLiteral(".review.json"));
}

}  // namespace tvm
