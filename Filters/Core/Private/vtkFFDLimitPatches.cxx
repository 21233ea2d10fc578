// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDLimitPatches.h"

#include "vtkFFDBindingArrays.h"
#include "vtkFFDThreading.h"

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

namespace
{
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

/// Refinement around extraordinary vertices: the Gregory end caps that approximate the limit
/// surface there shrink by half with each level.
constexpr int Isolation = 6;
// The most maps FindOrFitQuartic tries for one parametrization (rotated triangles have a few).
constexpr std::size_t MaximumSharedFits = 8;
/// The most control vertices a patch has (a Gregory basis patch: 20).
constexpr int MaximumPatchPoints = 20;
/// Memory a patch takes with its share of the refinement, the patch table, the stencils of its
/// points and the binding's tessellation, per patch of EstimatePatches(): the most measured
/// (peak resident size of a binding, meshes of 70,000 to 1.3 million estimated patches:
/// Documentation/binding-modes.md) with a margin. Loop's patches take more than
/// Catmull-Clark's.
constexpr double LoopBytesPerPatch = 6500.0;
constexpr double CatmullClarkBytesPerPatch = 3500.0;
}

struct vtkFFDLimitPatches::vtkInternals
{
  std::unique_ptr<Far::TopologyRefiner> Refiner;
  std::unique_ptr<Far::PatchTable> Patches;
  std::unique_ptr<Far::PatchMap> Map;
  std::vector<Far::PatchTable::PatchHandle> Handles; // by flat patch index
};

vtkFFDLimitPatches::vtkFFDLimitPatches()
  : Internals(new vtkInternals)
{
}

vtkFFDLimitPatches::~vtkFFDLimitPatches() = default;

bool vtkFFDLimitPatches::Build(const vtkFFDBindingArrays::LimitSurface& limit, double memoryBudget)
{
  this->Loop = limit.Loop;
  this->NumberOfControlPoints = limit.ControlPoints->GetNumberOfTuples();
  this->IsolationLevel = Isolation;
  std::vector<vtkIdType> original;
  if (!this->CreateRefiner(limit, memoryBudget, original))
  {
    return false;
  }
  this->BuildPatchTable();
  this->BuildPatchPointRows(original);
  this->ClassifyPatches();
  return true;
}

bool vtkFFDLimitPatches::CreateRefiner(const vtkFFDBindingArrays::LimitSurface& limit,
  double memoryBudget, std::vector<vtkIdType>& original)
{
  const bool loop = limit.Loop;
  const vtkIdType* offsets = limit.FaceOffsets->GetPointer(0);
  const vtkIdType* points = limit.FacePoints->GetPointer(0);
  // OpenSubdiv wants the used points only, numbered compactly.
  std::vector<int> compact(this->NumberOfControlPoints, -1), corners;
  std::vector<int>& sizes = this->BaseFaceSizes;
  sizes.clear();
  original.clear();
  auto addCorner = [&](vtkIdType point)
  {
    int& id = compact[point];
    if (id < 0)
    {
      id = static_cast<int>(original.size());
      original.push_back(point);
    }
    corners.push_back(id);
  };
  for (vtkIdType f = 0; f + 1 < limit.FaceOffsets->GetNumberOfValues(); ++f)
  {
    const vtkIdType* face = points + offsets[f];
    const int size = static_cast<int>(offsets[f + 1] - offsets[f]);
    if (!loop)
    {
      std::for_each(face, face + size, addCorner);
      sizes.push_back(size);
      continue;
    }
    for (int k = 1; k + 1 < size; ++k)
    {
      for (vtkIdType corner : { face[0], face[k], face[k + 1] })
      {
        addCorner(corner);
      }
      sizes.push_back(3);
    }
  }
  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = static_cast<int>(original.size());
  descriptor.numFaces = static_cast<int>(sizes.size());
  descriptor.numVertsPerFace = sizes.data();
  descriptor.vertIndicesPerFace = corners.data();
  Sdc::Options rules;
  rules.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  vtkInternals& internals = *this->Internals;
  internals.Refiner.reset(Factory::Create(
    descriptor, Factory::Options(loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK, rules)));
  if (!internals.Refiner)
  {
    this->ErrorMessage = "OpenSubdiv refused the control mesh topology for the limit patches";
    return false;
  }
  if (!this->CheckSize(memoryBudget))
  {
    internals.Refiner.reset();
    return false;
  }
  return true;
}

