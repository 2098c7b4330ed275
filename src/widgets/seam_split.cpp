#include "widgets/seam_split.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>

#include <unordered_map>

namespace tvm {

namespace {

// A copy of `source`'s tuples picked by `pick` (point → vertex), named as the source.
vtkSmartPointer<vtkDataArray> gathered(vtkDataArray* source, const std::vector<int32_t>& pick) {
  vtkSmartPointer<vtkDataArray> out = vtk::TakeSmartPointer(source->NewInstance());
  out->SetName(source->GetName());
  out->SetNumberOfComponents(source->GetNumberOfComponents());
  out->SetNumberOfTuples(static_cast<vtkIdType>(pick.size()));
  for (size_t i = 0; i < pick.size(); ++i)
    out->SetTuple(static_cast<vtkIdType>(i), pick[i], source);
  return out;
}

}  // namespace

vtkSmartPointer<vtkPolyData> splitAtSeams(const Eigen::Ref<const Points>& vertices,
                                          const Eigen::Ref<const Triangles>& triangles,
                                          const std::vector<int32_t>& selected,
                                          const SurfaceAttributes& attributes,
                                          vtkDataArray* vertexNormals, vtkDataArray* vertexColors) {
  // Most vertices are used with one coordinate: the first is kept per vertex, the others
  // (seams) in a map.
  std::vector<int32_t> firstPoint(static_cast<size_t>(vertices.rows()), -1);
  std::vector<int32_t> firstTex(static_cast<size_t>(vertices.rows()), -1);
  std::unordered_map<uint64_t, int32_t> seamPoint;
  std::vector<int32_t> pointVertex, pointTex;
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(selected.size() * 3));
  int32_t* out = connectivity->GetPointer(0);
  const auto pointOf = [&](int32_t v, int32_t t) {
    if (firstPoint[v] < 0 || firstTex[v] == t) {
      if (firstPoint[v] < 0) {
        firstPoint[v] = static_cast<int32_t>(pointVertex.size());
        firstTex[v] = t;
        pointVertex.push_back(v);
        pointTex.push_back(t);
      }
      return firstPoint[v];
    }
    const uint64_t key = (uint64_t(uint32_t(v)) << 32) | uint32_t(t);
    const auto [it, added] = seamPoint.try_emplace(key, static_cast<int32_t>(pointVertex.size()));
    if (added) {
      pointVertex.push_back(v);
      pointTex.push_back(t);
    }
    return it->second;
  };
  for (const int32_t triangle : selected)
    for (int k = 0; k < 3; ++k)
      *out++ = pointOf(triangles(triangle, k), attributes.texCorners(triangle, k));

  const vtkIdType count = static_cast<vtkIdType>(pointVertex.size());
  auto coords = vtkSmartPointer<vtkFloatArray>::New();
  coords->SetNumberOfComponents(3);
  coords->SetNumberOfTuples(count);
  auto tcoords = vtkSmartPointer<vtkFloatArray>::New();
  tcoords->SetName("TextureCoordinates");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(count);
  const TexCoords& uv = attributes.texCoords;
  for (vtkIdType p = 0; p < count; ++p) {
    coords->SetTypedTuple(p, vertices.row(pointVertex[p]).data());
    const int32_t t = pointTex[p];
    const float st[2] = {t >= 0 ? uv(t, 0) : 0.0f, t >= 0 && uv.cols() > 1 ? uv(t, 1) : 0.0f};
    tcoords->SetTypedTuple(p, st);
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coords);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(3, connectivity);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(cells);
  data->GetPointData()->SetTCoords(tcoords);
  if (vertexNormals) data->GetPointData()->SetNormals(gathered(vertexNormals, pointVertex));
  if (vertexColors) data->GetPointData()->SetScalars(gathered(vertexColors, pointVertex));
  return data;
}

}  // namespace tvm
