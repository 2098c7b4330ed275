#include "widgets/brush_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <algorithm>

#include "pipeline/edit/falloff.h"
#include "pipeline/edit/time_window.h"
#include "ui_brush_panel.h"
#include "widgets/brush_preset_store.h"
#include "widgets/enum_combo.h"

namespace tvm {

namespace {

// The carry and surface-weight lists say what each method does; the others show their names.
QString carryLabel(CarryMethod method) {
  return method == CarryMethod::ChainedKabsch ? BrushPanel::tr("Chained Kabsch (frame to frame)")
                                              : BrushPanel::tr("Rigid (most affine)");
}

QString surfaceWeightsLabel(BindingWeights weights) {
  return weights == BindingWeights::LinearDistance ? BrushPanel::tr("Linear (1 − d/d_k)")
                                                   : BrushPanel::tr("Softmin");
}

const QString kPressureKey = QStringLiteral("tablet/pressureScales");

}  // namespace

BrushSettings withPressure(const BrushSettings& settings, PressureTarget target, double pressure) {
  // A pen touching lightly still does something: never below 5 %.
  const double p = std::clamp(pressure, 0.05, 1.0);
  BrushSettings scaled = settings;
  if (target == PressureTarget::Strength)
    scaled.brush.strength = static_cast<float>(settings.brush.strength * p);
  if (target == PressureTarget::Radius)
    scaled.brush.falloff.radius = settings.brush.falloff.radius * p;
  return scaled;
}

// The rows, ranges and tooltips are the form's (brush_panel.ui); the enum boxes' choices, the
// remembered pen pressure and the wiring are here.
BrushPanel::BrushPanel(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::BrushPanel>()) {
  ui_->setupUi(this);
  ui_->presetMessage->hide();
  addEnumItems(*ui_->falloff, falloffShapeNames());
  addEnumItems<CarryMethod>(*ui_->carry, carryMethodNames(), carryLabel);
  addEnumItems(*ui_->timeWindow, windowShapeNames());
  addEnumItems<BindingWeights>(*ui_->surfaceWeights, bindingWeightsNames(), surfaceWeightsLabel);
  ui_->pressure->setCurrentIndex(
      std::clamp(QSettings().value(kPressureKey, 1).toInt(), 0, ui_->pressure->count() - 1));
  connect(ui_->pressure, &QComboBox::currentIndexChanged, this,
          [](int index) { QSettings().setValue(kPressureKey, index); });

  askName_ = [this](const QString& title, const QString& suggested) {
    return QInputDialog::getText(this, title, tr("Preset name:"), QLineEdit::Normal, suggested);
  };
  confirm_ = [this](const QString& question) {
    return QMessageBox::question(this, tr("Brush presets"), question) == QMessageBox::Yes;
  };
  connect(ui_->preset, &QComboBox::activated, this,
          [this](int index) { choosePreset(ui_->preset->itemText(index)); });
  connect(ui_->savePreset, &QToolButton::clicked, this, &BrushPanel::savePresetAs);
  connect(ui_->renamePreset, &QToolButton::clicked, this, &BrushPanel::renamePreset);
  connect(ui_->deletePreset, &QToolButton::clicked, this, &BrushPanel::deletePreset);

  setSettings(shown_);
  auto edited = [this] { emitEdited(); };
  connect(ui_->falloff, &QComboBox::currentIndexChanged, this, edited);
  connect(ui_->brushRadius, &QDoubleSpinBox::valueChanged, this, edited);
  connect(ui_->strength, &QDoubleSpinBox::valueChanged, this, edited);
  connect(ui_->affinity, &QCheckBox::toggled, this, edited);
  connect(ui_->carry, &QComboBox::currentIndexChanged, this, edited);
  connect(ui_->carryNeighbors, &QSpinBox::valueChanged, this, edited);
  connect(ui_->timeWindow, &QComboBox::currentIndexChanged, this, edited);
  connect(ui_->timeWindowWidth, &QDoubleSpinBox::valueChanged, this, edited);
  connect(ui_->surfaceWeights, &QComboBox::currentIndexChanged, this, edited);
  connect(ui_->surfaceNeighbors, &QSpinBox::valueChanged, this, edited);

  loadPresets(std::make_unique<BrushPresetStore>(BrushPresetStore::builtInPath(),
                                                 BrushPresetStore::defaultUserPath()));
}

BrushPanel::~BrushPanel() = default;

QStringList BrushPanel::loadPresets(std::unique_ptr<BrushPresetStore> store) {
  presets_ = std::move(store);
  presets_->load();
  refreshPresets({});
  showPresetMessage(presets_->problems().join(QLatin1Char('\n')), true);
  return presets_->problems();
}

void BrushPanel::refreshPresets(const QString& select) {
  const QSignalBlocker blocker(ui_->preset);
  ui_->preset->clear();
  for (const BrushPreset& preset : presets_->presets()) {
    ui_->preset->addItem(preset.name);
    ui_->preset->setItemData(ui_->preset->count() - 1,
                             preset.builtIn ? tr("Shipped with TVM Studio") : tr("Your preset"),
                             Qt::ToolTipRole);
  }
  ui_->preset->setCurrentIndex(ui_->preset->findText(select));
  updateEnabled();
}

bool BrushPanel::choosePreset(const QString& name) {
  const BrushPreset* preset = presets_ ? presets_->find(name) : nullptr;
  if (!preset) return false;
  const BrushSettings applied = presets_->apply(*preset, settings());
  setSettings(applied);
  {
    const QSignalBlocker blocker(ui_->preset);
    ui_->preset->setCurrentIndex(ui_->preset->findText(name));
  }
  showPresetMessage({}, false);
  updateEnabled();
  emit settingsEdited(settings());
  return true;
}

bool BrushPanel::savePresetAs() {
  const QString current = ui_->preset->currentIndex() >= 0 ? ui_->preset->currentText() : QString();
  const BrushPreset* chosen = presets_->find(current);
  const QString name =
      askName_(tr("Save brush preset"), chosen && !chosen->builtIn ? current : QString());
  if (name.trimmed().isEmpty()) return false;
  QString error;
  if (!presets_->save(name, settings(), &error)) {
    showPresetMessage(error, true);
    return false;
  }
  refreshPresets(name.trimmed());
  showPresetMessage(tr("Saved \"%1\".").arg(name.trimmed()), false);
  return true;
}

bool BrushPanel::renamePreset() {
  const QString from = ui_->preset->currentIndex() >= 0 ? ui_->preset->currentText() : QString();
  if (from.isEmpty()) return false;
  const QString to = askName_(tr("Rename brush preset"), from);
  if (to.trimmed().isEmpty() || to.trimmed() == from) return false;
  QString error;
  if (!presets_->rename(from, to, &error)) {
    showPresetMessage(error, true);
    return false;
  }
  refreshPresets(to.trimmed());
  showPresetMessage({}, false);
  return true;
}

bool BrushPanel::deletePreset() {
  const QString name = ui_->preset->currentIndex() >= 0 ? ui_->preset->currentText() : QString();
  if (name.isEmpty() || !confirm_(tr("Delete the brush preset \"%1\"?").arg(name))) return false;
  QString error;
  if (!presets_->remove(name, &error)) {
    showPresetMessage(error, true);
    return false;
  }
  refreshPresets({});
  showPresetMessage(tr("Deleted \"%1\".").arg(name), false);
  return true;
}

void BrushPanel::showPresetMessage(const QString& message, bool problem) {
  ui_->presetMessage->setText(message);
  ui_->presetMessage->setStyleSheet(problem ? QStringLiteral("color: #d04040;") : QString());
  ui_->presetMessage->setVisible(!message.isEmpty());
}

PressureTarget BrushPanel::pressureTarget() const {
  switch (ui_->pressure->currentIndex()) {
    case 1:
      return PressureTarget::Strength;
    case 2:
      return PressureTarget::Radius;
    default:
      return PressureTarget::None;
  }
}

void BrushPanel::setPressureTarget(PressureTarget target) {
  ui_->pressure->setCurrentIndex(target == PressureTarget::Strength ? 1
                                 : target == PressureTarget::Radius ? 2
                                                                    : 0);
}

// The chosen preset stays shown while the settings are what it makes of them.
void BrushPanel::updatePresetSelection() {
  if (!presets_ || ui_->preset->currentIndex() < 0) return;
  const BrushPreset* chosen = presets_->find(ui_->preset->currentText());
  const BrushSettings current = settings();
  if (!chosen || !samePresetSettings(presets_->apply(*chosen, current), current)) {
    const QSignalBlocker blocker(ui_->preset);
    ui_->preset->setCurrentIndex(-1);
  }
}

void BrushPanel::setSurfaceFixed(bool fixed) {
  const QString why =
      fixed ? tr("Fixed while the sequence has edits (they were made with it); save and "
                 "reopen to change it")
            : QString();
  ui_->surfaceWeights->setEnabled(!fixed);
  ui_->surfaceNeighbors->setEnabled(!fixed);
  ui_->surfaceWeights->setToolTip(fixed ? why
                                        : tr("How each vertex weighs the centers it follows"));
  ui_->surfaceNeighbors->setToolTip(
      fixed ? why
            : tr("Centers each vertex follows; automatic: those within reach of its nearest "
                 "one. Applies to the session (rebuilt at once while nothing is edited)"));
}

void BrushPanel::setSettings(const BrushSettings& settings) {
  shown_ = settings;
  const QSignalBlocker b0(ui_->falloff), b1(ui_->brushRadius), b2(ui_->strength), b3(ui_->affinity),
      b4(ui_->carry), b5(ui_->carryNeighbors), b6(ui_->timeWindow), b7(ui_->timeWindowWidth),
      b8(ui_->surfaceWeights), b9(ui_->surfaceNeighbors);
  setCurrentEnum(*ui_->falloff, falloffShapeNames(), settings.brush.falloff.shape);
  ui_->brushRadius->setValue(settings.brush.falloff.radius);
  ui_->strength->setValue(settings.brush.strength);
  ui_->affinity->setChecked(settings.brush.affinityAware);
  setCurrentEnum(*ui_->carry, carryMethodNames(), settings.carry.method);
  ui_->carryNeighbors->setValue(settings.carry.neighbors);
  setCurrentEnum(*ui_->timeWindow, windowShapeNames(), settings.carry.window.shape);
  ui_->timeWindowWidth->setValue(settings.carry.window.halfWidth);
  setCurrentEnum(*ui_->surfaceWeights, bindingWeightsNames(), settings.surface.weights);
  ui_->surfaceNeighbors->setValue(settings.surface.neighbors);
  updatePresetSelection();
  updateEnabled();
}

BrushSettings BrushPanel::settings() const {
  BrushSettings s = shown_;
  s.brush.falloff.shape = currentEnum(*ui_->falloff, falloffShapeNames());
  s.brush.falloff.radius = ui_->brushRadius->value();
  s.brush.strength = static_cast<float>(ui_->strength->value());
  s.brush.affinityAware = ui_->affinity->isChecked();
  s.carry.method = currentEnum(*ui_->carry, carryMethodNames());
  s.carry.neighbors = ui_->carryNeighbors->value();
  s.carry.window.shape = currentEnum(*ui_->timeWindow, windowShapeNames());
  s.carry.window.halfWidth = ui_->timeWindowWidth->value();
  s.surface.weights = currentEnum(*ui_->surfaceWeights, bindingWeightsNames());
  s.surface.neighbors = ui_->surfaceNeighbors->value();
  return s;
}

void BrushPanel::emitEdited() {
  updatePresetSelection();
  updateEnabled();
  emit settingsEdited(settings());
}

void BrushPanel::updateEnabled() {
  ui_->brushRadius->setEnabled(currentEnum(*ui_->falloff, falloffShapeNames()) !=
                               FalloffShape::Constant);
  ui_->timeWindowWidth->setEnabled(currentEnum(*ui_->timeWindow, windowShapeNames()) !=
                                   WindowShape::All);
  const BrushPreset* chosen = presets_ && ui_->preset->currentIndex() >= 0
                                  ? presets_->find(ui_->preset->currentText())
                                  : nullptr;
  ui_->renamePreset->setEnabled(chosen && !chosen->builtIn);
  ui_->deletePreset->setEnabled(chosen && !chosen->builtIn);
}

}  // namespace tvm
