#include "widgets/transform_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <cmath>

namespace tvm {

namespace {

QDoubleSpinBox* numberBox(QWidget* parent, double low, double high, int decimals) {
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setKeyboardTracking(false);
  box->setAccelerated(true);
  return box;
}

// QDoubleSpinBox::setValue repaints even when the value stays; the panel is refreshed on
// every frame change during playback, and any repainted widget makes Qt upload the window
// image around it.
void setShown(QDoubleSpinBox* box, double value) {
  const double scale = std::pow(10.0, box->decimals());
  if (box->value() == std::round(value * scale) / scale) return;
  const QSignalBlocker blocker(box);
  box->setValue(value);
}

}  // namespace

TransformPanel::TransformPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  pages_ = new QStackedWidget(this);

  auto* move = new QWidget(pages_);
  auto* moveForm = new QFormLayout(move);
  const double big = 1e6;
  const char* names[3] = {"X", "Y", "Z"};
  for (int a = 0; a < 3; ++a) {
    translation_[a] = numberBox(move, -big, big, 4);
    translation_[a]->setSingleStep(0.01);
    moveForm->addRow(tr("Move %1").arg(QLatin1String(names[a])), translation_[a]);
  }
  pages_->addWidget(move);

  auto* rotate = new QWidget(pages_);
  auto* rotateForm = new QFormLayout(rotate);
  angle_ = numberBox(rotate, -3600.0, 3600.0, 2);
  angle_->setSuffix(QStringLiteral("°"));
  rotateForm->addRow(tr("Angle"), angle_);
  axis_ = new QComboBox(rotate);
  axis_->addItems({tr("X"), tr("Y"), tr("Z"), tr("View")});
  axis_->setToolTip(tr("The axis through the pivot; View points at the viewer"));
  rotateForm->addRow(tr("Axis"), axis_);
  pages_->addWidget(rotate);

  auto* scale = new QWidget(pages_);
  auto* scaleForm = new QFormLayout(scale);
  factor_ = numberBox(scale, 0.01, 100.0, 4);
  factor_->setSingleStep(0.05);
  factor_->setValue(1.0);
  scaleForm->addRow(tr("Factor"), factor_);
  pages_->addWidget(scale);

  target_ = new QLabel(this);
  target_->setWordWrap(true);
  apply_ = new QPushButton(tr("Apply"), this);
  apply_->setToolTip(tr("Apply the typed values to the selected center as one edit"));
  layout->addWidget(pages_);
  layout->addWidget(target_);
  layout->addWidget(apply_);
  layout->addStretch(1);
  connect(apply_, &QPushButton::clicked, this, [this] { emit applyRequested(values()); });
  setValues({});
  setTarget(tr("Select a center"), false);
}

void TransformPanel::setTool(EditTool tool) {
  tool_ = tool;
  pages_->setCurrentIndex(static_cast<int>(tool));
}

void TransformPanel::setValues(const TransformValues& v) {
  for (int a = 0; a < 3; ++a)
    setShown(translation_[a], v.translation[a]);
  setShown(angle_, v.angleDegrees);
  {
    const QSignalBlocker blocker(axis_);
    axis_->setCurrentIndex(static_cast<int>(v.axis));
  }
  setShown(factor_, v.factor);
  setTool(v.tool);
}

void TransformPanel::setTarget(const QString& text, bool canApply) {
  target_->setText(text);
  apply_->setEnabled(canApply);
}

TransformValues TransformPanel::values() const {
  TransformValues v;
  v.tool = tool_;
  for (int a = 0; a < 3; ++a)
    v.translation[a] = static_cast<float>(translation_[a]->value());
  v.angleDegrees = static_cast<float>(angle_->value());
  v.axis = static_cast<TransformValues::Axis>(axis_->currentIndex());
  v.factor = static_cast<float>(factor_->value());
  return v;
}

}  // namespace tvm
