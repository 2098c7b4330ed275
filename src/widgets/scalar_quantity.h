#pragma once
// A named scalar quantity on a presented structure (one value per vertex or per center),
// shown through a colour map over a fixed range so colours mean the same in every frame.
#include <vtkSmartPointer.h>

#include <map>
#include <string>
#include <vector>

class vtkFloatArray;
class vtkScalarsToColors;

namespace tvm {

// Mask: 0 neutral grey, 1 red (a lock mask).
enum class ColorMap { Viridis, CoolWarm, Grey, Mask };

struct ScalarQuantity {
  std::vector<float> values;
  double min = 0.0;
  double max = 1.0;
  ColorMap colorMap = ColorMap::Viridis;
};

// A lookup table for `map` over [min, max].
vtkSmartPointer<vtkScalarsToColors> makeLookupTable(ColorMap map, double min, double max);

// The quantity's values as a named VTK array, ready to become a structure's point scalars.
vtkSmartPointer<vtkFloatArray> makeScalarArray(const std::string& name,
                                               const ScalarQuantity& quantity);

// The named quantities of one presented structure and the one shown (none by default).
class QuantitySet {
 public:
  // Adds or replaces a quantity; true when it is the one shown, so the caller redraws.
  bool set(const std::string& name, ScalarQuantity quantity) {
    quantities_[name] = std::move(quantity);
    return name == active_;
  }
  // Shows `name`, or nothing when no such quantity exists.
  void setActive(const std::string& name) { active_ = quantities_.count(name) ? name : ""; }
  const std::string& activeName() const { return active_; }
  // The shown quantity when it has exactly `count` values (one per point), else null.
  const ScalarQuantity* active(size_t count) const {
    const auto found = quantities_.find(active_);
    return found != quantities_.end() && found->second.values.size() == count ? &found->second
                                                                              : nullptr;
  }
  void clear() {
    quantities_.clear();
    active_.clear();
  }

 private:
  std::map<std::string, ScalarQuantity> quantities_;
  std::string active_;
};

}  // namespace tvm
