#pragma once
// The paint mask of a sequence: a weight per center (how much of an edit reaches it) and the
// locked centers (which never move). Center i is the same body part in every frame, so one
// mask holds for all frames. Painting changes it as undo steps of the edit document; every
// stroke committed through the document carries it in its brush (Brush::paint, ::locked).
#include <cstdint>
#include <vector>

#include "pipeline/edit/brush.h"

namespace tvm {

struct PaintMask {
  std::vector<float> weights;   // per center in [0, 1]; empty: every weight 1
  std::vector<int32_t> locked;  // ascending

  bool empty() const { return weights.empty() && locked.empty(); }
  friend bool operator==(const PaintMask&, const PaintMask&) = default;
};

PaintMask maskOf(const Brush& brush);
// `brush` with the mask's weights and locks (the rest of it unchanged).
Brush withMask(Brush brush, const PaintMask& mask);

// How many of `centers` centers have another effective weight or lock in `b` than in `a`
// (an empty weight list equals one of all 1). A mask sized for other centers differs in all.
int changedCenters(const PaintMask& a, const PaintMask& b, int centers);

// Throws Error naming the problem when the mask does not fit `centers` centers (the check a
// commit makes, validateBrush).
void validateMask(const PaintMask& mask, int centers);

// Per center: the painted weight (1 where nothing is painted), and 1 for locked, else 0.
std::vector<float> paintedWeights(const PaintMask& mask, int centers);
std::vector<float> lockFlags(const PaintMask& mask, int centers);
// The ascending indices of the centers a lock flag list marks.
std::vector<int32_t> lockedOf(const std::vector<float>& flags);

}  // namespace tvm
