// SPDX-License-Identifier: BSD-3-Clause
// Checks shared by the tests of the control-mesh tools: is a mesh a valid closed control mesh
// (VTK's feature edges and CGAL's closedness and orientation), its Euler characteristic and
// components, the distance from an object to it, and a bind-and-deform round trip through it.

#ifndef FFDTestControlMeshChecks_h
#define FFDTestControlMeshChecks_h

#include "FFDTestCGALChecks.h"
#include "FFDTestUtilities.h"

#include "vtkCellLocator.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkMassProperties.h"
#include "vtkPolyDataConnectivityFilter.h"

#include <map>
#include <set>
#include <utility>

namespace ffdtest
{
/// V - E + F of the polygons of `mesh`.
inline vtkIdType EulerCharacteristic(vtkPolyData* mesh)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      edges.insert(std::minmax(ids[k], ids[(k + 1) % npts]));
    }
  }
  return mesh->GetNumberOfPoints() - static_cast<vtkIdType>(edges.size()) +
    mesh->GetNumberOfCells();
}

inline int CountComponents(vtkPolyData* mesh)
{
  vtkNew<vtkPolyDataConnectivityFilter> connectivity;
  connectivity->SetInputData(mesh);
  connectivity->SetExtractionModeToAllRegions();
  connectivity->Update();
  return connectivity->GetNumberOfExtractedRegions();
}

/// Checks that `mesh` is a valid closed control mesh: polygons only, no boundary and no
/// non-manifold edge (vtkFeatureEdges), every directed edge once (consistent orientation),
/// closed and outward (CGAL), no face with a repeated point or zero area, no two points at the
/// same place, every point used.
inline bool CheckClosedControlMesh(vtkPolyData* mesh, const std::string& what)
{
  bool ok =
    Check(mesh->GetNumberOfPolys() > 0 && mesh->GetNumberOfCells() == mesh->GetNumberOfPolys(),
      what + ": polygons only (" + std::to_string(mesh->GetNumberOfPolys()) + ")");
  ok &= Check(CountFeatureEdges(mesh, true) == 0, what + ": no boundary edge (vtkFeatureEdges)");
  ok &=
    Check(CountFeatureEdges(mesh, false) == 0, what + ": no non-manifold edge (vtkFeatureEdges)");

  std::set<std::pair<vtkIdType, vtkIdType>> directed;
  bool once = true, distinct = true, nonzero = true;
  std::vector<char> used(static_cast<std::size_t>(mesh->GetNumberOfPoints()), 0);
  const double diagonal = Diagonal(mesh);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    std::set<vtkIdType> points(ids, ids + npts);
    distinct &= static_cast<vtkIdType>(points.size()) == npts;
    double area[3] = { 0.0, 0.0, 0.0 }, a[3], b[3], d[3], u[3], v[3], cross[3];
    mesh->GetPoint(ids[0], a);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      used[static_cast<std::size_t>(ids[k])] = 1;
      once &= directed.insert({ ids[k], ids[(k + 1) % npts] }).second;
      if (k >= 1 && k + 1 < npts)
      {
        mesh->GetPoint(ids[k], b);
        mesh->GetPoint(ids[k + 1], d);
        vtkMath::Subtract(b, a, u);
        vtkMath::Subtract(d, a, v);
        vtkMath::Cross(u, v, cross);
        vtkMath::Add(area, cross, area);
      }
    }
    nonzero &= vtkMath::Norm(area) > 1e-10 * diagonal * diagonal;
  }
  ok &= Check(once, what + ": every directed edge in one face (consistent orientation)");
  ok &= Check(distinct, what + ": no face repeats a point");
  ok &= Check(nonzero, what + ": no face of zero area");
  ok &= Check(std::all_of(used.begin(), used.end(), [](char u) { return u != 0; }),
    what + ": every point used");
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  bool separate = true;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    vtkNew<vtkIdList> near;
    locator->FindPointsWithinRadius(1e-12 * diagonal, mesh->GetPoint(i), near);
    separate &= near->GetNumberOfIds() == 1;
  }
  ok &= Check(separate, what + ": no two points at the same place (points shared)");

  ok &= CheckClosedOutwardWithCGAL(mesh, what);
  ok &= Check(SignedVolume(mesh) > 0.0, what + ": positive enclosed volume");
  return ok;
}

inline double MassVolume(vtkPolyData* mesh)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(mesh);
  mass->Update();
  return mass->GetVolume();
}

/// Largest distance from a point of `object` to the surface `mesh` (vtkCellLocator).
inline double DistanceToSurface(vtkPointSet* object, vtkPolyData* mesh)
{
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  double worst = 0.0;
  for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    double p[3], closest[3], d2;
    vtkIdType cellId;
    int subId;
    object->GetPoint(i, p);
    locator->FindClosestPoint(p, closest, cell, cellId, subId, d2);
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

/// Binds `object` to the Loop level-2 surface of `control` and deforms it with the control
/// mesh unchanged and with every control point moved by `shift`: checks that the first leaves
/// the object in place and the second translates it by `shift`, within 1e-9 of its diagonal.
inline bool CheckBindAndDeform(
  vtkPolyData* control, vtkPointSet* object, const double shift[3], const std::string& what)
{
  vtkNew<vtkFFDControlSurface> rest;
  rest->SetInputData(control);
  rest->SetSchemeToLoop();
  rest->SetLevel(2);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(rest->GetOutputPort());
  vtkNew<vtkFFDDeform> identity;
  identity->SetInputConnection(bind->GetOutputPort());
  identity->SetSurfaceConnection(rest->GetOutputPort());
  bool ok =
    Check(identity->GetExecutive()->Update() == 1, what + ": control surface, bind and deform run");
  const double diagonal = Diagonal(object);
  const double still = MaxDistance(object, identity->GetOutput()) / diagonal;
  ok &= Check(
    still < 1e-9, what + ": no edit leaves the object in place (" + Format(still) + " x diagonal)");

  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(control);
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    moved->GetPoints()->SetPoint(i, p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]);
  }
  vtkNew<vtkFFDControlSurface> movedSurface;
  movedSurface->SetInputData(moved);
  movedSurface->SetSchemeToLoop();
  movedSurface->SetLevel(2);
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(movedSurface->GetOutputPort());
  ok &= Check(
    deform->GetExecutive()->Update() == 1, what + ": deform with the moved control mesh runs");
  double worst = 0.0;
  vtkPointSet* result = deform->GetOutput();
  ok &=
    Check(result->GetNumberOfPoints() == object->GetNumberOfPoints(), what + ": as many points");
  for (vtkIdType i = 0; i < std::min(result->GetNumberOfPoints(), object->GetNumberOfPoints()); ++i)
  {
    double p[3], q[3];
    object->GetPoint(i, p);
    result->GetPoint(i, q);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(q[k] - p[k] - shift[k]));
    }
  }
  ok &= Check(worst / diagonal < 1e-9,
    what + ": translating the control mesh translates the object (" + Format(worst / diagonal) +
      " x diagonal)");
  return ok;
}
}

#endif
