// SPDX-License-Identifier: BSD-3-Clause
// The tear measurement of issue 15, shared by Cxx.TestFFDBlendedBinding and ffd_benchmark: an
// object (spot from the shared data folder, SUBDIVFFD_DATA_DIR) in a loose box control mesh (4 x
// 4 x 4 quads, margin 5 % of the object's size, triangulated), the edit of
// Testing/Benchmarks/ffd_band_blend_study.py, Loop level 3, and the edge stretch |e'| / |e| of
// the deformed object at L0, L1 and L2 (the object split 1-to-4 once and twice by
// vtkLinearSubdivisionFilter, so every edge halves). A continuous map keeps its largest stretch
// about constant under that refinement; a map with a tear doubles it at each level.
// Header-only, test code only.

#ifndef FFDTestTears_h
#define FFDTestTears_h

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFFDPrimitiveControlMesh.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

namespace ffdtears
{
/// Spot (duplicates merged, triangles) from `dataDir`, or nullptr, with a line that says so,
/// when the file is absent: the thresholds of the tear tests were measured on spot, so a caller
/// skips rather than measuring another object against them.
inline vtkSmartPointer<vtkPolyData> LoadSpot(const std::string& dataDir)
{
  const std::string file = dataDir + "/spot.obj";
  struct stat info;
  if (stat(file.c_str(), &info) != 0)
  {
    std::cout << "skipped: " << file << " is absent" << std::endl;
    return nullptr;
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->CopyStructure(triangles->GetOutput());
  // Double coordinates: the stretch of short edges is measured to full precision.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->DeepCopy(triangles->GetOutput()->GetPoints());
  mesh->SetPoints(points);
  return mesh;
}

inline double Diagonal(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

/// The loose box: 4 x 4 x 4 quads (98 points) around the object, triangulated.
inline vtkSmartPointer<vtkPolyData> MakeBox(vtkPolyData* object, int resolution = 4)
{
  vtkNew<vtkFFDPrimitiveControlMesh> box;
  box->SetInputData(object);
  box->SetResolution(resolution, resolution, resolution);
  box->SetMargin(0.05);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(box->GetOutputPort());
  triangles->Update();
  auto control = vtkSmartPointer<vtkPolyData>::New();
  control->DeepCopy(triangles->GetOutput());
  return control;
}

/// The ids of the `count` points of `control` lowest along `axis` (ties by id).
inline std::vector<vtkIdType> Lowest(vtkPolyData* control, int axis, vtkIdType count)
{
  std::vector<vtkIdType> ids(control->GetNumberOfPoints());
  std::iota(ids.begin(), ids.end(), 0);
  std::stable_sort(ids.begin(), ids.end(),
    [&](vtkIdType a, vtkIdType b)
    { return control->GetPoint(a)[axis] < control->GetPoint(b)[axis]; });
  ids.resize(count);
  return ids;
}

/// The study's edit: the top 20 % of control points (by y) move 10 % of the object's diagonal
/// along +x, then the lowest 20 % by x turn 15 degrees about the x-parallel axis through their
/// centroid.
inline vtkSmartPointer<vtkPolyData> IssueEdit(vtkPolyData* control, double diagonal)
{
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(control);
  const vtkIdType n = control->GetNumberOfPoints(), count = n / 5;
  std::vector<vtkIdType> byY(n);
  std::iota(byY.begin(), byY.end(), 0);
  std::stable_sort(byY.begin(), byY.end(),
    [&](vtkIdType a, vtkIdType b) { return control->GetPoint(a)[1] > control->GetPoint(b)[1]; });
  for (vtkIdType k = 0; k < count; ++k)
  {
    double p[3];
    moved->GetPoint(byY[k], p);
    p[0] += 0.1 * diagonal;
    moved->GetPoints()->SetPoint(byY[k], p);
  }
  const std::vector<vtkIdType> low = Lowest(control, 0, count);
  double centre[3] = { 0.0, 0.0, 0.0 };
  for (vtkIdType id : low)
  {
    double p[3];
    moved->GetPoint(id, p);
    for (int a = 0; a < 3; ++a)
    {
      centre[a] += p[a] / static_cast<double>(count);
    }
  }
  const double angle = vtkMath::RadiansFromDegrees(15.0);
  for (vtkIdType id : low)
  {
    double p[3];
    moved->GetPoint(id, p);
    const double y = p[1] - centre[1], z = p[2] - centre[2];
    p[1] = centre[1] + std::cos(angle) * y - std::sin(angle) * z;
    p[2] = centre[2] + std::sin(angle) * y + std::cos(angle) * z;
    moved->GetPoints()->SetPoint(id, p);
  }
  return moved;
}

/// `mesh` split 1-to-4 `times` times (vtkLinearSubdivisionFilter, which writes float points).
inline vtkSmartPointer<vtkPolyData> Refined(vtkPolyData* mesh, int times)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(mesh);
  if (times > 0)
  {
    vtkNew<vtkLinearSubdivisionFilter> split;
    split->SetInputData(mesh);
    split->SetNumberOfSubdivisions(times);
    split->Update();
    result->DeepCopy(split->GetOutput());
  }
  return result;
}

/// |e'| / |e| for every edge of the triangles of `mesh`, `deformed` its moved points.
inline std::vector<double> EdgeStretches(vtkPolyData* mesh, vtkPointSet* deformed)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfPolys(); ++c)
  {
    mesh->GetPolys()->GetCellAtId(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % ids->GetNumberOfIds());
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
  }
  std::vector<double> stretches;
  stretches.reserve(edges.size());
  for (const auto& edge : edges)
  {
    double a[3], b[3], a1[3], b1[3];
    mesh->GetPoint(edge.first, a);
    mesh->GetPoint(edge.second, b);
    deformed->GetPoint(edge.first, a1);
    deformed->GetPoint(edge.second, b1);
    stretches.push_back(
      std::sqrt(vtkMath::Distance2BetweenPoints(a1, b1) / vtkMath::Distance2BetweenPoints(a, b)));
  }
  return stretches;
}

