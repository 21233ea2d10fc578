// SPDX-License-Identifier: BSD-3-Clause
// Independent references for the Doo-Sabin, Modified Butterfly and Catmull-Clark surfaces of
// vtkFFDControlSurface, on closed meshes with extraordinary vertices, levels 1 to 3:
// - Doo-Sabin equals CGAL's DooSabin_subdivision, in double, to 1e-12: the points of our level-k
//   polygons (OutputTriangles off, the refined control mesh) against the points of CGAL's mesh,
//   with the same polygon count, and the triangulated output (OutputTriangles on) has the same
//   points. Meshes: the quad cube (valence 3), a 3x3 box and a 2x2 box (valence 3 and 4), a
//   genus-1 quad torus (valence 4), the fan-triangulated cube (triangles, valence 3 to 6).
// - Catmull-Clark equals CGAL's CatmullClark_subdivision to 1e-12 on the quad torus, the 2x2 box
//   and the fan-triangulated cube (triangles: TestFFDReferenceSurfaces covers the quad cube).
// - Modified Butterfly equals VTK's vtkButterflySubdivisionFilter (Zorin, Schroeder and Sweldens'
//   rules with the same treatment of extraordinary vertices) on the fan-triangulated cube, the
//   quad cube (which our filter must triangulate by fans itself), a regular triangle torus
//   (genus 1), a tetrahedron, an octahedron and an icosahedron (valence 3, 4, 5). VTK writes float
//   points, so two checks: (a) the whole pipeline, level k from the control mesh, to the float
//   rounding VTK makes at each level, propagated through the later levels (bounded below); (b) a
//   stronger one per level: VTK fed ONE level at a time with our level-(k-1) surface in double
//   computes in double and rounds once, so it must agree with our level k within one rounding of
//   its output type (2^-23 of the largest coordinate for float; 1e-12 if it wrote double).
// - Boundaries, beyond the closed meshes: Doo-Sabin against CGAL on the cube without its top
//   face, and Butterfly one level at a time against VTK (its four-point rule on boundary edges
//   and its substitutes for missing wing points) on that open cube, a 3x3 box without one side
//   and a triangle torus with a strip cut out.
// - With the argument shared-data (Cxx.TestFFDReferenceSchemes.SharedData, skipped when
//   ../shared/data is absent), spot.obj (a closed genus-0 cow, 5,856 triangles, irregular
//   valences), merged with vtkCleanPolyData: Doo-Sabin against CGAL at levels 1 and 2,
//   Butterfly against VTK one level at a time at levels 1 and 2.
// Orderings differ between the implementations, so point sets are compared: same counts, and
// every point of each set has a point of the other within the tolerance.

#include "FFDTestCGAL.h"
#include "FFDTestUtilities.h"

#include "vtkFFDControlSurface.h"

#include "vtkButterflySubdivisionFilter.h"
#include "vtkCleanPolyData.h"
#include "vtkOBJReader.h"
#include "vtkTesting.h"

#include <CGAL/subdivision_method_3.h>

#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <utility>

