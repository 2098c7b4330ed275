#include "app/gui/edit_autosave.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTimer>
#include <exception>

#include "app/gui/edit_controller.h"
#include "app/gui/viewer_model.h"
#include "pipeline/model/error.h"

namespace tvm {

QString autosavePath(const QString& folder) {
  const QString absolute = QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
  // A hash of the path: one file per input folder, whatever characters the path holds.
  const QByteArray key =
      QCryptographicHash::hash(absolute.toUtf8(), QCryptographicHash::Sha1).toHex();
  const QString base = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return base + QStringLiteral("/autosave/") + QString::fromLatin1(key) + QStringLiteral(".json");
}

void writeAutosave(const QString& folder, const EditLog& log) {
  const QString path = autosavePath(folder);
  QDir().mkpath(QFileInfo(path).absolutePath());
  nlohmann::json json = toJson(log);
  json["input_folder"] = QDir::cleanPath(QFileInfo(folder).absoluteFilePath()).toStdString();
  const std::string text = json.dump(1);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(text.data(), static_cast<qint64>(text.size())) !=
          static_cast<qint64>(text.size()) ||
      !file.commit())
    throw Error(path.toStdString() +
                ": cannot write the autosave: " + file.errorString().toStdString());
}

std::optional<EditLog> readAutosave(const QString& folder) {
  QFile file(autosavePath(folder));
  if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
  const QByteArray bytes = file.readAll();
  try {
    const nlohmann::json json = nlohmann::json::parse(bytes.begin(), bytes.end());
    // The hash names the folder; the stored path confirms it.
    const std::string expected =
        QDir::cleanPath(QFileInfo(folder).absoluteFilePath()).toStdString();
    if (json.value("input_folder", std::string()) != expected) return std::nullopt;
    return editLogFromJson(json);
  } catch (const std::exception&) {
    return std::nullopt;  // torn or foreign: nothing to recover
  }
}

void removeAutosave(const QString& folder) {
  QFile::remove(autosavePath(folder));
}

EditAutosave::EditAutosave(EditController& edit, ViewerModel& model, RecoveryHook hook,
                           QObject* parent)
    : QObject(parent), edit_(edit), model_(model), hook_(std::move(hook)) {
  connect(&edit_, &EditController::sessionChanged, this, &EditAutosave::onSessionChanged);
  connect(&edit_, &EditController::historyChanged, this, &EditAutosave::onHistoryChanged);
  connect(&edit_, &EditController::saved, this, &EditAutosave::clear);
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
  std::optional<EditLog> log = readAutosave(folder_);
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
  if (recovering_ || folder_.isEmpty() || !edit_.session()) return;
  const EditSession& session = *edit_.session();
  try {
    if (session.log().empty()) {
      clear();  // back at the original: nothing to lose
      return;
    }
    writeAutosave(folder_, EditLog{session.settings(), session.log()});
    owned_ = true;
    emit written(autosavePath(folder_));
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
  }
}

}  // namespace tvm
