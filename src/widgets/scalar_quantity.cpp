#include "widgets/scalar_quantity.h"

#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>

#include <algorithm>

namespace tvm {

vtkSmartPointer<vtkScalarsToColors> makeLookupTable(ColorMap map, double min, double max) {
  auto function = vtkSmartPointer<vtkColorTransferFunction>::New();
  const double span = max > min ? max - min : 1.0;
  auto at = [&](double t) { return min + t * span; };
  switch (map) {
    case ColorMap::Viridis:
      // A few of viridis' control colours; perceptually ordered, readable when printed grey.
      function->AddRGBPoint(at(0.00), 0.267, 0.005, 0.329);
      function->AddRGBPoint(at(0.25), 0.229, 0.322, 0.546);
      function->AddRGBPoint(at(0.50), 0.128, 0.567, 0.551);
      function->AddRGBPoint(at(0.75), 0.369, 0.789, 0.383);
      function->AddRGBPoint(at(1.00), 0.993, 0.906, 0.144);
      break;
    case ColorMap::CoolWarm:
      function->SetColorSpaceToDiverging();
      function->AddRGBPoint(at(0.0), 0.230, 0.299, 0.754);
      function->AddRGBPoint(at(1.0), 0.706, 0.016, 0.150);
      break;
    case ColorMap::Grey:
      function->AddRGBPoint(at(0.0), 0.0, 0.0, 0.0);
      function->AddRGBPoint(at(1.0), 1.0, 1.0, 1.0);
      break;
    case ColorMap::Mask:
      function->AddRGBPoint(at(0.0), 0.75, 0.75, 0.75);
      function->AddRGBPoint(at(1.0), 0.9, 0.05, 0.05);
      break;
  }
  function->ClampingOn();
  return function;
}

vtkSmartPointer<vtkFloatArray> makeScalarArray(const std::string& name,
                                               const ScalarQuantity& quantity) {
  auto scalars = vtkSmartPointer<vtkFloatArray>::New();
  scalars->SetName(name.c_str());
  scalars->SetNumberOfValues(static_cast<vtkIdType>(quantity.values.size()));
  std::copy(quantity.values.begin(), quantity.values.end(), scalars->GetPointer(0));
  return scalars;
}

}  // namespace tvm
