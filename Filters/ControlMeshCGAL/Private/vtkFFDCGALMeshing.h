// SPDX-License-Identifier: BSD-3-Clause
// Private helpers of the CGAL control-mesh tools (vtkFFDBooleanUnion, vtkFFDAutoControlMesh).
// Plain data in and out: the CGAL types stay in vtkFFDCGALUnion.cxx and vtkFFDCGALWrap.cxx, so
// that the public headers (parsed by the wrappers) never see them and each heavy CGAL part
// compiles on its own.

#ifndef vtkFFDCGALMeshing_h
#define vtkFFDCGALMeshing_h

#include "vtkType.h"

#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

class vtkPoints;
class vtkPolyData;

namespace vtkFFDCGALMeshing
{
/// A polygonal mesh: points and faces (point ids, any polygon size).
struct Mesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::vector<vtkIdType>> Faces;
};

/// A CGAL::Surface_mesh (any kernel with x(), y(), z() points) as a Mesh. A template, so that
/// this header includes no CGAL: only the .cxx files that have the mesh type instantiate it.
template <typename SurfaceMesh>
void FromSurfaceMesh(const SurfaceMesh& mesh, Mesh& result)
{
  result.Points.clear();
  result.Faces.clear();
  std::map<typename SurfaceMesh::Vertex_index, vtkIdType> ids;
  for (auto v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    ids[v] = static_cast<vtkIdType>(result.Points.size());
    result.Points.push_back({ p.x(), p.y(), p.z() });
  }
  for (auto f : mesh.faces())
  {
    std::vector<vtkIdType> face;
    for (auto v : mesh.vertices_around_face(mesh.halfedge(f)))
    {
      face.push_back(ids[v]);
    }
    result.Faces.push_back(std::move(face));
  }
}

/// What a helper reports besides its result: an error (empty when it succeeded) and warnings.
struct Messages
{
  std::string Error;
  std::vector<std::string> Warnings;
};

struct UnionSettings
{
  /// Remove the slivers corefinement leaves along the intersection curve (needles collapsed
  /// onto the curve, caps flipped; see vtkFFDCGALUnion.cxx).
  bool RemoveSlivers = true;
};

struct UnionReport : Messages
{
  vtkIdType IntersectionEdges = 0; // edges of the result on the intersection curve
  vtkIdType CollapsedVertices = 0; // vertices removed with the slivers
};

/// The union of two closed meshes (`names` says how messages call them) as a closed,
/// outward-oriented triangle mesh in `result`. Each input is checked (faces, manifold, closed,
/// degenerate faces, self-intersections), triangulated and oriented to bound a volume; the
/// union is computed exactly (corefinement on exact constructions) and rounded to doubles.
/// Returns false with `report.Error` set when an input is unusable or the union fails.
bool Union(const Mesh& first, const Mesh& second, const std::array<std::string, 2>& names,
  const UnionSettings& settings, Mesh& result, UnionReport& report);

/// One closed mesh checked and triangulated as Union checks its inputs, oriented outward and
/// rounded to doubles: the union of `input` with nothing.
bool CheckClosed(const Mesh& input, const std::string& name, Mesh& result, Messages& report);

/// An object to wrap: points, triangles over them and the ids of points that belong to no
/// triangle (vertices, lines, cell-less points), which are wrapped as points. The distance to
/// the result is measured from `ObjectPoints`, or from `Points` when it is empty.
struct WrapInput
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<vtkIdType, 3>> Triangles;
  std::vector<vtkIdType> LoosePoints;
  std::vector<std::array<double, 3>> ObjectPoints;
};

struct WrapSettings
{
  double Alpha = 0.0;  // absolute alpha of the first attempt
  double Offset = 0.0; // absolute offset
  vtkIdType TargetVertexCount = 200;
  int MaximumAttempts = 4;      // each retry doubles alpha
  bool SingleComponent = false; // retry until the wrap is one connected surface
};

struct WrapReport : Messages
{
  double Alpha = 0.0;            // alpha of the attempt that was kept
  int Attempts = 0;              // wraps computed
  vtkIdType WrapVertexCount = 0; // vertices of the kept wrap before simplification
  double ObjectDistance = 0.0;   // largest distance from an object point to the result
  vtkIdType PointsOutside = 0;   // object points outside the volume of the result
  int Components = 0;            // connected components of the result
  int EulerCharacteristic = 0;   // V - E + F of the result
};

/// A closed, 2-manifold, outward-oriented triangle mesh around the object: CGAL's alpha wrap,
/// simplified by edge collapse to at most `settings.TargetVertexCount` vertices. Returns false
/// with `report.Error` set when no attempt gives a valid mesh within the vertex count.
bool Wrap(const WrapInput& input, const WrapSettings& settings, Mesh& result, WrapReport& report);

// The VTK side (vtkFFDCGALMeshing.cxx, no CGAL).

/// The id of the first point of `points` with a NaN or infinite coordinate, or -1.
vtkIdType FirstNonFinitePoint(vtkPoints* points);

/// The points and polygons of `polydata` (strips split into triangles); `ignored` counts the
/// vertex and line cells left out.
void FromPolyData(vtkPolyData* polydata, Mesh& mesh, vtkIdType& ignored);

/// `mesh` as double-precision points and polygons in `output`.
void ToPolyData(const Mesh& mesh, vtkPolyData* output);
}

#endif