namespace
{
using Mesh = ffdtest::CGALMesh;
namespace Subdivision = CGAL::Subdivision_method_3;

vtkSmartPointer<vtkPolyData> Ours(
  vtkPolyData* control, int scheme, int level, bool triangles = true)
{
  ffdtest::MessageObserver* observer = ffdtest::MessageObserver::New();
  vtkNew<vtkFFDControlSurface> surface;
  observer->Watch(surface);
  surface->SetInputData(control);
  surface->SetScheme(scheme);
  surface->SetLevel(level);
  surface->SetOutputTriangles(triangles);
  surface->Update();
  if (!observer->Errors.empty())
  {
    std::cout << "FAILED: " << vtkFFDControlSurface::GetSchemeName(scheme) << " level " << level
              << " reported: " << observer->Errors << std::endl;
  }
  observer->Delete();
  return surface->GetOutput();
}

std::string Describe(const std::string& what, int level, double distance, double tolerance)
{
  std::ostringstream text;
  text << what << " level " << level << ": largest distance between the point sets "
       << ffdtest::Format(distance) << " (tolerance " << ffdtest::Format(tolerance) << ")";
  return text.str();
}

/// Doo-Sabin against CGAL: the level-k polygons and their points, and the triangulated output
/// on the same points.
bool DooSabinAgainstCGAL(const std::string& name, vtkPolyData* control, int maxLevel)
{
  bool ok = true;
  Mesh mesh = ffdtest::ToCGAL(control);
  for (int level = 1; level <= maxLevel; ++level)
  {
    Subdivision::DooSabin_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
    auto polygons = Ours(control, vtkFFDControlSurface::DOO_SABIN, level, false);
    auto triangles = Ours(control, vtkFFDControlSurface::DOO_SABIN, level, true);
    const double distance = ffdtest::PointSetDistance(polygons, ffdtest::PointsOf(mesh));
    const auto faces = static_cast<vtkIdType>(mesh.number_of_faces());
    ok &= ffdtest::Check(polygons->GetNumberOfPolys() == faces && distance <= 1e-12,
      Describe("DooSabin vs CGAL, " + name + ", " + std::to_string(polygons->GetNumberOfPolys()) +
          " polygons (CGAL " + std::to_string(faces) + "), " +
          std::to_string(polygons->GetNumberOfPoints()) + " points (CGAL " +
          std::to_string(mesh.number_of_vertices()) + "),",
        level, distance, 1e-12));
    const double sameSurface = ffdtest::PointSetDistance(polygons, triangles);
    ok &= ffdtest::Check(sameSurface == 0.0,
      "DooSabin, " + name + ", level " + std::to_string(level) +
        ": the triangulated output has the points of the polygons (distance " +
        ffdtest::Format(sameSurface) + ", must be 0)");
  }
  return ok;
}

bool CatmullClarkAgainstCGAL(const std::string& name, vtkPolyData* control)
{
  bool ok = true;
  Mesh mesh = ffdtest::ToCGAL(control);
  for (int level = 1; level <= 3; ++level)
  {
    Subdivision::CatmullClark_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
    auto ours = Ours(control, vtkFFDControlSurface::CATMULL_CLARK, level);
    const double distance = ffdtest::PointSetDistance(ours, ffdtest::PointsOf(mesh));
    ok &= ffdtest::Check(
      distance <= 1e-12, Describe("CatmullClark vs CGAL, " + name + ",", level, distance, 1e-12));
  }
  return ok;
}

/// One level of VTK's butterfly on `input` (triangles).
vtkSmartPointer<vtkPolyData> VTKButterfly(vtkPolyData* input, int levels)
{
  vtkNew<vtkButterflySubdivisionFilter> butterfly;
  butterfly->SetInputData(input);
  butterfly->SetNumberOfSubdivisions(levels);
  butterfly->Update();
  return butterfly->GetOutput();
}

/// Check (b): VTK fed our level k-1, one level, against our level k.
bool ButterflyPerLevel(const std::string& name, vtkPolyData* control, int maxLevel)
{
  bool ok = true;
  auto previous = Ours(control, vtkFFDControlSurface::MODIFIED_BUTTERFLY, 0);
  for (int level = 1; level <= maxLevel; ++level)
  {
    auto reference = VTKButterfly(previous, 1);
    auto ours = Ours(control, vtkFFDControlSurface::MODIFIED_BUTTERFLY, level);
    const bool isFloat =
      reference->GetPoints() && reference->GetPoints()->GetDataType() == VTK_FLOAT;
    const double tolerance = isFloat
      ? std::ldexp(
          std::max(ffdtest::LargestCoordinate(ours), ffdtest::LargestCoordinate(reference)), -23)
      : 1e-12;
    const double distance = ffdtest::PointSetDistance(ours, reference);
    ok &= ffdtest::Check(
      ours->GetNumberOfCells() == reference->GetNumberOfCells() && distance <= tolerance,
      Describe("ModifiedButterfly vs one level of vtkButterflySubdivisionFilter on our level " +
          std::to_string(level - 1) + ", " + name + ", " +
          std::to_string(ours->GetNumberOfCells()) + " triangles (VTK " +
          std::to_string(reference->GetNumberOfCells()) + "), VTK points " +
          (isFloat ? "float" : "double") + ",",
        level, distance, tolerance));
    previous = ours;
  }
  return ok;
}

/// Check (a): VTK's whole pipeline from the control mesh. VTK rounds its points to float at
/// every level and the later levels carry that error on: an edge point is a combination whose
/// absolute weights add up to at most 1.5 for valences up to 6 (regular: 1/2+1/2+2/8+4/16;
/// valence 3: 3/4+5/12+2/12; 4: 3/4+3/8+1/8; 5: about 1.32), the old points keep theirs. So the
/// error after k levels is at most u (1 + 1.5 + ... + 1.5^(k-1)), u the float rounding of a
/// point: 2^-23 of the largest coordinate (sqrt(3) 2^-24 per point, rounded up).
bool ButterflyWholePipeline(const std::string& name, vtkPolyData* control, vtkPolyData* triangles)
{
  bool ok = true;
  double largest = ffdtest::LargestCoordinate(control);
  double growth = 0.0;
  for (int level = 1; level <= 3; ++level)
  {
    auto reference = VTKButterfly(triangles, level);
    auto ours = Ours(control, vtkFFDControlSurface::MODIFIED_BUTTERFLY, level);
    if (level == 1)
    {
      std::cout << "vtkButterflySubdivisionFilter writes "
                << (reference->GetPoints()
                       ? reference->GetPoints()->GetData()->GetDataTypeAsString()
                       : "no points")
                << " points for double input" << std::endl;
    }
    largest = std::max(largest, ffdtest::LargestCoordinate(ours));
    growth = 1.0 + 1.5 * growth;
    const double tolerance = growth * std::ldexp(largest, -23);
    const double distance = ffdtest::PointSetDistance(ours, reference);
    ok &= ffdtest::Check(
      ours->GetNumberOfCells() == reference->GetNumberOfCells() && distance <= tolerance,
      Describe("ModifiedButterfly vs vtkButterflySubdivisionFilter, " + name + ",", level, distance,
        tolerance));
  }
  return ok;
}

/// Edges used by other than two polygons (0 for a closed manifold mesh).
vtkIdType NonManifoldOrBoundaryEdges(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % npts];
      ++uses[{ std::min(a, b), std::max(a, b) }];
    }
  }
  vtkIdType bad = 0;
  for (const auto& edge : uses)
  {
    bad += edge.second == 2 ? 0 : 1;
  }
  return bad;
}

