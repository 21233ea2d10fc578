// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDBindingArrays
 * @brief   Names and checks of the data that travels between the filters (private helper).
 *
 * Everything vtkFFDControlSurface, vtkFFDBind and vtkFFDDeform pass to each other is a plain
 * named array, so a chain survives a saved file and ParaView's client/server split. The surface
 * carries point `Normals`, field `FFDSignature`, the stencil rows over the control points (for
 * the influence colour), the patches of the refined faces and, with Limit on, the limit
 * signature, control points and face points. A bound object carries the arrays of its binding
 * kind (below, one group a kind: nearest facet, blended facet, nearest limit, blended limit)
 * and the same signature. The checks here return an empty string when all is well, otherwise
 * the message for vtkErrorMacro.
 */

#ifndef vtkFFDBindingArrays_h
#define vtkFFDBindingArrays_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkDataArray;
class vtkDataObject;
class vtkDoubleArray;
class vtkFFDChangedIds;
class vtkFFDCheckedWeights;
class vtkIdTypeArray;
class vtkPointSet;
class vtkPolyData;

namespace vtkFFDBindingArrays
{
extern const char* const SignatureName;
extern const char* const NormalsName;
extern const char* const TriangleName;
extern const char* const BarycentricName;
extern const char* const LocalName;
extern const char* const InfluenceName;
extern const char* const StencilOffsetsName;
extern const char* const StencilIndicesName;
extern const char* const StencilWeightsName;
extern const char* const ControlPointCountName;
// The surface's patches (vtkFFDSurfacePatches), for blended binding.
extern const char* const PatchName;
extern const char* const PatchDomainName;
extern const char* const PatchOffsetsName;
extern const char* const PatchCornersName;
// A blended binding: K anchors a point (vtkFFDBlendedBinding).
extern const char* const BlendTriangleName;
extern const char* const BlendBarycentricName;
extern const char* const BlendLocalName;
extern const char* const BlendWeightName;
// Field data of a blended binding: the BlendWidth it was made with, so that points added later
// (vtkFFDAdaptiveRefine) are bound with the same rule.
extern const char* const BlendWidthName;
// A blended binding with limit anchors (Limit on, vtkFFDBlendedLimit): K anchors a point, each
// a limit patch, its ptex (s, t), the local coordinates in its face's frame and a weight; in
// field data the FFDLimitSignature and FFDBlendWidth as above.
extern const char* const BlendLimitPatchName;
extern const char* const BlendLimitParameterName;
extern const char* const BlendLimitLocalName;
extern const char* const BlendLimitWeightName;

// A limit binding (vtkFFDLimitBinding): per point its limit patch, ptex (s, t) and coordinates
// in the limit frame; in field data the description of the patches it was bound to.
extern const char* const LimitPatchName;
extern const char* const LimitParameterName;
extern const char* const LimitLocalName;
extern const char* const LimitSignatureName;
// Field data of a limit surface (Loop or Catmull-Clark with Limit): the control points and the
// checked control polygons, from which vtkFFDLimitPatches is built.
extern const char* const LimitControlPointsName;
extern const char* const LimitFaceOffsetsName;
extern const char* const LimitFacePointsName;
/** The signature string stored in `data`'s field data, or "" when there is none. */
std::string GetSignature(vtkDataObject* data);
void SetSignature(vtkDataObject* data, const std::string& signature);

/**
 * The first tuple of `array` with a NaN or infinite component, or -1. Quick for doubles (a
 * vectorized test of the exponent bits): it runs on every update.
 */
vtkIdType FirstNonFinite(vtkDataArray* array);
/**
 * The same over the tuples of `tuples` only (a set over `array`'s tuples): for a local update,
 * whose other tuples hold values already checked.
 */
vtkIdType FirstNonFinite(vtkDoubleArray* array, const vtkFFDChangedIds& tuples);

/**
 * Check that `surface` can anchor a binding: triangles only, at least one, point ids in range,
 * finite coordinates, a finite 3-component `Normals` point array covering every point, and a
 * signature. Without `checkTriangles` (triangles known to have passed, vtkFFDCheckedTriangles)
 * the cells are only counted.
 */
std::string CheckSurface(vtkPolyData* surface, bool checkTriangles = true);

/**
 * The surface's stencil table, as vtkFFDControlSurface stores it in field data: row v of
 * `Offsets` .. `Offsets + 1` lists the control points (`Indices`) and `Weights` of surface
 * vertex v. It lets vtkFFDBind compute a control point's influence without the control mesh.
 */
struct Stencils
{
  vtkSmartPointer<vtkIdTypeArray> Offsets;
  vtkSmartPointer<vtkIdTypeArray> Indices;
  vtkSmartPointer<vtkDoubleArray> Weights;
  vtkSmartPointer<vtkIdTypeArray> ControlPointCount; // one value: the control mesh's points

