#include "app/gui/view_actions.h"

#include <QAction>
#include <QActionGroup>
#include <QKeySequence>
#include <QMenu>
#include <QSettings>
#include <QSignalBlocker>
#include <QToolBar>
#include <QToolButton>

#include "widgets/mesh_presenter.h"
#include "widgets/vtk_viewport.h"

namespace tvm {

namespace {

const QString kModeKey = QStringLiteral("view/meshMode");
const QString kWireframeKey = QStringLiteral("view/wireframeOverlay");
const QString kFlatKey = QStringLiteral("view/flatShading");
const QString kFileLookKey = QStringLiteral("view/fileLook");

QString modeName(ViewActions::MeshMode mode) {
  switch (mode) {
    case ViewActions::MeshMode::Opaque:
      return QStringLiteral("opaque");
    case ViewActions::MeshMode::Hidden:
      return QStringLiteral("hidden");
    case ViewActions::MeshMode::Transparent:
      break;
  }
  return QStringLiteral("transparent");
}

ViewActions::MeshMode modeFromName(const QString& name) {
  if (name == QLatin1String("opaque")) return ViewActions::MeshMode::Opaque;
  if (name == QLatin1String("hidden")) return ViewActions::MeshMode::Hidden;
  return ViewActions::MeshMode::Transparent;  // the default: the centers live inside
}

// The key on the main row and on the keypad (Blender's numpad views).
QList<QKeySequence> keys(Qt::Key key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
  return {QKeySequence(modifiers | key), QKeySequence(modifiers | Qt::KeypadModifier | key)};
}

}  // namespace

ViewActions::ViewActions(MeshPresenter& mesh, VtkViewport& viewport, std::function<void(bool)> fit,
                         QObject* parent)
    : QObject(parent), mesh_(mesh), viewport_(viewport), fit_(std::move(fit)) {
  modes_ = new QActionGroup(this);
  auto addMode = [this](const QString& text, const QString& tip) {
    QAction* action = modes_->addAction(text);
    action->setCheckable(true);
    action->setToolTip(tip);
    return action;
  };
  opaque_ = addMode(tr("&Opaque mesh"), tr("Draw the mesh as an opaque lit surface"));
  transparent_ = addMode(tr("&Transparent mesh"),
                         tr("Draw the mesh see-through, with the opacity slider's alpha"));
  hidden_ = addMode(tr("&Hidden mesh"), tr("Hide the mesh; the centers stay"));
  connect(modes_, &QActionGroup::triggered, this, [this](QAction* action) {
    setMeshMode(action == opaque_   ? MeshMode::Opaque
                : action == hidden_ ? MeshMode::Hidden
                                    : MeshMode::Transparent);
  });

  wireframe_ = new QAction(tr("&Wireframe overlay"), this);
  wireframe_->setCheckable(true);
  wireframe_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_W));
  wireframe_->setToolTip(tr("Draw the triangle edges over the surface (Shift+W)"));
  connect(wireframe_, &QAction::toggled, this, &ViewActions::setWireframeOverlay);

  flat_ = new QAction(tr("&Flat shading"), this);
  flat_->setCheckable(true);
  flat_->setToolTip(tr("One shade per triangle instead of smooth shading"));
  connect(flat_, &QAction::toggled, this, &ViewActions::setFlatShading);

  fileLook_ = new QAction(tr("Texture and &colours from the file"), this);
  fileLook_->setCheckable(true);
  fileLook_->setToolTip(
      tr("Show a frame's texture or per-vertex colours when its file has them; off: the "
         "surface colour"));
  connect(fileLook_, &QAction::toggled, this, &ViewActions::setFileLook);

  reset_ = new QAction(tr("&Reset camera"), this);
  reset_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  reset_->setToolTip(tr("Fit the camera to the current frame (Ctrl+R)"));
  connect(reset_, &QAction::triggered, this, [this] { fit_(false); });
  frameAll_ = new QAction(tr("Frame &all (whole sequence)"), this);
  frameAll_->setShortcut(QKeySequence(Qt::Key_A));
  frameAll_->setToolTip(tr("Fit the camera to every frame of the sequence (A)"));
  connect(frameAll_, &QAction::triggered, this, [this] { fit_(true); });

  const QSettings settings;
  mode_ = modeFromName(settings.value(kModeKey).toString());
  {
    const QSignalBlocker b0(wireframe_), b1(flat_), b2(fileLook_);
    wireframe_->setChecked(settings.value(kWireframeKey, false).toBool());
    flat_->setChecked(settings.value(kFlatKey, false).toBool());
    fileLook_->setChecked(settings.value(kFileLookKey, true).toBool());
  }
  apply();
}

