#include "pipeline/report/thumbnail_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tvm::qareport {

ThumbnailView viewOf(const std::vector<const Points*>& points, int size) {
  ThumbnailView v;
  v.size = size;
  v.lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  v.hi = -v.lo;
  for (const Points* p : points)
    if (p)
      for (Eigen::Index i = 0; i < p->rows(); ++i)
        if (p->row(i).allFinite()) {  // a point at NaN or infinity is left out
          v.lo = v.lo.cwiseMin(p->row(i).cast<double>().transpose());
          v.hi = v.hi.cwiseMax(p->row(i).cast<double>().transpose());
        }
  if (!(v.hi.x() >= v.lo.x())) v.lo.setZero(), v.hi.setOnes();
  return v;
}

namespace {

struct Projection {
  double scale, x0, y0;
  int width, height;
  Projection(const ThumbnailView& v) {
    const double w = std::max(v.hi.x() - v.lo.x(), 1e-12), h = std::max(v.hi.y() - v.lo.y(), 1e-12);
    const double margin = 0.06 * v.size;
    scale = (v.size - 2 * margin) / std::max(w, h);
    width = static_cast<int>(std::ceil(w * scale + 2 * margin));
    height = static_cast<int>(std::ceil(h * scale + 2 * margin));
    x0 = v.lo.x() - margin / scale;
    y0 = v.hi.y() + margin / scale;
  }
  Eigen::Vector2d operator()(const Eigen::Vector3d& p) const {
    return {(p.x() - x0) * scale, (y0 - p.y()) * scale};
  }
};

void fillTriangle(RgbImage& image, std::vector<float>& depth, const Eigen::Vector2d* s,
                  const double* z, uint8_t shade) {
  for (int k = 0; k < 3; ++k)  // a vertex at NaN or infinity draws nothing
    if (!s[k].allFinite() || !std::isfinite(z[k])) return;
  const int x0 =
      std::max(0, static_cast<int>(std::floor(std::min({s[0].x(), s[1].x(), s[2].x()}))));
  const int x1 = std::min(image.width - 1,
                          static_cast<int>(std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()}))));
  const int y0 =
      std::max(0, static_cast<int>(std::floor(std::min({s[0].y(), s[1].y(), s[2].y()}))));
  const int y1 = std::min(image.height - 1,
                          static_cast<int>(std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()}))));
  const auto edge = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double x, double y) {
    return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
  };
  const double area = edge(s[0], s[1], s[2].x(), s[2].y());
  if (std::abs(area) < 1e-12) return;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double w0 = edge(s[1], s[2], px, py) / area, w1 = edge(s[2], s[0], px, py) / area;
      const double w2 = 1 - w0 - w1;
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      const float d = static_cast<float>(w0 * z[0] + w1 * z[1] + w2 * z[2]);
      float& stored = depth[static_cast<size_t>(y) * image.width + x];
      if (d <= stored) continue;  // larger z is nearer the viewer
      stored = d;
      image.set(x, y, shade, shade, static_cast<uint8_t>(std::min(255, shade + 12)));
    }
}

void ring(RgbImage& image, const Eigen::Vector2d& c, double radius) {
  const int r = static_cast<int>(std::ceil(radius + 2));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const double d = std::hypot(dx, dy);
      const int x = static_cast<int>(c.x()) + dx, y = static_cast<int>(c.y()) + dy;
      if (std::abs(d - radius) < 1.1)
        image.set(x, y, 230, 20, 20);
      else if (std::abs(d - radius) < 2.1)
        image.set(x, y, 255, 255, 255);
      else if (d < 1.6)
        image.set(x, y, 230, 20, 20);
    }
}

}  // namespace

RgbImage renderThumbnail(const Mesh& mesh, const Points& centers, const std::vector<int>& marked,
                         const ThumbnailView& view) {
  const Projection project(view);
  RgbImage image(project.width, project.height, 250);
  std::vector<float> depth(static_cast<size_t>(image.width) * image.height,
                           -std::numeric_limits<float>::infinity());
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t) {
    Eigen::Vector3d p[3];
    Eigen::Vector2d s[3];
    double z[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = mesh.vertices.row(mesh.triangles(t, k)).cast<double>().transpose();
      s[k] = project(p[k]);
      z[k] = p[k].z();
    }
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    const double facing = n.norm() > 0 ? std::abs(n.z()) / n.norm() : 0;
    fillTriangle(image, depth, s, z, static_cast<uint8_t>(70 + 150 * facing));
  }
  const double radius = std::max(4.0, 0.02 * view.size);
  for (int i : marked)
    if (i >= 0 && i < centers.rows() && centers.row(i).allFinite())
      ring(image, project(centers.row(i).cast<double>().transpose()), radius);
  return image;
}

}  // namespace tvm::qareport
