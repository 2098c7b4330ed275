#include "app/gui/mask_painter.h"

#include <QSettings>
#include <algorithm>

#include "app/gui/edit_controller.h"
#include "app/gui/edit_input.h"
#include "app/gui/viewer_model.h"

namespace tvm {

namespace {

// The paint radius in mean center spacings: kept for the next start, it then means the same
// on a sequence in millimetres as on one in metres.
const QString kRadiusKey = QStringLiteral("paint/radiusSpacings");

}  // namespace

MaskPainter::MaskPainter(EditController& edit, ViewerModel& model, MaskPanel& panel,
                         QObject* parent)
    : QObject(parent), edit_(edit), model_(model), panel_(panel) {
  connect(&edit_, &EditController::sessionChanged, this, &MaskPainter::onSessionChanged);
  connect(&edit_, &EditController::brushChanged, this, &MaskPainter::updateCount);
  connect(&edit_.input(), &EditInput::toolChanged, this, &MaskPainter::viewChanged);
  connect(&panel_, &MaskPanel::coloringChanged, this, &MaskPainter::viewChanged);
  connect(&panel_, &MaskPanel::modeChanged, this, &MaskPainter::viewChanged);
  connect(&panel_, &MaskPanel::radiusChanged, this, &MaskPainter::viewChanged);
  connect(&panel_, &MaskPanel::radiusChanged, this, [this](double radius) {
    if (spacing_ > 0.0) QSettings().setValue(kRadiusKey, radius / spacing_);
  });
  connect(&panel_, &MaskPanel::clearWeightsRequested, this, &MaskPainter::clearWeights);
  connect(&panel_, &MaskPanel::clearLocksRequested, this, &MaskPainter::clearLocks);
  connect(&panel_, &MaskPanel::invertLocksRequested, this, &MaskPainter::invertLocks);
  onSessionChanged();
}

void MaskPainter::onSessionChanged() {
  // About one mean center spacing by default: a click paints a center and its nearest
  // neighbours; else as many spacings as the user last chose.
  if (const EditSession* session = edit_.session()) {
    // A session rebuilt for new surface settings (same spacing) keeps the user's radius.
    const double spacing = session->trajectoryAffinity().spacing();
    if (spacing > 0.0 && spacing != spacing_) {
      const double spacings = QSettings().value(kRadiusKey, 1.0).toDouble();
      panel_.setRadius((spacings >= 0.0 ? spacings : 1.0) * spacing);
    }
    spacing_ = spacing;
  }
  updateCount();
  emit viewChanged();
}

void MaskPainter::updateCount() {
  const int centers = edit_.session() ? edit_.session()->centerCount() : 0;
  const int locked = edit_.document() && !edit_.isBusy()
                         ? static_cast<int>(edit_.document()->mask().locked.size())
                         : 0;
  panel_.setLockedCount(locked, centers);
}

bool MaskPainter::paintAt(int center) {
  const Frame* frame = model_.frame();
  // Nothing is painted that is not shown (center_visibility.h).
  if (!edit_.canEdit() || !model_.centersVisible() || !frame || !frame->centers) return false;
  const Points& centers = *frame->centers;
  const int count = static_cast<int>(centers.rows());
  if (center < 0 || center >= count || count != edit_.session()->centerCount()) return false;
  const PaintMask& current = edit_.document()->mask();
  std::vector<float> weights = paintedWeights(current, count);
  std::vector<float> locks = lockFlags(current, count);
  const float radius = static_cast<float>(panel_.radius());
  const Eigen::RowVector3f at = centers.row(center);
  const PaintMode mode = panel_.mode();
  const float value = static_cast<float>(panel_.value());
  for (int i = 0; i < count; ++i) {
    // The picked center always, even with a radius of 0.
    if (i != center && (centers.row(i) - at).norm() > radius) continue;
    if (mode == PaintMode::Weight) {
      weights[static_cast<size_t>(i)] = value;
    } else {
      locks[static_cast<size_t>(i)] = mode == PaintMode::Lock ? 1.0f : 0.0f;
    }
  }
  PaintMask mask = current;
  QString label;
  if (mode == PaintMode::Weight) {
    mask.weights = std::move(weights);
    label = tr("Paint weights %1").arg(value);
  } else {
    mask.locked = lockedOf(locks);
    label = mode == PaintMode::Lock ? tr("Lock") : tr("Unlock");
  }
  // One undo step per press-drag-release (the controller merges until the drag ends).
  return edit_.input().paint(std::move(mask), label);
}

void MaskPainter::clearWeights() {
  if (!edit_.canEdit()) return;
  edit_.changeMask({{}, edit_.document()->mask().locked}, tr("Clear weights"));
}

void MaskPainter::clearLocks() {
  if (!edit_.canEdit()) return;
  edit_.changeMask({edit_.document()->mask().weights, {}}, tr("Clear locks"));
}

void MaskPainter::invertLocks() {
  if (!edit_.canEdit()) return;
  const PaintMask& mask = edit_.document()->mask();
  std::vector<float> locks = lockFlags(mask, edit_.session()->centerCount());
  for (float& lock : locks)
    lock = lock > 0.0f ? 0.0f : 1.0f;
  edit_.changeMask({mask.weights, lockedOf(locks)}, tr("Invert locks"));
}

CenterColoring MaskPainter::coloring() const {
  if (edit_.input().tool() == EditTool::Paint) {
    return panel_.mode() == PaintMode::Weight ? CenterColoring::PaintedWeights
                                              : CenterColoring::LockMask;
  }
  return panel_.coloring();
}

double MaskPainter::radius() const {
  return panel_.radius();
}

}  // namespace tvm
