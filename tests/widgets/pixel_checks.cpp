#include "widgets/pixel_checks.h"

#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "widgets/vtk_viewport.h"

namespace tvm::test {

QPoint projectToImage(VtkViewport& viewport, const Eigen::Vector3d& world, const QImage& image) {
  vtkRenderer* renderer = viewport.renderer();
  renderer->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
  renderer->WorldToDisplay();
  double display[3];
  renderer->GetDisplayPoint(display);
  // VTK's display coordinates start at the bottom-left pixel, the image's at the top-left.
  return QPoint(static_cast<int>(std::floor(display[0])),
                image.height() - 1 - static_cast<int>(std::floor(display[1])));
}

bool differs(const QColor& a, const QColor& b, int tolerance) {
  return std::abs(a.red() - b.red()) > tolerance || std::abs(a.green() - b.green()) > tolerance ||
         std::abs(a.blue() - b.blue()) > tolerance;
}

bool nearForeground(const QImage& image, QPoint p, const QColor& background) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const QPoint q = p + QPoint(dx, dy);
      if (image.rect().contains(q) && differs(image.pixelColor(q), background)) return true;
    }
  }
  return false;
}

bool sameHue(const QColor& seen, const QColor& expected, int degrees) {
  if (seen.hsvSaturationF() < 0.4f || seen.valueF() < 0.15f) return false;
  const int difference = std::abs(seen.hsvHue() - expected.hsvHue());
  return std::min(difference, 360 - difference) <= degrees;
}

std::optional<Eigen::Vector2d> foregroundCentroid(const QImage& image, const QColor& background) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  long count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      if (differs(image.pixelColor(x, y), background)) {
        sum += Eigen::Vector2d(x, y);
        ++count;
      }
    }
  }
  if (count == 0) return std::nullopt;
  return sum / static_cast<double>(count);
}

QColor backgroundColor(VtkViewport& viewport) {
  double rgb[3];
  viewport.renderer()->GetBackground(rgb);
  return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                          static_cast<float>(rgb[2]));
}

}  // namespace tvm::test
