#pragma once
// The edit document's two workers and which job holds it: the job worker runs one long
// document call at a time (preparing after a load, a commit, a save, a recovery) and says
// which it is, how far it got and how long it took; the binding worker builds every frame's
// surface binding in the background after a load, within a memory budget. The only owner of
// that state: the controller starts jobs here and reacts to finished().
#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <cstddef>
#include <functional>

#include "pipeline/model/progress.h"

namespace tvm {

class BackgroundJob;
class EditSession;

class EditJobs : public QObject {
  Q_OBJECT

 public:
  enum class Job { None, Prepare, Commit, Save, Recover };

  explicit EditJobs(QObject* parent = nullptr);
  ~EditJobs() override;

  Job running() const { return job_; }
  bool isBusy() const { return job_ != Job::None; }
  // The running job for the progress bar ("Editing", "Saving", …).
  QString label() const;
  // Runs `work` as `job` on the worker; false while another job runs.
  bool start(Job job, std::function<void(const Progress&)> work);
  void cancel();
  // Blocks until the running job is done and its outcome delivered.
  void wait();
  // Wall time of the last finished job, for the status bar.
  double lastSeconds() const { return lastSeconds_; }

  // Every frame's surface is bound in the background after a load, unless that would hold
  // more than `bytes` (by default a quarter of the machine's memory): a long sequence of
  // large frames is then edited without it, each commit binding what it reaches. Applies
  // from the next document on.
  void setBindAheadBudget(size_t bytes) { bindAheadBudget_ = bytes; }
  // Starts binding `session` ahead when it fits the budget (it must outlive the binding).
  void bindAhead(const EditSession& session);
  // Whether the current session's frames are bound ahead (false: they are too large).
  bool bindsAhead() const { return bindsAhead_; }
  bool isBinding() const;
  // Blocks until a Prepare job and the background binding are done.
  void waitUntilPrepared();
  // Stops both workers at once, dropping what they would still report (a new sequence, or
  // the document is going).
  void abandon();

 signals:
  void busyChanged(bool busy);
  void progress(double fraction, const QString& stage);
  // After busyChanged(false): `job` stopped on cancel (nothing changed), failed with `error`,
  // or succeeded (both empty).
  void finished(tvm::EditJobs::Job job, bool cancelled, const QString& error);
  void bindingFinished();

 private:
  void onFinished(bool cancelled, const QString& error);

  BackgroundJob* worker_;
  BackgroundJob* binder_;
  Job job_ = Job::None;
  QElapsedTimer clock_;
  double lastSeconds_ = 0;
  size_t bindAheadBudget_;
  bool bindsAhead_ = false;
};

}  // namespace tvm
