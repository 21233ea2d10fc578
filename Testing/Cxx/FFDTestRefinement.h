// SPDX-License-Identifier: BSD-3-Clause
// Shared pieces of the adaptive refinement test and benchmark (issue 18): a coarse sphere, a
// multiresolution bump (one vertex of a twice-refined control mesh moved), a uniform midpoint
// subdivision to compare with, and the measures of the refined mesh (distance to a fine
// reference, feature-edge counts, orientation). Header-only, test code only.

#ifndef FFDTestRefinement_h
#define FFDTestRefinement_h

#include "FFDTestUtilities.h"

#include "vtkFFDAdaptiveRefine.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStaticCellLocator.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace ffdrefine
{
/// A detached copy of an algorithm's output.
template <typename T = vtkPolyData>
vtkSmartPointer<T> Copy(vtkDataObject* data)
{
  auto copy = vtkSmartPointer<T>::New();
  copy->DeepCopy(data);
  return copy;
}

/// Add the point array `Linear` (x + 2y + 3z) and the cell array `InputCell` (the cell id):
/// a refined object must interpolate the first exactly and copy the second to every child.
inline void AddMarkers(vtkPolyData* mesh)
{
  vtkNew<vtkDoubleArray> linear;
  linear->SetName("Linear");
  linear->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    linear->SetValue(i, p[0] + 2.0 * p[1] + 3.0 * p[2]);
  }
  mesh->GetPointData()->AddArray(linear);
  vtkNew<vtkIdTypeArray> cells;
  cells->SetName("InputCell");
  cells->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    cells->SetValue(c, c);
  }
  mesh->GetCellData()->AddArray(cells);
}

/// A unit sphere of theta x phi resolution (double points, triangles, no normals).
inline vtkSmartPointer<vtkPolyData> MakeSphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->SetRadius(1.0);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(sphere->GetOutput()->GetPoints());
  mesh->SetPolys(sphere->GetOutput()->GetPolys());
  AddMarkers(mesh);
  return mesh;
}

/// The control mesh refined once: the Catmull-Clark level-1 quads.
inline vtkSmartPointer<vtkPolyData> RefineControl(vtkPolyData* control)
{
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(control);
  surface->SetSchemeToCatmullClark();
  surface->SetLevel(1);
  surface->SetOutputTriangles(false);
  surface->Update();
  auto refined = vtkSmartPointer<vtkPolyData>::New();
  refined->SetPoints(surface->GetOutput()->GetPoints());
  refined->SetPolys(surface->GetOutput()->GetPolys());
  return Copy(refined);
}

/// A cube of 8 points and 6 quads around `object` (a margin of 15% of its size), refined
/// twice (98 points): the control mesh of a multiresolution edit.
inline vtkSmartPointer<vtkPolyData> MakeTwiceRefinedBox(vtkPolyData* object)
{
  double b[6];
  object->GetBounds(b);
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(b[0] - 0.15 * (b[1] - b[0]), b[1] + 0.15 * (b[1] - b[0]),
    b[2] - 0.15 * (b[3] - b[2]), b[3] + 0.15 * (b[3] - b[2]), b[4] - 0.15 * (b[5] - b[4]),
    b[5] + 0.15 * (b[5] - b[4]));
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(cube->GetOutputPort());
  clean->Update();
  vtkNew<vtkPolyData> box;
  box->SetPoints(clean->GetOutput()->GetPoints());
  box->SetPolys(clean->GetOutput()->GetPolys());
  return RefineControl(RefineControl(box));
}

/// The control point farthest along `direction` (the middle of a face of the box).
inline vtkIdType FarthestAlong(vtkPolyData* control, const double direction[3])
{
  vtkIdType best = 0;
  double bestScore = -VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; i < control->GetNumberOfPoints(); ++i)
  {
    double p[3];
    control->GetPoint(i, p);
    const double along = p[0] * direction[0] + p[1] * direction[1] + p[2] * direction[2];
    const double across2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - along * along;
    const double score = along - std::sqrt(std::max(0.0, across2));
    if (score > bestScore)
    {
      bestScore = score;
      best = i;
    }
  }
  return best;
}

