// SPDX-License-Identifier: BSD-3-Clause
// Shared checks of the control-mesh tools' tests: a mesh is a valid control mesh by the
// project's own check filter and, independently, by CGAL (Surface_mesh accepts every face,
// is_valid_polygon_mesh, is_closed, is_outward_oriented) and vtkFeatureEdges (boundary and
// non-manifold edge counts); its Euler characteristic and bounds are the expected ones; it
// subdivides with Loop and Catmull-Clark without error. Polyline builders for the inputs.

#ifndef FFDTestControlMeshes_h
#define FFDTestControlMeshes_h

#include "FFDTestUtilities.h"
#ifdef FFD_TEST_WITH_CGAL
#include "FFDTestCGALChecks.h"
#endif

#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkFFDCheckControlMesh.h"
#include "vtkFFDControlSurface.h"

#include <array>
#include <string>
#include <vector>

namespace ffdtest
{
/// A polyline through `points` (closed: the first id repeated at the end).
inline vtkSmartPointer<vtkPolyData> MakePolyline(
  const std::vector<std::array<double, 3>>& points, bool closed = false)
{
  vtkNew<vtkPoints> coordinates;
  coordinates->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(points.size() + (closed ? 1 : 0)));
  for (const auto& p : points)
  {
    lines->InsertCellPoint(coordinates->InsertNextPoint(p.data()));
  }
  if (closed)
  {
    lines->InsertCellPoint(0);
  }
  auto polyline = vtkSmartPointer<vtkPolyData>::New();
  polyline->SetPoints(coordinates);
  polyline->SetLines(lines);
  return polyline;
}

/// `count` points of the circle of `radius` about `centre` in the plane (u, v).
inline std::vector<std::array<double, 3>> Circle(int count, double radius,
  std::array<double, 3> centre = { 0, 0, 0 }, std::array<double, 3> u = { 1, 0, 0 },
  std::array<double, 3> v = { 0, 1, 0 }, double start = 0.0, double end = 2.0 * vtkMath::Pi(),
  bool includeEnd = false)
{
  std::vector<std::array<double, 3>> points;
  const int steps = includeEnd ? count - 1 : count;
  for (int i = 0; i < count; ++i)
  {
    const double angle = start + (end - start) * i / steps;
    std::array<double, 3> p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = centre[k] + radius * (std::cos(angle) * u[k] + std::sin(angle) * v[k]);
    }
    points.push_back(p);
  }
  return points;
}

/// Every property a tool's output must have; `bounds` (or nullptr) within `tolerance`.
inline bool CheckControlMesh(vtkPolyData* mesh, const std::string& name, bool closed, int euler,
  const double* bounds = nullptr, double tolerance = 1e-9)
{
  bool ok =
    Check(mesh->GetNumberOfPolys() > 0 && mesh->GetNumberOfPolys() == mesh->GetNumberOfCells(),
      name + ": the output holds polygons only (" + std::to_string(mesh->GetNumberOfPolys()) + ")");

  vtkNew<vtkFFDCheckControlMesh> check;
  check->SetInputData(mesh);
  check->Update();
  ok &= Check(check->GetValid(), name + ": vtkFFDCheckControlMesh finds no problem");
  if (!check->GetValid())
  {
    std::cout << check->GetReport();
  }
  ok &= Check(check->GetClosed() == closed,
    name + (closed ? ": the check filter says closed" : ": the check filter says open"));
  ok &= Check(check->GetEulerCharacteristic() == euler,
    name + ": Euler characteristic " + std::to_string(check->GetEulerCharacteristic()) +
      ", expected " + std::to_string(euler));

  // Independent: vtkFeatureEdges.
  const vtkIdType boundaryEdges = CountFeatureEdges(mesh, true);
  ok &= Check(
    CountFeatureEdges(mesh, false) == 0, name + ": vtkFeatureEdges finds no non-manifold edge");
  ok &= Check((boundaryEdges == 0) == closed,
    name + ": vtkFeatureEdges finds " + std::to_string(boundaryEdges) + " boundary edges");
  ok &= Check(boundaryEdges == check->GetNumberOfBoundaryEdges(),
    name + ": boundary edge counts agree (vtkFeatureEdges and the check filter)");

#ifdef FFD_TEST_WITH_CGAL
  // Independent: CGAL.
  ok &= CheckControlMeshWithCGAL(mesh, name, closed, euler);
#endif
  if (closed)
  {
    ok &= Check(
      SignedVolume(mesh) > 0.0, name + ": positive enclosed volume " + Format(SignedVolume(mesh)));
  }

  if (bounds)
  {
    double actual[6];
    mesh->GetBounds(actual);
    double worst = 0.0;
    for (int k = 0; k < 6; ++k)
    {
      worst = std::max(worst, std::abs(actual[k] - bounds[k]));
    }
    ok &= Check(worst <= tolerance, name + ": bounds within " + Format(worst) + " of the target");
  }

  // The mesh subdivides.
  for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK })
  {
    vtkNew<vtkFFDControlSurface> surface;
    vtkNew<MessageObserver> observer;
    observer->Watch(surface);
    surface->SetInputData(mesh);
    surface->SetScheme(scheme);
    surface->SetLevel(2);
    const int status = surface->GetExecutive()->Update();
    ok &= Check(status == 1 && observer->Errors.empty() && observer->Warnings.empty() &&
        surface->GetOutput()->GetNumberOfPolys() > 0,
      name + ": vtkFFDControlSurface " + vtkFFDControlSurface::GetSchemeName(scheme) +
        " level 2 runs without error or warning (" +
        std::to_string(surface->GetOutput()->GetNumberOfPolys()) + " triangles)");
    if (!observer->Errors.empty() || !observer->Warnings.empty())
    {
      std::cout << observer->Errors << observer->Warnings << std::endl;
    }
  }
  return ok;
}
}

#endif
