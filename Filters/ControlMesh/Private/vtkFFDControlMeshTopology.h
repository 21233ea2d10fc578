// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDControlMeshTopology
 * @brief   Checked, consistently oriented polygons of a control mesh (private helper).
 *
 * The gate in front of OpenSubdiv, which reads out of bounds on bad indices before its own
 * validation runs. Build() reads the polygons of a vtkPolyData and refuses, with a message that
 * names the face, edge or point: no polygons, point ids out of range, faces with fewer than
 * three points or a repeated point, non-finite coordinates, edges in more than two faces, bow-tie
 * vertices and orientations that cannot be made consistent (a non-orientable piece). Faces whose
 * orientation disagrees with their piece are flipped, and the count is reported. The hash of the
 * input connectivity identifies the topology for caching and signatures.
 */

#ifndef vtkFFDControlMeshTopology_h
#define vtkFFDControlMeshTopology_h

#include "SubdivisionFFDControlMeshModule.h" // for export macro
#include "vtkType.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkPolyData;

/**
 * Everything wrong with a control mesh, found at once (where Build() stops at the first fault),
 * for vtkFFDCheckControlMesh and the tools' own output checks. Face ids are cell ids of the
 * vtkPolyData (vertices and lines come first there); only its polygons are read. Edges, pieces,
 * orientation and fans are those of the polygons usable as faces (3 or more points, ids in
 * range, no repeated point), found by the same steps as Build().
 */
struct SUBDIVISIONFFDCONTROLMESH_EXPORT vtkFFDControlMeshDiagnosis
{
  vtkIdType NumberOfPoints = 0;
  vtkIdType NumberOfUsedPoints = 0;
  vtkIdType NumberOfFaces = 0;
  vtkIdType NumberOfEdges = 0;
  vtkIdType NumberOfBoundaryEdges = 0;
  vtkIdType NumberOfPieces = 0;
  vtkIdType NumberOfNonPolygonCells = 0;
  vtkIdType EulerCharacteristic = 0;
  /** No boundary edge, no non-manifold edge, at least one face. */
  bool Closed = false;
  /** Edges in three or more faces, as (low, high) point ids. */
  std::vector<std::array<vtkIdType, 2>> NonManifoldEdges;
  /** Faces with an edge in three or more faces. */
  std::vector<vtkIdType> NonManifoldFaces;
  /** Points on a boundary edge (an edge of one face): not a fault. */
  std::vector<vtkIdType> BoundaryPoints;
  /** Points where separate fans of faces meet. */
  std::vector<vtkIdType> BowTieVertices;
  /**
   * Faces walking a shared edge the same way as their neighbour: in each piece the faces of the
   * smaller orientation class, plus, in a piece that cannot be oriented, the faces where the
   * contradiction shows.
   */
  std::vector<vtkIdType> InconsistentFaces;
  /** Faces with fewer than 3 points, a repeated point, a point id out of range or zero area. */
  std::vector<vtkIdType> DegenerateFaces;
  /** Points with a NaN or infinite coordinate. */
  std::vector<vtkIdType> NonFinitePoints;
  /** Used points at the position of a lower-numbered used point (unshared copies). */
  std::vector<vtkIdType> DuplicatePoints;
  /** Faces of closed, orientable pieces that enclose a negative volume (normals inward). */
  std::vector<vtkIdType> InwardFaces;
  vtkIdType NumberOfInwardPieces = 0;

  /** True when there is no problem at all (and at least one face). */
  bool Ok() const;
  /** A readable, multi-line account: the counts, then every problem with the ids involved. */
  std::string Report() const;
};

class SUBDIVISIONFFDCONTROLMESH_EXPORT vtkFFDControlMeshTopology
{
public:
  /**
   * Read and check the polygons of `control`. Returns false and sets Error() on a fault.
   */
  bool Build(vtkPolyData* control);

  /**
   * Check only the coordinates of `control` (finite), for a control mesh whose polygons are
   * those of the last successful Build(). Returns false and sets Error() on a fault.
   */
  bool CheckPoints(vtkPolyData* control);

  /** Why Build() failed. */
  const std::string& Error() const { return this->ErrorMessage; }

  /** Number of faces whose orientation was flipped to agree with their piece. */
  vtkIdType GetNumberOfFlippedFaces() const { return this->FlippedFaces; }

  /** Number of points of the control mesh, used or not. */
  vtkIdType GetNumberOfPoints() const { return this->NumberOfPoints; }

  /** Faces as offsets (size faces + 1) into point ids, consistently oriented. */
  const std::vector<vtkIdType>& GetFaceOffsets() const { return this->FaceOffsets; }
  const std::vector<vtkIdType>& GetFacePoints() const { return this->FacePoints; }
  vtkIdType GetNumberOfFaces() const
  {
    return static_cast<vtkIdType>(this->FaceOffsets.size()) - 1;
  }

  /** Look for every problem of `control` at once; never fails. */
  static vtkFFDControlMeshDiagnosis Diagnose(vtkPolyData* control);

  /** FNV-1a hash of the point count and the input polygons, as given. */
  std::uint64_t GetConnectivityHash() const { return this->ConnectivityHash; }

private:
  bool ReadPolygons(vtkPolyData* control);
  bool CheckCoordinates(vtkPolyData* control);
  bool CheckEdgesAndOrient();
  bool CheckVertexFans();
  void Fail(const std::string& message);

  vtkIdType NumberOfPoints = 0;
  std::vector<vtkIdType> FaceOffsets;
  std::vector<vtkIdType> FacePoints;
  std::uint64_t ConnectivityHash = 0;
  vtkIdType FlippedFaces = 0;
  std::string ErrorMessage;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDControlMeshTopology.h