/// `control` with point `k` moved by `amount` along `direction` (a multiresolution bump).
inline vtkSmartPointer<vtkPolyData> Bumped(
  vtkPolyData* control, vtkIdType k, const double direction[3], double amount)
{
  auto moved = Copy(control);
  double p[3];
  moved->GetPoint(k, p);
  for (int i = 0; i < 3; ++i)
  {
    p[i] += amount * direction[i];
  }
  moved->GetPoints()->SetPoint(k, p);
  return moved;
}

/// Every triangle split 1-to-4 at its edge midpoints, `levels` times (double points): the
/// uniform resampling the adaptive one is compared with, and the fine reference.
inline vtkSmartPointer<vtkPolyData> UniformSplit(vtkPolyData* mesh, int levels)
{
  auto result = Copy(mesh);
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> midpoints;
    vtkPoints* points = result->GetPoints();
    auto midpoint = [&](vtkIdType a, vtkIdType b)
    {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      double p[3], q[3];
      points->GetPoint(key.first, p);
      points->GetPoint(key.second, q);
      const vtkIdType id =
        points->InsertNextPoint(0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]));
      midpoints[key] = id;
      return id;
    };
    vtkNew<vtkCellArray> triangles;
    vtkIdType count;
    const vtkIdType* c;
    vtkCellArray* polys = result->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(count, c);)
    {
      const vtkIdType m0 = midpoint(c[0], c[1]), m1 = midpoint(c[1], c[2]),
                      m2 = midpoint(c[2], c[0]);
      const vtkIdType children[4][3] = { { c[0], m0, m2 }, { m0, c[1], m1 }, { m2, m1, c[2] },
        { m0, m1, m2 } };
      for (const auto& child : children)
      {
        triangles->InsertNextCell(3, child);
      }
    }
    auto split = vtkSmartPointer<vtkPolyData>::New();
    split->SetPoints(points);
    split->SetPolys(triangles);
    result = split;
  }
  return result;
}

/// The rest surface, the binding and the moved surface of one set-up, as a pipeline.
struct Pipeline
{
  vtkNew<vtkFFDControlSurface> Rest;
  vtkNew<vtkFFDBind> Bind;
  vtkNew<vtkFFDControlSurface> Moved;

  Pipeline(vtkPointSet* object, vtkPolyData* control, int level)
  {
    this->Rest->SetInputData(control);
    this->Rest->SetSchemeToCatmullClark();
    this->Rest->SetLevel(level);
    this->Bind->SetBindingModeToNearest(); // adaptive refinement needs a facet binding
    this->Bind->SetInputData(object);
    this->Bind->SetSurfaceConnection(this->Rest->GetOutputPort());
    this->Moved->SetInputData(control);
    this->Moved->SetSchemeToCatmullClark();
    this->Moved->SetLevel(level);
  }

  /// `object` bound to the rest surface and deformed with the moved one (a detached copy).
  vtkSmartPointer<vtkPolyData> Deform(vtkPolyData* object)
  {
    vtkNew<vtkFFDBind> bind;
    bind->SetBindingModeToNearest();
    bind->SetInputData(object);
    bind->SetSurfaceConnection(this->Rest->GetOutputPort());
    vtkNew<vtkFFDDeform> deform;
    deform->SetInputConnection(bind->GetOutputPort());
    deform->SetSurfaceConnection(this->Moved->GetOutputPort());
    deform->Update();
    return Copy(deform->GetOutput());
  }

  /// A vtkFFDAdaptiveRefine wired to this pipeline.
  vtkSmartPointer<vtkFFDAdaptiveRefine> MakeRefine()
  {
    auto refine = vtkSmartPointer<vtkFFDAdaptiveRefine>::New();
    refine->SetInputConnection(this->Bind->GetOutputPort());
    refine->SetSurfaceConnection(this->Moved->GetOutputPort());
    refine->SetRestSurfaceConnection(this->Rest->GetOutputPort());
    return refine;
  }
};