/// The mesh without its first `count` polygons (an open mesh when it was closed).
vtkSmartPointer<vtkPolyData> WithoutFirstPolygons(vtkPolyData* mesh, vtkIdType count)
{
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c = count; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    polys->InsertNextCell(npts, ids);
  }
  auto open = vtkSmartPointer<vtkPolyData>::New();
  open->SetPoints(mesh->GetPoints());
  open->SetPolys(polys);
  return open;
}

/// The spot.obj comparisons: EXIT_SUCCESS, EXIT_FAILURE or VTK_SKIP_RETURN_CODE (no file).
int SharedDataModel()
{
  const std::string file = ffdtest::SharedDataFile("spot.obj");
  if (file.empty())
  {
    return VTK_SKIP_RETURN_CODE;
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(reader->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  // Only the points and the triangles: the reader's texture coordinates play no part.
  auto spot = vtkSmartPointer<vtkPolyData>::New();
  spot->SetPoints(clean->GetOutput()->GetPoints());
  spot->SetPolys(clean->GetOutput()->GetPolys());
  const vtkIdType badEdges = NonManifoldOrBoundaryEdges(spot);
  bool ok = ffdtest::Check(
    spot->GetNumberOfPoints() == 2930 && spot->GetNumberOfPolys() == 5856 && badEdges == 0,
    "spot.obj merged: " + std::to_string(spot->GetNumberOfPoints()) + " points, " +
      std::to_string(spot->GetNumberOfPolys()) + " triangles, " + std::to_string(badEdges) +
      " edges not shared by exactly two triangles (expected 2930, 5856, 0)");
  if (!ok)
  {
    return EXIT_FAILURE;
  }
  ok &= DooSabinAgainstCGAL("spot", spot, 2);
  ok &= ButterflyPerLevel("spot", spot, 2);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

int TestFFDReferenceSchemes(int argc, char* argv[])
{
  if (ffdtest::SharedDataCases(argc, argv))
  {
    return SharedDataModel();
  }
  auto cube = ffdtest::MakeCube();
  auto triangulatedCube = ffdtest::FanTriangulated(cube);
  auto quadTorus = ffdtest::MakeQuadTorus(8, 6);
  auto box2 = ffdtest::MakeBox(2);
  bool ok = true;

  ok &= DooSabinAgainstCGAL("cube", cube, 3);
  ok &= DooSabinAgainstCGAL("2x2 box", box2, 3);
  ok &= DooSabinAgainstCGAL("3x3 box", ffdtest::MakeBox(3), 3);
  ok &= DooSabinAgainstCGAL("8x6 quad torus", quadTorus, 3);
  ok &= DooSabinAgainstCGAL("fan-triangulated cube", triangulatedCube, 3);

  ok &= CatmullClarkAgainstCGAL("8x6 quad torus", quadTorus);
  ok &= CatmullClarkAgainstCGAL("2x2 box", box2);
  ok &= CatmullClarkAgainstCGAL("fan-triangulated cube", triangulatedCube);

  auto torus = ffdtest::MakeRegularTorus(12, 8);
  auto tetrahedron = ffdtest::MakeTetrahedron();
  auto octahedron = ffdtest::MakeOctahedron();
  auto icosahedron = ffdtest::MakeIcosahedron();
  ok &= ffdtest::Check(tetrahedron->GetNumberOfPolys() == 4 &&
      octahedron->GetNumberOfPolys() == 8 && icosahedron->GetNumberOfPolys() == 20,
    "the tetrahedron, octahedron and icosahedron have 4, 8 and 20 faces");
  ok &= ButterflyWholePipeline("fan-triangulated cube", triangulatedCube, triangulatedCube);
  ok &= ButterflyWholePipeline("quad cube (triangulated by our filter)", cube, triangulatedCube);
  ok &= ButterflyWholePipeline("12x8 triangle torus", torus, torus);
  ok &= ButterflyWholePipeline("tetrahedron", tetrahedron, tetrahedron);
  ok &= ButterflyWholePipeline("octahedron", octahedron, octahedron);
  ok &= ButterflyWholePipeline("icosahedron", icosahedron, icosahedron);
  ok &= ButterflyPerLevel("fan-triangulated cube", triangulatedCube, 3);
  ok &= ButterflyPerLevel("quad cube", cube, 3);
  ok &= ButterflyPerLevel("12x8 triangle torus", torus, 3);
  ok &= ButterflyPerLevel("tetrahedron", tetrahedron, 3);
  ok &= ButterflyPerLevel("octahedron", octahedron, 3);
  ok &= ButterflyPerLevel("icosahedron", icosahedron, 3);

  // MakeCube's first face is z = -1, MakeBox(3)'s first 9 faces are its side x = -1, and the
  // torus's first 16 triangles are the strip between its first two rings.
  auto openCube = WithoutFirstPolygons(cube, 1);
  ok &= DooSabinAgainstCGAL("open cube", openCube, 3);
  ok &= ButterflyPerLevel("open cube", openCube, 3);
  ok &= ButterflyPerLevel("open 3x3 box", WithoutFirstPolygons(ffdtest::MakeBox(3), 9), 3);
  ok &= ButterflyPerLevel("cut torus", WithoutFirstPolygons(torus, 16), 3);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
