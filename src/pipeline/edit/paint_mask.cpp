#include "pipeline/edit/paint_mask.h"

#include <string>

#include "pipeline/model/error.h"

namespace tvm {

PaintMask maskOf(const Brush& brush) {
  return {brush.paint, brush.locked};
}

Brush withMask(Brush brush, const PaintMask& mask) {
  brush.paint = mask.weights;
  brush.locked = mask.locked;
  return brush;
}

int changedCenters(const PaintMask& a, const PaintMask& b, int centers) {
  const auto sized = [centers](const PaintMask& m) {
    return m.weights.empty() || static_cast<int>(m.weights.size()) == centers;
  };
  if (!sized(a) || !sized(b)) return centers;
  const std::vector<float> weightsA = paintedWeights(a, centers);
  const std::vector<float> weightsB = paintedWeights(b, centers);
  const std::vector<float> locksA = lockFlags(a, centers), locksB = lockFlags(b, centers);
  int changed = 0;
  for (size_t i = 0; i < weightsA.size(); ++i)
    if (weightsA[i] != weightsB[i] || locksA[i] != locksB[i]) ++changed;
  return changed;
}

void validateMask(const PaintMask& mask, int centers) {
  validateBrush(withMask(Brush{}, mask), centers);
  for (size_t i = 1; i < mask.locked.size(); ++i)
    if (mask.locked[i] <= mask.locked[i - 1])
      throw Error("locked centers must be ascending without repeats (center " +
                  std::to_string(mask.locked[i]) + " after " + std::to_string(mask.locked[i - 1]) +
                  ")");
}

std::vector<float> paintedWeights(const PaintMask& mask, int centers) {
  if (static_cast<int>(mask.weights.size()) == centers) return mask.weights;
  return std::vector<float>(static_cast<size_t>(centers), 1.0f);
}

std::vector<float> lockFlags(const PaintMask& mask, int centers) {
  std::vector<float> flags(static_cast<size_t>(centers), 0.0f);
  for (const int32_t i : mask.locked)
    if (i >= 0 && i < centers) flags[static_cast<size_t>(i)] = 1.0f;
  return flags;
}

std::vector<int32_t> lockedOf(const std::vector<float>& flags) {
  std::vector<int32_t> locked;
  for (size_t i = 0; i < flags.size(); ++i)
    if (flags[i] > 0.0f) locked.push_back(static_cast<int32_t>(i));
  return locked;
}

}  // namespace tvm
