#include "pipeline/edit/amount_curve.h"

#include <cmath>
#include <string>

#include "pipeline/model/error.h"

namespace tvm {

double AmountCurve::at(int frame) const {
  if (keys.empty()) return 1.0;
  if (frame <= keys.front().frame) return keys.front().value;
  if (frame >= keys.back().frame) return keys.back().value;
  size_t i = 0;
  while (keys[i + 1].frame <= frame)
    ++i;
  const AmountKey& a = keys[i];
  const AmountKey& b = keys[i + 1];
  const double s = static_cast<double>(frame - a.frame) / (b.frame - a.frame);
  switch (a.ease) {
    case AmountEase::Linear:
      return a.value + (b.value - a.value) * s;
    case AmountEase::Smooth:
      return a.value + (b.value - a.value) * s * s * (3 - 2 * s);
    case AmountEase::Hold:
      return a.value;
  }
  return a.value;
}

void validateAmount(const AmountCurve& curve) {
  for (size_t i = 0; i < curve.keys.size(); ++i) {
    const AmountKey& k = curve.keys[i];
    if (!std::isfinite(k.value) || k.value < 0)
      throw Error("amount key " + std::to_string(i) + " (frame " + std::to_string(k.frame) +
                  "): the amount must be a finite number ≥ 0");
    if (i > 0 && k.frame <= curve.keys[i - 1].frame)
      throw Error("amount key " + std::to_string(i) + ": frame " + std::to_string(k.frame) +
                  " does not come after frame " + std::to_string(curve.keys[i - 1].frame) +
                  " (keys must ascend)");
  }
}

const EnumNames<AmountEase>& amountEaseNames() {
  static constexpr EnumName<AmountEase> kNames[] = {
      {AmountEase::Linear, "linear"}, {AmountEase::Smooth, "smooth"}, {AmountEase::Hold, "hold"}};
  static constexpr EnumNames<AmountEase> kTable{"amount ease", kNames, {}};
  return kTable;
}

std::string_view toString(AmountEase ease) {
  return amountEaseNames().name(ease);
}

}  // namespace tvm
