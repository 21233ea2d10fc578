// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDBlendedLimit
 * @brief   Limit anchors of the blended binding: control-face domains on the limit surface.
 *
 * With Limit on (Loop, Catmull-Clark), a blended binding (vtkFFDBlendedBinding) anchors its
 * points on the exact limit surface instead of the facets of a level. The blended
 * search is unchanged: it ends, for each anchor, at a point of a control face's domain (the
 * regular n-gon of vtkFFDSurfacePatches). This class carries that domain point to the limit
 * surface and moves the anchors with it:
 * - domain -> ptex: a Loop triangle (the control polygons split into fans from their first
 *   corner, as vtkFFDLimitPatches::Build does) and a Catmull-Clark quad are one ptex face each,
 *   mapped affinely (corner 0 at (0, 0), corner 1 at (1, 0), the last corner at (0, 1)); a
 *   Catmull-Clark n-gon owns n ptex quads, sub-face k the kite (corner k, midpoint of edge k,
 *   centre, midpoint of edge k - 1) of the domain, mapped bilinearly. Both maps agree along the
 *   edges two faces or two sub-faces share, as the limit surface's ptex parametrization does,
 *   so the anchor q = S(patch, s, t) moves continuously with the domain point;
 * - frames: the constant frame of each control face (vtkFFDSurfacePatches::Frame) from the limit
 *   points at its corners 0, 1 and n - 1, evaluated from the patch points, so that binding and
 *   deformation build it by the same arithmetic and a local update knows which patch points it
 *   reads (AnchorVertices());
 * - placement: p' = sum_j w_j (S'(patch_j, s_j, t_j) + F'_j local_j), F_j the frame of the
 *   control face holding patch j. Each anchor alone gives the point back at rest and moves it
 *   rigidly with a rigid motion, so the blend keeps both; q' is smooth in (s, t).
 * An anchor is 56 bytes, as a facet anchor: its limit patch, (s, t), 3 local coordinates and its
 * weight. The queries are thread-safe once built.
 */

#ifndef vtkFFDBlendedLimit_h
#define vtkFFDBlendedLimit_h

#include "vtkType.h"

#include <vector>

class vtkFFDLimitPatches;

class vtkFFDBlendedLimit
{
public:
  /**
   * Take the faces of `patches` (kept by reference): the faces it gave OpenSubdiv, each with
   * its first ptex face, and the face of each patch.
   */
  void Build(const vtkFFDLimitPatches& patches);

  /** The faces: the patches of the surface (Loop: the fanned triangles). */
  vtkIdType GetNumberOfFaces() const { return static_cast<vtkIdType>(this->FaceSize.size()); }
  int GetFaceSize(vtkIdType face) const { return this->FaceSize[face]; }

  /**
   * The limit patch of `domain` (a point of face `face`'s regular n-gon) and its ptex (s, t);
   * -1 when the patch map finds none.
   */
  int ToLimit(vtkIdType face, const double domain[2], double& s, double& t) const;

  /**
   * The frame (9 values: U, V, W, vtkFFDSurfacePatches::Frame) of every face from the limit
   * points of its corners 0, 1 and n - 1 in `patchPoints`.
   */
  void Frames(const double* patchPoints, std::vector<double>& frames) const;

  /**
   * The patch points each limit patch's anchor reads: the patch's own and those of the patches
   * that give its face's frame corners. Patch p's are vertices[offsets[p] .. offsets[p + 1]).
   */
  void AnchorVertices(std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& vertices) const;

  /** The points' anchors: K slots a point, the used ones first, patch -1 ends the list. */
  struct Binding
  {
    int Anchors;
    const vtkIdType* Patch;  // K
    const double* Parameter; // 2 K
    const double* Local;     // 3 K
    const double* Weight;    // K
  };
  struct Problems
  {
    vtkIdType BadPatches = 0;
    vtkIdType BadParameters = 0; // not finite, or far outside the patch
    vtkIdType NonFinite = 0;
  };
  /** Move points first .. last - 1 into `moved`, adding their problems to `problems`. */
  void MoveRange(const double* patchPoints, const double* frames, const Binding& binding,
    vtkIdType first, vtkIdType last, double* moved, Problems& problems) const;

  /** The limit point of patch `patch` at (s, t). */
  void Point(const double* patchPoints, int patch, double s, double t, double q[3]) const;

private:
  /** The ptex face and (s, t) of corner k of `face`. */
  void Corner(vtkIdType face, int k, int& ptex, double& s, double& t) const;

  const vtkFFDLimitPatches* Patches = nullptr;
  std::vector<int> FaceSize;        // corners of each face
  std::vector<int> FirstPtex;       // each face's first ptex face
  std::vector<vtkIdType> PatchFace; // the face of each limit patch
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDBlendedLimit.h
