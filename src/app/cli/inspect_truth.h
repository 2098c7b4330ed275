#pragma once
// `tvm inspect --truth-centers DIR | --truth-surface DIR`: the tracked centers' drift from true
// trajectories — centers files per frame in DIR (line i the same material in every frame), or
// a surface per frame with one vertex layout that carries the tracked frame-0 centers
// (truth_drift.h) — and how far the last frame's centers are from the first's (the loop
// closure of a clip whose last frame repeats its first).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "pipeline/model/sequence.h"
#include "pipeline/quality/truth_drift.h"

namespace tvm::cli {

struct TruthReport {
  std::string source;  // what the truth is, for a person
  TruthDrift drift;
  LoopClosure loop;
  std::vector<Points> trajectories;  // where each center should be, per frame
};

// Nothing when both are empty. Throws Error naming the folder when its frame or center
// counts do not match the sequence's.
std::optional<TruthReport> truthReportFor(const Sequence& tracked, const std::string& truthCenters,
                                          const std::string& truthSurface);

// Rows for the text report (distances in mean center spacings and voxels).
void printTruthReport(const TruthReport& report, double spacing, double voxelSize);
nlohmann::json toJson(const TruthReport& report, double spacing, double voxelSize);

}  // namespace tvm::cli