void vtkFFDLimitPatches::BuildPatchTable()
{
  vtkInternals& internals = *this->Internals;
  Far::PatchTableFactory::Options patchOptions(Isolation);
  patchOptions.SetPatchPrecision<double>();
  patchOptions.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  patchOptions.generateVaryingTables = false;
  internals.Refiner->RefineAdaptive(patchOptions.GetRefineAdaptiveOptions());
  internals.Patches.reset(Far::PatchTableFactory::Create(*internals.Refiner, patchOptions));
  internals.Map.reset(new Far::PatchMap(*internals.Patches));
}

void vtkFFDLimitPatches::BuildPatchPointRows(const std::vector<vtkIdType>& original)
{
  // One table of every patch point over the control points, in OpenSubdiv's point order.
  vtkInternals& internals = *this->Internals;
  Far::StencilTableFactoryReal<double>::Options stencilOptions;
  stencilOptions.generateOffsets = true;
  stencilOptions.generateIntermediateLevels = true;
  stencilOptions.generateControlVerts = true;
  std::unique_ptr<const Far::StencilTableReal<double>> refined(
    Far::StencilTableFactoryReal<double>::Create(*internals.Refiner, stencilOptions));
  std::unique_ptr<const Far::StencilTableReal<double>> all;
  if (const auto* local = internals.Patches->GetLocalPointStencilTable<double>())
  {
    all.reset(Far::StencilTableFactoryReal<double>::AppendLocalPointStencilTable(
      *internals.Refiner, refined.get(), local));
  }
  const Far::StencilTableReal<double>& table = all ? *all : *refined;
  this->RowOffsets.assign(1, 0);
  this->RowIndices.clear();
  this->RowWeights.clear();
  for (int r = 0; r < table.GetNumStencils(); ++r)
  {
    const auto stencil = table.GetStencil(r);
    for (int e = 0; e < stencil.GetSize(); ++e)
    {
      this->RowIndices.push_back(original[stencil.GetVertexIndices()[e]]);
      this->RowWeights.push_back(stencil.GetWeights()[e]);
    }
    this->RowOffsets.push_back(static_cast<vtkIdType>(this->RowIndices.size()));
  }
}

void vtkFFDLimitPatches::ClassifyPatches()
{
  vtkInternals& internals = *this->Internals;
  internals.Handles.clear();
  this->PatchFaces.clear();
  this->Kinds.clear();
  this->QuarticMaps.clear();
  this->QuarticIndex.clear();
  this->QuarticCenters.clear();
  this->CoefficientStart.clear();
  // The polynomial patches' coefficients follow the patch points (EvaluatePatchPoints).
  this->PatchValues = 3 * this->GetNumberOfPatchPoints();
  this->PatchCorner.clear();
  this->PatchScale.clear();
  this->FirstPatchVertex.clear();
  this->BSplineVertices.clear();
  QuarticFits fits; // FindOrFitQuartic's fits by patch parametrization
  for (int a = 0; a < internals.Patches->GetNumPatchArrays(); ++a)
  {
    const int perPatch = internals.Patches->GetPatchArrayDescriptor(a).GetNumControlVertices();
    for (int p = 0; p < internals.Patches->GetNumPatches(a); ++p)
    {
      Far::PatchTable::PatchHandle handle;
      handle.arrayIndex = a;
      handle.patchIndex = static_cast<int>(internals.Handles.size());
      handle.vertIndex = p * perPatch; // within the array
      internals.Handles.push_back(handle);
      const Far::PatchParam param = internals.Patches->GetPatchParam(a, p);
      this->PatchFaces.push_back(param.GetFaceId());
      const bool bspline =
        internals.Patches->GetPatchArrayDescriptor(a).GetType() == Far::PatchDescriptor::REGULAR &&
        !this->Loop && param.GetBoundary() == 0;
      const double fraction = param.GetParamFraction();
      this->PatchCorner.push_back(param.GetU() * fraction);
      this->PatchCorner.push_back(param.GetV() * fraction);
      this->PatchScale.push_back(1.0 / fraction); // a power of 2: exact
      const int q =
        internals.Patches->GetPatchArrayDescriptor(a).GetType() == Far::PatchDescriptor::LOOP
        ? this->FindOrFitQuartic(static_cast<int>(internals.Handles.size()) - 1, fits)
        : -1;
      const bool quartic = q >= 0;
      this->Kinds.push_back(bspline ? BICUBIC : (quartic ? QUARTIC : GENERAL));
      this->CoefficientStart.push_back(bspline || quartic ? this->PatchValues : -1);
      this->PatchValues += bspline ? 48 : (quartic ? 45 : 0);
      this->QuarticIndex.push_back(q);
      this->FirstPatchVertex.push_back(static_cast<int>(this->BSplineVertices.size()));
      if (bspline || quartic)
      {
        const Far::ConstIndexArray cvs = internals.Patches->GetPatchVertices(a, p);
        this->BSplineVertices.insert(this->BSplineVertices.end(), cvs.begin(), cvs.end());
      }
    }
  }
}

