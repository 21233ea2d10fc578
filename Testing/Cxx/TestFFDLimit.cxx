// SPDX-License-Identifier: BSD-3-Clause
// Limit (exact limit positions and normals, Loop and Catmull-Clark), on the quad cube (valence
// 3 corners; Loop gets it split into fans, valences 3 to 6) and on a 2x2 box (valence 3 and 4):
// 1. Limit positions do not depend on the level: the vertices of level 2 persist into level 3,
//    so every point of the level-2 limit surface has a point of the level-3 limit surface within
//    1e-12; and their limit normals agree there (angle below 1e-12 rad).
// 2. Limit normals are the normals of the limit surface: for each vertex of the level-2 limit
//    surface, its `Normals` against a finite-difference normal built at a finer level L (the
//    area-weighted sum of the normals of its triangles there, whose corners lie on the limit
//    surface). The 1-ring at level L spans h = 2^-L control edges, and such a chord normal is off
//    by O(h) (O(h^2) where the ring is symmetric), so the largest angle must shrink by at least a
//    factor 1.6 per level as L goes 4, 5, 6 (first order gives 2, second order 4) and be below
//    1e-2 rad at L = 6, where h is 1/64 of an edge of length 2 and the curvature about 1: a
//    first-order error of h/3. The normals must also be unit (to 1e-12) and outward on these
//    closed convex meshes (dot with the position minus the centre > 0).
// 3. Limit off and on differ (level-k points are not limit points) but converge: the largest
//    distance between the level-k vertices without Limit and the limit positions of the same
//    vertices (same connectivity, so the same ids) must exceed 1e-3 at k = 2 and decrease for
//    k = 2, 3, 4.

#include "FFDTestUtilities.h"

#include "vtkFFDControlSurface.h"

#include "vtkIdList.h"
#include "vtkPointData.h"

#include <cstdlib>

