/**
 * @class   vtkFFDSubdivisionStencils
 * @brief   A subdivision surface as a fixed sparse matrix times the control points (private).
 *
 * Build() refines the checked control polygons once with OpenSubdiv (Loop or Catmull-Clark) and
 * keeps: the stencil table (row i gives surface vertex i as a weighted sum of control points,
 * with indices into the original, uncompacted control points), the level-k polygons, their
 * triangulation by connectivity (a fan from each polygon's first vertex) and the triangles
 * around each vertex. Evaluate() is then the whole per-edit cost: the sparse product and the
 * area-weighted unit vertex normals, both threaded with vtkSMPTools.
 */

#ifndef vtkFFDSubdivisionStencils_h
#define vtkFFDSubdivisionStencils_h

#include "vtkType.h"

#include <string>
#include <vector>

class vtkFFDControlMeshTopology;

class vtkFFDSubdivisionStencils
{
public:
  enum class Scheme
  {
    Loop,
    CatmullClark
  };

  /**
   * Refine `topology` `level` times. Refuses (false, Error()) when the estimated memory of the
   * result exceeds `memoryBudget` bytes, before anything large is allocated.
   */
  bool Build(
    const vtkFFDControlMeshTopology& topology, Scheme scheme, int level, double memoryBudget);
  const std::string& Error() const { return this->ErrorMessage; }

  /** Estimated bytes for refining `topology` to `level` (stencils, topology, output). */
  static double EstimateBytes(const vtkFFDControlMeshTopology& topology, Scheme scheme, int level);

  /**
   * Surface points (3 per vertex) and unit normals from control points given as 3 doubles each.
   */
  void Evaluate(const double* controlPoints, double* surfacePoints, double* normals) const;

  vtkIdType GetNumberOfVertices() const
  {
    return static_cast<vtkIdType>(this->StencilOffsets.size()) - 1;
  }
  /** Level-k polygons, as offsets and point ids. */
  const std::vector<vtkIdType>& GetPolygonOffsets() const { return this->PolygonOffsets; }
  const std::vector<vtkIdType>& GetPolygonPoints() const { return this->PolygonPoints; }
  /** Their triangulation: three point ids per triangle. */
  const std::vector<vtkIdType>& GetTriangles() const { return this->Triangles; }
  vtkIdType GetNumberOfTriangles() const
  {
    return static_cast<vtkIdType>(this->Triangles.size() / 3);
  }

private:
  void SetIdentityStencils(const vtkFFDControlMeshTopology& topology);
  bool RefineWithOpenSubdiv(const vtkFFDControlMeshTopology& topology, Scheme scheme, int level);
  void Triangulate();
  void BuildVertexTriangles();
  void ComputeNormals(const double* surfacePoints, double* normals) const;

  // Stencil table, compressed rows: StencilOffsets[i] .. StencilOffsets[i+1].
  std::vector<vtkIdType> StencilOffsets;
  std::vector<vtkIdType> StencilIndices;
  std::vector<double> StencilWeights;

  std::vector<vtkIdType> PolygonOffsets;
  std::vector<vtkIdType> PolygonPoints;
  std::vector<vtkIdType> Triangles;

  // Triangles around each vertex, compressed rows.
  std::vector<vtkIdType> VertexTriangleOffsets;
  std::vector<vtkIdType> VertexTriangles;

  std::string ErrorMessage;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDSubdivisionStencils.h
