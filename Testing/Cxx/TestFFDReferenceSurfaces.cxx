// SPDX-License-Identifier: BSD-3-Clause
// Independent references for the subdivision surfaces of vtkFFDControlSurface (OpenSubdiv):
// - Loop equals VTK's own vtkLoopSubdivisionFilter on a closed, regularly triangulated torus
//   (every vertex of valence 6, where VTK's weights are Loop's). VTK writes float points, so the
//   tolerance is float rounding: 2^-23 of the largest coordinate per level.
// - Loop equals CGAL's Loop_subdivision, in double, to 1e-12, on the torus and on a
//   triangulated cube (extraordinary vertices of valence 3 to 6), levels 1 to 3.
// - Catmull-Clark equals CGAL's CatmullClark_subdivision to 1e-12 on a quad cube and a 3x3 quad
//   box, levels 1 to 3.
// Orderings differ, so point sets are compared: same counts, and every point of each set has a
// point of the other within the tolerance.
// - The stencil table the surface carries (FFDStencilOffsets, -Indices, -Weights: each vertex
//   over the control points) reproduces its points, to 1e-12 x the diagonal, for every scheme
//   and Limit setting at levels 0 to 4 on a bent 2x2 box: an update refines level by level and
//   does not read the table, which FFDInfluence and the Python helpers use.

#include "FFDTestCGAL.h"
#include "FFDTestUtilities.h"

#include "vtkFFDControlSurface.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkMath.h"

#include <CGAL/subdivision_method_3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace
{
using Mesh = ffdtest::CGALMesh;

vtkSmartPointer<vtkPolyData> Ours(vtkPolyData* control, int scheme, int level)
{
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(control);
  surface->SetScheme(scheme);
  surface->SetLevel(level);
  surface->Update();
  return surface->GetOutput();
}

std::string Describe(const std::string& what, int level, double distance, double tolerance)
{
  std::ostringstream text;
  text << what << " level " << level << ": largest distance between the point sets " << distance
       << " (tolerance " << tolerance << ")";
  return text.str();
}

bool CompareWithVTKLoop(vtkPolyData* torus)
{
  bool ok = true;
  double bounds[6];
  torus->GetBounds(bounds);
  double largest = 0.0;
  for (double b : bounds)
  {
    largest = std::max(largest, std::abs(b));
  }
  for (int level = 1; level <= 3; ++level)
  {
    vtkNew<vtkLoopSubdivisionFilter> reference;
    reference->SetInputData(torus);
    reference->SetNumberOfSubdivisions(level);
    reference->Update();
    auto ours = Ours(torus, vtkFFDControlSurface::LOOP, level);
    const double tolerance = level * std::ldexp(largest, -23);
    const double distance = ffdtest::PointSetDistance(ours, reference->GetOutput());
    ok &= ffdtest::Check(ours->GetNumberOfCells() == reference->GetOutput()->GetNumberOfCells() &&
        distance <= tolerance,
      Describe("Loop vs vtkLoopSubdivisionFilter, torus,", level, distance, tolerance));
  }
  return ok;
}

bool CompareWithCGAL(const std::string& name, vtkPolyData* control, int scheme,
  const std::function<void(Mesh&, int)>& subdivide)
{
  bool ok = true;
  for (int level = 1; level <= 3; ++level)
  {
    Mesh mesh = ffdtest::ToCGAL(control);
    subdivide(mesh, level);
    auto ours = Ours(control, scheme, level);
    const double distance = ffdtest::PointSetDistance(ours, ffdtest::PointsOf(mesh));
    ok &= ffdtest::Check(distance <= 1e-12,
      Describe(std::string(vtkFFDControlSurface::GetSchemeName(scheme)) + " vs CGAL, " + name + ",",
        level, distance, 1e-12));
  }
  return ok;
}

/// The cube's quads split into triangles along a fixed diagonal.
vtkSmartPointer<vtkPolyData> TriangulatedCube()
{
  auto cube = ffdtest::MakeCube();
  vtkNew<vtkCellArray> triangles;
  for (vtkIdType c = 0; c < cube->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    cube->GetCellPoints(c, npts, ids);
    const vtkIdType first[3] = { ids[0], ids[1], ids[2] }, second[3] = { ids[0], ids[2], ids[3] };
    triangles->InsertNextCell(3, first);
    triangles->InsertNextCell(3, second);
  }
  cube->SetPolys(triangles);
  return cube;
}
}