/// The largest distance from the points `from` to the surface `to`.
inline double LargestDistance(vtkPoints* from, vtkPolyData* to)
{
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(to);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  double worst = 0.0;
  for (vtkIdType i = 0; i < from->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3], distance2;
    vtkIdType id;
    int sub;
    from->GetPoint(i, p);
    locator->FindClosestPoint(p, q, cell, id, sub, distance2);
    worst = std::max(worst, std::sqrt(distance2));
  }
  return worst;
}

/// The largest distance from the deformed fine reference's points to a deformed mesh: how far
/// the mesh is from the deformed object.
inline double DistanceToReference(vtkPolyData* mesh, vtkPolyData* reference)
{
  return LargestDistance(reference->GetPoints(), mesh);
}

/// Boundary and non-manifold edge counts (vtkFeatureEdges).
inline std::pair<vtkIdType, vtkIdType> OpenAndNonManifoldEdges(vtkPolyData* mesh)
{
  return { ffdtest::CountFeatureEdges(mesh, true), ffdtest::CountFeatureEdges(mesh, false) };
}

/// How many edges two faces cross in the same direction (0 when the orientation agrees).
inline vtkIdType OrientationConflicts(vtkPolyData* mesh)
{
  std::set<std::pair<vtkIdType, vtkIdType>> directed;
  vtkIdType conflicts = 0;
  vtkIdType count;
  const vtkIdType* c;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, c);)
  {
    for (vtkIdType k = 0; k < count; ++k)
    {
      conflicts += !directed.insert({ c[k], c[(k + 1) % count] }).second;
    }
  }
  return conflicts;
}

/// The figures of issue 18's "Show": the adaptive refinement of `object` under a bump and the
/// uniform split that reaches the same distance to the fine reference.
struct Figures
{
  vtkIdType InputPoints = 0;
  vtkIdType AdaptivePoints = 0;
  vtkIdType BoundPoints = 0;
  double AdaptiveDistance = 0.0; // fraction of the diagonal
  double UnrefinedDistance = 0.0;
  int UniformLevel = -1; // the first level whose distance is within the tolerance, or -1
  vtkIdType UniformPoints = 0;
  double UniformDistance = 0.0;
  double Milliseconds = 0.0;
};

/**
 * `object` bound to the twice-refined box around it (Catmull-Clark, `level`), the box point in
 * the middle of its +x face pushed out by `amount` times the object's diagonal, then refined
 * with `tolerance` and compared with the deformation of the uniform split of the object at
 * `referenceLevel` (the fine reference) and with uniform splits of levels 0, 1, ...
 */
inline Figures MeasureBump(vtkPolyData* object, int level, double amount, double tolerance,
  int referenceLevel, double (*clock)() = nullptr)
{
  Figures figures;
  auto control = MakeTwiceRefinedBox(object);
  Pipeline pipeline(object, control, level);
  const double x[3] = { 1.0, 0.0, 0.0 };
  double bounds[6];
  object->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  pipeline.Moved->SetInputData(Bumped(control, FarthestAlong(control, x), x, amount * diagonal));
  auto refine = pipeline.MakeRefine();
  refine->SetTolerance(tolerance);
  pipeline.Bind->Update();
  pipeline.Moved->Update();
  const double start = clock ? clock() : 0.0;
  refine->Update();
  figures.Milliseconds = clock ? clock() - start : 0.0;
  auto refined = Copy(refine->GetOutput());
  auto reference = pipeline.Deform(UniformSplit(object, referenceLevel));
  figures.InputPoints = object->GetNumberOfPoints();
  figures.AdaptivePoints = refined->GetNumberOfPoints();
  figures.BoundPoints = refine->GetNumberOfBoundPoints();
  figures.AdaptiveDistance = DistanceToReference(refined, reference) / diagonal;
  for (int uniform = 0; uniform < referenceLevel; ++uniform)
  {
    auto split = pipeline.Deform(UniformSplit(object, uniform));
    const double distance = DistanceToReference(split, reference) / diagonal;
    if (uniform == 0)
    {
      figures.UnrefinedDistance = distance;
    }
    if (distance <= tolerance)
    {
      figures.UniformLevel = uniform;
      figures.UniformPoints = split->GetNumberOfPoints();
      figures.UniformDistance = distance;
      break;
    }
  }
  return figures;
}
}

#endif
