#include "support/edit_replay.h"

#include <memory>

#include "pipeline/edit/edit_document.h"
#include "pipeline/model/error.h"
#include "support/tiny_sequence.h"

namespace tvm::fuzz {

void replayOnTinySequence(const EditLog& log) {
  std::unique_ptr<EditSession> session;
  try {
    session = std::make_unique<EditSession>(tinySequence(), log.settings);
  } catch (const Error&) {
    return;  // settings the session refuses
  }
  EditDocument document(std::move(session));
  for (const Stroke& stroke : log.strokes) {
    try {  // the workstation's drag: preview, then commit
      if (document.beginDrag(stroke)) document.commitDrag();
    } catch (const Error&) {
      document.cancelDrag();
    }
    try {
      document.commit(stroke);
    } catch (const Error&) {
    }
  }
  while (document.canUndo())
    document.undo();
  while (document.canRedo())
    document.redo();
}

}  // namespace tvm::fuzz
