#pragma once
// A named scalar quantity on a presented structure (one value per vertex or per center),
// shown through a colour map over a fixed range so colours mean the same in every frame.
#include <vtkSmartPointer.h>
#include <vector>

class vtkScalarsToColors;

namespace tvm {

enum class ColorMap { Viridis, CoolWarm, Grey };

struct ScalarQuantity {
  std::vector<float> values;
  double min = 0.0;
  double max = 1.0;
  ColorMap colorMap = ColorMap::Viridis;
};

// A lookup table for `map` over [min, max].
vtkSmartPointer<vtkScalarsToColors> makeLookupTable(ColorMap map, double min, double max);

}  // namespace tvm
