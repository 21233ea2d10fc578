// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDVolumeBinding
 * @brief   Binds an object to the volume space of a control surface: a lattice whose nodes near
 *          or outside the surface are bound by the paper's nearest rule (private).
 *
 * vtkFFDBind's VOLUME mode. A loose cage (a box around the object) has a medial axis where
 * the nearest rule tears; the volume space does not. Bind() places a vtkFFDVolumeLattice over
 * the surface, marks the nodes deep inside it, and binds the other nodes with a vtkFFDBind of
 * its own in nearest mode, so they follow the surface exactly as the paper's points do (on the
 * limit surface when the surface carries one). The deep nodes carry nothing: their
 * displacement is the harmonic extension of the bound nodes' (vtkFFDHarmonicField). The
 * object's points carry only their rest position; they read the lattice by cubic B-spline
 * (vtkFFDTricubicRead). Nothing grows with the control mesh: 24 bytes a point and, per node,
 * one byte and the nearest binding of the nodes that have one.
 *
 * Write() adds to a bound object the point array `FFDVolumeRest` and the field arrays
 * `FFDVolumeGrid` (vtkFFDVolumeLattice), `FFDVolumeDeep` (one byte a node) and the node
 * binding: the arrays of the node's nearest kind, their names prefixed by `FFDVolumeNode`
 * (`FFDVolumeNodeLimitPatch` for `FFDLimitPatch`, ...), one tuple per node that is not deep,
 * in node order. vtkFFDVolumeDeformation reads them back.
 *
 * The influence of a control point (AddInfluence()) is read from the nodes the same way.
 */

#ifndef vtkFFDVolumeBinding_h
#define vtkFFDVolumeBinding_h

#include "vtkFFDHarmonicField.h"
#include "vtkFFDVolumeLattice.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>

class vtkAlgorithm;
class vtkDataObject;
class vtkFFDBind;
class vtkFFDSurfaceLocator;
class vtkPointSet;
class vtkFFDOwnedFilterMessages;
class vtkPolyData;
class vtkUnsignedCharArray;

class vtkFFDVolumeBinding
{
public:
  static const char* const DeepName;
  /** The field-array name of node binding array `name` ("FFDLimitPatch" ->
   * "FFDVolumeNodeLimitPatch"). */
  static std::string NodeArrayName(const char* name);

  vtkFFDVolumeBinding();
  ~vtkFFDVolumeBinding();
  vtkFFDVolumeBinding(const vtkFFDVolumeBinding&) = delete;
  vtkFFDVolumeBinding& operator=(const vtkFFDVolumeBinding&) = delete;

  /**
   * Bind to `surface` (closed: IsClosed()) on a lattice of `resolution` nodes along its longest
   * side, deep nodes beyond `band` spacings inside, reporting progress as `progress` (may be
   * null). The problem, or "" on success.
   */
  std::string Bind(vtkPolyData* surface, const vtkFFDSurfaceLocator& locator, int resolution,
    double band, vtkAlgorithm* progress);

  /** Whether every edge of `surface`'s triangles has two of them: the surface has an inside. */
  static bool IsClosed(vtkPolyData* surface);

  /** Remove the field arrays of any volume binding from `data`. */
  static void Remove(vtkDataObject* data);

  /** Add the binding of `output`'s points (their rest positions) and of the lattice to it. */
  void Write(vtkPointSet* output) const;

  /**
   * Add `FFDInfluence` for control point `controlPoint` to `output` (bound by the last Bind()):
   * the nodes' influence (that of their nearest anchors), extended harmonically to the deep
   * nodes and read like the displacement, so it is the weight of the control point in how the
   * point moves. The problem, or "".
   */
  std::string AddInfluence(vtkPointSet* output, vtkIdType controlPoint);

  const vtkFFDVolumeLattice& GetLattice() const { return this->Lattice; }

private:
  vtkFFDVolumeLattice Lattice;
  vtkSmartPointer<vtkUnsignedCharArray> Deep;
  std::unique_ptr<vtkFFDHarmonicField> Field; // for the influence, made with its first request
  vtkNew<vtkFFDBind> NodeBind;
  vtkNew<vtkFFDOwnedFilterMessages> Messages; // of NodeBind
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDVolumeBinding.h
