// SPDX-License-Identifier: BSD-3-Clause
// CGAL's side of the reference tests: a vtkPolyData as a CGAL Surface_mesh (the faces of the
// same points, in the same order) and a Surface_mesh's points back as a vtkPolyData. Apart from
// FFDTestUtilities.h so that only the tests that compare with CGAL include its headers.

#ifndef FFDTestCGAL_h
#define FFDTestCGAL_h

#include "FFDTestUtilities.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <vector>

namespace ffdtest
{
using CGALKernel = CGAL::Simple_cartesian<double>;
using CGALMesh = CGAL::Surface_mesh<CGALKernel::Point_3>;

/// `polydata`'s points and polygons as a Surface_mesh; a face CGAL refuses is reported as a
/// failed check.
inline CGALMesh ToCGAL(vtkPolyData* polydata)
{
  CGALMesh mesh;
  for (vtkIdType i = 0; i < polydata->GetNumberOfPoints(); ++i)
  {
    double p[3];
    polydata->GetPoint(i, p);
    mesh.add_vertex(CGALKernel::Point_3(p[0], p[1], p[2]));
  }
  for (vtkIdType c = 0; c < polydata->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    polydata->GetCellPoints(c, npts, ids);
    std::vector<CGALMesh::Vertex_index> face;
    for (vtkIdType k = 0; k < npts; ++k)
    {
      face.emplace_back(static_cast<CGALMesh::size_type>(ids[k]));
    }
    if (mesh.add_face(face) == CGALMesh::null_face())
    {
      std::cout << "FAILED: CGAL refused face " << c << " of the control mesh" << std::endl;
    }
  }
  return mesh;
}

/// The points of `mesh`, as a vtkPolyData without cells.
inline vtkSmartPointer<vtkPolyData> PointsOf(const CGALMesh& mesh)
{
  std::vector<double> xyz;
  for (const auto& vertex : mesh.vertices())
  {
    const auto& p = mesh.point(vertex);
    xyz.insert(xyz.end(), { p.x(), p.y(), p.z() });
  }
  return MakePolyData(xyz, {});
}
}

#endif
