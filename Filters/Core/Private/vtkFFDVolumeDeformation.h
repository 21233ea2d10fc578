// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDVolumeDeformation
 * @brief   Moves an object bound in the volume space of a control surface (private).
 *
 * vtkFFDDeform's path for a volume binding (vtkFFDVolumeBinding writes it). Per update: the
 * lattice's bound nodes move with the moved surface, through a vtkFFDDeform of its own (exact
 * on the limit surface when the binding is; its local updates re-place only the nodes near a
 * moved part); the deep nodes take the harmonic extension of their displacement
 * (vtkFFDHarmonicField, factored once per binding); every object point reads the displacement
 * at its rest position by cubic B-spline (vtkFFDTricubicRead). The deep nodes depend on the
 * whole cage, so every object point is placed at every update.
 *
 * Prepare() reads and checks the binding and is cheap while its arrays are the ones of the
 * last update (same arrays, unmodified): the node set, the factorization and the nodes'
 * deformation are kept.
 */

#ifndef vtkFFDVolumeDeformation_h
#define vtkFFDVolumeDeformation_h

#include "vtkFFDHarmonicField.h"
#include "vtkFFDVolumeLattice.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkWeakPointer.h"

#include <string>
#include <utility>
#include <vector>

class vtkAbstractArray;
class vtkDoubleArray;
class vtkFFDDeform;
class vtkPointSet;
class vtkFFDOwnedFilterMessages;
class vtkPolyData;

class vtkFFDVolumeDeformation
{
public:
  vtkFFDVolumeDeformation();
  ~vtkFFDVolumeDeformation();
  vtkFFDVolumeDeformation(const vtkFFDVolumeDeformation&) = delete;
  vtkFFDVolumeDeformation& operator=(const vtkFFDVolumeDeformation&) = delete;

  /**
   * Move the points of `object` with the moved control surface `surface` into `moved` (3
   * doubles a point). The problem, or "" on success.
   */
  std::string Move(vtkPointSet* object, vtkPolyData* surface, double* moved);

private:
  /** Read the binding of `object` (unless it is the last one); the problem or "". */
  std::string Prepare(vtkPointSet* object);
  std::string ReadNodes(vtkPointSet* object);

  vtkFFDVolumeLattice Lattice;
  vtkFFDHarmonicField Field;
  vtkNew<vtkFFDDeform> NodeDeform;
  vtkNew<vtkFFDOwnedFilterMessages> Messages; // of NodeDeform
  vtkNew<vtkPolyData> Nodes;
  std::vector<vtkIdType> FixedNodes; // lattice id of each node of Nodes
  std::vector<double> Displacement;  // 3 a lattice node
  // The arrays the prepared binding was read from, with their modification times.
  std::vector<std::pair<vtkWeakPointer<vtkAbstractArray>, vtkMTimeType>> Source;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDVolumeDeformation.h
