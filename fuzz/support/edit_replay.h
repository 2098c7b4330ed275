#pragma once
// What the workstation and `tvm edit` do with an edit log read from a file, on the tiny
// sequence: a session with the log's settings, every stroke previewed in its frame and
// committed (one at a time, so a rejected stroke does not hide the ones after it), then
// everything undone and redone. Only tvm::Error may come out of any of it.
#include "pipeline/edit/edit_log.h"

namespace tvm::fuzz {

void replayOnTinySequence(const EditLog& log);

}  // namespace tvm::fuzz
