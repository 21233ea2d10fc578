// SPDX-License-Identifier: BSD-3-Clause
#include "FFDTestCGALChecks.h"

#include "FFDTestCGAL.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/helpers.h>

bool ffdtest::CheckControlMeshWithCGAL(
  vtkPolyData* mesh, const std::string& name, bool closed, int euler)
{
  // CGAL refuses non-manifold or inconsistently oriented faces in add_face.
  CGALMesh cgal = ToCGAL(mesh);
  bool ok = Check(cgal.number_of_faces() == static_cast<std::size_t>(mesh->GetNumberOfPolys()),
    name + ": CGAL Surface_mesh accepts every face (manifold, consistently oriented)");
  ok &= Check(CGAL::is_valid_polygon_mesh(cgal), name + ": CGAL is_valid_polygon_mesh");
  ok &= Check(CGAL::is_closed(cgal) == closed, name + ": CGAL is_closed agrees");
  const long cgalEuler = static_cast<long>(cgal.number_of_vertices()) -
    static_cast<long>(cgal.number_of_edges()) + static_cast<long>(cgal.number_of_faces());
  ok &= Check(cgalEuler == euler, name + ": CGAL V - E + F = " + std::to_string(cgalEuler));
  if (closed)
  {
    CGALMesh triangles = ToCGAL(FanTriangulated(mesh));
    ok &= Check(CGAL::Polygon_mesh_processing::is_outward_oriented(triangles),
      name + ": CGAL is_outward_oriented");
  }
  return ok;
}

bool ffdtest::CheckClosedOutwardWithCGAL(vtkPolyData* mesh, const std::string& what)
{
  const CGALMesh cgal = ToCGAL(mesh);
  bool ok = Check(CGAL::is_closed(cgal), what + ": CGAL is_closed");
  ok &= Check(
    CGAL::Polygon_mesh_processing::is_outward_oriented(cgal), what + ": CGAL is_outward_oriented");
  return ok;
}
