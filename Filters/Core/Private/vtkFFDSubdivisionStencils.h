// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDSubdivisionStencils
 * @brief   A subdivision surface as fixed linear steps from the control points (private).
 *
 * Build() refines the checked control polygons once and keeps: the steps between levels (the
 * rows that give each level's vertices as weighted sums of the previous level's), their
 * composition, the table of rows that give each surface vertex over the control points (indices
 * of the original, uncompacted control points), the level-k polygons, their triangulation by
 * connectivity (a fan from each polygon's first vertex) and the triangles around each vertex.
 * Evaluate() is then the whole per-edit cost: the steps, level by level (fewer operations than
 * the composed table, whose rows widen with the level), and the vertex normals, threaded by
 * vtkFFDThreading.
 *
 * Loop and Catmull-Clark steps come from OpenSubdiv (PrimvarRefiner::Interpolate); with Limit,
 * its limit masks (PrimvarRefiner::Limit) follow the last step: exact limit positions, and exact
 * limit normals from the two limit tangents. Doo-Sabin and modified Butterfly steps come from
 * vtkFFDDooSabinRefinement and vtkFFDButterflyRefinement. Without Limit the normals are the
 * unit, area-weighted averages of the triangle normals.
 *
 * Everything an evaluation computes stays until the next one (every level's points, the
 * triangles' cross products, which limit normals vanished), so vtkFFDLocalSurfaceUpdate can
 * recompute the part that moved control points reach, through the same range functions
 * (vtkFFDSparseRows::ApplyRange, CrossTriangles, SumCrosses, EvaluateLimitRange) a full
 * evaluation runs: the same bits.
 */

#ifndef vtkFFDSubdivisionStencils_h
#define vtkFFDSubdivisionStencils_h

#include "vtkFFDPolygons.h"
#include "vtkFFDSparseRows.h"
#include "vtkFFDSurfacePatches.h"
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
    CatmullClark,
    DooSabin,
    ModifiedButterfly
  };

  /**
   * Refine `topology` `level` times (at the limit for Loop and Catmull-Clark when `limit`).
   * Refuses (false, Error()) when the result would exceed `memoryBudget` bytes or OpenSubdiv's
   * index range, before anything large is allocated.
   */
  bool Build(const vtkFFDControlMeshTopology& topology, Scheme scheme, int level, bool limit,
    double memoryBudget);
  const std::string& Error() const { return this->ErrorMessage; }

  /**
   * Surface points (3 per vertex) and unit normals from control points given as 3 doubles each.
   * Not for concurrent calls on one object (it reuses its scratch space).
   */
  void Evaluate(const double* controlPoints, double* surfacePoints, double* normals) const;

  vtkIdType GetNumberOfVertices() const { return this->Positions.GetNumberOfRows(); }
  /** The rows of the surface vertices over the control points. */
  const vtkFFDSparseRows& GetPositions() const { return this->Positions; }
  /** Level-k polygons. */
  const vtkFFDPolygons& GetPolygons() const { return this->Polygons; }
  /** Their triangulation: three point ids per triangle. */
  const std::vector<vtkIdType>& GetTriangles() const { return this->Triangles; }
  /** The control face each triangle refines, and where in it (for blended binding). */
  const vtkFFDSurfacePatches& GetPatches() const { return this->Patches; }

private:
  friend class vtkFFDLocalSurfaceUpdate;

  bool CheckSize(
    const vtkFFDControlMeshTopology& topology, Scheme scheme, int level, double memoryBudget);
  bool RefineWithOpenSubdiv(
    const vtkFFDControlMeshTopology& topology, Scheme scheme, int level, bool limit);
  void RefineLevelByLevel(const vtkFFDControlMeshTopology& topology, Scheme scheme, int level);
  void Triangulate();
  void BuildVertexTriangles();
  void AverageTriangleNormals(const double* surfacePoints, double* normals) const;
  /** TriangleCrosses of triangles first .. last - 1 from the surface points. */
  void CrossTriangles(const double* surfacePoints, vtkIdType first, vtkIdType last) const;
  /** Normals of vertices first .. last - 1: their triangles' TriangleCrosses summed, unit. */
  void SumCrosses(double* normals, vtkIdType first, vtkIdType last) const;
  void AverageNormalAt(const double* surfacePoints, vtkIdType vertex, double normal[3]) const;
  void MergeLimitRows(const vtkFFDSparseRows& position, const vtkFFDSparseRows& first,
    const vtkFFDSparseRows& second);
  /**
   * Runs the steps between levels from the control points; the last one writes into
   * `lastLevel`, or into scratch space when it is null. Returns the last level's points.
   */
  const double* RefinePoints(const double* controlPoints, double* lastLevel) const;
  /** Limit points and normals from the last level's points. */
  void EvaluateAtLimit(const double* lastLevel, double* surfacePoints, double* normals) const;
  /** The limit rows of vertices first .. last - 1 (zero normals where the tangents vanish). */
  void EvaluateLimitRange(const double* lastLevel, double* surfacePoints, double* normals,
    vtkIdType first, vtkIdType last) const;

  // The rows of the surface vertices over the control points: the stencil table the output
  // carries. An update does not use them: it refines level by level (LevelSteps[k] gives level
  // k + 1's vertices from level k's; LevelSteps[0] reads the control points by their ids), a
  // third fewer multiply-adds at level 4 than the composed rows, which grow with the level.
  vtkFFDSparseRows Positions;
  std::vector<vtkFFDSparseRows> LevelSteps;
  // With Limit: the rows of the limit position and of the two limit tangents (whose cross
  // product is the limit normal) of each last-level vertex over its ring, merged over the union
  // of their vertices, three weights an entry.
  std::vector<vtkIdType> LimitOffsets;
  std::vector<vtkIdType> LimitIndices;
  std::vector<double> LimitEntryWeights;
  bool UseLimitNormals = false;

  vtkFFDPolygons Polygons;
  std::vector<vtkIdType> Triangles;
  vtkFFDSurfacePatches Patches;
  // Triangles around each vertex, compressed rows.
  std::vector<vtkIdType> VertexTriangleOffsets;
  std::vector<vtkIdType> VertexTriangles;
  // What Evaluate() computed, kept between updates so an edit does not allocate (and the kernel
  // does not zero) fresh pages, and a local update has the last evaluation to build on.
  mutable std::vector<double> TriangleCrosses;
  mutable std::vector<std::vector<double>> LevelPoints; // of each step (not the last without Limit)
  mutable std::vector<unsigned char> VanishedLimitNormals; // with Limit: replaced by averages

  std::string ErrorMessage;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDSubdivisionStencils.h
