// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDLimitPatches
 * @brief   The exact limit surface of a Loop or Catmull-Clark control mesh as patches (private).
 *
 * A limit binding anchors each object point at a point of the limit surface itself,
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
 * Most of a surface is regular patches, and those are polynomials: an interior regular
 * Catmull-Clark patch is the bicubic uniform B-spline of its 16 points (s fastest), a regular
 * Loop patch a quartic (Build() fits, per patch, the map from its 12 points to the 15
 * coefficients of the quartic in the patch's square (s - s0, t - t0) / size about the patch's
 * centroid: OpenSubdiv's basis at 15 lattice points, refined on the residual and made affine,
 * checked at 3 others to 1e-12; a patch that fails keeps the general path). Each update,
 * EvaluatePatchPoints() appends every such patch's coefficients in the power basis (from its
 * points relative to the first, so far-off coordinates lose no digits), and Evaluate(), inline
 * in the caller's loop, costs a point a few dozen vector multiply-adds by Horner's rule
 * (vtkFFDHorner): no basis functions, no gather of patch points, no call (callgrind, 100,000
 * points, Catmull-Clark: the deform loop fell from 548 to 186 instructions a point against
 * evaluating the B-spline basis at each point). The other patches go through
 * Far::PatchTable::EvaluateBasis.
 * GetDescription() names the patch layout (faces, patches, isolation) for the binding signature.
 */

#ifndef vtkFFDLimitPatches_h
#define vtkFFDLimitPatches_h

#include "vtkFFDHorner.h"
#include "vtkType.h"

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace vtkFFDBindingArrays
{
struct LimitSurface;
}

class vtkFFDLimitPatches
{
public:
  vtkFFDLimitPatches();
  ~vtkFFDLimitPatches();
  vtkFFDLimitPatches(const vtkFFDLimitPatches&) = delete;
  vtkFFDLimitPatches& operator=(const vtkFFDLimitPatches&) = delete;

  /**
   * Build the patches of a limit surface's control polygons (its `FaceOffsets` into
   * `FacePoints`, ids of its `ControlPoints`), Loop (other polygons split into fans from their
   * first vertex, as vtkFFDSubdivisionStencils does) or Catmull-Clark. False and Error() when
   * OpenSubdiv refuses the topology, or when the patches would take more than `memoryBudget`
   * bytes (estimated from the base topology, before anything is refined).
   */
  bool Build(const vtkFFDBindingArrays::LimitSurface& limit, double memoryBudget);
  const std::string& Error() const { return this->ErrorMessage; }

  bool IsTriangular() const { return this->Loop; }
  /**
   * The sizes of the faces given to OpenSubdiv, in order: the control polygons (Catmull-Clark)
   * or the triangles of their fans (Loop).
   */
  const std::vector<int>& GetBaseFaceSizes() const { return this->BaseFaceSizes; }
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
  /**
   * Whether a binding's stored (s, t) can be a patch's: finite and within [-1, 2], the
   * deformation's refusal of damaged parameters (a foot may lie a little outside its face).
   */
  static bool IsStoredParameter(double s, double t)
  {
    return std::abs(s - 0.5) <= 1.5 && std::abs(t - 0.5) <= 1.5;
  }

  vtkIdType GetNumberOfPatchPoints() const
  {
    return static_cast<vtkIdType>(this->RowOffsets.size()) - 1;
  }
  /**
   * The patch points each patch reads (indices into EvaluatePatchPoints()'s output): patch p's
   * are vertices[offsets[p] .. offsets[p + 1]). What a local update compares.
   */
  void GetPatchVertices(std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& vertices) const;

  /**
   * All patch points (3 doubles each) from the control points (3 doubles each, original ids),
   * then the quartic patches' coefficients and one value of padding: Evaluate() reads a point
   * as four values.
   */
  void EvaluatePatchPoints(const double* controlPoints, std::vector<double>& patchPoints) const;

