#pragma once
// Saving from the window: File > Save writes a new timestamped folder beside the input,
// Save As a folder the user names (the save refuses existing folders, so no directory
// chooser), both on the EditController's worker; and before unsaved edits would be let go
// (open, drop, close, a tracked copy) the question whether to save them first.
#include <QObject>
#include <QString>
#include <filesystem>
#include <functional>

class QStatusBar;
class QWidget;

namespace tvm {

class EditController;

class SaveFlow : public QObject {
  Q_OBJECT

 public:
  enum class UnsavedAnswer { Save, Discard, Cancel };
  using UnsavedChangesHook = std::function<UnsavedAnswer()>;

  // The default hook asks with a QMessageBox on `window`.
  SaveFlow(QWidget& window, QStatusBar& status, EditController& edit);

  void setUnsavedChangesHook(UnsavedChangesHook hook) { unsavedHook_ = std::move(hook); }
  // False when a save cannot start now.
  bool save();
  bool saveAs(const std::filesystem::path& target);
  // Save As with a file dialog for the new folder's name.
  void chooseFolder();
  // True when there is nothing unsaved or the user let it go (or saved it).
  bool confirmDiscard();

 private:
  QWidget& window_;
  QStatusBar& status_;
  EditController& edit_;
  UnsavedChangesHook unsavedHook_;
};

}  // namespace tvm
