// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDRefinementForest
 * @brief   Conforming adaptive refinement of triangles, polygons and lines (private helper).
 *
 * The topology and rest geometry of vtkFFDAdaptiveRefine, with no pipeline in it. Every object
 * triangle is the root of a tree of 1-to-4 splits at its edge midpoints ("red" splits), every
 * polygon is kept whole until it is split into a fan from its first corner (by connectivity),
 * and every line segment is split at midpoints. An edge is split once for all the cells that
 * share it, so its midpoint is one point: no T-junction and no crack. The leaves are written
 * out with the edge midpoints their neighbours made ("green" closure: one split edge gives two
 * triangles, two give three, three give four), each child in its parent's orientation.
 *
 * Two rules keep the output well shaped. A leaf triangle never has an edge split twice (before
 * a half of an edge is split, the coarser leaf faces that hold the whole edge are refined
 * first, recursively), so the closure patterns above are all there is; and a refinable leaf
 * triangle with two or more split edges is refined itself, so green triangles do not pile up.
 *
 * Points are kept across refinements: an edge's midpoint is made once, at the mean of its ends'
 * rest positions, and reused when the same edge is split again later (after ResetCells(), or a
 * green diagonal tested in an earlier pass). New points are "pending" until the owner has bound
 * and deformed them (MarkPointsBound()). Edges of cells that must not change (FreezeEdge()) are
 * never split, and the leaves holding them are never refined.
 *
 * A refinement pass (MakeTestMidpoints(), then RefinePass()) tests the output edges of every
 * refinable leaf: an edge is bad when the deformed position of its rest midpoint is farther
 * than a tolerance from the mean of its deformed ends. The triangles a leaf is written as are
 * tested the same way at their centroids (a bend inside a triangle whose edges pass can stray
 * up to 4/3 of the tolerance from it at the centroid; centroids are test points only, never
 * output). A leaf with a bad edge or centroid is refined (a polygon: split into its fan), a bad
 * line piece is split, up to the maximum level.
 */

#ifndef vtkFFDRefinementForest_h
#define vtkFFDRefinementForest_h

#include "vtkNew.h"
#include "vtkType.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

class vtkDoubleArray;

class vtkFFDRefinementForest
{
public:
  vtkFFDRefinementForest();
  ~vtkFFDRefinementForest();
  vtkFFDRefinementForest(const vtkFFDRefinementForest&) = delete;
  vtkFFDRefinementForest& operator=(const vtkFFDRefinementForest&) = delete;

  ///@{
  /** Points: the input's first (ids kept), then the midpoints made so far. */
  void ResetPoints(vtkDoubleArray* inputPoints);
  vtkIdType GetNumberOfPoints() const;
  vtkIdType GetNumberOfInputPoints() const { return this->InputPoints; }
  /** Rest positions of every point, 3 components, double. */
  vtkDoubleArray* GetRestPoints() { return this->Rest; }
  /** The two points whose midpoint `point` is (for a new point; input points have none). */
  void GetParents(vtkIdType point, vtkIdType& a, vtkIdType& b) const;
  /** The points from this one on are pending: not yet bound and deformed by the owner. */
  vtkIdType GetFirstPendingPoint() const { return this->FirstPending; }
  void MarkPointsBound() { this->FirstPending = this->GetNumberOfPoints(); }
  ///@}

  ///@{
  /**
   * Cells. Reset to none (the points and their bindings stay), then add the input's cells.
   * Each Add returns the index to write the cell with. Ids must be valid, distinct where it
   * matters (the owner checks).
   */
  void ResetCells(int maximumLevel);
  vtkIdType AddTriangle(vtkIdType a, vtkIdType b, vtkIdType c);
  vtkIdType AddPolygon(const vtkIdType* ids, vtkIdType count);
  vtkIdType AddPolyline(const vtkIdType* ids, vtkIdType count);
  /** An edge of a cell that passes through unchanged: it is never split. */
  void FreezeEdge(vtkIdType a, vtkIdType b);
  ///@}

  /** Keep the cells, allow them to be refined to another level (a higher one). */
  void SetMaximumLevel(int level) { this->MaximumLevel = level; }
  int GetMaximumLevel() const { return this->MaximumLevel; }

  ///@{
  /**
   * One refinement pass, in two steps: MakeTestMidpoints() makes the midpoint of every edge
   * the pass tests (pending when new). Once the owner has bound and deformed the pending
   * points, RefinePass() refines where an edge is bad: where its deformed midpoint lies farther
   * than `tolerance` from the mean of its deformed ends (`deformed` holds 3 doubles per point).
   * Returns how many cells changed.
   */
  void MakeTestMidpoints();
  vtkIdType RefinePass(const double* deformed, double tolerance);
  /**
   * A pass skips the leaves it found good since their neighbourhood last changed; after the
   * deformation changed (a new update), every leaf must be tested again.
   */
  void ForgetTests();
  ///@}