double vtkFFDLimitPatches::EstimatePatches() const
{
  // Adaptive refinement isolates every irregular corner of a ptex face: each level leaves three
  // regular patches beside the corner's quarter, the last level an end cap, so a corner costs
  // about 3 x Isolation - 2 patches and a regular face one. The corners are the control faces'
  // corners at irregular vertices, and for Catmull-Clark the centre of every non-quad (an
  // n-gon's n ptex faces meet there at valence n).
  const Far::TopologyLevel& base = this->Internals->Refiner->GetLevel(0);
  double ptexFaces = 0.0, irregularCorners = 0.0;
  for (int f = 0; f < base.GetNumFaces(); ++f)
  {
    const Far::ConstIndexArray corners = base.GetFaceVertices(f);
    const bool split = !this->Loop && corners.size() != 4;
    ptexFaces += split ? corners.size() : 1;
    irregularCorners += split ? corners.size() : 0;
    for (const int corner : corners)
    {
      irregularCorners += base.IsVertexValenceRegular(corner) ? 0.0 : 1.0;
    }
  }
  return ptexFaces + irregularCorners * (3.0 * Isolation - 2.0);
}

bool vtkFFDLimitPatches::CheckSize(double memoryBudget)
{
  const double patches = this->EstimatePatches();
  const double bytes = patches * (this->Loop ? LoopBytesPerPatch : CatmullClarkBytesPerPatch);
  if (bytes <= memoryBudget)
  {
    return true;
  }
  std::ostringstream why;
  why << "the exact limit surface of this control mesh would take about "
      << static_cast<long long>(patches) << " patches (refined to isolation " << Isolation
      << " around its irregular vertices) and about " << static_cast<long long>(bytes / (1 << 20))
      << " MiB, more than the " << static_cast<long long>(memoryBudget / (1 << 20))
      << " MiB available; bind with Limit off (the facet binding) or use a control mesh with "
         "fewer irregular vertices";
  this->ErrorMessage = why.str();
  return false;
}

void vtkFFDLimitPatches::GetPatchVertices(
  std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& vertices) const
{
  offsets.assign(1, 0);
  vertices.clear();
  for (const Far::PatchTable::PatchHandle& handle : this->Internals->Handles)
  {
    const Far::ConstIndexArray cvs = this->Internals->Patches->GetPatchVertices(handle);
    vertices.insert(vertices.end(), cvs.begin(), cvs.end());
    offsets.push_back(static_cast<vtkIdType>(vertices.size()));
  }
}

int vtkFFDLimitPatches::GetNumberOfPtexFaces() const
{
  return this->Internals->Patches ? this->Internals->Patches->GetNumPtexFaces() : 0;
}

std::string vtkFFDLimitPatches::GetDescription() const
{
  std::ostringstream description;
  description << (this->Loop ? "Loop" : "CatmullClark")
              << " limit patches: " << this->GetNumberOfPtexFaces() << " ptex faces, "
              << this->GetNumberOfPatches() << " patches, " << this->RowOffsets.size() - 1
              << " patch points, isolation " << this->IsolationLevel;
  return description.str();
}

int vtkFFDLimitPatches::GetPatchOf(int face, double s, double t) const
{
  const Far::PatchTable::PatchHandle* handle = this->Internals->Map->FindPatch(face, s, t);
  return handle ? handle->patchIndex : -1;
}

void vtkFFDLimitPatches::Clamp(double& s, double& t) const
{
  s = std::min(1.0, std::max(0.0, s));
  t = std::min(1.0, std::max(0.0, t));
  if (this->Loop && s + t > 1.0)
  {
    // The nearest point of the hypotenuse, inside its ends.
    const double excess = 0.5 * (s + t - 1.0);
    s = std::min(1.0, std::max(0.0, s - excess));
    t = 1.0 - s;
  }
}

