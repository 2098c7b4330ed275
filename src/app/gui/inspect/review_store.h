#pragma once
// Where a folder's review (review_file.h) is read from and written to: the workstation's
// per-folder state (inspect_state_paths.h), written atomically after every change; on open,
// that, else the folder's own review.json (a saved copy carries one), else none. A save
// writes the review into the saved folder too, so the copy and `tvm inspect --report` on it
// have the notes and the verdict.
#include <QString>

#include "pipeline/quality/review_file.h"

namespace tvm {

// `note` (when given) says where the review came from or why it could not be read.
Review loadReview(const QString& folder, QString* note = nullptr);
// Throws Error naming the file.
void saveReviewState(const QString& folder, const Review& review);
// Writes `saved`/review.json and `saved`'s per-folder state. Throws Error naming the file.
void writeReviewIntoCopy(const QString& saved, const Review& review);

}  // namespace tvm
