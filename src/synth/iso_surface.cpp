#include "synth/iso_surface.h"

#include <tbb/parallel_for.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace tvm::synth {

namespace {

// Samples on the lattice, skipping 4³ blocks whose center is far enough from the surface
// that the whole block has the same sign (the blended distance grows by at most kLipschitz
// per unit, a prop's exact one by 1, and so does their minimum); those get a value of the
// right sign that is still a lower bound of |d|, so no edge of the grid that crosses the
// surface ever touches a skipped node.
constexpr int kBlock = 4;
constexpr float kLipschitz = 1.5f;

void sample(const GroundTruth& scene, int frame, const Eigen::Vector3f& origin, float h,
            const Eigen::Vector3i& n, std::vector<float>& values) {
  values.assign(size_t(n.x()) * n.y() * n.z(), 0.f);
  const Eigen::Vector3i blocks = (n.array() + kBlock - 1) / kBlock;
  const float halfDiagonal = 0.5f * (kBlock - 1) * h * std::sqrt(3.f);
  const float skip = kLipschitz * halfDiagonal + 2.f * h;
  tbb::parallel_for(0, blocks.z(), [&](int bz) {
    for (int by = 0; by < blocks.y(); ++by)
      for (int bx = 0; bx < blocks.x(); ++bx) {
        const Eigen::Vector3i first(bx * kBlock, by * kBlock, bz * kBlock);
        const Eigen::Vector3i last = (first.array() + kBlock).min(n.array());
        const Eigen::Vector3f middle =
            origin + h * (first.cast<float>() + Eigen::Vector3f::Constant(0.5f * (kBlock - 1)));
        const float dm = scene.signedDistance(frame, middle);
        const bool far = std::abs(dm) > skip;
        const float fill = far ? std::copysign(std::abs(dm) - kLipschitz * halfDiagonal, dm) : 0;
        for (int z = first.z(); z < last.z(); ++z)
          for (int y = first.y(); y < last.y(); ++y)
            for (int x = first.x(); x < last.x(); ++x) {
              float d = fill;
              if (!far) {
                d = scene.signedDistance(frame, origin + h * Eigen::Vector3f(x, y, z));
                // A node exactly on the surface would give degenerate triangles.
                if (d == 0.f) d = 1e-6f * h;
              }
              values[(size_t(z) * n.y() + y) * n.x() + x] = d;
            }
      }
  });
}

}  // namespace

Mesh isoSurface(const GroundTruth& scene, int frame, float h) {
  Eigen::Vector3f lo, hi;
  scene.bounds(frame, lo, hi);
  const Eigen::Vector3i first = (lo / h).array().floor().cast<int>() - 2;
  const Eigen::Vector3i last = (hi / h).array().ceil().cast<int>() + 2;
  const Eigen::Vector3i n = last - first + Eigen::Vector3i::Ones();
  const Eigen::Vector3f origin = first.cast<float>() * h;

  std::vector<float> values;
  sample(scene, frame, origin, h, n, values);

  vtkNew<vtkFloatArray> scalars;
  scalars->SetArray(values.data(), static_cast<vtkIdType>(values.size()), 1);  // no copy
  vtkNew<vtkImageData> image;
  image->SetDimensions(n.x(), n.y(), n.z());
  image->SetOrigin(origin.x(), origin.y(), origin.z());
  image->SetSpacing(h, h, h);
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->InterpolateAttributesOff();
  contour->Update();
  vtkPolyData* out = contour->GetOutput();

  Mesh mesh;
  const vtkIdType nv = out->GetNumberOfPoints();
  mesh.vertices.resize(nv, 3);
  for (vtkIdType i = 0; i < nv; ++i) {
    double p[3];
    out->GetPoint(i, p);
    mesh.vertices.row(i) << float(p[0]), float(p[1]), float(p[2]);
  }
  vtkCellArray* polys = out->GetPolys();
  mesh.triangles.resize(polys->GetNumberOfCells(), 3);
  polys->InitTraversal();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  Eigen::Index t = 0;
  while (polys->GetNextCell(count, ids))
    if (count == 3) mesh.triangles.row(t++) << int32_t(ids[0]), int32_t(ids[1]), int32_t(ids[2]);
  mesh.triangles.conservativeResize(t, 3);

  // Flying edges orients by the scalar gradient; make the normals point out (negative
  // distance inside) whatever its convention, by the sign of the enclosed volume.
  double volume = 0;
  for (Eigen::Index f = 0; f < t; ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.triangles(f, 0)).cast<double>();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.triangles(f, 1)).cast<double>();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.triangles(f, 2)).cast<double>();
    volume += a.dot(b.cross(c));
  }
  if (volume < 0) mesh.triangles.col(1).swap(mesh.triangles.col(2));
  return mesh;
}

}  // namespace tvm::synth
