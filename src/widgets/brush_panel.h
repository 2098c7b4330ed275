#pragma once
// The brush dock: falloff shape and radius, strength, affinity-aware on/off, how the edit is
// carried to other frames (method, Kabsch neighbours) and the time window. It shows the
// model's settings (setSettings blocks its signals) and reports user edits as a whole.
#include <QWidget>

#include "pipeline/edit/brush.h"
#include "pipeline/edit/operation.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace tvm {

// Everything about a stroke except what it does: how it spreads and how it is carried.
struct BrushSettings {
  Brush brush;
  CarrySettings carry;
};

class BrushPanel : public QWidget {
  Q_OBJECT

 public:
  explicit BrushPanel(QWidget* parent = nullptr);

  void setSettings(const BrushSettings& settings);  // from the model: no signal back
  BrushSettings settings() const;

  QComboBox* falloffBox() const { return falloff_; }
  QDoubleSpinBox* radiusBox() const { return radius_; }
  QDoubleSpinBox* strengthBox() const { return strength_; }
  QCheckBox* affinityBox() const { return affinity_; }
  QComboBox* carryBox() const { return carry_; }
  QSpinBox* neighborsBox() const { return neighbors_; }
  QComboBox* windowBox() const { return window_; }
  QDoubleSpinBox* windowWidthBox() const { return windowWidth_; }

 signals:
  void settingsEdited(const tvm::BrushSettings& settings);

 private:
  void emitEdited();
  void updateEnabled();

  BrushSettings shown_;  // keeps what the panel does not edit (paint, locks, anisotropy)
  QComboBox* falloff_;
  QDoubleSpinBox* radius_;
  QDoubleSpinBox* strength_;
  QCheckBox* affinity_;
  QComboBox* carry_;
  QSpinBox* neighbors_;
  QComboBox* window_;
  QDoubleSpinBox* windowWidth_;
};

}  // namespace tvm
