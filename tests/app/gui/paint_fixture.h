#pragma once
// The paint tool's tests in a real window: a sphere sequence with 60 centers, and clicks,
// drags and tool keys as a user gives them.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QTest>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "app/gui/editing_fixture.h"
#include "app/gui/main_window.h"
#include "widgets/centers_presenter.h"
#include "widgets/mask_panel.h"
#include "widgets/sample_sequence.h"

namespace tvm::test {

inline bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0);
}

inline bool sameBits(const std::vector<Points>& a, const std::vector<Points>& b) {
  if (a.size() != b.size()) return false;
  for (size_t f = 0; f < a.size(); ++f)
    if (!sameBits(a[f], b[f])) return false;
  return true;
}

class PaintFixture : public EditingFixture {
 protected:
  void openSpheres() {
    SphereSequenceOptions options;
    options.centers = 60;
    sequence_ = makeSphereSequence(options);
    open(sequence_);
    window_.model().setMeshOpacity(0.0);
  }
  // Clicks (press and release without moving) on center k where it projects.
  void click(int k) {
    const QPointF at = screenPosition(k);
    sendMouse(QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    sendMouse(QEvent::MouseButtonRelease, at, Qt::NoButton, Qt::LeftButton);
  }
  // A center other than k, nearest to it, that picks itself at its screen position.
  int pickableNeighbour(int k) {
    const Points& centers = *window_.model().frame()->centers;
    int best = -1;
    float nearest = std::numeric_limits<float>::max();
    for (int i = 0; i < centers.rows(); ++i) {
      if (i == k) continue;
      const QPointF at = screenPosition(i);
      const int picked = window_.centersPresenter().pick(
          static_cast<int>(std::lround(at.x())),
          viewport().height() - 1 - static_cast<int>(std::lround(at.y())));
      const float d = (centers.row(i) - centers.row(k)).norm();
      if (picked == i && d < nearest) nearest = d, best = i;
    }
    return best;
  }
  MaskPanel& panel() { return *window_.findChild<MaskPanel*>("maskPanel"); }
  // Brute force: `value` for every center of frame 0 within `radius` of center k, else 1.
  std::vector<float> weightsAround(int k, double radius, float value) const {
    const Points& c = *sequence_.frames[0].centers;
    std::vector<float> weights(static_cast<size_t>(c.rows()), 1.0f);
    for (int i = 0; i < c.rows(); ++i)
      if ((c.row(i) - c.row(k)).cast<double>().norm() <= radius)
        weights[static_cast<size_t>(i)] = value;
    return weights;
  }
  // Switches the tool with its shortcut, as a user would (shortcuts need the window active).
  void pressToolKey(Qt::Key key) {
    window_.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&window_));
    QTest::keyClick(&window_, key);
  }

  Sequence sequence_;
};

}  // namespace tvm::test
