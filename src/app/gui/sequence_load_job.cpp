#include "app/gui/sequence_load_job.h"

#include <QFile>
#include <QMetaObject>
#include <cmath>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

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

SequenceLoadJob::SequenceLoadJob(QObject* parent) : QObject(parent) {}

SequenceLoadJob::~SequenceLoadJob() {
  cancel();
  join();
}

bool SequenceLoadJob::canLoad() {
  return TVM_HAVE_SEQUENCE_LOADER != 0;
}

void SequenceLoadJob::cancel() {
  if (cancelFlag_) cancelFlag_->store(true);
  running_ = false;
  ++generation_;  // whatever the cancelled worker still posts is ignored
}

void SequenceLoadJob::join() {
  if (worker_.joinable()) worker_.join();
}

void SequenceLoadJob::start(const QString& folder) {
  cancel();
  join();
  const unsigned generation = ++generation_;
  auto flag = std::make_shared<std::atomic<bool>>(false);
  cancelFlag_ = flag;
  running_ = true;
  const std::filesystem::path path = QFile::encodeName(folder).toStdString();

  worker_ = std::thread([this, generation, flag, path, folder] {
    // Posts `work` to the GUI thread, where it runs only if this load is still the current
    // one (a later start() or cancel() bumps the generation).
    auto post = [this, generation](auto work) {
      QMetaObject::invokeMethod(
          this,
          [this, generation, work] {
            if (generation == generation_) work();
          },
          Qt::QueuedConnection);
    };
    double lastFraction = -1.0;
    std::string lastStage;
    const Progress progress = [&](double fraction, std::string_view stage) {
      if (flag->load()) return false;
      // Per-frame callbacks would flood the event queue on long sequences; 1 % steps do.
      if (std::abs(fraction - lastFraction) >= 0.01 || stage != lastStage) {
        lastFraction = fraction;
        lastStage = stage;
        const QString text = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
        post([this, fraction, text] { emit this->progress(fraction, text); });
      }
      return true;
    };
    try {
      std::vector<std::string> warnings;
      auto sequence = std::make_shared<const Sequence>(load(path, progress, &warnings));
      QStringList warningList;
      for (const std::string& warning : warnings)
        warningList << QString::fromStdString(warning);
      post([this, sequence, folder, warningList] {
        running_ = false;
        emit loaded(sequence, folder, warningList);
      });
    } catch (const Cancelled&) {
      // The user moved on; nothing to report.
    } catch (const std::exception& error) {
      const QString message = QString::fromUtf8(error.what());
      post([this, folder, message] {
        running_ = false;
        emit failed(folder, message);
      });
    }
  });
}

}  // namespace tvm
