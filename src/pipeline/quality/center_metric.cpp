#include "pipeline/quality/center_metric.h"

namespace tvm {

namespace {

constexpr std::array<CenterMetricInfo, kCenterMetricCount> kInfo = {{
    {CenterMetric::Uniformity, "uniformity", "uniformity residual",
     "cell volume / the frame's mean cell volume − 1 (0: even; the frame's RMS of it is the "
     "DFU)",
     MetricUnit::Ratio},
    {CenterMetric::Outside, "outside", "outside the volume",
     "1 when the center's voxel is not inside the frame's volume", MetricUnit::Flag},
    {CenterMetric::KabschRmsd, "kabsch_rmsd", "neighbourhood Kabsch RMSD",
     "RMS residual of the best rigid fit of the center's frame-0 nearest neighbours from the "
     "previous frame (0: the neighbourhood moves rigidly)",
     MetricUnit::Distance},
    {CenterMetric::Irregularity, "irregularity", "spacing irregularity",
     "distance to the nearest other center / the frame's mean of it − 1 (negative: clumping)",
     MetricUnit::Ratio},
    {CenterMetric::Smoothness, "smoothness", "trajectory jitter",
     "length of the trajectory's second difference c(f+1) − 2c(f) + c(f−1) (0 at the ends; "
     "0: moving at constant velocity)",
     MetricUnit::Distance},
    {CenterMetric::PcaResidual, "pca_residual", "PCA residual",
     "distance from the center to its trajectory rebuilt from the trajectories' first "
     "principal components (what a smooth low-rank motion does not explain)",
     MetricUnit::Distance},
    {CenterMetric::CellVolumeDrift, "cell_volume_drift", "cell-volume drift",
     "the cell's share of the volume / its frame-0 share − 1: the cell's size changing over "
     "time, not the center's position",
     MetricUnit::Ratio},
    {CenterMetric::GroundTruthError, "ground_truth_error", "ground-truth error",
     "distance from where the ground truth carries the center's frame-0 position",
     MetricUnit::Distance},
}};

constexpr std::array<EnumName<CenterMetric>, kCenterMetricCount> kNames = {{
    {CenterMetric::Uniformity, kInfo[0].key},
    {CenterMetric::Outside, kInfo[1].key},
    {CenterMetric::KabschRmsd, kInfo[2].key},
    {CenterMetric::Irregularity, kInfo[3].key},
    {CenterMetric::Smoothness, kInfo[4].key},
    {CenterMetric::PcaResidual, kInfo[5].key},
    {CenterMetric::CellVolumeDrift, kInfo[6].key},
    {CenterMetric::GroundTruthError, kInfo[7].key},
}};

constexpr std::array<EnumName<CenterMetric>, 1> kAliases = {{
    {CenterMetric::CellVolumeDrift, "volume_drift"},  // tvm inspect --json's older key
}};

}  // namespace

const CenterMetricInfo& info(CenterMetric metric) {
  return kInfo[static_cast<size_t>(metric)];
}

const EnumNames<CenterMetric>& centerMetricNames() {
  static const EnumNames<CenterMetric> names{"metric", kNames, kAliases};
  return names;
}

}  // namespace tvm
