#pragma once
// The editing docks on the right and the Tools toolbar: Brush (brush_panel.h, with what a
// pen's pressure scales), History (one row per step; a click goes to that state), Paint (the
// mask painter's choices, a tab beside History that the paint tool raises) and Transform
// (typed values). They show the EditController's state and send the user's changes to it;
// their toggles and the centers' colour-by choice go into the View menu.
#include <QObject>

class QDockWidget;
class QMainWindow;
class QMenu;

namespace tvm {

class BrushPanel;
class EditController;
class EditToolActions;
class HistoryPanel;
class MaskPainter;
class MaskPanel;
class PenPressureBrush;
class TransformDock;
class ViewerModel;
class VtkViewport;

class EditDocks : public QObject {
  Q_OBJECT

 public:
  EditDocks(QMainWindow& window, EditController& edit, ViewerModel& model, VtkViewport& viewport,
            const EditToolActions& tools);

  const MaskPainter& painter() const { return *painter_; }
  // Paints around a center of the current frame (mask_painter.h), for the viewport's input.
  bool paintAt(int center);
  void addToViewMenu(QMenu* view) const;
  void updateEnabled();

 signals:
  // The overlay's quantity or radius may have changed (the paint tool, the colour-by choice).
  void overlayChanged();

 private:
  void connectEditing();

  EditController& edit_;
  BrushPanel* brushPanel_;
  HistoryPanel* historyPanel_;
  MaskPanel* maskPanel_;
  MaskPainter* painter_;
  PenPressureBrush* pen_;
  TransformDock* transform_;
  QDockWidget *brushDock_, *historyDock_, *paintDock_;
};

}  // namespace tvm
