#include "app/gui/inspect/review_store.h"

#include <QFile>
#include <QObject>
#include <filesystem>

#include "app/gui/inspect/inspect_state_paths.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace fs = std::filesystem;

Review loadReview(const QString& folder, QString* note) {
  const fs::path own = QFile::encodeName(folder).toStdString();
  for (const fs::path& file : {reviewStatePath(folder), own / "review.json"}) {
    std::error_code error;
    if (!fs::exists(file, error)) continue;
    try {
      Review review = readReviewFile(file);
      if (note)
        *note = QObject::tr("Review read from %1").arg(QString::fromStdString(file.string()));
      return review;
    } catch (const Error& e) {
      if (note) *note = QString::fromUtf8(e.what());
    }
  }
  return {};
}

void saveReviewState(const QString& folder, const Review& review) {
  const fs::path file = reviewStatePath(folder);
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  writeReviewFile(file, review);
}

void writeReviewIntoCopy(const QString& saved, const Review& review) {
  writeReviewFile(fs::path(QFile::encodeName(saved).toStdString()) / "review.json", review);
  saveReviewState(saved, review);
}

}  // namespace tvm
