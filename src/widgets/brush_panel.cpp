#include "widgets/brush_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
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

// The preset box with its buttons, and the line under it that says why a preset was refused.
void BrushPanel::addPresetRows(QFormLayout& form) {
  preset_ = new QComboBox(this);
  preset_->setPlaceholderText(tr("Custom"));
  preset_->setToolTip(tr("Named brush settings: the shipped ones and your own"));
  preset_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  preset_->setMinimumContentsLength(12);
  auto button = [this](const QString& text, const QString& tip) {
    auto* b = new QToolButton(this);
    b->setText(text);
    b->setToolTip(tip);
    return b;
  };
  savePreset_ = button(tr("Save…"), tr("Save these settings as a preset of your own"));
  renamePreset_ = button(tr("Rename…"), tr("Rename the chosen preset of your own"));
  deletePreset_ = button(tr("Delete"), tr("Delete the chosen preset of your own"));
  auto* presetRow = new QHBoxLayout;
  presetRow->setSpacing(2);
  presetRow->addWidget(preset_, 1);
  for (QToolButton* b : {savePreset_, renamePreset_, deletePreset_})
    presetRow->addWidget(b);
  form.addRow(tr("Preset"), presetRow);
  presetMessage_ = new QLabel(this);
  presetMessage_->setWordWrap(true);
  presetMessage_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  presetMessage_->hide();
  form.addRow(presetMessage_);
}

// Long but flat: one form row per setting.
void BrushPanel::addSettingRows(QFormLayout& form) {
  falloff_ = new QComboBox(this);
  addEnumItems(*falloff_, falloffShapeNames());
  falloff_->setToolTip(tr("How the weight falls with distance from the dragged center"));
  form.addRow(tr("Falloff"), falloff_);

  radius_ = new QDoubleSpinBox(this);
  radius_->setRange(0.0001, 1e5);
  radius_->setDecimals(4);
  radius_->setSingleStep(0.01);
  radius_->setToolTip(tr("Effect radius in scene units (Gaussian: weight 0.01 there)"));
  form.addRow(tr("Radius"), radius_);

  strength_ = new QDoubleSpinBox(this);
  strength_->setRange(0.0, 1.0);
  strength_->setSingleStep(0.05);
  form.addRow(tr("Strength"), strength_);

  affinity_ = new QCheckBox(tr("Affinity-aware"), this);
  affinity_->setToolTip(tr("Only centers that move with the dragged one over the sequence"));
  form.addRow(QString(), affinity_);

  carry_ = new QComboBox(this);
  addEnumItems<CarryMethod>(*carry_, carryMethodNames(), carryLabel);
  form.addRow(tr("Carry"), carry_);

  neighbors_ = new QSpinBox(this);
  neighbors_->setRange(3, 256);
  neighbors_->setToolTip(tr("Kabsch neighbours that carry the edit to the other frames"));
  form.addRow(tr("Kabsch neighbours"), neighbors_);

  window_ = new QComboBox(this);
  addEnumItems(*window_, windowShapeNames());
  window_->setToolTip(tr("How strongly the edit reaches frames away from this one"));
  form.addRow(tr("Time window"), window_);

  windowWidth_ = new QDoubleSpinBox(this);
  windowWidth_->setRange(0.0, 1e5);
  windowWidth_->setDecimals(1);
  windowWidth_->setSuffix(tr(" frames"));
  form.addRow(tr("Half width"), windowWidth_);

  surfaceWeights_ = new QComboBox(this);
  addEnumItems<BindingWeights>(*surfaceWeights_, bindingWeightsNames(), surfaceWeightsLabel);
  surfaceWeights_->setToolTip(tr("How each vertex weighs the centers it follows"));
  form.addRow(tr("Surface weights"), surfaceWeights_);
  surfaceNeighbors_ = new QSpinBox(this);
  surfaceNeighbors_->setRange(0, 64);
  surfaceNeighbors_->setSpecialValueText(tr("automatic"));
  surfaceNeighbors_->setToolTip(
      tr("Centers each vertex follows; automatic: those within reach of its nearest one. "
         "Applies to the session (rebuilt at once while nothing is edited)"));
  form.addRow(tr("Surface neighbours"), surfaceNeighbors_);

  pressure_ = new QComboBox(this);
  pressure_->addItem(tr("Nothing"));
  pressure_->addItem(tr("Strength"));
  pressure_->addItem(tr("Radius"));
  pressure_->setToolTip(
      tr("What a tablet pen's pressure scales while dragging (a mouse "
         "always drags at full strength and radius)"));
  pressure_->setCurrentIndex(
      std::clamp(QSettings().value(kPressureKey, 1).toInt(), 0, pressure_->count() - 1));
  form.addRow(tr("Pen pressure"), pressure_);
  connect(pressure_, &QComboBox::currentIndexChanged, this,
          [](int index) { QSettings().setValue(kPressureKey, index); });
}

