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

#include "vtkType.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkPolyData;

class vtkFFDControlMeshTopology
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
