#pragma once
// What the per-frame figures of the metrics (frame_summary.h) mean, in the words a reviewer
// reads in the workstation's plots and tooltips; the per-center metrics' own words are in
// center_metric.h's info(). One line each.
#include <string_view>

namespace tvm::words {

inline constexpr std::string_view kDfu =
    "DFU, deviation from uniformity: std / mean of the cells' voxel counts in the frame "
    "(0: every cell the same size)";
inline constexpr std::string_view kCentersOutside =
    "centers outside: how many centers lie outside the frame's volume (0 is right)";
inline constexpr std::string_view kCellVolumeDriftRms =
    "cell-volume drift RMS: how much the cells' shares of the volume changed since frame 0 "
    "(cells changing size, not centers moving)";
inline constexpr std::string_view kMetricMean = "mean over the frame's centers of |value|";
inline constexpr std::string_view kMetricMax = "the frame's largest |value| (its worst center)";
inline constexpr std::string_view kCenterHistogram =
    "how many centers have their worst |value| (over every frame) in each bin; the red line is "
    "the threshold";
inline constexpr std::string_view kThreshold =
    "centers whose |value| exceeds the threshold are drawn larger and counted as outliers";

}  // namespace tvm::words
