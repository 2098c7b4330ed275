#pragma once
// Helpers for screenshot checks: where a world point lands in a grabbed viewport image, and
// which pixels differ from the background.
#include <Eigen/Core>
#include <QColor>
#include <QImage>
#include <QPoint>
#include <optional>

namespace tvm {
class VtkViewport;
}

namespace tvm::test {

// Projects a world point with the renderer's current camera into image pixel coordinates
// (top row first). The camera's aspect is the one of the last render, so grab first.
QPoint projectToImage(VtkViewport& viewport, const Eigen::Vector3d& world, const QImage& image);

// True when `a` and `b` differ by more than `tolerance` in any channel.
bool differs(const QColor& a, const QColor& b, int tolerance = 8);

// True when the pixel at `p` or one of its 8 neighbours differs from `background`: a vertex
// on a silhouette may land just beside the rasterized edge.
bool nearForeground(const QImage& image, QPoint p, const QColor& background);

// True when `seen` is a shade of `expected`: same hue within `degrees`, clearly saturated.
// Lit spheres are darker at their rim and brighter at the highlight, but keep their hue.
bool sameHue(const QColor& seen, const QColor& expected, int degrees = 15);

// Mean position of the pixels that differ from `background`, or nothing when none does.
std::optional<Eigen::Vector2d> foregroundCentroid(const QImage& image, const QColor& background);

// The renderer's background as an 8-bit colour.
QColor backgroundColor(VtkViewport& viewport);

}  // namespace tvm::test