/// The largest distance between the surface's points and its stencil table's product.
double StencilTableError(vtkPolyData* control, vtkPolyData* surface)
{
  vtkFieldData* field = surface->GetFieldData();
  auto* offsets = vtkIdTypeArray::SafeDownCast(field->GetAbstractArray("FFDStencilOffsets"));
  auto* indices = vtkIdTypeArray::SafeDownCast(field->GetAbstractArray("FFDStencilIndices"));
  auto* weights = vtkDoubleArray::SafeDownCast(field->GetAbstractArray("FFDStencilWeights"));
  if (!offsets || !indices || !weights ||
    offsets->GetNumberOfValues() != surface->GetNumberOfPoints() + 1)
  {
    return VTK_DOUBLE_MAX;
  }
  double largest = 0.0;
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
  {
    double sum[3] = { 0.0, 0.0, 0.0 }, p[3], q[3];
    for (vtkIdType e = offsets->GetValue(v); e < offsets->GetValue(v + 1); ++e)
    {
      control->GetPoint(indices->GetValue(e), p);
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += weights->GetValue(e) * p[c];
      }
    }
    surface->GetPoint(v, q);
    largest = std::max(largest, std::sqrt(vtkMath::Distance2BetweenPoints(sum, q)));
  }
  return largest;
}

bool CheckStencilTables()
{
  auto control = ffdtest::MakeBox(2);
  vtkPoints* points = control->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, p[0] + 0.3 * p[2] * p[2], p[1] * (1.0 + 0.2 * p[0]), p[2]);
  }
  const double tolerance = 1e-12 * ffdtest::Diagonal(control);
  bool ok = true;
  for (const ffdtest::Setting& setting : ffdtest::AllSettings)
  {
    for (int level = 0; level <= 4; ++level)
    {
      auto surface = ffdtest::MakeSurface(control, setting, level);
      const double error = StencilTableError(control, surface->GetOutput());
      std::ostringstream what;
      what << setting.Name() << " level " << level << ": stencil table against the "
           << surface->GetOutput()->GetNumberOfPoints() << " surface points, largest distance "
           << error << " (tolerance " << tolerance << ")";
      ok &= ffdtest::Check(error <= tolerance, what.str());
    }
  }
  return ok;
}

int TestFFDReferenceSurfaces(int, char*[])
{
  namespace Subdivision = CGAL::Subdivision_method_3;
  auto loop = [](Mesh& mesh, int level)
  { Subdivision::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(level)); };
  auto catmullClark = [](Mesh& mesh, int level)
  { Subdivision::CatmullClark_subdivision(mesh, CGAL::parameters::number_of_iterations(level)); };
  auto torus = ffdtest::MakeRegularTorus(12, 8);
  bool ok = CompareWithVTKLoop(torus);
  ok &= CompareWithCGAL("torus", torus, vtkFFDControlSurface::LOOP, loop);
  ok &= CompareWithCGAL("triangulated cube", TriangulatedCube(), vtkFFDControlSurface::LOOP, loop);
  ok &=
    CompareWithCGAL("cube", ffdtest::MakeCube(), vtkFFDControlSurface::CATMULL_CLARK, catmullClark);
  ok &= CompareWithCGAL(
    "3x3 box", ffdtest::MakeBox(3), vtkFFDControlSurface::CATMULL_CLARK, catmullClark);
  ok &= CheckStencilTables();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
