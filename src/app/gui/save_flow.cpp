#include "app/gui/save_flow.h"

#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QMessageBox>
#include <QStatusBar>
#include <chrono>

#include "app/gui/edit_controller.h"

namespace tvm {

SaveFlow::SaveFlow(QWidget& window, QStatusBar& status, EditController& edit)
    : QObject(&window), window_(window), status_(status), edit_(edit) {
  unsavedHook_ = [this] {
    const auto answer = QMessageBox::question(
        &window_, tr("Unsaved edits"), tr("The sequence has unsaved edits. Save them first?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    return answer == QMessageBox::Save      ? UnsavedAnswer::Save
           : answer == QMessageBox::Discard ? UnsavedAnswer::Discard
                                            : UnsavedAnswer::Cancel;
  };
}

bool SaveFlow::save() {
  const EditDocument* document = edit_.document();
  return document && saveAs(document->defaultSaveTarget(std::chrono::system_clock::now()));
}

bool SaveFlow::saveAs(const std::filesystem::path& target) {
  if (!edit_.startSave(target)) return false;
  status_.showMessage(
      tr("Saving to %1…").arg(QDir::toNativeSeparators(QString::fromStdString(target.string()))));
  return true;
}

void SaveFlow::chooseFolder() {
  const EditDocument* document = edit_.document();
  if (!document) return;
  const QString suggested = QString::fromStdString(
      document->defaultSaveTarget(std::chrono::system_clock::now()).string());
  // A new folder's name: the save refuses existing folders, so no directory chooser.
  const QString folder =
      QFileDialog::getSaveFileName(&window_, tr("Save the sequence as a new folder"), suggested,
                                   QString(), nullptr, QFileDialog::DontConfirmOverwrite);
  if (!folder.isEmpty()) saveAs(QFile::encodeName(folder).toStdString());
}

bool SaveFlow::confirmDiscard() {
  if (!edit_.isDirty()) return true;
  switch (unsavedHook_ ? unsavedHook_() : UnsavedAnswer::Discard) {
    case UnsavedAnswer::Discard:
      return true;
    case UnsavedAnswer::Cancel:
      return false;
    case UnsavedAnswer::Save:
      break;
  }
  if (edit_.isBusy()) edit_.jobs().wait();
  if (!save()) return false;
  edit_.jobs().wait();
  return !edit_.isDirty();
}

}  // namespace tvm
