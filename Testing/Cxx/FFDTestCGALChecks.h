// SPDX-License-Identifier: BSD-3-Clause
// CGAL's independent verdict on a control mesh, for the tests of the control-mesh tools. Only
// declarations: the CGAL code is compiled once, in FFDTestCGALChecks.cxx (a build with CGAL),
// instead of in every test that checks a mesh.

#ifndef FFDTestCGALChecks_h
#define FFDTestCGALChecks_h

#include <string>

class vtkPolyData;

namespace ffdtest
{
/**
 * CGAL's Surface_mesh accepts every face of `mesh` (manifold, consistently oriented),
 * is_valid_polygon_mesh, is_closed is `closed`, V - E + F is `euler`, and a closed mesh's fan
 * triangulation is_outward_oriented; each a check named after `name`.
 */
bool CheckControlMeshWithCGAL(vtkPolyData* mesh, const std::string& name, bool closed, int euler);

/// CGAL's is_closed and is_outward_oriented on `mesh`, each a check named after `what`.
bool CheckClosedOutwardWithCGAL(vtkPolyData* mesh, const std::string& what);
}

#endif
