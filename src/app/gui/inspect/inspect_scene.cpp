#include "app/gui/inspect/inspect_scene.h"

#include <algorithm>
#include <cmath>

#include "app/gui/inspect/inspect_measurement.h"
#include "pipeline/geometry/point_index.h"
#include "widgets/cell_voxels_presenter.h"
#include "widgets/center_trail_presenter.h"
#include "widgets/centers_presenter.h"
#include "widgets/mesh_presenter.h"
#include "widgets/metric_color_bar.h"

namespace tvm {

namespace {

constexpr const char* kDistanceQuantity = "distance to the nearest center";

}  // namespace

std::vector<float> nearestCenterDistances(const Points& vertices, const Points& centers) {
  std::vector<float> out(static_cast<size_t>(vertices.rows()), 0.0f);
  if (centers.rows() == 0) return out;
  const PointIndex index(centers);
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    const Eigen::Vector3f p = vertices.row(v).transpose();
    int32_t nearest = 0;
    float squared = 0;
    index.nearest(p.data(), 1, &nearest, &squared);
    out[static_cast<size_t>(v)] = std::sqrt(squared);
  }
  return out;
}

InspectScene::InspectScene(vtkRenderer* renderer, CentersPresenter& editingCenters,
                           MeshPresenter& mesh)
    : editingCenters_(editingCenters),
      mesh_(mesh),
      centers_(std::make_unique<MetricCentersPresenter>(renderer)),
      bar_(std::make_unique<MetricColorBar>(renderer)),
      trail_(std::make_unique<CenterTrailPresenter>(renderer)),
      cell_(std::make_unique<CellVoxelsPresenter>(renderer)) {
  bar_->setTable(centers_->lookupTable());
}

InspectScene::~InspectScene() = default;

void InspectScene::setActive(bool active, bool centers) {
  active_ = active;
  editingCenters_.setVisible(!active && centers);
  centers_->setVisible(active && centers);
  bar_->setVisible(active && centers);
  trail_->setVisible(active);
  cell_->setVisible(active);
  if (!active) setMeshDistances({}, 0);
}

void InspectScene::setCenters(const Points& centers, double radius) {
  centers_->setRadius(radius);
  centers_->setCenters(centers);
}

void InspectScene::setColoring(std::span<const float> values, const MetricColoring& coloring,
                               const std::string& title) {
  centers_->setColoring(coloring);
  centers_->setValues(values);
  bar_->setTable(centers_->lookupTable());
  bar_->setTitle(title);
}

void InspectScene::clearSelection() {
  trail_->clear();
  cell_->clear();
}

void InspectScene::setMeshDistances(std::vector<float> distances, double top) {
  if (distances.empty()) {
    if (meshColoured_) mesh_.setActiveQuantity({});
    meshColoured_ = false;
    return;
  }
  ScalarQuantity quantity;
  quantity.values = std::move(distances);
  quantity.min = 0;
  quantity.max = top > 0 ? top : 1.0;
  quantity.colorMap = ColorMap::Viridis;
  mesh_.setQuantity(kDistanceQuantity, std::move(quantity));
  mesh_.setActiveQuantity(kDistanceQuantity);
  meshColoured_ = true;
}

void InspectScene::showSelection(const Sequence& sequence, int frame, int center,
                                 const InspectMeasurement* measured,
                                 const SelectionDisplay& display) {
  if (display.trail) {
    std::vector<const Points*> centers;
    for (const Frame& f : sequence.frames)
      centers.push_back(&*f.centers);
    int first = 0;
    const Points positions = trailOf(centers, center, frame, display.trailHalfWindow, &first);
    trail_->setTrail(positions, first, first + static_cast<int>(positions.rows()) - 1);
  } else {
    trail_->clear();
  }
  if (display.cell && measured && frame < static_cast<int>(measured->voxels.grids.size())) {
    const VoxelGrid& grid = measured->voxels.grids[static_cast<size_t>(frame)];
    // A cell of a tracked sequence lies within a few spacings of its center.
    const double spacing =
        measured->table.meanSpacing > 0 ? measured->table.meanSpacing : 8.0 * grid.spec().voxelSize;
    cell_->setVoxels(cellVoxelCenters(grid, *sequence.frames[frame].centers, center, 3 * spacing),
                     grid.spec().voxelSize);
  } else {
    cell_->clear();
  }
}

void InspectScene::showMeshDistances(const Frame* frame) {
  if (!frame || !frame->centers) {
    setMeshDistances({}, 0);
    return;
  }
  std::vector<float> distances = nearestCenterDistances(frame->vertices, *frame->centers);
  const float top =
      distances.empty() ? 0.0f : *std::max_element(distances.begin(), distances.end());
  setMeshDistances(std::move(distances), top);
}

}  // namespace tvm