  /** The weight of control point `k` in surface vertex `v` (0 when it has none). */
  double Weight(vtkIdType v, vtkIdType k) const;
};

/** Store `stencils` in `surface`'s field data (the arrays are shared, not copied). */
void SetStencils(vtkDataObject* surface, const Stencils& stencils);

/**
 * Read and check the stencil arrays of `surface` (one row per point, indices in range). On
 * failure returns the message.
 */
std::string GetStencils(vtkPolyData* surface, Stencils& stencils);

/**
 * The point arrays of a binding of one kind (vtkFFDBindingKind), as the types the filters read:
 * K = Anchors slots a point (1 for the nearest kinds), K anchor ids (a surface triangle or a
 * limit patch; -1 ends a point's list), 2 K surface parameters (barycentric or ptex), 3 K local
 * coordinates and, for the blended kinds, K weights.
 */
struct KindArrays
{
  int Kind = -1;
  int Anchors = 0;
  vtkSmartPointer<vtkIdTypeArray> Anchor;
  vtkSmartPointer<vtkDoubleArray> Parameter;
  vtkSmartPointer<vtkDoubleArray> Local;
  vtkSmartPointer<vtkDoubleArray> Weight;

  /** Array `index` in the kind's order (vtkFFDBindingKind::GetArrayName), or nullptr. */
  vtkDataArray* Get(int index) const;
};

/**
 * Find, check and convert the point arrays of binding kind `kind` in `object`: each present
 * with its components (vtkFFDBindingKind::GetComponentsPerAnchor times K, K the anchor array's
 * components) and one tuple per point, the anchors integers; for the blended kinds the
 * weights of the anchors before the first -1 finite and non-negative with a sum of 1 at every
 * point (not checked again while `checked`, if given, holds them). Other numeric types are
 * converted. On failure returns the message and leaves `arrays` partial.
 */
std::string GetKindArrays(
  vtkPointSet* object, int kind, KindArrays& arrays, vtkFFDCheckedWeights* checked = nullptr);

/**
 * Check the patch arrays of `surface` that blended binding and its deformation read: integer
 * cell array `FFDPatch` and 6-component cell array `FFDPatchDomain` with one tuple per
 * triangle, integer field arrays `FFDPatchOffsets` (from 0 to the corner count, at least 3
 * corners a patch) and `FFDPatchCorners` (surface point ids), patch ids in range.
 */
std::string CheckPatches(vtkPolyData* surface);

/** What a limit surface carries for limit bindings. */
struct LimitSurface
{
  bool Loop = false; // else Catmull-Clark
  vtkSmartPointer<vtkDoubleArray> ControlPoints;
  vtkSmartPointer<vtkIdTypeArray> FaceOffsets;
  vtkSmartPointer<vtkIdTypeArray> FacePoints;
};
/** Store `limit` in `surface`'s field data (the arrays are shared). */
void SetLimitSurface(vtkDataObject* surface, const LimitSurface& limit);
/** Whether `surface` carries a limit surface's arrays. */
bool HasLimitSurface(vtkPolyData* surface);
/**
 * Read and check the limit arrays of `surface`: 3-component finite control points, offsets
 * from 0 increasing to the point count, point ids in range. On failure returns the message.
 */
std::string GetLimitSurface(vtkPolyData* surface, LimitSurface& limit);
/** The string field `name` of `data`, or "". */
std::string GetFieldString(vtkDataObject* data, const char* name);
void SetFieldString(vtkDataObject* data, const char* name, const std::string& value);
/** Store the BlendWidth of a blended binding in `object`'s field data. */
void SetBlendWidth(vtkPointSet* object, double width);

/**
 * Check the stored BlendWidth: none (a binding from before it was stored) or one finite,
 * non-negative number. On failure returns the message.
 */
std::string CheckBlendWidth(vtkPointSet* object);

/** The BlendWidth stored in `object`'s field data (passed CheckBlendWidth), or `fallback` when
 * there is none. */
double GetBlendWidth(vtkPointSet* object, double fallback);
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDBindingArrays.h
