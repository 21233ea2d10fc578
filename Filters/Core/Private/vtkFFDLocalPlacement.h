// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDLocalPlacement
 * @brief   Which object points an edit moves, for vtkFFDDeform's local updates (private helper).
 *
 * The paper's section 3.4: moving one control point changes a finite region of the surface, so
 * only the object points anchored there move. Between two updates of vtkFFDDeform with the same
 * binding and the same surface connectivity, Begin() compares the surface's points and normals
 * with those of the last update, bit for bit, and finds the anchors (triangles) with a changed
 * vertex, then, through a vtkFFDAnchorIndex of the binding, the points with a changed anchor.
 * PlaceChanged() hands runs of those points to the same placement code a full update runs on
 * every point, so the output is bit for bit that of a full update. The rest of the output is the
 * last update's: the very array when nothing else holds it, else the one handed out before,
 * brought up to date, or a copy (vtkFFDRecycledArray), so a downstream filter that kept the last
 * output never sees it change.
 *
 * The dirty test is "a point has an anchor with a changed vertex", whatever the anchors are:
 * the triangle of the nearest binding (one anchor a point, three vertices an anchor), several
 * triangles of a blended binding (several anchors a point, unused slots -1), a patch of an
 * exact-limit binding (the patch's control vertices; Surface::AnchorVertexOffsets for patches
 * of different sizes), several patches of a blended binding with limit anchors (each patch's
 * points and those of its face's frame corners, vtkFFDBlendedLimit::AnchorVertices).
 *
 * It declines (Begin() returns null: place every point) on the first update, after a failed
 * one, when the binding arrays or the surface connectivity are others or were modified, when the
 * last output array was changed by someone, and when more than half the anchors or points would
 * be placed anyway (a whole-mesh edit costs one comparison of the surface more than before).
 * The index is built at the first local update of a binding: one pass over the anchor array.
 */

#ifndef vtkFFDLocalPlacement_h
#define vtkFFDLocalPlacement_h

#include "vtkDataArray.h"
#include "vtkFFDAnchorIndex.h"
#include "vtkFFDChangedIds.h"
#include "vtkFFDThreading.h"
#include "vtkType.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <vector>

class vtkDataArray;
class vtkDoubleArray;
class vtkFFDRecycledArray;

class vtkFFDLocalPlacement
{
public:
  /** What the placement reads from the surface. */
  struct Surface
  {
    const double* Points = nullptr;  // 3 a vertex
    const double* Normals = nullptr; // 3 a vertex
    vtkIdType NumberOfVertices = 0;
    // Anchor a's vertices: AnchorVertices[AnchorVertexOffsets[a] .. AnchorVertexOffsets[a + 1]),
    // or, without offsets, AnchorVertices[VerticesPerAnchor a + j] for j < VerticesPerAnchor.
    const vtkIdType* AnchorVertices = nullptr;
    const vtkIdType* AnchorVertexOffsets = nullptr;
    int VerticesPerAnchor = 3;
    vtkIdType NumberOfAnchors = 0;
    vtkDataArray* Connectivity = nullptr; // the array the anchors' vertices come from
  };

  /** What the placement reads from the bound object. */
  struct Binding
  {
    const vtkIdType* Anchors = nullptr; // AnchorsPerPoint a point; ids out of range: none
    int AnchorsPerPoint = 1;
    vtkIdType NumberOfPoints = 0;
    std::vector<vtkDataArray*> Arrays; // every array the placement reads
  };

  /**
   * Start an update: compare `surface` with the last update's and remember it and `binding`.
   * Returns the array to place into when only some points need placing (the last output with
   * its values, from `output`), or null when every point must be placed.
   */
  vtkDoubleArray* Begin(
    const Surface& surface, const Binding& binding, vtkFFDRecycledArray& output);

  /**
   * Calls place(first, last) for runs of the points Begin() found (threaded through
   * vtkFFDThreading, as a full update) and returns how many there were.
   */
  template <typename Place>
  vtkIdType PlaceChanged(Place& place);

  /** The end of an update: a failed one leaves nothing for the next one to build on. */
  void End(bool succeeded) { this->Valid = succeeded; }

private:
  bool SameBinding(const Binding& binding) const;
  void RememberBinding(const Binding& binding);
  bool SameConnectivity(const Surface& surface) const;
  void RememberConnectivity(const Surface& surface);
  /** Copies the surface's points and normals, marking the vertices that differ. */
  void CompareVertices(const Surface& surface, bool mark);
  /** The same, vertex by vertex, for the vertices first .. last - 1. */
  void CompareRange(const Surface& surface, vtkIdType first, vtkIdType last);
  void BuildVertexAnchors(const Surface& surface);
  /** The anchors with a changed vertex; false when more than half of them. */
  bool FindChangedAnchors(const Surface& surface);
  /** The points with a changed anchor; false when more than half of them. */
  bool FindChangedPoints(const Binding& binding);

  bool Valid = false;
  // The binding and surface connectivity of the last update.
  std::vector<vtkWeakPointer<vtkDataArray>> BindingArrays;
  std::vector<vtkMTimeType> BindingTimes;
  vtkIdType NumberOfPoints = -1;
  int AnchorsPerPoint = 0;
  vtkWeakPointer<vtkDataArray> Connectivity;
  vtkMTimeType ConnectivityTime = 0;
  vtkIdType NumberOfVertices = -1;
  vtkIdType NumberOfAnchors = -1;
  // The surface of the last update, and the anchors around each vertex (compressed rows).
  std::vector<double> LastPoints;
  std::vector<double> LastNormals;
  std::vector<vtkIdType> VertexAnchorOffsets;
  std::vector<vtkIdType> VertexAnchors;
  vtkFFDAnchorIndex Index;
  vtkFFDChangedIds ChangedVertices;
  vtkFFDChangedIds ChangedAnchors;
  vtkFFDChangedIds ChangedPoints;
};

template <typename Place>
vtkIdType vtkFFDLocalPlacement::PlaceChanged(Place& place)
{
  const vtkIdType words = this->ChangedPoints.ListWords();
  const vtkIdType count = this->ChangedPoints.Count();
  // Threads when a full update would use them for as many points (vtkFFDDeform), in chunks of
  // about a grain of points.
  const vtkIdType threadFrom = 4 * vtkFFDThreading::Grain;
  const vtkIdType grain =
    count <= threadFrom ? words : std::max<vtkIdType>(1, words * vtkFFDThreading::Grain / count);
  vtkFFDThreading::For(
    0, words,
    [&](vtkIdType first, vtkIdType last)
    { this->ChangedPoints.ForEachRunOfWords(first, last, place); },
    grain);
  this->ChangedPoints.Clear();
  return count;
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDLocalPlacement.h
