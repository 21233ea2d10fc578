// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDBindingKind
 * @brief   The kinds of binding vtkFFDBind makes and the point arrays each one stores.
 *
 * A bound object carries its binding as plain point arrays, so that it survives a saved file
 * and ParaView's client/server split. Which arrays depends on the kind:
 *
 * | kind           | made by vtkFFDBind with        | point arrays (components)                  |
 * |----------------|--------------------------------|--------------------------------------------|
 * | NEAREST        | BindingMode NEAREST            | FFDTriangle (1), FFDBarycentric (2),       |
 * |                |                                | FFDLocal (3)                               |
 * | NEAREST_LIMIT  | NEAREST on a surface with Limit| FFDLimitPatch (1), FFDLimitParameter (2),  |
 * |                |                                | FFDLimitLocal (3)                          |
 * | BLENDED        | BindingMode BLENDED            | FFDBlendTriangle (K), FFDBlendBarycentric  |
 * |                |                                | (2 K), FFDBlendLocal (3 K), FFDBlendWeight |
 * |                |                                | (K)                                        |
 * | BLENDED_LIMIT  | BLENDED on a surface with Limit| FFDBlendLimitPatch (K), FFDBlendLimitPara- |
 * |                |                                | meter (2 K), FFDBlendLimitLocal (3 K),     |
 * |                |                                | FFDBlendLimitWeight (K)                    |
 * | VOLUME         | BindingMode VOLUME             | FFDVolumeRest (3)                          |
 *
 * A VOLUME binding keeps only the rest position of each point: the point reads the
 * displacement of a lattice of nodes (field arrays `FFDVolumeGrid`, `FFDVolumeDeep` and the
 * nodes' own nearest binding, `FFDVolumeNode...`; see vtkFFDBind), so it has no anchors.
 * K is the number of anchor slots a point has (vtkFFDBind's MaximumAnchors); the first array
 * of a kind holds the anchors (a surface triangle or a limit patch; -1 ends a point's list),
 * and its presence says which kind an object carries (Find()). This class is that table, the
 * one place the filters and the Python package read it from; it has only static members.
 *
 * @sa vtkFFDBind vtkFFDDeform
 */

#ifndef vtkFFDBindingKind_h
#define vtkFFDBindingKind_h

#include "SubdivisionFFDFiltersModule.h" // for export macro
#include "vtkObject.h"

class vtkPointSet;

class SUBDIVISIONFFDFILTERS_EXPORT vtkFFDBindingKind : public vtkObject
{
public:
  static vtkFFDBindingKind* New();
  vtkTypeMacro(vtkFFDBindingKind, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum KindType
  {
    NEAREST = 0,
    NEAREST_LIMIT,
    BLENDED,
    BLENDED_LIMIT,
    VOLUME,
    NUMBER_OF_KINDS
  };

  /** The kind's name ("Nearest", "NearestLimit", "Blended", "BlendedLimit",
   * "Volume"), or nullptr. */
  static const char* GetName(int kind);

  /** Whether the kind's anchors are limit patches (a surface with Limit on). */
  static bool IsLimit(int kind);

  /** Whether the kind blends several anchors a point with weights (its last array). */
  static bool IsBlended(int kind);

  /** How many point arrays the kind stores (0 for a kind out of range). */
  static int GetNumberOfArrays(int kind);

  /** The name of the kind's point array `index` (the anchors first), or nullptr. */
  static const char* GetArrayName(int kind, int index);

  /**
   * Components of array `index` for each anchor slot: the array has this many times K
   * components (K = 1 for the nearest kinds). 0 when out of range.
   */
  static int GetComponentsPerAnchor(int kind, int index);

  /**
   * The kind of binding `object` carries (the first kind whose anchor array it has), or -1.
   * The arrays are not checked here (vtkFFDDeform does that).
   */
  static int Find(vtkPointSet* object);

protected:
  vtkFFDBindingKind() = default;
  ~vtkFFDBindingKind() override = default;

private:
  vtkFFDBindingKind(const vtkFFDBindingKind&) = delete;
  void operator=(const vtkFFDBindingKind&) = delete;
};

#endif
