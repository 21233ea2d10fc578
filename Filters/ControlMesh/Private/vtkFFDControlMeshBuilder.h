// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDControlMeshBuilder
 * @brief   Shared pieces of the control-mesh tools (private helper).
 *
 * Reading one polyline (a generatrix, a profile, a path) out of a vtkPolyData with the checks
 * every tool needs, a small face-vertex mesh to build into, and the final gate: a tool's output
 * must pass vtkFFDControlMeshTopology::Diagnose() before it leaves the filter.
 */

#ifndef vtkFFDControlMeshBuilder_h
#define vtkFFDControlMeshBuilder_h

#include "vtkFFDPolygons.h"
#include "vtkType.h"

#include <array>
#include <initializer_list>
#include <string>
#include <vector>

class vtkPolyData;

/** A polyline's points; a closed one does not repeat its first point at the end. */
struct vtkFFDPolyline
{
  std::vector<std::array<double, 3>> Points;
  bool Closed = false;
};

/** Points and faces being built; turned into a vtkPolyData at the end. */
struct vtkFFDBuiltMesh
{
  std::vector<std::array<double, 3>> Points;
  vtkFFDPolygons Faces;

  vtkIdType AddPoint(const double p[3]);
  void AddFace(std::initializer_list<vtkIdType> corners);
  /** Volume enclosed by the faces (positive when a closed mesh faces outward). */
  double SignedVolume() const;
  /** Reverse every face. */
  void Flip();
  void ToPolyData(vtkPolyData* output) const;
};

namespace vtkFFDControlMeshBuilder
{
/**
 * Read the one polyline of `input` (several line cells are first joined with vtkStripper; with
 * `allowPolygon`, a single polygon is read as a closed polyline). A polyline is closed when its
 * last point id repeats its first or its last point lies on its first. Fails, with `error`
 * naming `role`, on no polyline or several, non-finite coordinates or consecutive points that
 * coincide.
 */
bool ReadPolyline(vtkPolyData* input, const char* role, bool allowPolygon, vtkFFDPolyline& line,
  std::string& error);

/**
 * The gate every tool's output passes: a valid control mesh (no non-manifold edge, bow tie,
 * inconsistent or inward orientation, degenerate face, non-finite or duplicate point).
 * Returns false with the diagnosis in `error`.
 */
bool CheckOutput(vtkPolyData* mesh, std::string& error);
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDControlMeshBuilder.h