  /**
   * Position and derivatives at ptex (s, t) of `patch`, from EvaluatePatchPoints()'s output
   * (and only from it: it is padded for this).
   */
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
  void Evaluate(
    const double* patchPoints, int patch, double s, double t, Sample& sample, bool second) const;

private:
  /** Evaluate() of the other patches, through OpenSubdiv's patch basis. */
  void EvaluateGeneral(
    const double* patchPoints, int patch, double s, double t, Sample& sample, bool second) const;
  /**
   * Evaluate() of an interior regular Catmull-Clark patch (a bicubic B-spline) and of a regular
   * Loop patch (a quartic), from their coefficients in the power basis (Horner's rule), inline
   * in the caller's loop.
   */
  template <bool Second>
  void EvaluateBicubic(
    const double* patchPoints, int patch, double s, double t, Sample& sample) const;
  template <bool Second>
  void EvaluateQuartic(
    const double* patchPoints, int patch, double s, double t, Sample& sample) const;
  /** The patch's square (x, y) at ptex (s, t); returns its scale, 1 / the patch's size. */
  double ToSquare(int patch, double s, double t, double& x, double& y) const;
  /**
   * The sample from the rows of a polynomial in (x, y), by power of y: each row's value, its
   * x derivative and half its second (zero past a row's degree), scaled to ptex units.
   */
  template <int Rows, bool Second>
  static void CombineRows(const vtkFFDHorner::Lanes* row, const vtkFFDHorner::Lanes* rowX,
    const vtkFFDHorner::Lanes* rowXX, double y, double scale, Sample& sample);
  /**
   * OpenSubdiv's refiner of the control polygons of `limit` (Loop: split into fans), over the
   * used control points numbered compactly; `original` maps them back. False and Error() when
   * OpenSubdiv refuses the topology or the patches would not fit in `memoryBudget` bytes.
   */
  bool CreateRefiner(const vtkFFDBindingArrays::LimitSurface& limit, double memoryBudget,
    std::vector<vtkIdType>& original);
  /** The adaptive refinement, patch table and patch map of the refiner. */
  void BuildPatchTable();
  /** The rows of every patch point over the control points (`original` numbering). */
  void BuildPatchPointRows(const std::vector<vtkIdType>& original);
  /** Each patch's face, parametrization, kind (bicubic, quartic, general) and coefficients. */
  void ClassifyPatches();
  /** About how many patches the refined topology will make, from its base level. */
  double EstimatePatches() const;
  /** False and Error() when the patches would not fit in `memoryBudget` bytes. */
  bool CheckSize(double memoryBudget);
  /** EvaluatePatchPoints() of the coefficients of a quartic and of a bicubic patch. */
  void FillQuartic(int patch, std::vector<double>& patchPoints) const;
  void FillBicubic(int patch, std::vector<double>& patchPoints) const;
  using QuarticKey = std::array<int, 4>; // boundary, depth, non-quad root, rotated
  using QuarticFits = std::map<QuarticKey, std::vector<int>>;
  /**
   * The row among the quartic maps of regular Loop patch `flat` (its index in Handles), or -1
   * when it is not a quartic. Patches with the same parametrization (boundary, depth, rotation)
   * mostly share a map (rotated triangles come in a few variants): a map of `fits` for that
   * key is taken when it reproduces this patch's basis, else the patch is fitted and its map
   * added (a mesh's patches then share a few dozen maps).
   */
  int FindOrFitQuartic(int flat, QuarticFits& fits);
  /** The map from a regular Loop patch's 12 points to its quartic's 15 coefficients, or false. */
  bool FitQuartic(int flat, std::vector<double>& map, double center[2]) const;
  /** Whether `map` gives patch `flat`'s 12 basis weights to 1e-12 at 18 points of the patch. */
  bool ReproducesBasis(int flat, const double* map, const double center[2]) const;
  /** Patch `flat`'s 12 basis weights at normalized (u, v), and the point in the patch's square. */
  void BasisAt(int flat, double u, double v, double weights[12], double& x, double& y) const;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
  bool Loop = false;
  vtkIdType NumberOfControlPoints = 0;
  int IsolationLevel = 0;
  std::vector<int> BaseFaceSizes;
  std::vector<int> PatchFaces; // ptex face of each patch
  // How a patch is evaluated: by OpenSubdiv's basis, or as a polynomial of its own (interior
  // regular Catmull-Clark patches, most of such a surface, are bicubic; regular Loop patches
  // quartic), in the patch's square: its corner and size in its ptex face.
  enum Kind : unsigned char
  {
    GENERAL,
    BICUBIC,
    QUARTIC
  };
  std::vector<unsigned char> Kinds;
  std::vector<double> QuarticMaps;    // 15 x 12 a quartic patch
  std::vector<int> QuarticIndex;      // a patch's row among the quartic patches (or -1)
  std::vector<double> QuarticCenters; // the monomials' origin in the patch's square, 2 a patch
  // Where a quartic's or bicubic's coefficients start in EvaluatePatchPoints()'s output (or -1),
  // and that output's size without its padding.
  std::vector<vtkIdType> CoefficientStart;
  vtkIdType PatchValues = 0;
  std::vector<double> PatchCorner;   // (s0, t0) a patch
  std::vector<double> PatchScale;    // 1 / the patch's size in its ptex face
  std::vector<int> FirstPatchVertex; // 16 patch point ids a B-spline patch, from here
  std::vector<int> BSplineVertices;
  // Rows of the patch points over the original control points.
  std::vector<vtkIdType> RowOffsets;
  std::vector<vtkIdType> RowIndices;
  std::vector<double> RowWeights;
  std::string ErrorMessage;
};

