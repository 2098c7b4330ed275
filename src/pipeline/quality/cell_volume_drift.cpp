#include "pipeline/quality/cell_volume_drift.h"

#include <numeric>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

std::vector<std::vector<double>> cellVolumeDrift(const std::vector<std::vector<int64_t>>& counts) {
  std::vector<std::vector<double>> drift(counts.size());
  if (counts.empty()) return drift;
  const auto total = [](const std::vector<int64_t>& n) {
    return static_cast<double>(std::accumulate(n.begin(), n.end(), int64_t{0}));
  };
  const double total0 = total(counts[0]);
  for (size_t f = 0; f < counts.size(); ++f) {
    if (counts[f].size() != counts[0].size())
      throw Error("quality: frame " + std::to_string(f) + " has " +
                  std::to_string(counts[f].size()) + " cells, frame 0 has " +
                  std::to_string(counts[0].size()));
    const double totalF = total(counts[f]);
    drift[f].assign(counts[f].size(), 0.0);
    if (totalF == 0 || total0 == 0) continue;
    for (size_t i = 0; i < counts[f].size(); ++i)
      if (counts[0][i] > 0)
        drift[f][i] = (static_cast<double>(counts[f][i]) / totalF) /
                          (static_cast<double>(counts[0][i]) / total0) -
                      1.0;
  }
  return drift;
}

}  // namespace tvm
