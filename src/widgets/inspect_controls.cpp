#include "widgets/inspect_controls.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "pipeline/quality/frame_figure_words.h"

namespace tvm {

namespace {

QString qstr(std::string_view text) {
  return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

QDoubleSpinBox* valueBox(QWidget* parent, const QString& name, const QString& tip) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setDecimals(4);
  box->setRange(0.0, 1e6);
  box->setSingleStep(0.01);
  box->setKeyboardTracking(false);
  box->setToolTip(tip);
  return box;
}

}  // namespace

InspectControls::InspectControls(QWidget* parent) : QWidget(parent) {
  metric_ = new QComboBox(this);
  metric_->setObjectName(QStringLiteral("inspectMetric"));
  metric_->setToolTip(tr("The per-center metric the centers, the plots and the outliers show"));
  min_ = valueBox(this, QStringLiteral("rangeMin"), tr("|value| drawn in the lowest colour"));
  max_ = valueBox(this, QStringLiteral("rangeMax"),
                  tr("|value| drawn in the top colour (and everything above it)"));
  threshold_ = valueBox(this, QStringLiteral("threshold"), qstr(words::kThreshold));
  resetRange_ = new QPushButton(tr("Reset"), this);
  resetRange_->setObjectName(QStringLiteral("resetRange"));
  resetRange_->setToolTip(
      tr("Range 0 … the 95th percentile of the centers' worst values; threshold the same"));
  trail_ = new QCheckBox(tr("Trail of the selected center"), this);
  trail_->setObjectName(QStringLiteral("showTrail"));
  trail_->setChecked(true);
  trail_->setToolTip(tr("Its trajectory around the current frame, blue early to red late"));
  trailWindow_ = new QSpinBox(this);
  trailWindow_->setObjectName(QStringLiteral("trailWindow"));
  trailWindow_->setRange(1, 1000);
  trailWindow_->setValue(15);
  trailWindow_->setPrefix(tr("± "));
  trailWindow_->setSuffix(tr(" frames"));
  cell_ = new QCheckBox(tr("Voxel cell of the selected center"), this);
  cell_->setObjectName(QStringLiteral("showCell"));
  cell_->setChecked(true);
  cell_->setToolTip(
      tr("The voxels of the current frame's volume nearer to it than to any other center"));
  meshDistance_ = new QCheckBox(tr("Surface by distance to the nearest center"), this);
  meshDistance_->setObjectName(QStringLiteral("meshByDistance"));
  meshDistance_->setToolTip(
      tr("Each vertex coloured by how far the nearest center is: where "
         "the surface is far from every center, edits carry poorly"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("inspectProgress"));
  progress_->setRange(0, 1000);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("inspectCancel"));
  cancel_->setToolTip(tr("Stop measuring; nothing is cached"));
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("inspectStatus"));
  status_->setWordWrap(true);

  auto* range = new QHBoxLayout;
  range->addWidget(min_);
  range->addWidget(new QLabel(tr("to"), this));
  range->addWidget(max_);
  range->addWidget(resetRange_);
  auto* trail = new QHBoxLayout;
  trail->addWidget(trail_);
  trail->addWidget(trailWindow_);
  auto* busy = new QHBoxLayout;
  busy->addWidget(progress_, 1);
  busy->addWidget(cancel_);
  auto* form = new QFormLayout;
  form->addRow(tr("Colour by"), metric_);
  form->addRow(tr("Range"), range);
  form->addRow(tr("Threshold"), threshold_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(trail);
  layout->addWidget(cell_);
  layout->addWidget(meshDistance_);
  layout->addLayout(busy);
  layout->addWidget(status_);
  layout->addStretch(1);
  setBusy(false);

  connect(metric_, &QComboBox::activated, this, [this] { emit metricChosen(metric()); });
  for (QDoubleSpinBox* box : {min_, max_, threshold_})
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] { emit coloringEdited(); });
  connect(resetRange_, &QPushButton::clicked, this, &InspectControls::resetRangeRequested);
  connect(cancel_, &QPushButton::clicked, this, &InspectControls::cancelRequested);
  for (QCheckBox* box : {trail_, cell_, meshDistance_})
    connect(box, &QCheckBox::toggled, this, &InspectControls::displayEdited);
  connect(trailWindow_, &QSpinBox::valueChanged, this, &InspectControls::displayEdited);
}

void InspectControls::setMetrics(const std::vector<CenterMetric>& available) {
  const QSignalBlocker blocker(metric_);
  const int chosen = metric_->currentData().isValid() ? metric_->currentData().toInt() : -1;
  metric_->clear();
  for (CenterMetric m : available) {
    metric_->addItem(qstr(info(m).label), index(m));
    metric_->setItemData(metric_->count() - 1, qstr(info(m).explanation), Qt::ToolTipRole);
  }
  const int found = metric_->findData(chosen);
  if (found >= 0) metric_->setCurrentIndex(found);
}

CenterMetric InspectControls::metric() const {
  const QVariant data = metric_->currentData();
  return data.isValid() ? static_cast<CenterMetric>(data.toInt()) : CenterMetric::Uniformity;
}

void InspectControls::setMetric(CenterMetric metric) {
  const QSignalBlocker blocker(metric_);
  const int found = metric_->findData(index(metric));
  if (found >= 0) metric_->setCurrentIndex(found);
  metric_->setToolTip(qstr(info(metric).explanation));
}

void InspectControls::setColoring(const MetricColoring& coloring) {
  const QSignalBlocker a(min_), b(max_), c(threshold_);
  min_->setValue(coloring.min);
  max_->setValue(coloring.max);
  threshold_->setValue(coloring.threshold);
}

MetricColoring InspectControls::coloring() const {
  return {min_->value(), max_->value(), threshold_->value()};
}

void InspectControls::setBusy(bool busy) {
  progress_->setVisible(busy);
  cancel_->setVisible(busy);
  if (busy) progress_->setValue(0);
}

void InspectControls::setProgress(double fraction, const QString& stage) {
  progress_->setValue(static_cast<int>(fraction * 1000.0));
  if (!stage.isEmpty()) progress_->setFormat(stage + QStringLiteral(" %p%"));
}

void InspectControls::setStatus(const QString& status) {
  status_->setText(status);
}

bool InspectControls::showsTrail() const {
  return trail_->isChecked();
}

bool InspectControls::showsCell() const {
  return cell_->isChecked();
}

bool InspectControls::colorsMeshByDistance() const {
  return meshDistance_->isChecked();
}

int InspectControls::trailHalfWindow() const {
  return trailWindow_->value();
}

}  // namespace tvm