void vtkFFDLimitPatches::EvaluatePatchPoints(
  const double* controlPoints, std::vector<double>& patchPoints) const
{
  const vtkIdType rows = static_cast<vtkIdType>(this->RowOffsets.size()) - 1;
  patchPoints.resize(3 * rows);
  for (vtkIdType r = 0; r < rows; ++r)
  {
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (vtkIdType e = this->RowOffsets[r]; e < this->RowOffsets[r + 1]; ++e)
    {
      const double* c = controlPoints + 3 * this->RowIndices[e];
      const double w = this->RowWeights[e];
      sum[0] += w * c[0];
      sum[1] += w * c[1];
      sum[2] += w * c[2];
    }
    std::copy(sum, sum + 3, &patchPoints[3 * r]);
  }
  // The polynomial patches' coefficients after the points, and one value more: the evaluation
  // reads a point or a coefficient as four lanes (vtkFFDHorner).
  patchPoints.resize(this->PatchValues + 1);
  for (int patch = 0; patch < this->GetNumberOfPatches(); ++patch)
  {
    if (this->Kinds[patch] == QUARTIC)
    {
      this->FillQuartic(patch, patchPoints);
    }
    else if (this->Kinds[patch] == BICUBIC)
    {
      this->FillBicubic(patch, patchPoints);
    }
  }
}

void vtkFFDLimitPatches::FillQuartic(int patch, std::vector<double>& patchPoints) const
{
  const int q = this->QuarticIndex[patch];
  const int* cvs = this->BSplineVertices.data() + this->FirstPatchVertex[patch];
  const double* map = this->QuarticMaps.data() + 15 * 12 * q;
  double* out = patchPoints.data() + this->CoefficientStart[patch];
  // From the points relative to the first (the weights of every monomial but the constant sum
  // to 0), so far-off coordinates lose no digits to cancellation.
  const double* first = patchPoints.data() + 3 * cvs[0];
  for (int m = 0; m < 15; ++m)
  {
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (int c = 1; c < 12; ++c)
    {
      const double* point = patchPoints.data() + 3 * cvs[c];
      for (int i = 0; i < 3; ++i)
      {
        sum[i] += map[12 * m + c] * (point[i] - first[i]);
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      out[3 * m + i] = m == 0 ? first[i] + sum[i] : sum[i];
    }
  }
}

namespace
{
/// The uniform cubic B-spline in the power basis, times 6: weight of point a in the coefficient
/// of u^k is BSplinePowers[k][a] / 6. The weights of u^0 sum to 6, the others' to 0.
constexpr double BSplinePowers[4][4] = { { 1.0, 4.0, 1.0, 0.0 }, { -3.0, 0.0, 3.0, 0.0 },
  { 3.0, -6.0, 3.0, 0.0 }, { -1.0, 3.0, -3.0, 1.0 } };
}

void vtkFFDLimitPatches::FillBicubic(int patch, std::vector<double>& patchPoints) const
{
  const int* cvs = this->BSplineVertices.data() + this->FirstPatchVertex[patch];
  double* out = patchPoints.data() + this->CoefficientStart[patch];
  // Relative to the first point, as the quartics are; along s (u) within each row of four
  // points, then along t (v) over the rows.
  const double* first = patchPoints.data() + 3 * cvs[0];
  double alongU[4][4][3]; // [row][power of u][xyz]
  for (int row = 0; row < 4; ++row)
  {
    for (int k = 0; k < 4; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        double sum = 0.0;
        for (int col = 0; col < 4; ++col)
        {
          sum += BSplinePowers[k][col] * (patchPoints[3 * cvs[4 * row + col] + i] - first[i]);
        }
        alongU[row][k][i] = sum;
      }
    }
  }
  constexpr double sixth2 = 1.0 / 36.0;
  for (int j = 0; j < 4; ++j)
  {
    for (int k = 0; k < 4; ++k)
    {
      for (int i = 0; i < 3; ++i)
      {
        double sum = 0.0;
        for (int row = 0; row < 4; ++row)
        {
          sum += BSplinePowers[j][row] * alongU[row][k][i];
        }
        out[3 * (4 * j + k) + i] = sixth2 * sum + (j == 0 && k == 0 ? first[i] : 0.0);
      }
    }
  }
}

