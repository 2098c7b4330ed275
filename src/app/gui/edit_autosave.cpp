#include "app/gui/edit_autosave.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QTimer>
#include <exception>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/viewer_model.h"
#include "pipeline/edit/document_files.h"
#include "pipeline/model/error.h"

namespace tvm {

namespace {

std::filesystem::path fsPath(const QString& path) {
  return QFile::encodeName(path).toStdString();
}

}  // namespace

QString autosavePath(const QString& folder) {
  const QString absolute = QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
  // A hash of the path: one file per input folder, whatever characters the path holds.
  const QByteArray key =
      QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha1).toHex();
  const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return base + QStringLiteral("/autosave/") + QString::fromLatin1(key) + QStringLiteral(".json");
}

void removeAutosave(const QString& folder) {
  QFile::remove(autosavePath(folder));
}

QString maskPath(const QString& folder) {
  QString path = autosavePath(folder);
  path.chop(5);  // ".json"
  return path + QStringLiteral(".mask.json");
}

void writeMask(const QString& folder, const PaintMask& mask) {
  writeMaskFile(fsPath(maskPath(folder)), fsPath(folder), mask);
}

std::optional<PaintMask> readMask(const QString& folder, int centers) {
  return readMaskFile(fsPath(maskPath(folder)), fsPath(folder), centers);
}

void removeMask(const QString& folder) {
  QFile::remove(maskPath(folder));
}

EditAutosave::EditAutosave(EditController& edit, ViewerModel& model, RecoveryHook hook,
                           QObject* parent)
    : QObject(parent), edit_(edit), model_(model), hook_(std::move(hook)) {
  connect(&edit_, &EditController::sessionChanged, this, &EditAutosave::onSessionChanged);
  connect(&edit_, &EditController::historyChanged, this, &EditAutosave::onHistoryChanged);
  connect(&edit_, &EditController::saved, this, [this](const QString& target) {
    clear();
    try {
      writeMask(target, edit_.document()->mask());
    } catch (const std::exception& error) {
      emit errorOccurred(QString::fromUtf8(error.what()));
    }
  });
  // A drag is written once, when it ends (its last change comes with historyChanged).
  connect(&edit_, &EditController::maskChanged, this, &EditAutosave::saveMask);
  connect(&edit_, &EditController::historyChanged, this, &EditAutosave::saveMask);
  connect(&edit_, &EditController::recovered, this, [this] {
    recovering_ = false;
    onHistoryChanged();
  });
}

EditAutosave::RecoveryHook EditAutosave::askWithDialog(QWidget* parent) {
  return [parent](const QString& folder, int strokes) {
    QMessageBox box(QMessageBox::Question, tr("Recover unsaved edits"),
                    tr("%n edit(s) of %1 were not saved when TVM Studio last stopped. Recover "
                       "them?",
                       "", strokes)
                        .arg(QDir::toNativeSeparators(folder)),
                    QMessageBox::NoButton, parent);
    QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
    box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box.setDefaultButton(recover);
    box.exec();
    return box.clickedButton() == recover;
  };
}

void EditAutosave::clear() {
  if (owned_ && !folder_.isEmpty()) removeAutosave(folder_);
  owned_ = false;
}

void EditAutosave::onSessionChanged() {
  // The window only moves on from edits it asked about (saved or discarded): the old
  // folder's autosave goes.
  clear();
  folder_.clear();
  owned_ = false;
  recovering_ = false;
  if (!edit_.hasSession() || model_.folder().isEmpty()) return;
  folder_ = model_.folder();
  // The mask painted on this folder before, back in the brush (not an undo step).
  const int centers = edit_.session()->centerCount();
  savedMask_ = {};
  if (std::optional<PaintMask> mask = readMask(folder_, centers)) {
    savedMask_ = std::move(*mask);
    if (!(savedMask_ == edit_.document()->mask())) edit_.restoreMask(savedMask_);
  }
  std::optional<EditLog> log = readAutosave(fsPath(autosavePath(folder_)), fsPath(folder_));
  if (!log || log->strokes.empty()) return;
  // The file is this run's from now on: recovered or not, later edits overwrite it.
  owned_ = true;
  recovering_ = true;
  // Asked after the signal's other observers ran, so the window shows the sequence first.
  QTimer::singleShot(0, this, [this, folder = folder_, log = std::move(*log)] {
    if (folder != folder_ || !edit_.hasSession()) return;
    const bool recover = hook_ && hook_(folder, static_cast<int>(log.strokes.size()));
    if (!recover || !edit_.recover(log)) {
      recovering_ = false;
      clear();
    }
  });
}

void EditAutosave::onHistoryChanged() {
  if (recovering_ || folder_.isEmpty() || !edit_.document() || edit_.isBusy()) return;
  const EditDocument& document = *edit_.document();
  try {
    const EditLog log = document.editLog();
    if (log.strokes.empty()) {
      clear();  // back at the opened frames: nothing to lose
      return;
    }
    writeAutosave(fsPath(autosavePath(folder_)), fsPath(folder_), log);
    owned_ = true;
    emit written(autosavePath(folder_));
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
  }
}

void EditAutosave::saveMask() {
  if (folder_.isEmpty() || !edit_.document() || edit_.isBusy() || edit_.input().isPainting())
    return;
  const PaintMask& mask = edit_.document()->mask();
  if (mask == savedMask_) return;
  try {
    writeMask(folder_, mask);
    savedMask_ = mask;
    emit written(maskPath(folder_));
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
  }
}

}  // namespace tvm
