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
#include "pipeline/formats/json_integer.h"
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

namespace {

QString absoluteFolder(const QString& folder) {
  return QDir::cleanPath(QFileInfo(folder).absoluteFilePath());
}

// All or nothing: a crash while writing leaves the previous file.
void writeAtomically(const QString& path, const nlohmann::json& json, const char* what) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  const std::string text = json.dump(1);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(text.data(), static_cast<qint64>(text.size())) !=
          static_cast<qint64>(text.size()) ||
      !file.commit()) {
    std::string message = path.toStdString();
    message.append(": cannot write the ").append(what).append(": ");
    message.append(file.errorString().toStdString());
    throw Error(message);
  }
}

std::optional<nlohmann::json> readJsonOf(const QString& path, const QString& folder) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
  const QByteArray bytes = file.readAll();
  try {
    nlohmann::json json = nlohmann::json::parse(bytes.begin(), bytes.end());
    // The hash names the folder; the stored path confirms it.
    if (json.value("input_folder", std::string()) != absoluteFolder(folder).toStdString())
      return std::nullopt;
    return json;
  } catch (const std::exception&) {
    return std::nullopt;  // torn or foreign: nothing to bring back
  }
}

}  // namespace

void writeAutosave(const QString& folder, const EditLog& log) {
  nlohmann::json json = toJson(log);
  json["input_folder"] = absoluteFolder(folder).toStdString();
  writeAtomically(autosavePath(folder), json, "autosave");
}

std::optional<EditLog> readAutosave(const QString& folder) {
  const std::optional<nlohmann::json> json = readJsonOf(autosavePath(folder), folder);
  if (!json) return std::nullopt;
  try {
    return editLogFromJson(*json);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void removeAutosave(const QString& folder) {
  QFile::remove(autosavePath(folder));
}

QString maskPath(const QString& folder) {
  QString path = autosavePath(folder);
  path.chop(5);  // ".json"
  return path + QStringLiteral(".mask.json");
}

void writeMask(const QString& folder, const EditController::Mask& mask) {
  if (mask.paint.empty() && mask.locked.empty()) {
    removeMask(folder);
    return;
  }
  nlohmann::json json;
  json["input_folder"] = absoluteFolder(folder).toStdString();
  // Floats widen to doubles exactly and print with 17 digits: they read back bit for bit.
  json["paint"] = mask.paint;
  json["locked"] = mask.locked;
  writeAtomically(maskPath(folder), json, "paint mask");
}

std::optional<EditController::Mask> readMask(const QString& folder, int centers) {
  const std::optional<nlohmann::json> json = readJsonOf(maskPath(folder), folder);
  if (!json) return std::nullopt;
  try {
    EditController::Mask mask;
    mask.paint = json->at("paint").get<std::vector<float>>();
    mask.locked = jsonIntegers<int32_t>(json->at("locked"), "locked");  // range-checked
    // Validated as a commit would (Brush's check): a mask of other centers is not this one's.
    if (!mask.paint.empty() && static_cast<int>(mask.paint.size()) != centers) return std::nullopt;
    for (const float w : mask.paint)
      if (!(w >= 0.0f && w <= 1.0f)) return std::nullopt;
    for (size_t i = 0; i < mask.locked.size(); ++i)
      if (mask.locked[i] < 0 || mask.locked[i] >= centers ||
          (i > 0 && mask.locked[i] <= mask.locked[i - 1]))
        return std::nullopt;
    return mask;
  } catch (const std::exception&) {
    return std::nullopt;
  }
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
      writeMask(target, {edit_.brushSettings().brush.paint, edit_.brushSettings().brush.locked});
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
  if (std::optional<EditController::Mask> mask = readMask(folder_, centers)) {
    savedMask_ = std::move(*mask);
    const Brush& brush = edit_.brushSettings().brush;
    if (savedMask_.paint != brush.paint || savedMask_.locked != brush.locked)
      edit_.restoreMask(savedMask_);
  }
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

void EditAutosave::saveMask() {
  if (folder_.isEmpty() || !edit_.session() || edit_.isPainting()) return;
  const Brush& brush = edit_.brushSettings().brush;
  if (brush.paint == savedMask_.paint && brush.locked == savedMask_.locked) return;
  try {
    const EditController::Mask mask{brush.paint, brush.locked};
    writeMask(folder_, mask);
    savedMask_ = mask;
    emit written(maskPath(folder_));
  } catch (const std::exception& error) {
    emit errorOccurred(QString::fromUtf8(error.what()));
  }
}

}  // namespace tvm