inline void vtkFFDLimitPatches::Evaluate(
  const double* patchPoints, int patch, double s, double t, Sample& sample, bool second) const
{
  switch (this->Kinds[patch])
  {
    case QUARTIC:
      second ? this->EvaluateQuartic<true>(patchPoints, patch, s, t, sample)
             : this->EvaluateQuartic<false>(patchPoints, patch, s, t, sample);
      return;
    case BICUBIC:
      second ? this->EvaluateBicubic<true>(patchPoints, patch, s, t, sample)
             : this->EvaluateBicubic<false>(patchPoints, patch, s, t, sample);
      return;
    default:
      this->EvaluateGeneral(patchPoints, patch, s, t, sample, second);
  }
}

inline double vtkFFDLimitPatches::ToSquare(
  int patch, double s, double t, double& x, double& y) const
{
  const double scale = this->PatchScale[patch];
  x = (s - this->PatchCorner[2 * patch]) * scale;
  y = (t - this->PatchCorner[2 * patch + 1]) * scale;
  return scale;
}

template <bool Second>
__attribute__((always_inline)) inline void vtkFFDLimitPatches::EvaluateBicubic(
  const double* patchPoints, int patch, double s, double t, Sample& sample) const
{
  double u, v;
  const double scale = this->ToSquare(patch, s, t, u, v);
  const double* c = patchPoints + this->CoefficientStart[patch];
  // Per power of v, the cubic in u; then those four in v.
  vtkFFDHorner::Lanes row[4], rowU[4], rowUU[4];
#pragma GCC unroll 4
  for (int j = 0; j < 4; ++j)
  {
    vtkFFDHorner::Horner<4, Second ? 2 : 1>(
      vtkFFDHorner::Stored{ c + 12 * j }, u, row[j], rowU[j], rowUU[j]);
  }
  CombineRows<4, Second>(row, rowU, rowUU, v, scale, sample);
}

template <bool Second>
__attribute__((always_inline)) inline void vtkFFDLimitPatches::EvaluateQuartic(
  const double* patchPoints, int patch, double s, double t, Sample& sample) const
{
  using vtkFFDHorner::Horner;
  using vtkFFDHorner::Stored;
  constexpr int Order = Second ? 2 : 1;
  double x, y;
  const double scale = this->ToSquare(patch, s, t, x, y);
  const int q = this->QuarticIndex[patch];
  x -= this->QuarticCenters[2 * q];
  y -= this->QuarticCenters[2 * q + 1];
  const double* c = patchPoints + this->CoefficientStart[patch];
  // Per power j of y the polynomial in x of degree 4 - j (the monomials x^i y^j in order of j,
  // then i), then those five in y.
  vtkFFDHorner::Lanes row[5], rowX[5], rowXX[5];
  Horner<5, Order>(Stored{ c }, x, row[0], rowX[0], rowXX[0]);
  Horner<4, Order>(Stored{ c + 3 * 5 }, x, row[1], rowX[1], rowXX[1]);
  Horner<3, Order>(Stored{ c + 3 * 9 }, x, row[2], rowX[2], rowXX[2]);
  Horner<2, Order>(Stored{ c + 3 * 12 }, x, row[3], rowX[3], rowXX[3]);
  Horner<1, Order>(Stored{ c + 3 * 14 }, x, row[4], rowX[4], rowXX[4]);
  CombineRows<5, Second>(row, rowX, rowXX, y, scale, sample);
}

template <int Rows, bool Second>
__attribute__((always_inline)) inline void vtkFFDLimitPatches::CombineRows(
  const vtkFFDHorner::Lanes* row, const vtkFFDHorner::Lanes* rowX, const vtkFFDHorner::Lanes* rowXX,
  double y, double scale, Sample& sample)
{
  using vtkFFDHorner::Held;
  using vtkFFDHorner::Horner;
  vtkFFDHorner::Lanes p, py, halfPyy, px, pxy, halfPxx, unused;
  Horner<Rows, Second ? 2 : 1>(Held{ row }, y, p, py, halfPyy);
  Horner<Rows, Second ? 1 : 0>(Held{ rowX }, y, px, pxy, unused);
  vtkFFDHorner::Store(p, 1.0, sample.P);
  vtkFFDHorner::Store(px, scale, sample.Ds);
  vtkFFDHorner::Store(py, scale, sample.Dt);
  if (Second)
  {
    Horner<Rows, 0>(Held{ rowXX }, y, halfPxx, unused, unused);
    const double scale2 = scale * scale;
    vtkFFDHorner::Store(halfPxx, 2.0 * scale2, sample.Dss);
    vtkFFDHorner::Store(pxy, scale2, sample.Dst);
    vtkFFDHorner::Store(halfPyy, 2.0 * scale2, sample.Dtt);
  }
}

#endif

// VTK-HeaderTest-Exclude: vtkFFDLimitPatches.h
