// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDSurfacePatches
 * @brief   Which control face each surface triangle refines, and where in it (private helper).
 *
 * A blended binding (vtkFFDBlendedBinding) carries points of each control face onto the part of
 * the subdivision surface that face refines, its patch, and needs that map to be continuous
 * across the faces. Subdivision gives it for free: every refined polygon lies in one face of the
 * level before (OpenSubdiv's Far::TopologyLevel::GetFaceParentFace, or the fixed child order of
 * vtkFFDButterflyRefinement), and each of its corners is the child of a corner, an edge or the
 * whole of that face. Giving each control face with n corners the regular n-gon as its domain
 * (corner k at angle 2 pi k / n) and every child the domain position of what it refines (the
 * corner's, the edge's midpoint, the centre) tiles that n-gon with the surface polygons: a
 * linear parametrization of the patch, the same along an edge from both of its faces.
 *
 * The corners of a patch are the surface vertices that refine the control face's corners, so
 * the polygon they span (its chord) hugs the patch. Doo-Sabin refines vertices and edges into
 * faces of their own, so there every surface polygon is its own patch (SetToPolygons), as at
 * level 0.
 */

#ifndef vtkFFDSurfacePatches_h
#define vtkFFDSurfacePatches_h

#include "vtkFFDPolygons.h"
#include "vtkType.h"

#include <cmath>
#include <vector>

struct vtkFFDSurfacePatches
{
  /** The corners of each patch (surface vertex ids, in the control face's order). */
  vtkFFDPolygons Corners;
  /** The patch of each polygon of the current level. */
  std::vector<vtkIdType> PolygonPatch;
  /** Two domain coordinates for each corner of each polygon of the current level. */
  std::vector<double> PolygonDomain;
  /** After Triangulate(): the patch of each triangle, and 6 domain coordinates (3 corners). */
  std::vector<vtkIdType> TrianglePatch;
  std::vector<double> TriangleDomain;

  /** How a refined polygon's corner derives from its parent polygon (Refine()). */
  static constexpr int FaceChild = -1000000;
  static int VertexChild(int corner) { return corner; }
  static int EdgeChild(int edge) { return -1 - edge; } // edge k joins corners k and k + 1

  /** Corner k of the regular n-gon, the domain of a face with n corners. */
  static void RegularCorner(vtkIdType n, vtkIdType k, double domain[2])
  {
    const double angle =
      2.0 * 3.14159265358979323846 * static_cast<double>(k % n) / static_cast<double>(n);
    domain[0] = std::cos(angle);
    domain[1] = std::sin(angle);
  }

  /**
   * The frame of a patch from three of its corners: U = c1 - c0, V = cLast - c0 and the unit
   * normal W = U x V / |U x V|, the columns of `frame` (U, V, W: 9 values). The tangential
   * offset of a blended anchor moves with it, the same wherever on the patch the anchor lies.
   * False when the corners span no area.
   */
  static bool Frame(const double* c0, const double* c1, const double* cLast, double frame[9])
  {
    for (int i = 0; i < 3; ++i)
    {
      frame[i] = c1[i] - c0[i];
      frame[3 + i] = cLast[i] - c0[i];
    }
    frame[6] = frame[1] * frame[5] - frame[2] * frame[4];
    frame[7] = frame[2] * frame[3] - frame[0] * frame[5];
    frame[8] = frame[0] * frame[4] - frame[1] * frame[3];
    const double length =
      std::sqrt(frame[6] * frame[6] + frame[7] * frame[7] + frame[8] * frame[8]);
    if (!(length > 0.0))
    {
      return false;
    }
    for (int i = 6; i < 9; ++i)
    {
      frame[i] /= length;
    }
    return true;
  }

  /** Every polygon of `polygons` a patch of its own, over its regular polygon. */
  void SetToPolygons(const vtkFFDPolygons& polygons);

  /**
   * One refinement step: `child` polygons from `parent` ones (the current level), child c lying
   * in parent `childParent[c]`, each of its corners given by a rule (`rules`, aligned with
   * child.Points: VertexChild(k), EdgeChild(k) or FaceChild of the parent's corners).
   */
  void Refine(const vtkFFDPolygons& parent, const vtkFFDPolygons& child,
    const std::vector<vtkIdType>& childParent, const std::vector<int>& rules);

  /**
   * One step of vtkFFDButterflyRefinement: triangle t becomes children 4t .. 4t + 3, with
   * corners (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca).
   */
  void SplitTriangles(const vtkFFDPolygons& parent, const vtkFFDPolygons& child);

  /** The triangles of `polygons` (the current level) as fans from each first corner. */
  void Triangulate(const vtkFFDPolygons& polygons);
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDSurfacePatches.h
