#pragma once
// Loads a sequence folder on a worker thread so the window stays responsive. Results and
// progress come back as signals emitted on the thread that owns the job (the GUI thread):
// the worker posts functors to it with a queued invokeMethod, so no metatype registration
// is needed and nothing touches Qt widgets off the GUI thread.
//
// One load at a time: start() cancels the running one (through the Progress callback) and
// its late result is dropped. The destructor cancels and joins.
#include <QObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <memory>
#include <thread>

#include "pipeline/model/sequence.h"

namespace tvm {

class SequenceLoadJob : public QObject {
  Q_OBJECT

 public:
  explicit SequenceLoadJob(QObject* parent = nullptr);
  ~SequenceLoadJob() override;

  void start(const QString& folder);
  void cancel();
  bool isRunning() const { return running_; }

  // False when this build has no sequence reader (the formats layer is not linked in).
  static bool canLoad();

 signals:
  void progress(double fraction, const QString& stage);
  void loaded(std::shared_ptr<const tvm::Sequence> sequence, const QString& folder,
              const QStringList& warnings);
  void failed(const QString& folder, const QString& message);

 private:
  void join();

  std::thread worker_;
  // Shared with the worker so a cancelled load can still read its flag after start() moved
  // on to the next one.
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  unsigned generation_ = 0;
  bool running_ = false;
};

}  // namespace tvm
