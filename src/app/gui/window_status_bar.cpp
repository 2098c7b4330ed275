#include "app/gui/window_status_bar.h"

#include <QDir>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

#include "app/gui/edit_controller.h"
#include "app/gui/viewer_model.h"
#include "widgets/elided_label.h"
#include "widgets/mesh_presenter.h"
#include "widgets/rate_limited_call.h"

namespace tvm {

QString commitReport(const EditController& edit) {
  const CommitTimings t = edit.session() ? edit.session()->lastCommitTimings() : CommitTimings{};
  auto ms = [](double seconds) { return QString::number(seconds * 1e3, 'f', 1); };
  return EditController::tr(
             "Edit applied in %1 s: carry %2 ms, spread %3 ms, surface %4 ms; "
             "shown in %5 ms (%6 frames updated).")
      .arg(edit.jobs().lastSeconds(), 0, 'f', 2)
      .arg(ms(t.carry), ms(t.spread), ms(t.surface), ms(edit.shown().lastShowSeconds()))
      .arg(edit.shown().lastFramesUpdated());
}

WindowStatusBar::WindowStatusBar(QStatusBar& bar, const ViewerModel& model,
                                 const MeshPresenter& mesh, EditController& edit)
    : QObject(&bar), bar_(bar), model_(model), mesh_(mesh), edit_(edit) {
  // Elided when the window is narrow, instead of cut off (elided_label.h).
  name_ = new ElidedLabel(Qt::ElideMiddle, &bar);
  frame_ = new ElidedLabel(Qt::ElideRight, &bar);
  counts_ = new ElidedLabel(Qt::ElideRight, &bar);
  progress_ = new QProgressBar(&bar);
  progress_->setObjectName(QStringLiteral("jobProgress"));
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(true);
  progress_->hide();
  cancel_ = new QToolButton(&bar);
  cancel_->setObjectName(QStringLiteral("cancelJob"));
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Stop the running edit or save; nothing changes"));
  cancel_->hide();
  commit_ = new ElidedLabel(Qt::ElideRight, &bar);
  commit_->setObjectName(QStringLiteral("commitReport"));
  bar.addPermanentWidget(commit_, 1);
  bar.addPermanentWidget(progress_);
  bar.addPermanentWidget(cancel_);
  bar.addPermanentWidget(name_);
  bar.addPermanentWidget(frame_);
  bar.addPermanentWidget(counts_);
  redraw_ = new RateLimitedCall(
      100, [this] { update(); }, this);
  connectEditing();
}

void WindowStatusBar::connectEditing() {
  EditJobs& jobs = edit_.jobs();
  connect(cancel_, &QToolButton::clicked, &jobs, &EditJobs::cancel);
  connect(&jobs, &EditJobs::busyChanged, this, [this](bool busy) {
    if (busy) showProgress(edit_.jobs().label() + QStringLiteral(" %p%"));
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
  });
  connect(&jobs, &EditJobs::progress, this, &WindowStatusBar::setProgress);
  connect(&edit_, &EditController::committed, this,
          [this] { commit_->setText(commitReport(edit_)); });
  // After an undo or redo the last commit's figures no longer describe the state.
  connect(&edit_, &EditController::historyMoved, this, [this](bool back, int applied) {
    const int rows = static_cast<int>(edit_.history().texts.size());
    commit_->setText(back ? tr("Undone: %1 of %2 steps applied.").arg(applied).arg(rows)
                          : tr("Redone: %1 of %2 steps applied.").arg(applied).arg(rows));
  });
  connect(&edit_, &EditController::commitCancelled, this,
          [this] { bar_.showMessage(tr("Edit cancelled; nothing changed."), 4000); });
  connect(&edit_, &EditController::saved, this, &WindowStatusBar::showSaved);
}

void WindowStatusBar::showSaved(const QString& folder) {
  QString message = tr("Saved to %1 in %2 s.")
                        .arg(QDir::toNativeSeparators(folder))
                        .arg(edit_.jobs().lastSeconds(), 0, 'f', 2);
  // Material files that could not be copied along (sequence_writer.h).
  QStringList warnings;
  if (const EditDocument* document = edit_.document())
    for (const std::string& warning : document->lastSaveWarnings())
      warnings << QString::fromStdString(warning);
  if (!warnings.isEmpty())
    message += QLatin1Char(' ') + tr("%n warning(s): ", "", int(warnings.size())) +
               warnings.join(QStringLiteral("; "));
  bar_.showMessage(message);
}

void WindowStatusBar::showLoaded(const QStringList& warnings, const QString& notice) {
  const Sequence* loaded = model_.sequence().get();
  QString message;
  if (loaded && loaded->frames.empty()) {
    message = tr("The sequence has no frames.");
  } else if (loaded && !loaded->hasCenters()) {
    message = tr("No centers: the sequence needs tracking before editing (Sequence > Track…).");
  } else {
    message = tr("Loaded %n frame(s).", "", model_.frameCount());
  }
  if (!warnings.isEmpty()) {
    message += QLatin1Char(' ') + tr("%n warning(s): ", "", static_cast<int>(warnings.size())) +
               warnings.join(QStringLiteral("; "));
  }
  if (!notice.isEmpty()) message += QLatin1Char(' ') + notice;
  bar_.showMessage(message);
}

void WindowStatusBar::showProgress(const QString& format) {
  progress_->setValue(0);
  progress_->setFormat(format);
  progress_->show();
}

void WindowStatusBar::setProgress(double fraction, const QString& stage) {
  progress_->setValue(static_cast<int>(fraction * 1000.0));
  if (!stage.isEmpty()) progress_->setFormat(stage + QStringLiteral(" %p%"));
}

void WindowStatusBar::hideProgress() {
  progress_->hide();
}

void WindowStatusBar::requestUpdate() {
  redraw_->request();
}

void WindowStatusBar::clearCommitReport() {
  commit_->clear();
}

void WindowStatusBar::update() {
  const Sequence* sequence = model_.sequence().get();
  if (!sequence) {
    name_->setText(tr("No sequence"));
    frame_->clear();
    counts_->clear();
    return;
  }
  name_->setText(QString::fromStdString(sequence->name));
  // From 0, as the CLI, --frame and edit logs count.
  frame_->setText(tr("Frame %1 of 0–%2").arg(model_.currentFrame()).arg(model_.frameCount() - 1));
  const Frame* frame = model_.frame();
  const qlonglong vertices = frame ? frame->vertices.rows() : 0;
  QString counts =
      sequence->hasCenters()
          ? tr("%1 vertices, %2 centers").arg(vertices).arg(sequence->centersPerFrame())
          : tr("%1 vertices, no centers").arg(vertices);
  // A frame whose file names a texture that cannot be read says so (the tooltip says which).
  const QString problem = QString::fromStdString(mesh_.lookProblem());
  if (!problem.isEmpty()) counts += tr(", texture not shown");
  counts_->setText(counts);
  counts_->setToolTip(problem);
}

}  // namespace tvm
