#pragma once
// Making an edit document after a load, on a worker: the session copies the sequence, the
// trajectory affinity (whose mean center spacing sets the default brush radius) visits
// every frame, and the viewer gets its own copy to update in place. Then whether every
// frame's surface binding may be built ahead in the background, within a memory budget.
#include <filesystem>
#include <memory>

#include "pipeline/edit/edit_document.h"

namespace tvm {

struct PreparedDocument {
  std::unique_ptr<EditDocument> document;
  std::unique_ptr<EditSession> session;  // new surface settings: swapped into a document
  std::shared_ptr<Sequence> shown;
  double spacing = 0;  // mean center spacing (the default brush radius is 3 of them)
};

// Reports progress; throws Error when the sequence cannot be edited.
void prepareDocument(PreparedDocument& out, const Sequence& sequence,
                     const SessionSettings& settings, const std::filesystem::path& folder,
                     const Progress& progress);

// A quarter of the machine's memory: the default budget for binding ahead.
size_t defaultBindAheadBudget();
// Whether binding every frame of `session` would hold at most `budget` bytes.
bool bindsAheadWithin(const EditSession& session, size_t budget);

}  // namespace tvm
