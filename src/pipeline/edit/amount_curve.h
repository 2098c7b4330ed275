#pragma once
// How much of an edit each frame gets: a curve of keys at absolute frames (an edit that
// animates, e.g. "grow the hair from frame 30 to 60": 0 at 30, 1 at 60). Between two keys
// the value goes from the first to the second as the first key's ease says; before the first
// key it is the first value, after the last the last. No keys: 1 in every frame (the edits
// before curves). It multiplies the time window's factor.
#include <string_view>
#include <vector>

#include "pipeline/model/enum_names.h"

namespace tvm {

enum class AmountEase {
  Linear,  // straight to the next key
  Smooth,  // ease in and out: 3s² − 2s³ of the way at s ∈ [0, 1]
  Hold     // this key's value until the next key
};

struct AmountKey {
  int frame = 0;
  float value = 1;
  AmountEase ease = AmountEase::Smooth;  // towards the next key
};

struct AmountCurve {
  std::vector<AmountKey> keys;  // frames strictly ascending

  bool animated() const { return !keys.empty(); }
  double at(int frame) const;
};

// Throws Error naming the key when frames do not ascend strictly or a value is not a finite
// number ≥ 0.
void validateAmount(const AmountCurve& curve);

const EnumNames<AmountEase>& amountEaseNames();  // "linear", "smooth", "hold"
std::string_view toString(AmountEase ease);

}  // namespace tvm