  ///@{
  /**
   * The refined cells. `emit(type, ids, count)` is called once per output cell with a VTK
   * cell type (VTK_TRIANGLE; VTK_POLYGON, or the input's own type when unchanged; a polyline
   * is written as one VTK_POLY_LINE, or VTK_LINE when still a single segment).
   */
  using Emitter = std::function<void(int, const vtkIdType*, vtkIdType)>;
  void WriteTriangle(vtkIdType index, const Emitter& emit) const;
  void WritePolygon(vtkIdType index, int unchangedType, const Emitter& emit) const;
  void WritePolyline(vtkIdType index, int unchangedType, const Emitter& emit) const;
  ///@}

private:
  struct Edge
  {
    vtkIdType A, B; // A < B
    Edge(vtkIdType a, vtkIdType b)
      : A(a < b ? a : b)
      , B(a < b ? b : a)
    {
    }
    bool operator==(const Edge& other) const { return this->A == other.A && this->B == other.B; }
  };
  /// Three point ids, sorted: a triangle's centroid.
  struct Triple
  {
    vtkIdType Id[3];
    Triple(vtkIdType a, vtkIdType b, vtkIdType c)
      : Id{ a, b, c }
    {
      std::sort(this->Id, this->Id + 3);
    }
    bool operator==(const Triple& o) const
    {
      return this->Id[0] == o.Id[0] && this->Id[1] == o.Id[1] && this->Id[2] == o.Id[2];
    }
  };
  struct TripleHash
  {
    std::size_t operator()(const Triple& t) const
    {
      return std::hash<std::uint64_t>()(
        (static_cast<std::uint64_t>(t.Id[0]) * 0x9E3779B97F4A7C15ull ^
          static_cast<std::uint64_t>(t.Id[1])) *
          0xC2B2AE3D27D4EB4Full ^
        static_cast<std::uint64_t>(t.Id[2]));
    }
  };
  struct EdgeHash
  {
    std::size_t operator()(const Edge& e) const
    {
      return std::hash<std::uint64_t>()(
        static_cast<std::uint64_t>(e.A) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(e.B));
    }
  };
  struct Midpoint
  {
    vtkIdType Point;
    bool Split; // the edge is split in the current cells
  };
  struct Triangle
  {
    vtkIdType Corner[3];
    vtkIdType FirstChild; // -1 for a leaf; children are consecutive
    int Level;
    bool Good; // tested and found good, none of its edges split since
  };
  struct Polygon
  {
    vtkIdType Offset, Count; // in PolygonIds
    vtkIdType FirstTriangle; // -1 until split into its fan of Count - 2 triangles
    bool Good;
  };
  struct Polyline
  {
    vtkIdType Offset, Count; // in PolylineIds
  };
  /// A leaf face holding an edge: a triangle (>= 0) or an unsplit polygon (~index, < 0).
  using FaceRef = vtkIdType;

  vtkIdType MidpointOf(vtkIdType a, vtkIdType b);
  vtkIdType CentroidOf(vtkIdType a, vtkIdType b, vtkIdType c);
  vtkIdType NewPoint(const double rest[3], vtkIdType a, vtkIdType b, int level);
  const Midpoint* FindMidpoint(vtkIdType a, vtkIdType b) const;
  bool IsSplit(vtkIdType a, vtkIdType b) const;
  bool IsFrozen(vtkIdType a, vtkIdType b) const;
  int PointLevel(vtkIdType point) const;
  bool ParentEdge(vtkIdType a, vtkIdType b, vtkIdType& p, vtkIdType& q) const;

  bool CanRefine(const Triangle& triangle) const;
  bool Refine(vtkIdType triangle);
  bool SplitPiece(vtkIdType a, vtkIdType b);
  bool PrepareSplit(vtkIdType a, vtkIdType b);
  bool ReleaseEdge(vtkIdType a, vtkIdType b);
  void Split(vtkIdType a, vtkIdType b);
  void SplitIntoFan(vtkIdType polygon);
  vtkIdType CloseGreenTriangles();

  void AddFace(vtkIdType a, vtkIdType b, FaceRef face);
  void RemoveFace(vtkIdType a, vtkIdType b, FaceRef face);
  void AddTriangleFaces(vtkIdType triangle);

  /// The triangles a leaf is written as, with its neighbours' midpoints: 3 ids each in
  /// `corners` (room for 4 triangles); returns the number of ids.
  int LeafPattern(const Triangle& triangle, vtkIdType corners[12]) const;
  void WriteChain(vtkIdType a, vtkIdType b, std::vector<vtkIdType>& ids) const;
  bool ChainIsBad(vtkIdType a, vtkIdType b, const double* deformed, double tolerance2);
  void ForEachPolygonTest(
    const Polygon& polygon, const std::function<void(vtkIdType, vtkIdType)>& visit) const;
  void ForEachLeafTest(const Triangle& triangle,
    const std::function<void(vtkIdType, vtkIdType)>& visit,
    const std::function<void(vtkIdType, vtkIdType, vtkIdType)>& visitTriangle) const;
  void ForEachPieceTest(
    vtkIdType a, vtkIdType b, const std::function<void(vtkIdType, vtkIdType)>& visit) const;
  bool IsBad(vtkIdType a, vtkIdType b, const double* deformed, double tolerance2) const;
  /// Whether the test point `point` (bound, deformed) strays from the mean of `ids` (2 or 3).
  bool Strays(vtkIdType point, const vtkIdType* ids, int count, const double* deformed,
    double tolerance2) const;

  vtkNew<vtkDoubleArray> Rest;
  vtkIdType InputPoints = 0;
  vtkIdType FirstPending = 0;
  std::vector<vtkIdType> Parents;    // two per new point
  std::vector<unsigned char> Levels; // per new point
  std::unordered_map<Edge, Midpoint, EdgeHash> Midpoints;
  std::unordered_map<Triple, vtkIdType, TripleHash> Centroids;
  std::unordered_set<Edge, EdgeHash> Frozen;
  std::unordered_map<Edge, std::vector<FaceRef>, EdgeHash> Faces;

  int MaximumLevel = 0;
  std::vector<Triangle> Triangles;
  std::vector<Polygon> Polygons;
  std::vector<vtkIdType> PolygonIds;
  std::vector<Polyline> Polylines;
  std::vector<vtkIdType> PolylineIds;
  std::vector<vtkIdType> GreenQueue; // leaf triangles that gained a split edge
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDRefinementForest.h
