#pragma once
// Crash safety for edits: after every commit, undo or redo the document's edit log is
// written (atomically, pipeline/edit/document_files.h) to the application data folder under
// a name derived from the input folder's path — the input folder may be read-only. A clean
// exit, a discard or a save removes it. When a folder is opened whose autosave is still
// there (the last run ended without that), the user is offered to recover: the log is
// replayed through the document, one undo step per stroke.
// The paint mask is kept beside it, written whenever it changes, and brought back into the
// document whenever the folder opens again — after a crash, a Discard or a clean exit
// alike: it belongs to that sequence, which no edit needs to have used, not an unsaved edit
// (edits.json holds only each stroke's own mask). A save writes it for the saved folder too,
// so opening that brings the mask back.
#include <QObject>
#include <QString>
#include <functional>
#include <optional>

#include "app/gui/edit_controller.h"
#include "pipeline/edit/paint_mask.h"

class QWidget;

namespace tvm {

class ViewerModel;

// Where the autosave of the input `folder` lives (the folder need not exist).
QString autosavePath(const QString& folder);
void removeAutosave(const QString& folder);

// The paint mask of `folder`, beside its autosave. An empty mask removes the file.
QString maskPath(const QString& folder);
void writeMask(const QString& folder, const PaintMask& mask);  // throws Error
// The mask written for `folder` if it fits `centers` centers (else, or damaged: none).
std::optional<PaintMask> readMask(const QString& folder, int centers);
void removeMask(const QString& folder);

class EditAutosave : public QObject {
  Q_OBJECT

 public:
  // Asked when a folder with an autosave opens: true recovers, false discards it.
  using RecoveryHook = std::function<bool(const QString& folder, int strokes)>;

  EditAutosave(EditController& edit, ViewerModel& model, RecoveryHook hook, QObject* parent);
  // The default question: a dialog over `parent` with Recover and Discard.
  static RecoveryHook askWithDialog(QWidget* parent);

  void setRecoveryHook(RecoveryHook hook) { hook_ = std::move(hook); }
  // The edits are safe elsewhere (saved, or the user closed without them): forget them.
  void clear();
  bool isRecovering() const { return recovering_; }

 signals:
  void written(const QString& file);
  void errorOccurred(const QString& message);

 private:
  void onSessionChanged();
  void onHistoryChanged();
  void saveMask();

  EditController& edit_;
  ViewerModel& model_;
  RecoveryHook hook_;
  QString folder_;      // the folder whose session is edited
  bool owned_ = false;  // this run wrote (or took over) folder_'s autosave
  bool recovering_ = false;
  PaintMask savedMask_;  // what maskPath(folder_) holds
};

}  // namespace tvm
