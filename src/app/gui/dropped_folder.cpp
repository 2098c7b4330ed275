#include "app/gui/dropped_folder.h"

#include <QFileInfo>
#include <QMimeData>
#include <QString>
#include <QUrl>

namespace tvm {

QString droppedFolder(const QMimeData* mime) {
  if (!mime || !mime->hasUrls() || mime->urls().size() != 1) return {};
  const QUrl url = mime->urls().front();
  if (!url.isLocalFile() || !QFileInfo(url.toLocalFile()).isDir()) return {};
  return url.toLocalFile();
}

}  // namespace tvm