BrushPanel::BrushPanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  addPresetRows(*form);
  addSettingRows(*form);
  askName_ = [this](const QString& title, const QString& suggested) {
    return QInputDialog::getText(this, title, tr("Preset name:"), QLineEdit::Normal, suggested);
  };
  confirm_ = [this](const QString& question) {
    return QMessageBox::question(this, tr("Brush presets"), question) == QMessageBox::Yes;
  };
  connect(preset_, &QComboBox::activated, this,
          [this](int index) { choosePreset(preset_->itemText(index)); });
  connect(savePreset_, &QToolButton::clicked, this, &BrushPanel::savePresetAs);
  connect(renamePreset_, &QToolButton::clicked, this, &BrushPanel::renamePreset);
  connect(deletePreset_, &QToolButton::clicked, this, &BrushPanel::deletePreset);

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
  connect(surfaceWeights_, &QComboBox::currentIndexChanged, this, edited);
  connect(surfaceNeighbors_, &QSpinBox::valueChanged, this, edited);

  loadPresets(std::make_unique<BrushPresetStore>(BrushPresetStore::builtInPath(),
                                                 BrushPresetStore::defaultUserPath()));
  // Names to find them by (findChild), as a Designer form would give.
  falloff_->setObjectName(QStringLiteral("falloff"));
  radius_->setObjectName(QStringLiteral("brushRadius"));
  strength_->setObjectName(QStringLiteral("strength"));
  affinity_->setObjectName(QStringLiteral("affinity"));
  carry_->setObjectName(QStringLiteral("carry"));
  neighbors_->setObjectName(QStringLiteral("carryNeighbors"));
  window_->setObjectName(QStringLiteral("timeWindow"));
  windowWidth_->setObjectName(QStringLiteral("timeWindowWidth"));
  surfaceWeights_->setObjectName(QStringLiteral("surfaceWeights"));
  surfaceNeighbors_->setObjectName(QStringLiteral("surfaceNeighbors"));
  preset_->setObjectName(QStringLiteral("preset"));
  savePreset_->setObjectName(QStringLiteral("savePreset"));
  renamePreset_->setObjectName(QStringLiteral("renamePreset"));
  deletePreset_->setObjectName(QStringLiteral("deletePreset"));
  presetMessage_->setObjectName(QStringLiteral("presetMessage"));
  pressure_->setObjectName(QStringLiteral("pressure"));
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
  const QSignalBlocker blocker(preset_);
  preset_->clear();
  for (const BrushPreset& preset : presets_->presets()) {
    preset_->addItem(preset.name);
    preset_->setItemData(preset_->count() - 1,
                         preset.builtIn ? tr("Shipped with TVM Studio") : tr("Your preset"),
                         Qt::ToolTipRole);
  }
  preset_->setCurrentIndex(preset_->findText(select));
  updateEnabled();
}

bool BrushPanel::choosePreset(const QString& name) {
  const BrushPreset* preset = presets_ ? presets_->find(name) : nullptr;
  if (!preset) return false;
  const BrushSettings applied = presets_->apply(*preset, settings());
  setSettings(applied);
  {
    const QSignalBlocker blocker(preset_);
    preset_->setCurrentIndex(preset_->findText(name));
  }
  showPresetMessage({}, false);
  updateEnabled();
  emit settingsEdited(settings());
  return true;
}

bool BrushPanel::savePresetAs() {
  const QString current = preset_->currentIndex() >= 0 ? preset_->currentText() : QString();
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
  const QString from = preset_->currentIndex() >= 0 ? preset_->currentText() : QString();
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
  const QString name = preset_->currentIndex() >= 0 ? preset_->currentText() : QString();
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
  presetMessage_->setText(message);
  presetMessage_->setStyleSheet(problem ? QStringLiteral("color: #d04040;") : QString());
  presetMessage_->setVisible(!message.isEmpty());
}

