#pragma once
// The summary of a farm submission (tvm farm collect, the summary job): one index of every
// sequence with its state and, once QA ran, the figures a reviewer decides on (DFU, centers
// outside, neighbourhood rigidity, trajectory compactness, convergence), the report's path,
// and the failures with their reasons. Written as index.json and index.txt (a table).
#include <nlohmann/json.hpp>
#include <vector>

#include "app/farm/farm_folder.h"
#include "app/farm/farm_status.h"

namespace tvm::farm {

nlohmann::json farmIndex(const Farm& farm, const std::vector<SequenceStatus>& status);

// index.json and index.txt in the farm's folder, atomically.
void writeFarmIndex(const Farm& farm, const nlohmann::json& index);

std::string indexTable(const nlohmann::json& index);

}  // namespace tvm::farm
