// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDBind
 * @brief   Attach any point set to a subdivision control surface (the paper's eqs. 1-4).
 *
 * vtkFFDBind takes an object on port 0 (any vtkPointSet: a surface mesh, a point cloud, an
 * unstructured grid) and the output of vtkFFDControlSurface on port 1 (SetSurfaceConnection).
 * How each point is bound is BindingMode. The default, VOLUME (below), binds a grid over the
 * control surface and keeps each point's rest position: smooth in a loose cage, a box around
 * the object, where the paper's rule tears. NEAREST is the paper's rule, local and the cheapest
 * to update. For every object point p it finds the nearest point q on the triangulated surface
 * (Embree closest-point queries, finished in double precision), with barycentric weights (uq, vq,
 * 1 - uq - vq) of the triangle's vertices v1, v2, v3. It interpolates the vertex normals to nq,
 * builds the frame U = v2 - v1, V = v3 - v1, W = nq / |nq| and solves p = q + uU + vV + wW.
 *
 * The output is the object itself, unchanged (cells, points and arrays pass through), plus the
 * point arrays that freeze it in the deformation space, with the nearest rule:
 * - `FFDTriangle` (vtkIdType): the surface triangle holding q;
 * - `FFDBarycentric` (2 components): (uq, vq), the weights of v1 and v2;
 * - `FFDLocal` (3 components): (u, v, w);
 * (and `FFDInfluence` when InfluenceControlPoint is set) and the surface's `FFDSignature` in
 * field data. These are plain named arrays, so a binding
 * survives a saved file, ParaView's client/server split and pyvista. Binding costs 48 bytes per
 * point whatever the size of the control mesh.
 *
 * Ties between equally near triangles go to the lowest triangle id, so the binding does not
 * depend on Embree's traversal order or the number of threads. The query radius is seeded with
 * the distance to the nearest surface vertex, so points far from the surface stay cheap. The
 * loop over points is threaded (as many threads as VTK's SMP backend gives, one under
 * Sequential; the setting is never changed) and reports progress.
 *
 * Properties (defaults): BindingMode (VOLUME), VolumeResolution (40), VolumeBand (1.5),
 * BlendWidth (2), MaximumAnchors (24),
 * InfluenceControlPoint (-1, off). Read-only counters for tests:
 * NumberOfBindings, NumberOfLocatorBuilds. Ports: see vtkFFDSurfaceInputAlgorithm (port 1 is a
 * vtkFFDControlSurface output; InfluenceControlPoint also reads its stencil arrays
 * `FFDStencilOffsets`, `FFDStencilIndices`, `FFDStencilWeights`, `FFDControlPointCount`).
 *
 * The last binding is kept while the object and the surface are unchanged (changing only
 * InfluenceControlPoint binds nothing anew), and the surface's closest-point structure while the
 * surface is unchanged, so a modified or another object binds without building it again. Points
 * are visited in a spatial order (a counting sort into a grid), so each search is seeded by a
 * nearby point's answer even for a shuffled point cloud.
 *
 * A limit of the nearest-point rule (the paper's): where a point has two nearly equidistant
 * surface points (the medial axis of the surface, e.g. the middle of a box-shaped control mesh)
 * its neighbours may bind to different sheets, and a non-rigid edit tears the object there.
 * SetBindingModeToBlended() binds every point to up to MaximumAnchors anchors instead, each one
 * the record of a nearest binding plus a weight, with anchors and weights continuous in the
 * point (see Documentation/binding-modes.md): no tears, for K times the memory and about K
 * times the deformation cost. Its point arrays are `FFDBlendTriangle` (K components),
 * `FFDBlendBarycentric` (2 K), `FFDBlendLocal` (3 K) and `FFDBlendWeight` (K), unused slots last
 * with triangle -1 and weight 0; it needs the patch arrays vtkFFDControlSurface writes
 * (`FFDPatch`, `FFDPatchDomain`, `FFDPatchOffsets`, `FFDPatchCorners`).
 *
 * Limit binding: when the surface comes from vtkFFDControlSurface with Limit on (Loop
 * or Catmull-Clark), the nearest rule binds each point to its nearest point on the exact limit
 * surface instead of the facets: a limit patch, its ptex parameters (s, t) and the point's
 * coordinates in the orthonormal frame of the limit tangent and normal there (point arrays
 * `FFDLimitPatch` (vtkIdType), `FFDLimitParameter` (2), `FFDLimitLocal` (3), 48 bytes a point,
 * and the patches' description `FFDLimitSignature` in field data). The frame turns smoothly
 * with the point, so the deformed object has no kinks at the level's facet edges. The nearest
 * point is found on a tessellation of the limit surface and finished by Newton steps on the
 * limit patches (vtkFFDLimitBinding); the patches are OpenSubdiv's (adaptive refinement, Gregory
 * end caps at extraordinary vertices). Blended mode on such a surface keeps its search but anchors
 * on the limit surface too (vtkFFDBlendedLimit): each anchor's point of its control face is carried
 * to its limit patch and ptex (s, t), the anchor is that exact limit point, and the point's offset
 * from it is stored in the face's frame (point arrays `FFDBlendLimitPatch` (K, vtkIdType),
 * `FFDBlendLimitParameter` (2 K), `FFDBlendLimitLocal` (3 K), `FFDBlendLimitWeight` (K), 56 bytes
 * an anchor as a facet one, with `FFDLimitSignature` and `FFDBlendWidth` in field data). Limit
 * off, Doo-Sabin and Butterfly keep the facet binding.
 *
 * Volume binding (the default, SetBindingModeToVolume()): for a loose control mesh, a box around
 * the object, whose medial axis the nearest rule tears at and the blended mode crumples around. A
 * regular grid of VolumeResolution nodes along the longest side covers the surface; nodes outside
 * the surface or within VolumeBand spacings inside it are bound by the nearest rule (on the limit
 * surface when the surface has one), and the displacement of the deeper nodes is the harmonic
 * extension of theirs. Object points read that displacement by cubic B-spline at their rest
 * position: smooth (C2) everywhere, exact for identity and rigid motions, and 24 bytes a point
 * (the point array `FFDVolumeRest`) whatever the control mesh; the grid (`FFDVolumeGrid`,
 * `FFDVolumeDeep` and the nodes' binding `FFDVolumeNode...`) is in field data. A point beyond
 * the grid continues the field linearly. An open control surface has no inside: it is bound by
 * the nearest rule, with a warning. vtkFFDAdaptiveRefine and the local updates of vtkFFDDeform
 * need a nearest or blended binding. See Documentation/binding-modes.md.
 *
 * Errors, each with an empty output: a surface without triangles, `Normals` or `FFDSignature`,
 * or with non-finite points or normals or point ids out of range; object points with NaN or
 * infinite coordinates (the first is named); points Embree cannot place; a point whose frame
 * is degenerate. An empty object gives an empty output and no error.
 *
 * Example (`object` any vtkPointSet, `control` its control mesh):
 *
 * @code
 * vtkNew< vtkFFDControlSurface > surface; // Loop, level 3
 * surface->SetInputData(control);
 * vtkNew< vtkFFDBind > bind;
 * bind->SetInputData(object);
 * bind->SetSurfaceConnection(surface->GetOutputPort());
 * bind->Update(); // the object with FFDVolumeRest, the grid and FFDSignature
 * bind->SetBindingModeToNearest();
 * bind->Update(); // the paper's rule: FFDTriangle, FFDBarycentric, FFDLocal and FFDSignature
 * @endcode
 *
 * @sa vtkFFDControlSurface vtkFFDDeform
 */

#ifndef vtkFFDBind_h
#define vtkFFDBind_h

#include "SubdivisionFFDFiltersModule.h" // for export macro
#include "vtkFFDSurfaceInputAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkDoubleArray;

class SUBDIVISIONFFDFILTERS_EXPORT vtkFFDBind : public vtkFFDSurfaceInputAlgorithm
{
public:
  static vtkFFDBind* New();
  vtkTypeMacro(vtkFFDBind, vtkFFDSurfaceInputAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Binding modes: the paper's nearest point, a blend of several anchors, or the volume space
   * of the control surface.
   */
  enum BindingModeType
  {
    NEAREST = 0,
    BLENDED = 1,
    VOLUME = 2
  };

  ///@{
  /**
   * How points are bound. NEAREST: the paper's rule, one anchor at the nearest surface
   * point, 48 bytes a point; it tears where two sheets of the surface are about equally near.
   * BLENDED: up to MaximumAnchors anchors with smooth weights, continuous everywhere (see the
   * class description), 56 bytes an anchor slot. VOLUME (default): the points read a smooth
   * displacement field of the volume inside a closed control surface (see the class
   * description), 24 bytes a point; an open surface has no inside, and is bound as NEAREST
   * with a warning.
   */
  vtkSetClampMacro(BindingMode, int, NEAREST, VOLUME);
  vtkGetMacro(BindingMode, int);
  void SetBindingModeToNearest() { this->SetBindingMode(NEAREST); }
  void SetBindingModeToBlended() { this->SetBindingMode(BLENDED); }
  void SetBindingModeToVolume() { this->SetBindingMode(VOLUME); }
  ///@}

  ///@{
  /**
   * Volume mode: the nodes of the volume grid along the longest side of the control surface's
   * bounds (the grid has cubic cells and 2 more on each side). Finer follows the surface's
   * bends more closely and costs more at binding time and at each update. Default 40, range 8
   * to 512.
   */
  vtkSetClampMacro(VolumeResolution, int, 8, 512);
  vtkGetMacro(VolumeResolution, int);
  ///@}

  ///@{
  /**
   * Volume mode: the depth, in grid spacings, of the band inside the control surface whose
   * nodes follow the surface by the nearest rule; deeper nodes take the harmonic extension of
   * theirs. Default 1.5, range 0.5 to 16.
   */
  vtkSetClampMacro(VolumeBand, double, 0.5, 16.0);
  vtkGetMacro(VolumeBand, double);
  ///@}

  ///@{
  /**
   * Blended mode: the width of the band of anchors, relative to the point's nearest distance d0
   * (anchors up to (1 + BlendWidth) d0 away count, with weights falling to zero at the band's
   * edge). Wider is smoother and uses more anchors. Default 2, range 0 to 100.
   */
  vtkSetClampMacro(BlendWidth, double, 0.0, 100.0);
  vtkGetMacro(BlendWidth, double);
  ///@}

  ///@{
  /**
   * Blended mode: the most anchors a point keeps (K, the components of its arrays); beyond K
   * the band narrows to the (K+1)-th nearest, so anchors still enter with zero weight. Memory is
   * 56 K bytes a point whatever the control mesh. Default 24, range 1 to 64.
   */
  vtkSetClampMacro(MaximumAnchors, int, 1, 64);
  vtkGetMacro(MaximumAnchors, int);
  ///@}

  ///@{
  /**
   * A control point whose influence to write, or -1 (default: none). When set, the output also
   * holds the point array `FFDInfluence`: for every object point, the weight of that control
   * point in the point's anchor q on the surface (the sum over the anchor triangle's corners of
   * barycentric weight times the corner's subdivision weight), zero where q does not depend on
   * it. Colour the object by it to see the region the control point moves (paper figures 12,
   * 15, 22). It is read from the stencil arrays the control surface carries in field data. A
   * volume binding reads it like its displacement: the grid nodes' influence, extended
   * harmonically to the deep nodes.
   * Changing only this setting does not bind again: the last binding is kept while the object
   * and the surface are unchanged, and only `FFDInfluence` is computed anew.
   */
  vtkSetClampMacro(InfluenceControlPoint, vtkIdType, -1, VTK_ID_MAX);
  vtkGetMacro(InfluenceControlPoint, vtkIdType);
  ///@}

  /**
   * How many times this filter has bound an object. Tests use it to show that moving the
   * control mesh re-runs no binding.
   */
  vtkGetMacro(NumberOfBindings, vtkIdType);

  /**
   * How many times this filter has built the closest-point structure (Embree's BVH) of a
   * surface. It is kept while the surface on port 1 is unchanged, so binding another or a
   * modified object to the same surface does not build it again.
   */
  vtkGetMacro(NumberOfLocatorBuilds, vtkIdType);

protected:
  vtkFFDBind();
  ~vtkFFDBind() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int BindingMode = VOLUME;
  double BlendWidth = 2.0;
  int MaximumAnchors = 24;
  int VolumeResolution = 40;
  double VolumeBand = 1.5;
  vtkIdType InfluenceControlPoint = -1;
  vtkIdType NumberOfBindings = 0;
  vtkIdType NumberOfLocatorBuilds = 0;

private:
  vtkFFDBind(const vtkFFDBind&) = delete;
  void operator=(const vtkFFDBind&) = delete;

  bool CheckObjectPoints(vtkPointSet* object);
  bool PrepareLocator(vtkPolyData* surface);
  bool BindObject(vtkPointSet* object, vtkPolyData* surface);
  /** Volume mode: false (after an error) when it failed, else `bound` says whether it bound. */
  bool BindVolume(vtkPolyData* surface, bool& bound);
  bool PrepareBlended(vtkPolyData* surface);
  bool BindBlended(vtkPointSet* object, vtkPolyData* surface);
  bool AddInfluence(vtkPolyData* surface, vtkPointSet* output);
  /**
   * The limit patches of `surface`, built when its signature changed. Returns the surface's
   * control points, or null after an error.
   */
  vtkDoubleArray* PrepareLimitPatches(vtkPolyData* surface);
  bool PrepareBlendedLimit(vtkPolyData* surface);
  bool PrepareLimit(vtkPolyData* surface);
  bool BindLimit(vtkPointSet* object, vtkPolyData* surface);
  bool AddLimitInfluence(vtkPointSet* output);

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
