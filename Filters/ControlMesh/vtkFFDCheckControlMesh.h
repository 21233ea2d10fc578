// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDCheckControlMesh
 * @brief   Checks that a polygonal mesh is a valid control mesh and flags what is wrong.
 *
 * A control mesh for SubdivisionFFD needs polygons whose every edge lies in one or two faces,
 * one fan of faces around every vertex, a consistent orientation (outward normals where the
 * mesh is closed), no degenerate face and shared points. vtkFFDControlSurface refuses a mesh at
 * its first fault; this filter finds every fault at once, so a mesh can be repaired or a
 * control-mesh tool tested. The input passes through unchanged (shallow copy) with arrays that
 * flag the problems, for colouring or thresholding in ParaView:
 *
 * - cell arrays (unsigned char, 1 = problem): `FFDNonManifold` (the face has an edge in three
 *   or more faces), `FFDInconsistent` (the face walks a shared edge the same way as its
 *   neighbour; in each piece the faces of the smaller orientation class are flagged),
 *   `FFDDegenerate` (fewer than 3 points, a repeated point, a point id out of range or zero
 *   area), `FFDInward` (the face belongs to a closed piece enclosing a negative volume);
 * - point arrays: `FFDBowTie` (separate fans of faces meet at the point), `FFDNonFinite` (a
 *   NaN or infinite coordinate), `FFDDuplicate` (a used point at the position of a
 *   lower-numbered used point, within 1e-9 of the bounds diagonal), `FFDBoundary` (the point
 *   lies on a boundary edge, an edge of one face: not a fault).
 *
 * After Update(), GetReport() gives a readable account (counts, then each problem with its ids)
 * and the getters give the counts, the Euler characteristic (points used by faces minus edges
 * plus faces: 2 for a closed sphere-like mesh, 0 for a torus or an open tube) and the id lists.
 * Face ids are cell ids of the input (vertices and lines, if any, come first); only polygons
 * are checked. A mesh with problems is not an error: the filter only reports it.
 *
 * Example (Python):
 * @code
 * check = vtkFFDCheckControlMesh()
 * check.SetInputData(mesh)
 * check.Update()
 * if not check.GetValid():
 *     print(check.GetReport())
 * @endcode
 *
 * @sa vtkFFDControlSurface vtkFeatureEdges
 */

#ifndef vtkFFDCheckControlMesh_h
#define vtkFFDCheckControlMesh_h

#include "SubdivisionFFDControlMeshModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class vtkIdTypeArray;

class SUBDIVISIONFFDCONTROLMESH_EXPORT vtkFFDCheckControlMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkFFDCheckControlMesh* New();
  vtkTypeMacro(vtkFFDCheckControlMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The account of the last check: counts, then every problem with its ids. */
  const char* GetReport() const;

  ///@{
  /** Results of the last check (zero before the first Update()). */
  bool GetValid() const;
  bool GetClosed() const;
  vtkIdType GetEulerCharacteristic() const;
  vtkIdType GetNumberOfFaces() const;
  vtkIdType GetNumberOfEdges() const;
  vtkIdType GetNumberOfUsedPoints() const;
  vtkIdType GetNumberOfBoundaryEdges() const;
  vtkIdType GetNumberOfPieces() const;
  vtkIdType GetNumberOfInwardPieces() const;
  vtkIdType GetNumberOfNonManifoldEdges() const;
  vtkIdType GetNumberOfBowTieVertices() const;
  vtkIdType GetNumberOfInconsistentFaces() const;
  vtkIdType GetNumberOfDegenerateFaces() const;
  vtkIdType GetNumberOfNonFinitePoints() const;
  vtkIdType GetNumberOfDuplicatePoints() const;
  ///@}

  ///@{
  /**
   * The ids behind the counts: non-manifold edges as (low, high) point-id pairs (2
   * components), bow-tie, non-finite and duplicate point ids, inconsistent, degenerate and
   * inward face (cell) ids.
   */
  vtkIdTypeArray* GetNonManifoldEdges();
  vtkIdTypeArray* GetBowTieVertices();
  vtkIdTypeArray* GetInconsistentFaces();
  vtkIdTypeArray* GetDegenerateFaces();
  vtkIdTypeArray* GetNonFinitePoints();
  vtkIdTypeArray* GetDuplicatePoints();
  vtkIdTypeArray* GetInwardFaces();
  ///@}

protected:
  vtkFFDCheckControlMesh();
  ~vtkFFDCheckControlMesh() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkFFDCheckControlMesh(const vtkFFDCheckControlMesh&) = delete;
  void operator=(const vtkFFDCheckControlMesh&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals; // the last check's diagnosis, and its id lists
};

#endif
