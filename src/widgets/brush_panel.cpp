#include "widgets/brush_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSignalBlocker>
#include <QSpinBox>
#include <algorithm>

#include "pipeline/edit/falloff.h"
#include "pipeline/edit/time_window.h"

namespace tvm {

namespace {

constexpr FalloffShape kShapes[] = {FalloffShape::Gaussian, FalloffShape::Wendland,
                                    FalloffShape::Hard, FalloffShape::Constant};
constexpr WindowShape kWindows[] = {WindowShape::All, WindowShape::Gaussian, WindowShape::Linear,
                                    WindowShape::SmoothBump};

QString text(std::string_view name) {
  return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

template <typename T, size_t N>
int indexOf(const T (&values)[N], T value) {
  for (size_t i = 0; i < N; ++i)
    if (values[i] == value) return static_cast<int>(i);
  return 0;
}

}  // namespace

BrushPanel::BrushPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  falloff_ = new QComboBox(this);
  for (FalloffShape shape : kShapes)
    falloff_->addItem(text(toString(shape)));
  falloff_->setToolTip(tr("How the weight falls with distance from the dragged center"));
  form->addRow(tr("Falloff"), falloff_);

  radius_ = new QDoubleSpinBox(this);
  radius_->setRange(0.0001, 1e5);
  radius_->setDecimals(4);
  radius_->setSingleStep(0.01);
  radius_->setToolTip(tr("Effect radius in scene units (Gaussian: weight 0.01 there)"));
  form->addRow(tr("Radius"), radius_);

  strength_ = new QDoubleSpinBox(this);
  strength_->setRange(0.0, 1.0);
  strength_->setSingleStep(0.05);
  form->addRow(tr("Strength"), strength_);

  affinity_ = new QCheckBox(tr("Affinity-aware"), this);
  affinity_->setToolTip(tr("Only centers that move with the dragged one over the sequence"));
  form->addRow(QString(), affinity_);

  carry_ = new QComboBox(this);
  carry_->addItem(tr("Published (frame to frame)"));
  carry_->addItem(tr("Rigid (most affine)"));
  form->addRow(tr("Carry"), carry_);

  neighbors_ = new QSpinBox(this);
  neighbors_->setRange(3, 256);
  neighbors_->setToolTip(tr("Kabsch neighbours that carry the edit to the other frames"));
  form->addRow(tr("Kabsch neighbours"), neighbors_);

  window_ = new QComboBox(this);
  for (WindowShape shape : kWindows)
    window_->addItem(text(toString(shape)));
  window_->setToolTip(tr("How strongly the edit reaches frames away from this one"));
  form->addRow(tr("Time window"), window_);

  windowWidth_ = new QDoubleSpinBox(this);
  windowWidth_->setRange(0.0, 1e5);
  windowWidth_->setDecimals(1);
  windowWidth_->setSuffix(tr(" frames"));
  form->addRow(tr("Half width"), windowWidth_);

  setSettings(shown_);
  auto edited = [this] { emitEdited(); };
  connect(falloff_, &QComboBox::currentIndexChanged, this, edited);
  connect(radius_, &QDoubleSpinBox::valueChanged, this, edited);
  connect(strength_, &QDoubleSpinBox::valueChanged, this, edited);
  connect(affinity_, &QCheckBox::toggled, this, edited);
  connect(carry_, &QComboBox::currentIndexChanged, this, edited);
  connect(neighbors_, &QSpinBox::valueChanged, this, edited);
  connect(window_, &QComboBox::currentIndexChanged, this, edited);
  connect(windowWidth_, &QDoubleSpinBox::valueChanged, this, edited);
}

void BrushPanel::setSettings(const BrushSettings& settings) {
  shown_ = settings;
  const QSignalBlocker b0(falloff_), b1(radius_), b2(strength_), b3(affinity_), b4(carry_),
      b5(neighbors_), b6(window_), b7(windowWidth_);
  falloff_->setCurrentIndex(indexOf(kShapes, settings.brush.falloff.shape));
  radius_->setValue(settings.brush.falloff.radius);
  strength_->setValue(settings.brush.strength);
  affinity_->setChecked(settings.brush.affinityAware);
  carry_->setCurrentIndex(settings.carry.method == CarryMethod::Rigid ? 1 : 0);
  neighbors_->setValue(settings.carry.neighbors);
  window_->setCurrentIndex(indexOf(kWindows, settings.carry.window.shape));
  windowWidth_->setValue(settings.carry.window.halfWidth);
  updateEnabled();
}

BrushSettings BrushPanel::settings() const {
  BrushSettings s = shown_;
  s.brush.falloff.shape = kShapes[std::max(0, falloff_->currentIndex())];
  s.brush.falloff.radius = radius_->value();
  s.brush.strength = static_cast<float>(strength_->value());
  s.brush.affinityAware = affinity_->isChecked();
  s.carry.method = carry_->currentIndex() == 1 ? CarryMethod::Rigid : CarryMethod::Published;
  s.carry.neighbors = neighbors_->value();
  s.carry.window.shape = kWindows[std::max(0, window_->currentIndex())];
  s.carry.window.halfWidth = windowWidth_->value();
  return s;
}

void BrushPanel::emitEdited() {
  updateEnabled();
  emit settingsEdited(settings());
}

void BrushPanel::updateEnabled() {
  radius_->setEnabled(falloff_->currentIndex() != indexOf(kShapes, FalloffShape::Constant));
  windowWidth_->setEnabled(window_->currentIndex() != indexOf(kWindows, WindowShape::All));
}

}  // namespace tvm