namespace
{
/// The exponents (i, j) of the quartic's 15 monomials x^i y^j, i + j <= 4.
constexpr int QuarticX[15] = { 0, 1, 2, 3, 4, 0, 1, 2, 3, 0, 1, 2, 0, 1, 0 };
constexpr int QuarticY[15] = { 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 3, 3, 4 };

/// The 15 monomials x^QuarticX[m] y^QuarticY[m] of a quartic at (x, y), by products (std::pow
/// took a third of a limit binding's preparation).
void QuarticMonomials(double x, double y, double monomials[15])
{
  double xPower[5] = { 1.0 }, yPower[5] = { 1.0 };
  for (int e = 1; e < 5; ++e)
  {
    xPower[e] = xPower[e - 1] * x;
    yPower[e] = yPower[e - 1] * y;
  }
  for (int m = 0; m < 15; ++m)
  {
    monomials[m] = xPower[QuarticX[m]] * yPower[QuarticY[m]];
  }
}

/// Solves a x = b in place for n unknowns and `columns` right-hand sides (row-major, b is
/// n x columns), with partial pivoting. False when a is singular.
bool Solve(std::vector<double>& a, std::vector<double>& b, int n, int columns)
{
  for (int k = 0; k < n; ++k)
  {
    int pivot = k;
    for (int r = k + 1; r < n; ++r)
    {
      pivot = std::abs(a[r * n + k]) > std::abs(a[pivot * n + k]) ? r : pivot;
    }
    if (!(std::abs(a[pivot * n + k]) > 1e-14))
    {
      return false;
    }
    for (int c = 0; c < n; ++c)
    {
      std::swap(a[k * n + c], a[pivot * n + c]);
    }
    for (int c = 0; c < columns; ++c)
    {
      std::swap(b[k * columns + c], b[pivot * columns + c]);
    }
    for (int r = 0; r < n; ++r)
    {
      if (r == k)
      {
        continue;
      }
      const double factor = a[r * n + k] / a[k * n + k];
      for (int c = k; c < n; ++c)
      {
        a[r * n + c] -= factor * a[k * n + c];
      }
      for (int c = 0; c < columns; ++c)
      {
        b[r * columns + c] -= factor * b[k * columns + c];
      }
    }
  }
  for (int k = 0; k < n; ++k)
  {
    for (int c = 0; c < columns; ++c)
    {
      b[k * columns + c] /= a[k * n + k];
    }
  }
  return true;
}
}

int vtkFFDLimitPatches::FindOrFitQuartic(int flat, QuarticFits& fits)
{
  const vtkInternals& internals = *this->Internals;
  if (internals.Patches->GetPatchVertices(internals.Handles[flat]).size() != 12)
  {
    return -1;
  }
  const Far::PatchParam param = internals.Patches->GetPatchParam(internals.Handles[flat]);
  const QuarticKey key = { param.GetBoundary(), param.GetDepth(), param.NonQuadRoot(),
    param.IsTriangleRotated() };
  std::vector<int>& candidates = fits[key];
  for (const int q : candidates)
  {
    const double* map = &this->QuarticMaps[15 * 12 * q];
    if (this->ReproducesBasis(flat, map, &this->QuarticCenters[2 * q]))
    {
      return q;
    }
  }
  std::vector<double> map;
  double center[2];
  if (!this->FitQuartic(flat, map, center))
  {
    return -1;
  }
  const int q = static_cast<int>(this->QuarticMaps.size() / (15 * 12));
  this->QuarticMaps.insert(this->QuarticMaps.end(), map.begin(), map.end());
  this->QuarticCenters.insert(this->QuarticCenters.end(), center, center + 2);
  if (candidates.size() < MaximumSharedFits)
  {
    candidates.push_back(q);
  }
  return q;
}

void vtkFFDLimitPatches::BasisAt(
  int flat, double u, double v, double weights[12], double& x, double& y) const
{
  const vtkInternals& internals = *this->Internals;
  const Far::PatchTable::PatchHandle& handle = internals.Handles[flat];
  internals.Patches->GetPatchParam(handle).UnnormalizeTriangle(u, v);
  double ws[12], wt[12];
  internals.Patches->EvaluateBasis(handle, u, v, weights, ws, wt);
  x = (u - this->PatchCorner[2 * flat]) * this->PatchScale[flat];
  y = (v - this->PatchCorner[2 * flat + 1]) * this->PatchScale[flat];
}

