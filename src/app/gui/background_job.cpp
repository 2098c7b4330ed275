#include "app/gui/background_job.h"

#include <QCoreApplication>
#include <QEvent>
#include <QMetaObject>
#include <cmath>
#include <exception>
#include <mutex>
#include <string>

namespace tvm {

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

bool BackgroundJob::start(Work work) {
  if (running_) return false;
  if (worker_.joinable()) worker_.join();
  auto flag = std::make_shared<std::atomic<bool>>(false);
  cancelFlag_ = flag;
  running_ = true;
  const unsigned generation = generation_;
  worker_ = std::thread([this, flag, generation, work = std::move(work)] {
    double lastFraction = -1.0;
    std::string lastStage;
    std::mutex reporting;  // work may report from several of its threads at once
    const Progress progress = [&](double fraction, std::string_view stage) {
      if (flag->load()) return false;
      const std::lock_guard lock(reporting);
      // 1 % steps: per-frame reports would flood the GUI's event queue.
      if (std::abs(fraction - lastFraction) >= 0.01 || stage != lastStage) {
        lastFraction = fraction;
        lastStage = stage;
        const QString text = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
        QMetaObject::invokeMethod(
            this,
            [this, generation, fraction, text] {
              if (generation == generation_ && running_) emit this->progress(fraction, text);
            },
            Qt::QueuedConnection);
      }
      return true;
    };
    bool cancelled = false;
    QString error;
    try {
      work(progress);
    } catch (const Cancelled&) {
      cancelled = true;
    } catch (const std::exception& e) {
      error = QString::fromUtf8(e.what());
      if (error.isEmpty()) error = QStringLiteral("unknown error");
    }
    QMetaObject::invokeMethod(
        this, [this, generation, cancelled, error] { deliver(generation, cancelled, error); },
        Qt::QueuedConnection);
  });
  return true;
}

void BackgroundJob::deliver(unsigned generation, bool cancelled, const QString& error) {
  // Already delivered by wait(), or abandoned.
  if (!running_ || generation != generation_) return;
  if (worker_.joinable()) worker_.join();
  running_ = false;
  emit finished(cancelled, error);
}

void BackgroundJob::cancel() {
  if (cancelFlag_) cancelFlag_->store(true);
}

void BackgroundJob::abandon() {
  cancel();
  if (worker_.joinable()) worker_.join();
  ++generation_;
  running_ = false;
}

void BackgroundJob::wait() {
  if (!running_) return;
  if (worker_.joinable()) worker_.join();
  // The worker's last act was posting its outcome: run it (and any progress) now.
  QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
}

}  // namespace tvm
