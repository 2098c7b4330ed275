#pragma once
// The main window's menus: File (open, recent folders, save, save as, quit), Edit (undo,
// redo with Ctrl+Shift+Z and Ctrl+Y both, the tools), Sequence (track), View (the mesh and
// camera actions of view_actions.h, sphere glyphs; the docks add theirs) and Playback (space,
// arrows, Home, End). What the window does for an item comes back as a signal; the actions
// that depend on the editing state follow it through updateEnabled.
#include <QObject>
#include <QString>
#include <QStringList>

class QAction;
class QMainWindow;
class QMenu;

namespace tvm {

class CentersPresenter;
class EditController;
class EditToolActions;
class TimelineWidget;
class ViewActions;
class ViewerModel;
class VtkViewport;

class WindowMenus : public QObject {
  Q_OBJECT

 public:
  struct Parts {
    QMainWindow& window;
    ViewerModel& model;
    EditController& edit;
    TimelineWidget& timeline;
    VtkViewport& viewport;
    CentersPresenter& centers;
    ViewActions& view;
    const EditToolActions& tools;
  };
  explicit WindowMenus(const Parts& parts);

  QAction* undo() const { return undo_; }
  QAction* redo() const { return redo_; }
  QMenu* viewMenu() const { return view_; }
  // Undo, redo, save and track as the editing state allows.
  void updateEnabled();

  // Folders opened before, newest first (QSettings "recent/folders", at most 8).
  static QStringList recentFolders();
  void rememberFolder(const QString& folder);

 signals:
  void openRequested();
  void recentRequested(const QString& folder);
  void saveRequested();
  void saveAsRequested();
  void trackRequested();

 private:
  void buildFile();
  void buildEdit();
  void buildView();
  void buildPlayback();
  void updateRecentMenu();

  Parts parts_;
  QAction *undo_ = nullptr, *redo_ = nullptr, *save_ = nullptr, *saveAs_ = nullptr;
  QAction* track_ = nullptr;
  QMenu *recent_ = nullptr, *view_ = nullptr;
};

}  // namespace tvm
