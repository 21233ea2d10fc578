// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDLimitPatches
 * @brief   The exact limit surface of a Loop or Catmull-Clark control mesh as patches (private).
 *
 * A limit binding (issue 20) anchors each object point at a point of the limit surface itself,
 * named by a patch and its ptex parameters (s, t), not at a facet of a refined level. This class
 * holds what that needs, built once per control connectivity from OpenSubdiv: the topology
 * refined adaptively around extraordinary vertices (Far::TopologyRefiner::RefineAdaptive), the
 * patch table in double precision (regular B-spline or box-spline patches, Gregory end caps at
 * the isolation level), the patch map from (ptex face, s, t) to a patch, and one stencil table
 * that gives every patch point (control points, refined points, local points) as weights of the
 * control points, so an update is one pass over the control points (EvaluatePatchPoints) and
 * then a patch basis evaluation a point (Evaluate), which also gives the limit tangents and
 * second derivatives that the binding's Newton steps use.
 *
 * Patches are numbered 0 .. GetNumberOfPatches() - 1 over all of OpenSubdiv's patch arrays;
 * GetPatchOf() finds the patch of a ptex point. Loop's ptex faces
 * are triangles (s, t >= 0, s + t <= 1), Catmull-Clark's are quads ([0, 1]^2; an n-gon owns n).
 * Interior regular Catmull-Clark patches (no boundary) are evaluated here as the bicubic uniform
 * B-spline they are, with the weights in OpenSubdiv's order (16 points, s fastest), which
 * avoids the general basis evaluation's dispatch for the common case. Regular Loop patches are
 * quartic polynomials: Build() fits, per patch, the map from its 12 points to the 15 coefficients
 * of the quartic in the patch's square (s - s0, t - t0) / size, about the patch's centroid, from
 * points relative to the first (OpenSubdiv's basis at 15 lattice
 * points, refined on the residual and made affine, checked at 3 others to 1e-12; a patch that
 * fails keeps the general path), and
 * EvaluatePatchPoints() appends every such patch's coefficients to the patch points, so a point
 * costs one quartic and its derivatives. The others go through Far::PatchTable::EvaluateBasis.
 * GetDescription() names the patch layout (faces, patches, isolation) for the binding signature.
 */

#ifndef vtkFFDLimitPatches_h
#define vtkFFDLimitPatches_h

#include "vtkType.h"

#include <memory>
#include <string>
#include <vector>

class vtkFFDLimitPatches
{
public:
  vtkFFDLimitPatches();
  ~vtkFFDLimitPatches();
  vtkFFDLimitPatches(const vtkFFDLimitPatches&) = delete;
  vtkFFDLimitPatches& operator=(const vtkFFDLimitPatches&) = delete;

  /**
   * Build the patches of the control polygons (`offsets` into `points`, original control point
   * ids below `numberOfControlPoints`), Loop (other polygons split into fans from their first
   * vertex, as vtkFFDSubdivisionStencils does) or Catmull-Clark. False and Error()
   * when OpenSubdiv refuses the topology.
   */
  bool Build(bool loop, vtkIdType numberOfControlPoints, const std::vector<vtkIdType>& offsets,
    const std::vector<vtkIdType>& points);
  const std::string& Error() const { return this->ErrorMessage; }

  bool IsTriangular() const { return this->Loop; }
  int GetNumberOfPtexFaces() const;
  int GetNumberOfPatches() const { return static_cast<int>(this->PatchFaces.size()); }
  /** The ptex face `patch` lies in. */
  int GetPtexFaceOfPatch(int patch) const { return this->PatchFaces[patch]; }
  vtkIdType GetNumberOfControlPoints() const { return this->NumberOfControlPoints; }
  std::string GetDescription() const;

  /** The patch holding ptex point (face, s, t), or -1. */
  int GetPatchOf(int face, double s, double t) const;
  /** Moves (s, t) into the ptex face's domain. */
  void Clamp(double& s, double& t) const;

  vtkIdType GetNumberOfPatchPoints() const
  {
    return static_cast<vtkIdType>(this->RowOffsets.size()) - 1;
  }
  /**
   * The patch points each patch reads (indices into EvaluatePatchPoints()'s output): patch p's
   * are vertices[offsets[p] .. offsets[p + 1]). What a local update compares.
   */
  void GetPatchVertices(std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& vertices) const;

  /** All patch points (3 doubles each) from the control points (3 doubles each, original ids). */
  void EvaluatePatchPoints(const double* controlPoints, std::vector<double>& patchPoints) const;

  /** Position and derivatives at ptex (s, t) of `patch`, from EvaluatePatchPoints()'s output. */
  struct Sample
  {
    double P[3];
    double Ds[3];
    double Dt[3];
    double Dss[3];
    double Dst[3];
    double Dtt[3];
  };
  /** P, Ds, Dt always; the second derivatives when `second` (else they are left as they were). */
  void Evaluate(const double* patchPoints, int patch, double s, double t, Sample& sample,
    bool second) const;

private:
  /** Evaluate() of an interior regular Catmull-Clark patch: the bicubic B-spline directly. */
  template <bool Second>
  void EvaluateBSpline(const double* patchPoints, int patch, double s, double t,
    Sample& sample) const;
  /** Evaluate() of a regular Loop patch from its quartic's coefficients. */
  template <bool Second>
  void EvaluateQuartic(const double* patchPoints, int patch, double s, double t,
    Sample& sample) const;
  /** The map from a regular Loop patch's 12 points to its quartic's 15 coefficients, or false. */
  bool FitQuartic(int array, int patch, std::vector<double>& map, double center[2]) const;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
  bool Loop = false;
  vtkIdType NumberOfControlPoints = 0;
  int IsolationLevel = 0;
  std::vector<int> PatchFaces; // ptex face of each patch
  // Interior regular bicubic patches (most of a Catmull-Clark surface), evaluated directly: the
  // patch's corner and size in its ptex face.
  enum Kind : unsigned char
  {
    GENERAL,
    BSPLINE,
    QUARTIC
  };
  std::vector<unsigned char> Kinds;
  std::vector<double> QuarticMaps; // 15 x 12 a quartic patch
  std::vector<int> QuarticIndex;   // a patch's row among the quartic patches (or -1)
  std::vector<double> QuarticCenters; // the monomials' origin in the patch's square, 2 a patch
  std::vector<double> PatchCorner; // (s0, t0) a patch
  std::vector<double> PatchSize;
  std::vector<int> FirstPatchVertex; // 16 patch point ids a B-spline patch, from here
  std::vector<int> BSplineVertices;
  // Rows of the patch points over the original control points.
  std::vector<vtkIdType> RowOffsets;
  std::vector<vtkIdType> RowIndices;
  std::vector<double> RowWeights;
  std::string ErrorMessage;
};

#endif
// VTK-HeaderTest-Exclude: vtkFFDLimitPatches.h