/// The value below which `fraction` of `values` lie (nearest rank).
inline double Percentile(std::vector<double> values, double fraction)
{
  if (values.empty())
  {
    return 0.0;
  }
  const std::size_t rank = std::min(values.size() - 1,
    static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(values.size()))) - 1);
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  return values[rank];
}

/// What one binding mode does on one level of the object.
struct Figures
{
  double MaxStretch = 0.0;
  double P999Stretch = 0.0;
  double AnchorsPerPoint = 0.0; // used anchors, mean
  double BytesPerPoint = 0.0;   // the binding's point arrays
  double BindMs = 0.0;
  double UpdateMs = 0.0; // the deformation of an already bound object
};

/// Bind `object` to `rest` (a control surface output) in `mode`, deform it with `moved`, and
/// measure. `blendWidth` and `anchors` apply to blended mode.
inline Figures Measure(vtkPolyData* object, vtkPolyData* rest, vtkPolyData* moved, int mode,
  double blendWidth, int anchors, vtkSmartPointer<vtkPointSet>* deformedOut = nullptr)
{
  using Clock = std::chrono::steady_clock;
  Figures figures;
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceData(rest);
  bind->SetBindingMode(mode);
  bind->SetBlendWidth(blendWidth);
  bind->SetMaximumAnchors(anchors);
  auto start = Clock::now();
  bind->Update();
  figures.BindMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  vtkPointSet* bound = bind->GetOutput();
  for (int a = 0; a < bound->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = bound->GetPointData()->GetArray(a);
    const std::string name = array && array->GetName() ? array->GetName() : "";
    if (name.rfind("FFD", 0) == 0)
    {
      figures.BytesPerPoint +=
        static_cast<double>(array->GetNumberOfComponents()) * array->GetDataTypeSize();
    }
  }
  vtkDataArray* triangles = bound->GetPointData()->GetArray("FFDBlendTriangle");
  figures.AnchorsPerPoint = 1.0;
  if (triangles && bound->GetNumberOfPoints() > 0)
  {
    double used = 0.0;
    for (vtkIdType i = 0; i < triangles->GetNumberOfTuples(); ++i)
    {
      for (int j = 0; j < triangles->GetNumberOfComponents(); ++j)
      {
        used += triangles->GetComponent(i, j) >= 0.0 ? 1.0 : 0.0;
      }
    }
    figures.AnchorsPerPoint = used / static_cast<double>(bound->GetNumberOfPoints());
  }
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceData(moved);
  start = Clock::now();
  deform->Update();
  figures.UpdateMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  const std::vector<double> stretches = EdgeStretches(object, deform->GetOutput());
  figures.MaxStretch =
    stretches.empty() ? 0.0 : *std::max_element(stretches.begin(), stretches.end());
  figures.P999Stretch = Percentile(stretches, 0.999);
  if (deformedOut)
  {
    *deformedOut = deform->GetOutput();
  }
  return figures;
}

/// The control surface (Loop level 3) of `control`, updated and copied.
inline vtkSmartPointer<vtkPolyData> Surface(vtkPolyData* control)
{
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(control);
  surface->SetSchemeToLoop();
  surface->SetLevel(3);
  surface->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(surface->GetOutput());
  return result;
}
}

#endif
