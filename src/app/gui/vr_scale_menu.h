#pragma once
// View > VR scale: how big the scene stands in the headset. Automatic (true size when the
// bounding box is a plausible body height in metres, else fitted), true size (one unit is a
// metre) or fitted to a height the user sets (1.7 m unless changed). Remembered in QSettings;
// `tvm-studio --vr-scale` overrides it for one run. A change while in VR places the scene
// again in front of the viewer.
#include <QObject>
#include <QString>
#include <optional>

#include "widgets/xr/scene_placement.h"

class QAction;
class QActionGroup;
class QMenu;

namespace tvm {

class VrScaleMenu : public QObject {
  Q_OBJECT

 public:
  explicit VrScaleMenu(QObject* parent = nullptr);
  QMenu* menu() const { return menu_; }
  const PlacementSettings& settings() const { return settings_; }
  // Chooses and remembers; a fitted height must be positive and finite (else unchanged).
  void setSceneSize(SceneSize size);
  bool setFitHeight(double metres);
  // `auto`, `true` or a height in metres (fitted): the option's text, or nothing when it is
  // none of these.
  static std::optional<PlacementSettings> parse(const QString& text);
  // For one run, not remembered (the command line's choice).
  void override(const PlacementSettings& settings);

 signals:
  void changed(const PlacementSettings& settings);

 private:
  void askFitHeight();
  void apply(bool remember);
  void showChoice();

  PlacementSettings settings_;
  QMenu* menu_;
  QActionGroup* sizes_;
  QAction* automatic_;
  QAction* trueSize_;
  QAction* fitted_;
  QAction* fitHeightAction_;
};

}  // namespace tvm
