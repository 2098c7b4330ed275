#include "support/edit_replay.h"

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
  for (const Stroke& stroke : log.strokes) {
    try {
      session->preview(stroke.frame, stroke);
    } catch (const Error&) {
    }
    try {
      session->commit(stroke);
    } catch (const Error&) {
    }
  }
  while (session->canUndo())
    session->undo();
  while (session->canRedo())
    session->redo();
}

}  // namespace tvm::fuzz
