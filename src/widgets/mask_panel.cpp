#include "widgets/mask_panel.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <algorithm>

namespace tvm {

namespace {

// The dock's choices as the user left them (the radius is the painter's: mask_painter.h).
const QString kModeKey = QStringLiteral("paint/mode");
const QString kValueKey = QStringLiteral("paint/value");
// A View menu choice (View > Colour centers by), kept by name so a reordered list keeps it.
const QString kColoringKey = QStringLiteral("view/centerColoring");
const QStringList kColoringNames = {QStringLiteral("falloff"), QStringLiteral("weights"),
                                    QStringLiteral("locks")};

}  // namespace

MaskPanel::MaskPanel(QWidget* parent) : QWidget(parent) {
  mode_ = new QComboBox(this);
  mode_->addItem(tr("Weight paint"));
  mode_->addItem(tr("Lock"));
  mode_->addItem(tr("Unlock"));
  mode_->setToolTip(tr("What a paint stroke (P tool) writes into the centers it covers"));
  value_ = new QDoubleSpinBox(this);
  value_->setRange(0.0, 1.0);
  value_->setSingleStep(0.1);
  value_->setDecimals(2);
  value_->setValue(0.0);
  value_->setToolTip(tr("The painted weight: 0 the brush leaves a center alone, 1 full effect"));
  radius_ = new QDoubleSpinBox(this);
  radius_->setRange(0.0, 1e6);
  radius_->setDecimals(4);
  radius_->setSingleStep(0.01);
  radius_->setToolTip(
      tr("Centers within this distance (scene units) of the picked center are painted"));
  coloring_ = new QComboBox(this);
  coloring_->addItem(tr("Falloff (hover)"));
  coloring_->addItem(tr("Painted weights"));
  coloring_->addItem(tr("Lock mask"));
  coloring_->setToolTip(tr("What the centers are coloured by (the paint tool shows its own)"));
  clearWeights_ = new QPushButton(tr("Clear weights"), this);
  clearWeights_->setToolTip(tr("Every center's painted weight back to 1"));
  clearLocks_ = new QPushButton(tr("Clear locks"), this);
  invertLocks_ = new QPushButton(tr("Invert locks"), this);
  locked_ = new QLabel(this);
  setLockedCount(0, 0);

  auto* form = new QFormLayout;
  form->addRow(tr("Mode"), mode_);
  form->addRow(tr("Value"), value_);
  form->addRow(tr("Radius"), radius_);
  form->addRow(tr("Colour by"), coloring_);
  // Two rows: the dock must not widen the right dock area (and narrow the viewport).
  auto* buttons = new QGridLayout;
  buttons->addWidget(clearWeights_, 0, 0);
  buttons->addWidget(clearLocks_, 1, 0);
  buttons->addWidget(invertLocks_, 1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(locked_);
  layout->addStretch(1);

  const QSettings settings;
  mode_->setCurrentIndex(std::clamp(settings.value(kModeKey, 0).toInt(), 0, mode_->count() - 1));
  value_->setValue(settings.value(kValueKey, 0.0).toDouble());
  const auto shown = kColoringNames.indexOf(settings.value(kColoringKey).toString());
  coloring_->setCurrentIndex(shown < 0 ? 0 : static_cast<int>(shown));

  auto updateValue = [this] { value_->setEnabled(mode() == PaintMode::Weight); };
  updateValue();
  connect(mode_, &QComboBox::currentIndexChanged, this,
          [](int index) { QSettings().setValue(kModeKey, index); });
  connect(value_, &QDoubleSpinBox::valueChanged, this,
          [](double value) { QSettings().setValue(kValueKey, value); });
  connect(coloring_, &QComboBox::currentIndexChanged, this,
          [](int index) { QSettings().setValue(kColoringKey, kColoringNames.value(index)); });
  connect(mode_, &QComboBox::currentIndexChanged, this, [this, updateValue] {
    updateValue();
    emit modeChanged(mode());
  });
  connect(coloring_, &QComboBox::currentIndexChanged, this,
          [this] { emit coloringChanged(coloring()); });
  connect(radius_, &QDoubleSpinBox::valueChanged, this, &MaskPanel::radiusChanged);
  connect(clearWeights_, &QPushButton::clicked, this, &MaskPanel::clearWeightsRequested);
  connect(clearLocks_, &QPushButton::clicked, this, &MaskPanel::clearLocksRequested);
  connect(invertLocks_, &QPushButton::clicked, this, &MaskPanel::invertLocksRequested);
  // Names to find them by (findChild), as a Designer form would give.
  mode_->setObjectName(QStringLiteral("paintMode"));
  value_->setObjectName(QStringLiteral("paintValue"));
  radius_->setObjectName(QStringLiteral("paintRadius"));
  coloring_->setObjectName(QStringLiteral("coloring"));
  clearWeights_->setObjectName(QStringLiteral("clearWeights"));
  clearLocks_->setObjectName(QStringLiteral("clearLocks"));
  invertLocks_->setObjectName(QStringLiteral("invertLocks"));
  locked_->setObjectName(QStringLiteral("locked"));
}

PaintMode MaskPanel::mode() const {
  return static_cast<PaintMode>(mode_->currentIndex());
}

void MaskPanel::setMode(PaintMode mode) {
  mode_->setCurrentIndex(static_cast<int>(mode));
}

double MaskPanel::value() const {
  return value_->value();
}

void MaskPanel::setValue(double value) {
  value_->setValue(value);
}

double MaskPanel::radius() const {
  return radius_->value();
}

void MaskPanel::setRadius(double radius) {
  const QSignalBlocker blocker(radius_);
  radius_->setValue(radius);
}

CenterColoring MaskPanel::coloring() const {
  return static_cast<CenterColoring>(coloring_->currentIndex());
}

void MaskPanel::setColoring(CenterColoring coloring) {
  coloring_->setCurrentIndex(static_cast<int>(coloring));
}

void MaskPanel::setLockedCount(int locked, int centers) {
  locked_->setText(tr("%1 of %2 centers locked").arg(locked).arg(centers));
}

void MaskPanel::addColoringActions(QMenu* menu) {
  auto* group = new QActionGroup(menu);
  for (int i = 0; i < coloring_->count(); ++i) {
    QAction* action = menu->addAction(coloring_->itemText(i));
    action->setCheckable(true);
    action->setChecked(i == coloring_->currentIndex());
    group->addAction(action);
    connect(action, &QAction::triggered, this, [this, i] { coloring_->setCurrentIndex(i); });
    connect(coloring_, &QComboBox::currentIndexChanged, action,
            [action, i](int index) { action->setChecked(index == i); });
  }
}

}  // namespace tvm