namespace
{
vtkSmartPointer<vtkPolyData> Surface(vtkPolyData* control, int scheme, int level, bool limit)
{
  ffdtest::MessageObserver* observer = ffdtest::MessageObserver::New();
  vtkNew<vtkFFDControlSurface> surface;
  observer->Watch(surface);
  surface->SetInputData(control);
  surface->SetScheme(scheme);
  surface->SetLevel(level);
  surface->SetLimit(limit);
  surface->Update();
  if (!observer->Errors.empty())
  {
    std::cout << "FAILED: " << vtkFFDControlSurface::GetSchemeName(scheme) << " level " << level
              << " limit " << limit << " reported: " << observer->Errors << std::endl;
  }
  observer->Delete();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(surface->GetOutput());
  return output;
}

double Angle(const double a[3], const double b[3])
{
  double cross[3];
  vtkMath::Cross(a, b, cross);
  return std::atan2(vtkMath::Norm(cross), vtkMath::Dot(a, b));
}

/// Area-weighted normal of a vertex from its triangles (not normalized).
void FiniteDifferenceNormal(vtkPolyData* surface, vtkIdType vertex, vtkIdList* cells, double n[3])
{
  surface->GetPointCells(vertex, cells);
  n[0] = n[1] = n[2] = 0.0;
  for (vtkIdType c = 0; c < cells->GetNumberOfIds(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    surface->GetCellPoints(cells->GetId(c), npts, ids);
    double a[3], b[3], d[3], u[3], v[3], cross[3];
    surface->GetPoint(ids[0], a);
    surface->GetPoint(ids[1], b);
    surface->GetPoint(ids[2], d);
    vtkMath::Subtract(b, a, u);
    vtkMath::Subtract(d, a, v);
    vtkMath::Cross(u, v, cross);
    vtkMath::Add(n, cross, n);
  }
}

bool CheckMesh(const std::string& meshName, vtkPolyData* control, int scheme)
{
  const std::string name =
    std::string(vtkFFDControlSurface::GetSchemeName(scheme)) + ", " + meshName;
  bool ok = true;

  // 1. Level independence of the limit positions and normals.
  auto coarse = Surface(control, scheme, 2, true);
  auto next = Surface(control, scheme, 3, true);
  if (coarse->GetNumberOfPoints() == 0 || next->GetNumberOfPoints() == 0)
  {
    return ffdtest::Check(false, name + ": no limit surface");
  }
  const double persist = ffdtest::OneSidedPointDistance(coarse, next);
  ok &= ffdtest::Check(persist <= 1e-12,
    name + ": level-2 limit points found in the level-3 limit surface within " +
      ffdtest::Format(persist) + " (tolerance 1e-12)");

  vtkDataArray* normals = coarse->GetPointData()->GetArray("Normals");
  if (!normals)
  {
    return ffdtest::Check(false, name + ": the limit surface has no Normals");
  }
  double worstLength = 0.0, worstOutward = VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < coarse->GetNumberOfPoints(); ++i)
  {
    double n[3], p[3];
    normals->GetTuple(i, n);
    coarse->GetPoint(i, p);
    worstLength = std::max(worstLength, std::abs(vtkMath::Norm(n) - 1.0));
    worstOutward = std::min(worstOutward, vtkMath::Dot(n, p) / vtkMath::Norm(p));
  }
  ok &= ffdtest::Check(worstLength <= 1e-12 && worstOutward > 0.0,
    name + ": limit normals unit to " + ffdtest::Format(worstLength) +
      " (tolerance 1e-12), outward: smallest cosine with the direction from the centre " +
      std::to_string(worstOutward) + " (must be > 0)");

  // 2. Limit normals against finite differences of the limit surface at levels 4, 5, 6; and the
  // limit normals of those levels at the same vertices.
  std::vector<double> angles;
  double worstSameVertex = 0.0, worstNormalChange = 0.0;
  for (int fine = 4; fine <= 6; ++fine)
  {
    auto surface = Surface(control, scheme, fine, true);
    if (surface->GetNumberOfPoints() == 0)
    {
      return ffdtest::Check(false, name + ": no limit surface at level " + std::to_string(fine));
    }
    surface->BuildLinks();
    vtkDataArray* fineNormals = surface->GetPointData()->GetArray("Normals");
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(surface);
    locator->BuildLocator();
    vtkNew<vtkIdList> cells;
    double worst = 0.0;
    for (vtkIdType i = 0; i < coarse->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3], n[3], m[3], fd[3];
      coarse->GetPoint(i, p);
      normals->GetTuple(i, n);
      const vtkIdType same = locator->FindClosestPoint(p);
      surface->GetPoint(same, q);
      worstSameVertex = std::max(worstSameVertex, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
      if (fineNormals)
      {
        fineNormals->GetTuple(same, m);
        worstNormalChange = std::max(worstNormalChange, Angle(n, m));
      }
      FiniteDifferenceNormal(surface, same, cells, fd);
      worst = std::max(worst, Angle(n, fd));
    }
    angles.push_back(worst);
  }
  ok &= ffdtest::Check(worstSameVertex <= 1e-12 && worstNormalChange <= 1e-12,
    name + ": the level-2 vertices are found at levels 4-6 within " +
      ffdtest::Format(worstSameVertex) + " with limit normals within " +
      ffdtest::Format(worstNormalChange) + " rad (tolerances 1e-12)");
  ok &=
    ffdtest::Check(1.6 * angles[1] < angles[0] && 1.6 * angles[2] < angles[1] && angles[2] < 1e-2,
      name +
        ": largest angle between the limit normal and the finite-difference normal at levels "
        "4, 5, 6: " +
        ffdtest::Format(angles[0]) + ", " + ffdtest::Format(angles[1]) + ", " +
        ffdtest::Format(angles[2]) + " rad (must shrink by 1.6 per level, the last below 1e-2)");

  // 3. Level-k points converge to their limit positions.
  std::vector<double> gaps;
  bool sameConnectivity = true;
  for (int level = 2; level <= 4; ++level)
  {
    auto plain = Surface(control, scheme, level, false);
    auto limit = Surface(control, scheme, level, true);
    sameConnectivity = sameConnectivity &&
      plain->GetNumberOfPoints() == limit->GetNumberOfPoints() &&
      plain->GetNumberOfCells() == limit->GetNumberOfCells();
    for (vtkIdType c = 0; sameConnectivity && c < plain->GetNumberOfCells(); ++c)
    {
      vtkIdType n1, n2;
      const vtkIdType *ids1, *ids2;
      plain->GetCellPoints(c, n1, ids1);
      limit->GetCellPoints(c, n2, ids2);
      sameConnectivity = n1 == n2 && std::equal(ids1, ids1 + n1, ids2);
    }
    gaps.push_back(sameConnectivity ? ffdtest::MaxDistance(plain, limit) : VTK_DOUBLE_MAX);
  }
  ok &= ffdtest::Check(
    sameConnectivity, name + ": Limit on and off give the same connectivity at levels 2 to 4");
  ok &= ffdtest::Check(gaps[0] > 1e-3 && gaps[1] < gaps[0] && gaps[2] < gaps[1],
    name +
      ": largest distance between the level-k points and their limit positions, k = 2, 3, 4: " +
      ffdtest::Format(gaps[0]) + ", " + ffdtest::Format(gaps[1]) + ", " + ffdtest::Format(gaps[2]) +
      " (the first above 1e-3, then decreasing)");
  return ok;
}
}

int TestFFDLimit(int, char*[])
{
  auto cube = ffdtest::MakeCube();
  auto box = ffdtest::MakeBox(2);
  bool ok = true;
  for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK })
  {
    ok &= CheckMesh("cube", cube, scheme);
    ok &= CheckMesh("2x2 box", box, scheme);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