bool vtkFFDLimitPatches::FitQuartic(int flat, std::vector<double>& map, double center[2]) const
{
  std::vector<double> vandermonde(15 * 15), weights(15 * 12), xs(15), ys(15);
  center[0] = center[1] = 0.0;
  for (int k = 0; k < 15; ++k)
  {
    this->BasisAt(flat, QuarticX[k] / 4.0, QuarticY[k] / 4.0, &weights[12 * k], xs[k], ys[k]);
    center[0] += xs[k] / 15.0;
    center[1] += ys[k] / 15.0;
  }
  for (int k = 0; k < 15; ++k)
  {
    QuarticMonomials(xs[k] - center[0], ys[k] - center[1], &vandermonde[15 * k]);
  }
  // Solved, then refined twice on the residual (the lattice's Vandermonde matrix loses a few
  // digits), then made affine: the constant's weights sum to 1, the others' to 0, so a rigid
  // motion of the patch points moves the quartic rigidly to rounding.
  std::vector<double> fit = weights;
  for (int round = 0; round < 3; ++round)
  {
    std::vector<double> residual = weights;
    if (round > 0)
    {
      for (int k = 0; k < 15; ++k)
      {
        for (int c = 0; c < 12; ++c)
        {
          double sum = 0.0;
          for (int m = 0; m < 15; ++m)
          {
            sum += vandermonde[15 * k + m] * fit[12 * m + c];
          }
          residual[12 * k + c] -= sum;
        }
      }
    }
    std::vector<double> matrix = vandermonde;
    if (!Solve(matrix, residual, 15, 12))
    {
      return false;
    }
    for (std::size_t e = 0; e < fit.size(); ++e)
    {
      fit[e] = round == 0 ? residual[e] : fit[e] + residual[e];
    }
  }
  for (int m = 0; m < 15; ++m)
  {
    double sum = 0.0;
    for (int c = 0; c < 12; ++c)
    {
      sum += fit[12 * m + c];
    }
    const double excess = (sum - (m == 0 ? 1.0 : 0.0)) / 12.0;
    for (int c = 0; c < 12; ++c)
    {
      fit[12 * m + c] -= excess;
    }
  }
  map = fit;
  // The fit must reproduce the basis elsewhere, or the patch is not this quartic.
  return this->ReproducesBasis(flat, map.data(), center);
}

bool vtkFFDLimitPatches::ReproducesBasis(int flat, const double* map, const double center[2]) const
{
  // The 15 lattice points the fit interpolates (they determine the quartic), then three more.
  double points[18][2] = { { 0.2, 0.3 }, { 0.6, 0.1 }, { 0.1, 0.7 } };
  for (int k = 0; k < 15; ++k)
  {
    points[3 + k][0] = QuarticX[k] / 4.0;
    points[3 + k][1] = QuarticY[k] / 4.0;
  }
  for (const auto& point : points)
  {
    double expected[12], x, y, monomials[15];
    this->BasisAt(flat, point[0], point[1], expected, x, y);
    QuarticMonomials(x - center[0], y - center[1], monomials);
    for (int c = 0; c < 12; ++c)
    {
      double fitted = 0.0;
      for (int m = 0; m < 15; ++m)
      {
        fitted += map[12 * m + c] * monomials[m];
      }
      if (!(std::abs(fitted - expected[c]) < 1e-12))
      {
        return false;
      }
    }
  }
  return true;
}

void vtkFFDLimitPatches::EvaluateGeneral(
  const double* patchPoints, int patch, double s, double t, Sample& sample, bool second) const
{
  const vtkInternals& internals = *this->Internals;
  const Far::PatchTable::PatchHandle& handle = internals.Handles[patch];
  double w[MaximumPatchPoints], ws[MaximumPatchPoints], wt[MaximumPatchPoints];
  double wss[MaximumPatchPoints], wst[MaximumPatchPoints], wtt[MaximumPatchPoints];
  internals.Patches->EvaluateBasis(handle, s, t, w, ws, wt, second ? wss : nullptr,
    second ? wst : nullptr, second ? wtt : nullptr);
  const Far::ConstIndexArray cvs = internals.Patches->GetPatchVertices(handle);
  sample = Sample();
  for (int k = 0; k < cvs.size(); ++k)
  {
    const double* c = patchPoints + 3 * cvs[k];
    for (int i = 0; i < 3; ++i)
    {
      sample.P[i] += w[k] * c[i];
      sample.Ds[i] += ws[k] * c[i];
      sample.Dt[i] += wt[k] * c[i];
      if (second)
      {
        sample.Dss[i] += wss[k] * c[i];
        sample.Dst[i] += wst[k] * c[i];
        sample.Dtt[i] += wtt[k] * c[i];
      }
    }
  }
}
