#include "app/gui/edit_jobs.h"

#include "app/gui/background_job.h"
#include "app/gui/document_preparation.h"
#include "pipeline/edit/edit_session.h"

namespace tvm {

EditJobs::EditJobs(QObject* parent)
    : QObject(parent),
      worker_(new BackgroundJob(this)),
      binder_(new BackgroundJob(this)),
      bindAheadBudget_(defaultBindAheadBudget()) {
  connect(worker_, &BackgroundJob::progress, this, &EditJobs::progress);
  connect(worker_, &BackgroundJob::finished, this, &EditJobs::onFinished);
  connect(binder_, &BackgroundJob::finished, this, [this](bool cancelled, const QString& error) {
    if (!cancelled && error.isEmpty()) emit bindingFinished();
  });
}

EditJobs::~EditJobs() {
  // The workers may be using the document: stop them before it goes, without delivering
  // their outcome (the owner may be half gone already).
  worker_->disconnect(this);
  binder_->disconnect(this);
  abandon();
}

QString EditJobs::label() const {
  switch (job_) {
    case Job::Prepare:
      return tr("Preparing");
    case Job::Commit:
      return tr("Editing");
    case Job::Save:
      return tr("Saving");
    case Job::Recover:
      return tr("Recovering");
    case Job::None:
      break;
  }
  return {};
}

bool EditJobs::start(Job job, std::function<void(const Progress&)> work) {
  if (isBusy() || job == Job::None || worker_->isRunning()) return false;
  // Busy before the worker starts: what follows busyChanged (the window disabling editing)
  // must not give a short job the time to finish before a Cancel right after the start.
  clock_.start();
  job_ = job;
  emit busyChanged(true);
  worker_->start(std::move(work));
  return true;
}

void EditJobs::onFinished(bool cancelled, const QString& error) {
  const Job job = job_;
  lastSeconds_ = clock_.nsecsElapsed() / 1e9;
  job_ = Job::None;
  emit busyChanged(false);
  emit finished(job, cancelled, error);
}

void EditJobs::cancel() {
  worker_->cancel();
}

void EditJobs::wait() {
  worker_->wait();
}

void EditJobs::bindAhead(const EditSession& session) {
  // Every frame's binding, so the first commit does not pay for it; edits go on meanwhile.
  bindsAhead_ = bindsAheadWithin(session, bindAheadBudget_);
  if (!bindsAhead_) return;
  const EditSession* bound = &session;
  binder_->start([bound](const Progress& progress) { bound->bindAll(progress); });
}

bool EditJobs::isBinding() const {
  return binder_->isRunning();
}

void EditJobs::waitUntilPrepared() {
  if (job_ == Job::Prepare) worker_->wait();
  binder_->wait();
}

void EditJobs::abandon() {
  binder_->abandon();
  worker_->abandon();
  if (job_ == Job::None) return;
  job_ = Job::None;
  emit busyChanged(false);
}

}  // namespace tvm
