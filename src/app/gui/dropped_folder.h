#pragma once
// A sequence folder dragged onto the window opens: the one local folder a drag carries.
class QMimeData;
class QString;

namespace tvm {

// Empty unless `mime` holds exactly one URL, a local folder.
QString droppedFolder(const QMimeData* mime);

}  // namespace tvm
