// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDCGALDefects.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/helpers.h>

std::string vtkFFDCGALMeshing::Defects(const DoubleMesh& mesh, bool& selfIntersecting)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  selfIntersecting = false;
  if (mesh.is_empty())
  {
    return "is empty";
  }
  if (!CGAL::is_valid_polygon_mesh(mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    return "is not a valid triangle mesh";
  }
  if (!CGAL::is_closed(mesh))
  {
    return "is not closed";
  }
  for (auto f : mesh.faces())
  {
    if (PMP::is_degenerate_triangle_face(f, mesh))
    {
      return "has a degenerate triangle";
    }
  }
  if (PMP::does_self_intersect(mesh))
  {
    selfIntersecting = true;
    return "intersects itself";
  }
  if (!PMP::does_bound_a_volume(mesh))
  {
    return "is not oriented outward";
  }
  return std::string();
}

std::string vtkFFDCGALMeshing::Defects(const DoubleMesh& mesh)
{
  bool selfIntersecting = false;
  return vtkFFDCGALMeshing::Defects(mesh, selfIntersecting);
}
