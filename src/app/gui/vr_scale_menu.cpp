#include "app/gui/vr_scale_menu.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QInputDialog>
#include <QMenu>
#include <QSettings>
#include <QSignalBlocker>
#include <cmath>

namespace tvm {

namespace {

const QString kSizeKey = QStringLiteral("vr/sceneSize");
const QString kFitHeightKey = QStringLiteral("vr/fitHeight");

QString sizeName(SceneSize size) {
  switch (size) {
    case SceneSize::TrueSize:
      return QStringLiteral("true");
    case SceneSize::FitHeight:
      return QStringLiteral("fit");
    case SceneSize::Auto:
      break;
  }
  return QStringLiteral("auto");
}

SceneSize sizeFromName(const QString& name) {
  if (name == QLatin1String("true")) return SceneSize::TrueSize;
  if (name == QLatin1String("fit")) return SceneSize::FitHeight;
  return SceneSize::Auto;
}

bool plausibleHeight(double metres) {
  return std::isfinite(metres) && metres > 0;
}

}  // namespace

VrScaleMenu::VrScaleMenu(QObject* parent) : QObject(parent), menu_(new QMenu(tr("VR &scale"))) {
  connect(this, &QObject::destroyed, menu_, &QObject::deleteLater);
  sizes_ = new QActionGroup(this);
  auto addSize = [this](const QString& text, const QString& tip) {
    QAction* action = sizes_->addAction(text);
    action->setCheckable(true);
    action->setToolTip(tip);
    action->setStatusTip(tip);
    menu_->addAction(action);
    return action;
  };
  automatic_ =
      addSize(tr("&Automatic"), tr("True size when the sequence is 0.5–2.5 units tall (metres), "
                                   "else fitted to the height below"));
  trueSize_ = addSize(tr("&True size (units are metres)"),
                      tr("One unit of the sequence is one metre in the headset"));
  fitted_ = addSize(QString(), tr("The sequence's bounding box stands this tall"));
  menu_->addSeparator();
  fitHeightAction_ = menu_->addAction(tr("Set the fitted &height…"));
  menu_->setToolTipsVisible(true);

  const QSettings stored;
  settings_.size = sizeFromName(stored.value(kSizeKey).toString());
  const double height = stored.value(kFitHeightKey, settings_.fitHeight).toDouble();
  if (plausibleHeight(height)) settings_.fitHeight = height;
  showChoice();

  connect(automatic_, &QAction::triggered, this, [this] { setSceneSize(SceneSize::Auto); });
  connect(trueSize_, &QAction::triggered, this, [this] { setSceneSize(SceneSize::TrueSize); });
  connect(fitted_, &QAction::triggered, this, [this] { setSceneSize(SceneSize::FitHeight); });
  connect(fitHeightAction_, &QAction::triggered, this, &VrScaleMenu::askFitHeight);
}

void VrScaleMenu::setSceneSize(SceneSize size) {
  settings_.size = size;
  apply(true);
}

bool VrScaleMenu::setFitHeight(double metres) {
  if (!plausibleHeight(metres)) return false;
  settings_.fitHeight = metres;
  settings_.size = SceneSize::FitHeight;
  apply(true);
  return true;
}

void VrScaleMenu::override(const PlacementSettings& settings) {
  settings_ = settings;
  apply(false);
}

std::optional<PlacementSettings> VrScaleMenu::parse(const QString& text) {
  PlacementSettings settings;
  if (text == QLatin1String("auto")) return settings;
  if (text == QLatin1String("true")) {
    settings.size = SceneSize::TrueSize;
    return settings;
  }
  bool ok = false;
  const double metres = text.toDouble(&ok);
  if (!ok || !plausibleHeight(metres)) return std::nullopt;
  settings.size = SceneSize::FitHeight;
  settings.fitHeight = metres;
  return settings;
}

void VrScaleMenu::askFitHeight() {
  bool ok = false;
  const double metres = QInputDialog::getDouble(QApplication::activeWindow(), tr("VR scale"),
                                                tr("Height of the sequence in the headset (m):"),
                                                settings_.fitHeight, 0.01, 1000, 2, &ok);
  if (ok) setFitHeight(metres);
}

void VrScaleMenu::apply(bool remember) {
  if (remember) {
    QSettings stored;
    stored.setValue(kSizeKey, sizeName(settings_.size));
    stored.setValue(kFitHeightKey, settings_.fitHeight);
  }
  showChoice();
  emit changed(settings_);
}

void VrScaleMenu::showChoice() {
  const QSignalBlocker block(sizes_);
  fitted_->setText(tr("&Fitted to %1 m").arg(settings_.fitHeight, 0, 'g', 4));
  QAction* chosen = settings_.size == SceneSize::TrueSize    ? trueSize_
                    : settings_.size == SceneSize::FitHeight ? fitted_
                                                             : automatic_;
  chosen->setChecked(true);
}

}  // namespace tvm