PressureTarget BrushPanel::pressureTarget() const {
  switch (pressure_->currentIndex()) {
    case 1:
      return PressureTarget::Strength;
    case 2:
      return PressureTarget::Radius;
    default:
      return PressureTarget::None;
  }
}

void BrushPanel::setPressureTarget(PressureTarget target) {
  pressure_->setCurrentIndex(target == PressureTarget::Strength ? 1
                             : target == PressureTarget::Radius ? 2
                                                                : 0);
}

// The chosen preset stays shown while the settings are what it makes of them.
void BrushPanel::updatePresetSelection() {
  if (!presets_ || preset_->currentIndex() < 0) return;
  const BrushPreset* chosen = presets_->find(preset_->currentText());
  const BrushSettings current = settings();
  if (!chosen || !samePresetSettings(presets_->apply(*chosen, current), current)) {
    const QSignalBlocker blocker(preset_);
    preset_->setCurrentIndex(-1);
  }
}

void BrushPanel::setSurfaceFixed(bool fixed) {
  const QString why =
      fixed ? tr("Fixed while the sequence has edits (they were made with it); save and "
                 "reopen to change it")
            : QString();
  surfaceWeights_->setEnabled(!fixed);
  surfaceNeighbors_->setEnabled(!fixed);
  surfaceWeights_->setToolTip(fixed ? why : tr("How each vertex weighs the centers it follows"));
  surfaceNeighbors_->setToolTip(
      fixed ? why
            : tr("Centers each vertex follows; automatic: those within reach of its nearest "
                 "one. Applies to the session (rebuilt at once while nothing is edited)"));
}

void BrushPanel::setSettings(const BrushSettings& settings) {
  shown_ = settings;
  const QSignalBlocker b0(falloff_), b1(radius_), b2(strength_), b3(affinity_), b4(carry_),
      b5(neighbors_), b6(window_), b7(windowWidth_), b8(surfaceWeights_), b9(surfaceNeighbors_);
  setCurrentEnum(*falloff_, falloffShapeNames(), settings.brush.falloff.shape);
  radius_->setValue(settings.brush.falloff.radius);
  strength_->setValue(settings.brush.strength);
  affinity_->setChecked(settings.brush.affinityAware);
  setCurrentEnum(*carry_, carryMethodNames(), settings.carry.method);
  neighbors_->setValue(settings.carry.neighbors);
  setCurrentEnum(*window_, windowShapeNames(), settings.carry.window.shape);
  windowWidth_->setValue(settings.carry.window.halfWidth);
  setCurrentEnum(*surfaceWeights_, bindingWeightsNames(), settings.surface.weights);
  surfaceNeighbors_->setValue(settings.surface.neighbors);
  updatePresetSelection();
  updateEnabled();
}

BrushSettings BrushPanel::settings() const {
  BrushSettings s = shown_;
  s.brush.falloff.shape = currentEnum(*falloff_, falloffShapeNames());
  s.brush.falloff.radius = radius_->value();
  s.brush.strength = static_cast<float>(strength_->value());
  s.brush.affinityAware = affinity_->isChecked();
  s.carry.method = currentEnum(*carry_, carryMethodNames());
  s.carry.neighbors = neighbors_->value();
  s.carry.window.shape = currentEnum(*window_, windowShapeNames());
  s.carry.window.halfWidth = windowWidth_->value();
  s.surface.weights = currentEnum(*surfaceWeights_, bindingWeightsNames());
  s.surface.neighbors = surfaceNeighbors_->value();
  return s;
}

void BrushPanel::emitEdited() {
  updatePresetSelection();
  updateEnabled();
  emit settingsEdited(settings());
}

void BrushPanel::updateEnabled() {
  radius_->setEnabled(currentEnum(*falloff_, falloffShapeNames()) != FalloffShape::Constant);
  windowWidth_->setEnabled(currentEnum(*window_, windowShapeNames()) != WindowShape::All);
  const BrushPreset* chosen =
      presets_ && preset_->currentIndex() >= 0 ? presets_->find(preset_->currentText()) : nullptr;
  renamePreset_->setEnabled(chosen && !chosen->builtIn);
  deletePreset_->setEnabled(chosen && !chosen->builtIn);
}

}  // namespace tvm
