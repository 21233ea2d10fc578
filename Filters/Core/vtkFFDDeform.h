// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDDeform
 * @brief   Move a bound object with the subdivision surface of a moved control mesh (eqs. 5-8).
 *
 * Port 0 is a bound object: the output of vtkFFDBind, or a file saved from it, carrying the
 * point arrays `FFDTriangle`, `FFDBarycentric`, `FFDLocal` and the field-data `FFDSignature`.
 * Port 1 (SetSurfaceConnection) is the output of vtkFFDControlSurface for the moved control
 * mesh: same connectivity, scheme and level as the surface the object was bound to. For every
 * point, the stored numbers rebuild q', U', V', W' on the moved surface and the point moves to
 * p' = q' + uU' + vV' + wW'. Every cell and every array of the object passes through; the
 * output points are double precision.
 *
 * It has no settings: its interface is its two ports (and the read-only counter
 * NumberOfPlacedPoints). Port 1 needs what vtkFFDControlSurface writes: triangles, the point
 * array `Normals` and the field-data `FFDSignature`.
 *
 * The work per point is a handful of multiply-adds on three surface vertices, threaded in one
 * loop (on as many threads as VTK's SMP backend gives: one under Sequential; a million
 * points move in a few milliseconds, so progress is reported once, at the end). Nothing is
 * searched: the surface is never re-bound.
 *
 * Local updates (paper section 3.4): when the surface on port 1 changed only in part (a few
 * control points moved) and the binding is the one of the last update, only the points whose
 * anchor triangle has a moved vertex (position or normal, compared bit for bit with the last
 * update's surface; for a blended binding, any of its anchor triangles or the corners of that
 * triangle's patch frame) are placed again, into the last output's point array: in place when
 * nothing downstream holds it, otherwise into the array handed out before it (brought up to
 * date) or a copy, so whoever kept the last output never sees it change. The result is bit for bit
 * that of a full update. NumberOfPlacedPoints says how many points the last update placed. The
 * first local update of a binding indexes the points by triangle (one pass over them; a few bytes a
 * point).
 *
 * A limit binding (`FFDLimitPatch`, `FFDLimitParameter`, `FFDLimitLocal`, made by vtkFFDBind on
 * a Loop or Catmull-Clark surface with Limit on) is moved on the exact limit surface of the moved
 * control mesh: once per update the patch points of the moved control points, then per point
 * the limit patch's basis at its (s, t), the limit frame there and p' = q' + a E1' + b E2' + c N'.
 * Port 1 must then be a limit surface (its field arrays `FFDLimitControlPoints`,
 * `FFDLimitFaceOffsets`, `FFDLimitFacePoints`) whose patches match the binding's
 * `FFDLimitSignature`. A blended binding with limit anchors (`FFDBlendLimitPatch`,
 * `FFDBlendLimitParameter`, `FFDBlendLimitLocal`, `FFDBlendLimitWeight`, vtkFFDBind in blended
 * mode on such a surface) moves each anchor on the moved limit surface the same way, its offset
 * in the frame of its control face's limit corners, and the point to the weighted mean
 * (vtkFFDBlendedLimit). Local updates re-place the points one of whose anchors' patches, or
 * the patches of its face's frame corners, reads a moved patch point.
 *
 * A volume binding (`FFDVolumeRest` and the field arrays of its grid, vtkFFDBind in volume
 * mode) moves the grid's bound nodes with the moved surface (limit or facets, as they were
 * bound), extends their displacement harmonically to the deep nodes (a sparse Cholesky
 * factorization per binding, one solve per update) and moves every point by the cubic B-spline
 * read of that field at its rest position. The deep nodes depend on the whole control mesh, so
 * every point is placed at every update (NumberOfPlacedPoints counts them all).
 *
 * Errors, each with an empty output and a message that names the problem: a missing binding
 * array, one with the wrong number of components or of tuples (both counts are given), a
 * triangle id outside the surface, a surface whose `FFDSignature` differs from the one the
 * object was bound to (both are given), and points that would move to NaN or infinity. An
 * empty object gives an empty output and no error. In a VTK pipeline the outputs of the filters
 * below a failed one are emptied too (see vtkFFDSurfaceInputAlgorithm).
 *
 * Example (the moved control mesh `moved`, the bound object from vtkFFDBind `bind`):
 *
 * @code
 * vtkNew< vtkFFDControlSurface > movedSurface; // same scheme and level as the bound one
 * movedSurface->SetInputData(moved);
 * vtkNew< vtkFFDDeform > deform;
 * deform->SetInputConnection(bind->GetOutputPort());
 * deform->SetSurfaceConnection(movedSurface->GetOutputPort());
 * deform->Update(); // edit `moved`'s points, call Modified() on them, Update() again
 * @endcode
 *
 * @sa vtkFFDControlSurface vtkFFDBind
 */

