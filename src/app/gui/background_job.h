#pragma once
// One piece of long work (a load, a commit, a save, tracking) on a worker thread,
// cancellable through its Progress callback. Progress and the outcome come back as signals
// on the thread that owns the job (the GUI thread), posted with a queued invokeMethod, so no
// metatype registration is needed and nothing touches widgets off the GUI thread.
//
// One job at a time: start() refuses while one runs; abandon() cancels the running one and
// drops whatever it still posts (a new load replacing an old one). The destructor cancels
// and joins.
#include <QObject>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <thread>

#include "pipeline/model/progress.h"

namespace tvm {

class BackgroundJob : public QObject {
  Q_OBJECT

 public:
  using Work = std::function<void(const Progress& progress)>;

  explicit BackgroundJob(QObject* parent = nullptr);
  ~BackgroundJob() override;

  // Runs `work` on a new thread; false when a job is still running. Work throws Cancelled
  // when its progress callback returned false, Error (or any exception) when it failed.
  bool start(Work work);
  void cancel();
  // Cancels the running job, waits for its thread and forgets it: no signal of it follows.
  void abandon();
  bool isRunning() const { return running_; }
  // Blocks until the worker is done and delivers its outcome signal now (for closing the
  // window and for tests).
  void wait();

 signals:
  void progress(double fraction, const QString& stage);
  // `cancelled`: the work stopped on cancel and changed nothing; otherwise `error` is empty
  // on success.
  void finished(bool cancelled, const QString& error);

 private:
  void deliver(unsigned generation, bool cancelled, const QString& error);

  std::thread worker_;
  // Shared with the worker so an abandoned job can still read its flag.
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  unsigned generation_ = 0;  // bumped by abandon(): older posts are dropped
  bool running_ = false;
};

}  // namespace tvm
