// SPDX-License-Identifier: BSD-3-Clause
// The one check of a CGAL result (the union, the alpha wrap, their simplified forms) before it
// leaves as a control mesh. A private header with CGAL types: only the CGAL .cxx files of this
// folder include it.

#ifndef vtkFFDCGALDefects_h
#define vtkFFDCGALDefects_h

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <string>

namespace vtkFFDCGALMeshing
{
using DoubleKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using DoubleMesh = CGAL::Surface_mesh<DoubleKernel::Point_3>;

/// The first problem that keeps `mesh` from being a control mesh, as the end of a sentence about
/// it ("is not closed"), or an empty string: empty, not a valid triangle mesh, not closed, a
/// degenerate triangle, self-intersections, not bounding a volume with outward normals.
/// `selfIntersecting` is set when the problem is a self-intersection (the mesh is otherwise
/// valid and closed).
std::string Defects(const DoubleMesh& mesh, bool& selfIntersecting);
std::string Defects(const DoubleMesh& mesh);
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDCGALDefects.h
