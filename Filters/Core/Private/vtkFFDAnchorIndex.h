// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDAnchorIndex
 * @brief   For every anchor of a binding, the object points anchored to it (private helper).
 *
 * A bound point is placed from its anchors on the surface: the one triangle of the nearest
 * binding, several triangles of a blended one, a patch of an exact-limit one. When an edit
 * changes a few anchors, the points to place again are those with a changed anchor; this index,
 * the inverse of the binding's anchor array, finds them without visiting the others. It is kept
 * as words of a vtkFFDChangedIds: for anchor a, pairs (w, bits) meaning "the points 64 w + b for
 * the set bits b of `bits`", so a triangle covering a patch of a scanned mesh costs one pair per
 * run of its points rather than one entry per point (about 2 bytes a point for a mesh in scan
 * order, up to 12 for a shuffled cloud), and marking the points of an anchor is a few ORs.
 */

#ifndef vtkFFDAnchorIndex_h
#define vtkFFDAnchorIndex_h

#include "vtkType.h"

#include <cstdint>
#include <vector>

class vtkFFDChangedIds;

class vtkFFDAnchorIndex
{
public:
  /**
   * Index `numberOfPoints` points of `anchorsPerPoint` anchors each (point i's are
   * anchors[anchorsPerPoint i + k]) over the anchors 0 .. numberOfAnchors - 1; ids outside that
   * range (an unused slot, -1) anchor nothing.
   */
  void Build(const vtkIdType* anchors, int anchorsPerPoint, vtkIdType numberOfPoints,
    vtkIdType numberOfAnchors);
  void Clear();
  bool IsBuilt() const { return this->Built; }

  /** How many points anchor `anchor` (a point with the anchor twice counts twice). */
  vtkIdType GetNumberOfPoints(vtkIdType anchor) const { return this->PointCounts[anchor]; }
  /** Insert the points anchored to `anchor` into `points` (of the object's point count). */
  void InsertPoints(vtkIdType anchor, vtkFFDChangedIds& points) const;

private:
  std::vector<vtkIdType> Offsets;      // anchor a's pairs: Offsets[a] .. Offsets[a + 1] - 1
  std::vector<std::uint32_t> WordIds;  // w: the points 64 w .. 64 w + 63
  std::vector<std::uint64_t> WordBits; // which of those
  std::vector<vtkIdType> PointCounts;
  bool Built = false;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDAnchorIndex.h
