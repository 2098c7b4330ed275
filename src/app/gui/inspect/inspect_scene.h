#pragma once
// What the Inspect mode draws in the viewport: the centers coloured by a metric with its
// colour bar (instead of the editing overlay's centers, which are hidden meanwhile), the
// selected center's trail and voxel cell, and optionally the surface coloured by each
// vertex's distance to the nearest center.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "pipeline/model/geometry.h"
#include "pipeline/model/sequence.h"
#include "pipeline/track/voxel_grid.h"
#include "widgets/metric_centers_presenter.h"

class vtkRenderer;

namespace tvm {

class CellVoxelsPresenter;
class CenterTrailPresenter;
class CentersPresenter;
class MeshPresenter;
class MetricColorBar;
struct InspectMeasurement;

// What is drawn of the selected center.
struct SelectionDisplay {
  bool trail = true;
  int trailHalfWindow = 15;  // frames each side of the current one
  bool cell = true;
};

// Each vertex's distance to the nearest of `centers` (a k-d tree over the centers).
std::vector<float> nearestCenterDistances(const Points& vertices, const Points& centers);

class InspectScene {
 public:
  InspectScene(vtkRenderer* renderer, CentersPresenter& editingCenters, MeshPresenter& mesh);
  ~InspectScene();
  InspectScene(const InspectScene&) = delete;
  InspectScene& operator=(const InspectScene&) = delete;

  // Inspect on: the metric's centers and bar replace the editing centers (while `centers`
  // says centers are shown at all). Off: everything of the mode goes, the editing centers
  // come back as `centers` says.
  void setActive(bool active, bool centers);
  bool isActive() const { return active_; }

  void setCenters(const Points& centers, double radius);
  // The colouring of the shown centers: a metric switch or a new range is this call alone.
  void setColoring(std::span<const float> values, const MetricColoring& coloring,
                   const std::string& title);
  void clearSelection();
  // Center `center` of `frame`: its trail, and its voxel cell on `measured`'s grid (when
  // measured).
  void showSelection(const Sequence& sequence, int frame, int center,
                     const InspectMeasurement* measured, const SelectionDisplay& display);
  // The surface of `frame` by each vertex's distance to its nearest center (null: its own
  // look again).
  void showMeshDistances(const Frame* frame);
  // Colours the surface by `distances` over [0, top] (empty: the surface's own look).
  void setMeshDistances(std::vector<float> distances, double top);

  MetricCentersPresenter& centers() { return *centers_; }
  MetricColorBar& colorBar() { return *bar_; }
  CenterTrailPresenter& trail() { return *trail_; }
  CellVoxelsPresenter& cell() { return *cell_; }

 private:
  CentersPresenter& editingCenters_;
  MeshPresenter& mesh_;
  std::unique_ptr<MetricCentersPresenter> centers_;
  std::unique_ptr<MetricColorBar> bar_;
  std::unique_ptr<CenterTrailPresenter> trail_;
  std::unique_ptr<CellVoxelsPresenter> cell_;
  bool active_ = false;
  bool meshColoured_ = false;
};

}  // namespace tvm