#ifndef vtkFFDDeform_h
#define vtkFFDDeform_h

#include "SubdivisionFFDFiltersModule.h" // for export macro
#include "vtkFFDSurfaceInputAlgorithm.h"
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDoubleArray;
class vtkFFDBlendedLimit;
class vtkFFDCheckedTriangles;
class vtkFFDCheckedWeights;
class vtkFFDLimitPatches;
class vtkIdTypeArray;
class vtkFFDLocalPlacement;
class vtkFFDRecycledArray;
class vtkFFDVolumeDeformation;
class vtkPointSet;
class vtkPolyData;

class SUBDIVISIONFFDFILTERS_EXPORT vtkFFDDeform : public vtkFFDSurfaceInputAlgorithm
{
public:
  static vtkFFDDeform* New();
  vtkTypeMacro(vtkFFDDeform, vtkFFDSurfaceInputAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * How many object points the last update placed: all of them after a full update (the first
   * one, a new binding or surface connectivity, most of the surface moved), only those anchored
   * to a moved part of the surface after a local one, none after a failure or when the surface
   * did not change.
   */
  vtkGetMacro(NumberOfPlacedPoints, vtkIdType);

protected:
  vtkFFDDeform();
  ~vtkFFDDeform() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkIdType NumberOfPlacedPoints = 0;

private:
  vtkFFDDeform(const vtkFFDDeform&) = delete;
  void operator=(const vtkFFDDeform&) = delete;

  /** Moves a limit-bound object on the limit surface of `surface` into `output`. */
  bool DeformOnLimit(vtkPointSet* object, vtkPolyData* surface, vtkPointSet* output);
  /** Moves a volume binding with the volume space of `surface`. */
  bool DeformInVolume(vtkPointSet* object, vtkPolyData* surface, vtkPointSet* output);
  /** Moves a blended binding with limit anchors on the limit surface of `surface`. */
  bool DeformBlendedOnLimit(vtkPointSet* object, vtkPolyData* surface, vtkPointSet* output);
  /**
   * The limit patches of `surface`, built when its signature changed, and the check that
   * `object` was bound to them. Returns the surface's control points, or null after an error.
   */
  vtkDoubleArray* PrepareLimitPatches(vtkPointSet* object, vtkPolyData* surface);
  /** The object with `movedPoints` as `output`, which now holds them: the next update's last. */
  void HandOut(vtkPointSet* object, vtkDoubleArray* movedPoints, vtkPointSet* output);

  std::unique_ptr<vtkFFDRecycledArray> MovedPoints;
  std::unique_ptr<vtkFFDLocalPlacement> LocalPlacement;
  std::unique_ptr<vtkFFDCheckedTriangles> CheckedTriangles;
  std::unique_ptr<vtkFFDCheckedWeights> CheckedWeights;
  std::unique_ptr<vtkFFDVolumeDeformation> Volume;
  // The limit patches of the last limit surface, by its FFDSignature.
  std::unique_ptr<vtkFFDLimitPatches> LimitPatches;
  std::string LimitPatchesSignature;
  // Their patch points a patch, for local updates (the array stands for the connectivity).
  std::vector<vtkIdType> LimitPatchOffsets;
  vtkSmartPointer<vtkIdTypeArray> LimitPatchVertices;
  // The faces of those patches for blended limit anchors, and the patch points each anchor
  // reads, for local updates; built with the first blended limit binding on them.
  std::unique_ptr<vtkFFDBlendedLimit> BlendedLimit;
  std::vector<vtkIdType> BlendedLimitOffsets;
  vtkSmartPointer<vtkIdTypeArray> BlendedLimitVertices;
};

#endif
