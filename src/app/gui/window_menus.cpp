#include "app/gui/window_menus.h"

#include <QAction>
#include <QDir>
#include <QKeySequence>
#include <QMainWindow>
#include <QMenuBar>
#include <QSettings>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_tool_actions.h"
#include "app/gui/view_actions.h"
#include "app/gui/viewer_model.h"
#include "widgets/centers_presenter.h"
#include "widgets/timeline_widget.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

WindowMenus::WindowMenus(const Parts& parts) : QObject(&parts.window), parts_(parts) {
  buildFile();
  buildEdit();
  QMenu* sequence = parts_.window.menuBar()->addMenu(tr("&Sequence"));
  track_ = sequence->addAction(tr("&Track…"), this, &WindowMenus::trackRequested);
  track_->setObjectName(QStringLiteral("track"));
  track_->setToolTip(tr("Track volume centers through the sequence into a new folder"));
  buildView();
  buildPlayback();
}

void WindowMenus::buildFile() {
  QMenu* file = parts_.window.menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open folder…"), this, &WindowMenus::openRequested);
  open->setShortcut(QKeySequence::Open);
  recent_ = file->addMenu(tr("Open &recent"));
  updateRecentMenu();
  save_ = file->addAction(tr("&Save"), this, &WindowMenus::saveRequested);
  save_->setShortcut(QKeySequence::Save);
  save_->setToolTip(tr("Save the edited sequence to a new folder beside the input"));
  saveAs_ = file->addAction(tr("Save &As…"), this, &WindowMenus::saveAsRequested);
  saveAs_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), &parts_.window, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
}

void WindowMenus::buildEdit() {
  QMenu* edit = parts_.window.menuBar()->addMenu(tr("&Edit"));
  EditController& controller = parts_.edit;
  undo_ = edit->addAction(tr("&Undo"), &controller, &EditController::undo);
  undo_->setObjectName(QStringLiteral("undo"));
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = edit->addAction(tr("&Redo"), &controller, &EditController::redo);
  redo_->setObjectName(QStringLiteral("redo"));
  // Ctrl+Shift+Z and Ctrl+Y both, whatever the platform's standard one is.
  QList<QKeySequence> redoKeys = QKeySequence::keyBindings(QKeySequence::Redo);
  for (const QKeySequence& key :
       {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)}) {
    if (!redoKeys.contains(key)) redoKeys << key;
  }
  redo_->setShortcuts(redoKeys);
  edit->addSeparator();
  parts_.tools.addTo(nullptr, edit);
}

void WindowMenus::buildView() {
  view_ = parts_.window.menuBar()->addMenu(tr("&View"));
  // Mesh display, standard views, reset and frame all (view_actions.h).
  parts_.view.addToMenu(view_);
  QAction* glyphs = view_->addAction(tr("Centers as sphere &glyphs"));
  glyphs->setCheckable(true);
  glyphs->setToolTip(tr("Real spheres instead of shaded sprites (slower playback)"));
  connect(glyphs, &QAction::toggled, this, [this](bool on) {
    parts_.centers.setStyle(on ? CentersPresenter::Style::Glyphs
                               : CentersPresenter::Style::Sprites);
    parts_.viewport.render();
  });
}

void WindowMenus::buildPlayback() {
  QMenu* playback = parts_.window.menuBar()->addMenu(tr("&Playback"));
  auto add = [&](const QString& name, const QKeySequence& key, auto slot) {
    QAction* action = playback->addAction(name, this, slot);
    action->setShortcut(key);
    action->setShortcutContext(Qt::WindowShortcut);
  };
  ViewerModel& model = parts_.model;
  add(tr("&Play / pause"), QKeySequence(Qt::Key_Space), [this] { parts_.timeline.togglePlay(); });
  add(tr("&Next frame"), QKeySequence(Qt::Key_Right),
      [&model] { model.setCurrentFrame(model.currentFrame() + 1); });
  add(tr("P&revious frame"), QKeySequence(Qt::Key_Left),
      [&model] { model.setCurrentFrame(model.currentFrame() - 1); });
  add(tr("&First frame"), QKeySequence(Qt::Key_Home), [&model] { model.setCurrentFrame(0); });
  add(tr("&Last frame"), QKeySequence(Qt::Key_End),
      [&model] { model.setCurrentFrame(model.frameCount() - 1); });
}

void WindowMenus::updateEnabled() {
  const EditController& edit = parts_.edit;
  undo_->setEnabled(edit.canUndo());
  redo_->setEnabled(edit.canRedo());
  const bool canSave = edit.hasSession() && !edit.isBusy();
  track_->setEnabled(parts_.model.sequence() != nullptr && !edit.isBusy());
  save_->setEnabled(canSave);
  saveAs_->setEnabled(canSave);
}

QStringList WindowMenus::recentFolders() {
  return QSettings().value(QStringLiteral("recent/folders")).toStringList();
}

void WindowMenus::rememberFolder(const QString& folder) {
  if (folder.isEmpty()) return;
  QStringList folders = recentFolders();
  folders.removeAll(folder);
  folders.prepend(folder);
  while (folders.size() > 8)
    folders.removeLast();
  QSettings().setValue(QStringLiteral("recent/folders"), folders);
  updateRecentMenu();
}

void WindowMenus::updateRecentMenu() {
  recent_->clear();
  const QStringList folders = recentFolders();
  for (const QString& folder : folders) {
    recent_->addAction(QDir::toNativeSeparators(folder), this,
                       [this, folder] { emit recentRequested(folder); });
  }
  recent_->setEnabled(!folders.isEmpty());
}

}  // namespace tvm
