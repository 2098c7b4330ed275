#include "widgets/cell_voxels_presenter.h"

#include <vtkActor.h>
#include <vtkCubeSource.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tvm {

Points cellVoxelCenters(const VoxelGrid& grid, const Points& centers, int center, double reach) {
  if (center < 0 || center >= centers.rows()) return Points(0, 3);
  const GridSpec& spec = grid.spec();
  const Eigen::Vector3d c = centers.row(center).transpose().cast<double>();
  // Any center nearer to a voxel of the box than `center` is within twice its diagonal.
  const double candidateReach = 2.0 * std::sqrt(3.0) * reach;
  std::vector<int> candidates;
  for (int j = 0; j < centers.rows(); ++j)
    if (j != center && (centers.row(j).transpose().cast<double>() - c).norm() <= candidateReach)
      candidates.push_back(j);
  Eigen::Vector3i lo, hi;
  for (int a = 0; a < 3; ++a) {
    lo[a] =
        std::max(0, static_cast<int>(std::floor((c[a] - reach - spec.origin[a]) / spec.voxelSize)));
    hi[a] =
        std::min(spec.dims[a] - 1,
                 static_cast<int>(std::floor((c[a] + reach - spec.origin[a]) / spec.voxelSize)));
  }
  std::vector<Eigen::Vector3f> found;
  for (int i = lo.x(); i <= hi.x(); ++i)
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int k = lo.z(); k <= hi.z(); ++k) {
        if (!grid.inside(i, j, k)) continue;
        const Eigen::Vector3d p = spec.voxelCenter(i, j, k);
        const double own = (p - c).squaredNorm();
        const bool nearest = std::none_of(candidates.begin(), candidates.end(), [&](int o) {
          const double d = (p - centers.row(o).transpose().cast<double>()).squaredNorm();
          return d < own || (d == own && o < center);
        });
        if (nearest) found.push_back(p.cast<float>());
      }
  Points out(static_cast<Eigen::Index>(found.size()), 3);
  for (size_t r = 0; r < found.size(); ++r)
    out.row(static_cast<Eigen::Index>(r)) = found[r].transpose();
  return out;
}

CellVoxelsPresenter::CellVoxelsPresenter(vtkRenderer* renderer) : renderer_(renderer) {
  polyData_ = vtkSmartPointer<vtkPolyData>::New();
  cube_ = vtkSmartPointer<vtkCubeSource>::New();
  auto mapper = vtkSmartPointer<vtkGlyph3DMapper>::New();
  mapper->SetInputData(polyData_);
  mapper->SetSourceConnection(cube_->GetOutputPort());
  mapper->ScalingOff();
  mapper->OrientOff();
  mapper->ScalarVisibilityOff();
  actor_ = vtkSmartPointer<vtkActor>::New();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->SetColor(0.2, 0.75, 0.95);
  actor_->GetProperty()->SetOpacity(0.45);
  actor_->SetVisibility(false);
  renderer_->AddActor(actor_);
}

CellVoxelsPresenter::~CellVoxelsPresenter() {
  renderer_->RemoveActor(actor_);
}

void CellVoxelsPresenter::setVoxels(const Points& voxelCenters, double voxelSize) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetNumberOfPoints(voxelCenters.rows());
  for (Eigen::Index i = 0; i < voxelCenters.rows(); ++i)
    points->SetPoint(i, voxelCenters(i, 0), voxelCenters(i, 1), voxelCenters(i, 2));
  polyData_->Initialize();
  polyData_->SetPoints(points);
  polyData_->Modified();
  // A little smaller than a voxel, so the cubes read as voxels, not one block.
  const double side = 0.9 * voxelSize;
  cube_->SetXLength(side);
  cube_->SetYLength(side);
  cube_->SetZLength(side);
  count_ = static_cast<int>(voxelCenters.rows());
  actor_->SetVisibility(visible_ && count_ > 0);
}

void CellVoxelsPresenter::clear() {
  setVoxels(Points(0, 3), 1.0);
}

void CellVoxelsPresenter::setVisible(bool visible) {
  visible_ = visible;
  actor_->SetVisibility(visible_ && count_ > 0);
}

vtkActor* CellVoxelsPresenter::actor() const {
  return actor_;
}

}  // namespace tvm
