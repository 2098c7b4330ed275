#include "app/gui/sequence_load_job.h"

#include <QFile>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "app/gui/background_job.h"
#include "pipeline/model/error.h"
#include "pipeline/model/progress.h"

#if __has_include("pipeline/formats/sequence_loader.h")
#include "pipeline/formats/sequence_loader.h"
#define TVM_HAVE_SEQUENCE_LOADER 1
#else
#define TVM_HAVE_SEQUENCE_LOADER 0
#endif

namespace tvm {

namespace {

Sequence load(const std::filesystem::path& folder, const Progress& progress,
              std::vector<std::string>* warnings) {
#if TVM_HAVE_SEQUENCE_LOADER
  return loadSequence(folder, progress, warnings);
#else
  (void)progress;
  (void)warnings;
  throw Error(folder.string() + ": this build has no sequence reader");
#endif
}

}  // namespace

SequenceLoadJob::SequenceLoadJob(QObject* parent) : QObject(parent), job_(new BackgroundJob(this)) {
  connect(job_, &BackgroundJob::progress, this, &SequenceLoadJob::progress);
  connect(job_, &BackgroundJob::finished, this, [this](bool cancelled, const QString& error) {
    const std::shared_ptr<Result> result = std::move(result_);
    if (cancelled) return;  // the user moved on; nothing to report
    if (!error.isEmpty() || !result || !result->sequence) {
      emit failed(folder_, error);
      return;
    }
    emit loaded(result->sequence, folder_, result->warnings);
  });
}

SequenceLoadJob::~SequenceLoadJob() {
  job_->abandon();
}

bool SequenceLoadJob::canLoad() {
  return TVM_HAVE_SEQUENCE_LOADER != 0;
}

bool SequenceLoadJob::isRunning() const {
  return job_->isRunning();
}

void SequenceLoadJob::cancel() {
  job_->abandon();
  result_.reset();
}

void SequenceLoadJob::start(const QString& folder) {
  cancel();
  folder_ = folder;
  auto result = std::make_shared<Result>();
  result_ = result;
  const std::filesystem::path path = QFile::encodeName(folder).toStdString();
  job_->start([result, path](const Progress& progress) {
    std::vector<std::string> warnings;
    try {
      result->sequence = std::make_shared<const Sequence>(load(path, progress, &warnings));
    } catch (const std::bad_alloc&) {
      // The readers name the file (formats/out_of_memory.h); this is the backstop for the
      // rest of the load, so the dialog still names what was being opened.
      throw Error(path.string() +
                  ": out of memory while loading the sequence (expected a "
                  "sequence this machine can hold)");
    }
    for (const std::string& warning : warnings)
      result->warnings << QString::fromStdString(warning);
  });
}

}  // namespace tvm