void ViewActions::addToMenu(QMenu* view) {
  QMenu* mesh = view->addMenu(tr("&Mesh"));
  mesh->addActions(modes_->actions());
  mesh->addSeparator();
  mesh->addAction(wireframe_);
  mesh->addAction(flat_);
  mesh->addAction(fileLook_);

  view->addAction(reset_);
  view->addAction(frameAll_);
  using View = VtkViewport::StandardView;
  QMenu* standard = view->addMenu(tr("&Standard view"));
  auto add = [&](const QString& name, View which, const QList<QKeySequence>& shortcuts) {
    QAction* action =
        standard->addAction(name, this, [this, which] { viewport_.setStandardView(which); });
    action->setShortcuts(shortcuts);
    return action;
  };
  front_ = add(tr("&Front"), View::Front, keys(Qt::Key_1));
  otherViews_ << add(tr("&Back"), View::Back, keys(Qt::Key_1, Qt::ControlModifier));
  side_ = add(tr("&Right side"), View::Right, keys(Qt::Key_3));
  otherViews_ << add(tr("&Left side"), View::Left, keys(Qt::Key_3, Qt::ControlModifier));
  top_ = add(tr("&Top"), View::Top, keys(Qt::Key_7));
  otherViews_ << add(tr("B&ottom"), View::Bottom, keys(Qt::Key_7, Qt::ControlModifier));
}

void ViewActions::addToToolBar(QToolBar* toolBar) {
  // One button for the three modes (its menu), the overlay and the shading beside it.
  auto* mode = new QToolButton(toolBar);
  mode->setPopupMode(QToolButton::InstantPopup);
  mode->setText(tr("Mesh"));
  mode->setToolTip(tr("How the mesh is drawn: opaque, transparent or hidden"));
  auto* menu = new QMenu(mode);
  menu->addActions(modes_->actions());
  mode->setMenu(menu);
  toolBar->addWidget(mode);
  toolBar->addAction(wireframe_);
  toolBar->addAction(flat_);
  toolBar->addAction(fileLook_);
}

QAction* ViewActions::modeAction(MeshMode mode) const {
  switch (mode) {
    case MeshMode::Opaque:
      return opaque_;
    case MeshMode::Hidden:
      return hidden_;
    case MeshMode::Transparent:
      break;
  }
  return transparent_;
}

void ViewActions::setMeshMode(MeshMode mode) {
  const bool changed = mode != mode_;
  mode_ = mode;
  apply();
  store();
  if (changed) emit meshModeChanged(mode);
}

void ViewActions::setWireframeOverlay(bool on) {
  {
    const QSignalBlocker blocker(wireframe_);
    wireframe_->setChecked(on);
  }
  apply();
  store();
}

void ViewActions::setFlatShading(bool on) {
  {
    const QSignalBlocker blocker(flat_);
    flat_->setChecked(on);
  }
  apply();
  store();
}

void ViewActions::setFileLook(bool on) {
  {
    const QSignalBlocker blocker(fileLook_);
    fileLook_->setChecked(on);
  }
  apply();
  store();
}

void ViewActions::alphaEdited() {
  if (mode_ != MeshMode::Transparent) setMeshMode(MeshMode::Transparent);
}

void ViewActions::apply() {
  modeAction(mode_)->setChecked(true);
  mesh_.setVisible(mode_ != MeshMode::Hidden);
  mesh_.setTransparent(mode_ == MeshMode::Transparent);
  mesh_.setWireframeOverlay(wireframe_->isChecked());
  mesh_.setShading(flat_->isChecked() ? MeshPresenter::Shading::Flat
                                      : MeshPresenter::Shading::Smooth);
  mesh_.setFileLook(fileLook_->isChecked());
  viewport_.render();
}

void ViewActions::store() const {
  QSettings settings;
  settings.setValue(kModeKey, modeName(mode_));
  settings.setValue(kWireframeKey, wireframe_->isChecked());
  settings.setValue(kFlatKey, flat_->isChecked());
  settings.setValue(kFileLookKey, fileLook_->isChecked());
}

}  // namespace tvm
