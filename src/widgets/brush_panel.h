#pragma once
// The brush dock: falloff shape and radius, strength, affinity-aware on/off, how the edit is
// carried to other frames (method, Kabsch neighbours) and the time window, the surface
// weighting and neighbours; named presets
// (brush_preset_store.h) with save, rename and delete; what a tablet pen's pressure scales.
// It shows the model's settings (setSettings blocks its signals) and reports user edits as
// a whole; choosing a preset is such an edit.
#include <QWidget>
#include <functional>
#include <memory>

#include "pipeline/edit/brush_settings.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QSpinBox;
class QToolButton;

namespace tvm {

class BrushPresetStore;

// What a pen's pressure p ∈ (0, 1] scales while it drags: nothing, the strength or the
// radius (× p); a mouse always drags with the settings as they are.
enum class PressureTarget { None, Strength, Radius };
BrushSettings withPressure(const BrushSettings& settings, PressureTarget target, double pressure);

class BrushPanel : public QWidget {
  Q_OBJECT

 public:
  explicit BrushPanel(QWidget* parent = nullptr);
  ~BrushPanel() override;

  // Reads the presets (the default store: the shipped file and the user's config folder;
  // tests pass their own). Problems show in the panel and are returned.
  QStringList loadPresets(std::unique_ptr<BrushPresetStore> store);
  BrushPresetStore* presetStore() const { return presets_.get(); }
  // Applies the preset (as the user choosing it would); false for an unknown name.
  bool choosePreset(const QString& name);
  // Asks for a name (QInputDialog by default; tests answer themselves): empty cancels.
  using NameAsker = std::function<QString(const QString& title, const QString& suggested)>;
  void setNameAsker(NameAsker asker) { askName_ = std::move(asker); }
  // Asks before deleting (a QMessageBox by default).
  using Confirmer = std::function<bool(const QString& question)>;
  void setConfirmer(Confirmer confirm) { confirm_ = std::move(confirm); }
  // The buttons' actions: save the shown settings as a new or updated preset, rename or
  // delete the chosen user preset. False (with the reason shown) when refused.
  bool savePresetAs();
  bool renamePreset();
  bool deletePreset();

  PressureTarget pressureTarget() const;
  void setPressureTarget(PressureTarget target);  // also kept in QSettings

  void setSettings(const BrushSettings& settings);  // from the model: no signal back
  BrushSettings settings() const;

  // The surface binding belongs to the editing session: once a sequence has edits they were
  // made with it, so its boxes are shown read-only until the sequence is reopened.
  void setSurfaceFixed(bool fixed);

 signals:
  void settingsEdited(const tvm::BrushSettings& settings);

 private:
  void addPresetRows(QFormLayout& form);
  void addSettingRows(QFormLayout& form);
  void emitEdited();
  void updateEnabled();
  void refreshPresets(const QString& select);
  void updatePresetSelection();
  void showPresetMessage(const QString& message, bool problem);

  BrushSettings shown_;  // keeps what the panel does not edit (paint, locks, anisotropy)
  QComboBox* falloff_;
  QDoubleSpinBox* radius_;
  QDoubleSpinBox* strength_;
  QCheckBox* affinity_;
  QComboBox* carry_;
  QSpinBox* neighbors_;
  QComboBox* window_;
  QDoubleSpinBox* windowWidth_;
  QComboBox* surfaceWeights_;
  QSpinBox* surfaceNeighbors_;
  QComboBox* preset_;
  QToolButton* savePreset_;
  QToolButton* renamePreset_;
  QToolButton* deletePreset_;
  QLabel* presetMessage_;
  QComboBox* pressure_;
  std::unique_ptr<BrushPresetStore> presets_;
  NameAsker askName_;
  Confirmer confirm_;
};

}  // namespace tvm
