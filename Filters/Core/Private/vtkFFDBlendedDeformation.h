// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDBlendedDeformation
 * @brief   Move points bound by vtkFFDBlendedBinding: the weighted mean of their anchors (private).
 *
 * Each point has K anchor slots (the number of components of `FFDBlendWeight`); a used slot is
 * a surface triangle and barycentric weights (the anchor q, as in a nearest binding) and the
 * local coordinates of the point's offset from q in the frame of q's patch
 * (vtkFFDSurfacePatches::Frame), so an anchor's placement q' + uU' + vV' + wW' is continuous
 * wherever on its patch q lies. The point moves to the sum of those placements times the slot
 * weights (normalised when bound). The used slots come
 * first; the first slot with triangle -1 ends a point's list. The loop is threaded like the
 * nearest one and counts triangle ids outside the surface and non-finite results, which the
 * caller reports.
 */

#ifndef vtkFFDBlendedDeformation_h
#define vtkFFDBlendedDeformation_h

#include "vtkType.h"

#include <vector>

class vtkPolyData;

namespace vtkFFDBlendedDeformation
{
struct Surface
{
  const double* Points;
  const vtkIdType* Corners; // 3 per triangle
  vtkIdType NumberOfTriangles;
  const vtkIdType* TrianglePatch;
  const double* PatchFrames; // 9 per patch
};

/**
 * The frames of the patches of `surface` (checked by vtkFFDBindingArrays::CheckPatches) and
 * the patch of every triangle.
 */
void PatchFrames(vtkPolyData* surface, std::vector<double>& frames, std::vector<vtkIdType>& patch);

struct Binding
{
  int Anchors; // K
  const vtkIdType* Triangle;
  const double* Barycentric;
  const double* Local;
  const double* Weight;
};

struct Problems
{
  vtkIdType BadTriangles = 0;
  vtkIdType NonFinite = 0;
};

/** Move points 0 .. count - 1 into `moved` (3 doubles each). */
Problems Move(const Surface& surface, const Binding& binding, vtkIdType count, double* moved);

/** Move points first .. last - 1 only (a local update), adding their problems to `problems`. */
void MoveRange(const Surface& surface, const Binding& binding, vtkIdType first, vtkIdType last,
  double* moved, Problems& problems);

/**
 * The surface points each triangle's placement reads, 6 a triangle: its corners, then the
 * three corners of its patch that make the patch's frame. A local update re-places a point
 * when any of those moved for any of its anchors.
 */
void AnchorVertices(vtkPolyData* surface, const vtkIdType* triangleCorners,
  const std::vector<vtkIdType>& trianglePatch, std::vector<vtkIdType>& vertices);
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDBlendedDeformation.h
