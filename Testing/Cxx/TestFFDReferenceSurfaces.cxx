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

#include "FFDTestCGAL.h"
#include "FFDTestUtilities.h"

#include "vtkFFDControlSurface.h"

#include "vtkLoopSubdivisionFilter.h"

#include <CGAL/subdivision_method_3.h>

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
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
