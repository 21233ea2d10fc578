// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDBlendedBinding
 * @brief   Bind points to several anchors with weights that vary continuously (private helper).
 *
 * The nearest-point rule (the paper's) tears an object where two sheets of the surface are about
 * equally near: neighbours bind to different sheets. Here every point binds to up to K anchors,
 * each the same record as a nearest binding (a surface triangle, two barycentric weights, the
 * local coordinates of the point in the paper's frame there) plus a weight, and deforms to the
 * weighted mean of what its anchors place. Each anchor alone gives the point back at rest and
 * moves it rigidly with a rigid motion, so the blend keeps both exactly.
 *
 * Anchors are continuous in the point, and so are their weights:
 * - candidates: the triangles of each patch's chord (vtkFFDSurfacePatches: the polygon spanned
 *   by the surface vertices at a control face's corners, split into a fan). The nearest point
 *   of a triangle (a convex set) moves continuously with the point. It is carried onto the patch
 *   through the patch's linear parametrization (chord triangle -> domain -> surface triangle),
 *   which agrees along the edges shared by two patches, so the anchor q is continuous too;
 * - ranking: candidate j at distance d_j from its chord triangle and h_j from that triangle's
 *   plane ranks by r_j = d_j (d_j / h_j)^4: r = d where the point's foot lies inside the chord,
 *   more where it is clamped to an edge or corner, so the other chords of the same sheet, which
 *   would place the point about alike, rank behind those of other sheets (measured: the
 *   largest stretch of the edit falls from 4.1 to 2.8 at L0 for K = 12);
 * - weights: anchor j, of chord area A_j, weighs A_j (1 - t^2)^2 with
 *   t = (r_j - r0) / min(w r0, r_(K+1) - r0), zero for t >= 1, where r0 is the smallest rank,
 *   w the BlendWidth and r_(K+1) the rank of the (K+1)-th candidate. Both scales are
 *   continuous in the point, so an anchor enters or leaves only where its weight is zero; near
 *   the surface the band w r0 is thin and few anchors count, deep inside the cap K bounds them.
 * - placement: the offset p - q is stored in the frame of q's patch (vtkFFDSurfacePatches::
 *   Frame), not of q's surface triangle, so an anchor's placement does not jump where q
 *   crosses from one surface triangle to the next.
 * The weights are normalised; unused slots hold triangle -1 and weight 0, after the used ones.
 *
 * Limit anchors: after UseLimit(), the same search carries each anchor's domain point
 * to the exact limit surface instead of a surface triangle (vtkFFDBlendedLimit): an anchor's
 * slots then hold its limit patch (for the triangle), its ptex (s, t) (for the barycentric
 * weights), the offset p - S(patch, s, t) in the frame of its face built from the face's limit
 * corners, and the same weight.
 * The search measures only the chords that can be among the K + 1 best ranked (a rank is at
 * least the distance): the same anchors as ranking every chord within (1 + w) r0, bit for bit,
 * at a cost that grows little with the control mesh's resolution.
 *
 * Prepare() reads the patch arrays vtkFFDControlSurface writes (cell `FFDPatch`,
 * `FFDPatchDomain`; field `FFDPatchOffsets`, `FFDPatchCorners`), checks them and builds the
 * chords' closest-point structure (vtkFFDSurfaceLocator) and a grid over each patch's domain to
 * find the surface triangle holding a domain point. BindPoint() is thread-safe after it.
 */

#ifndef vtkFFDBlendedBinding_h
#define vtkFFDBlendedBinding_h

#include "vtkFFDSurfaceLocator.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkFFDBlendedLimit;
class vtkDataArray;
class vtkPolyData;

class vtkFFDBlendedBinding
{
public:
  /** Where BindPoint() writes one point's K anchors. */
  struct Anchors
  {
    vtkIdType* Triangle; // K
    double* Barycentric; // 2 K
    double* Local;       // 3 K
    double* Weight;      // K
  };

  /** A candidate chord triangle: its nearest point to the point bound, and its rank. */
  struct Candidate
  {
    double Rank;
    vtkFFDSurfaceLocator::Nearest Foot;
  };

  /** Space one thread reuses from point to point. */
  struct Scratch
  {
    std::vector<Candidate> Best; // the K + 1 best candidates
    // Per chord triangle, the surface triangle its last foot fell in (or -1): nearby points'
    // feet on a chord usually fall in the same one.
    std::vector<vtkIdType> LastTriangle;
  };

  /**
   * Check the patch arrays of `surface` and build the search structures. False and Error()
   * when the arrays are missing or inconsistent.
   */
  bool Prepare(vtkPolyData* surface);
  const std::string& Error() const { return this->ErrorMessage; }

  /**
   * Anchor on the limit surface of `limit` (kept by reference) at `patchPoints` (kept too, the
   * rest control points' patch points) from now on, with its faces' frames. False and Error()
   * when its faces are not the surface's patches.
   */
  bool UseLimit(const vtkFFDBlendedLimit& limit, const double* patchPoints);

  /**
   * Bind `p` to at most `maximumAnchors` anchors over a band of relative width `width`.
   * `hint` is a chord triangle near p (or -1), updated to p's nearest. False when no anchor
   * could be placed (no chord found, or every anchor's frame degenerate).
   */
  bool BindPoint(const double p[3], double width, int maximumAnchors, vtkIdType& hint,
    Scratch& scratch, const Anchors& anchors) const;

  /**
   * Bind every point of `coordinates`, visiting them in `order` (nearby points together),
   * threaded, with progress reported to `algorithm`; `all` points at the arrays of every point.
   * Returns how many points could not be bound; the lowest of their ids in `firstFailure`.
   */
  vtkIdType BindAll(vtkAlgorithm* algorithm, vtkDataArray* coordinates,
    const std::vector<vtkIdType>& order, double width, int maximumAnchors, const Anchors& all,
    vtkIdType& firstFailure) const;

private:
  class CandidateSearch;
  void BuildChords(vtkPolyData* surface);
  void BuildPatchInverses();
  /** Distance from `p` to the plane of chord triangle `chord`. */
  double PlaneDistance(const double p[3], vtkIdType chord) const;
  /**
   * A lower bound of the rank of `chord` from `p`, from the plane distance `h` and the chord's
   * bounding sphere, lowered by `slack` for rounding.
   */
  double RankBound(const double p[3], vtkIdType chord, double h, double slack) const;
  /** Solve the frame of `patch` x local = offset; false when the frame is degenerate. */
  bool ToPatchFrame(vtkIdType patch, const double offset[3], double local[3]) const;
  void BuildDomainGrids();
  /** The surface triangle holding `domain` in `patch`, and its barycentric weights there. */
  vtkIdType Locate(vtkIdType patch, const double domain[2], double weights[3]) const;
  /** Locate(), trying first `last`, a triangle of the patch that may hold `domain`. */
  vtkIdType LocateFrom(
    vtkIdType last, vtkIdType patch, const double domain[2], double weights[3]) const;

  vtkFFDSurfaceLocator Chords; // the chord triangles over the surface's points
  vtkIdType NumberOfPatches = 0;
  std::vector<vtkIdType> ChordPatch;    // per chord triangle
  std::vector<double> ChordDomain;      // per chord triangle, 6: its corners in the domain
  std::vector<double> ChordArea;        // per chord triangle
  std::vector<double> ChordNormal;      // per chord triangle, its unit normal
  std::vector<double> ChordSphere;      // per chord triangle, 4: a sphere around it
  std::vector<vtkIdType> Triangles;     // the surface triangles, 3 ids each
  std::vector<vtkIdType> TrianglePatch; // per surface triangle
  std::vector<double> TriangleDomain;   // per surface triangle, 6
  std::vector<double> PatchFrames;      // per patch, 9: U, V, W (vtkFFDSurfacePatches::Frame)
  // Per patch, 10: V x W, W x U, U x V and det(U, V, W), the inverse of its frame.
  std::vector<double> PatchInverses;
  // Per patch, a G x G grid over [-1, 1]^2 (the domain's bounds) listing the surface triangles
  // that may hold each cell's points: cells of patch p start at GridStart[p].
  std::vector<int> GridSize;
  std::vector<vtkIdType> GridStart;
  std::vector<vtkIdType> CellOffsets;
  std::vector<vtkIdType> CellTriangles;
  double CoordinateScale = 0.0;              // the largest absolute coordinate of the surface
  const vtkFFDBlendedLimit* Limit = nullptr; // limit anchors (UseLimit), else facet ones
  const double* LimitPatchPoints = nullptr;
  std::string ErrorMessage;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDBlendedBinding.h
