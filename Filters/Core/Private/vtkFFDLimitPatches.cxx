// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDLimitPatches.h"

#include "vtkFFDThreading.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <algorithm>
#include <sstream>

namespace
{
namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

/// Refinement around extraordinary vertices: the Gregory end caps that approximate the limit
/// surface there shrink by half with each level.
constexpr int Isolation = 6;
/// The most control vertices a patch has (a Gregory basis patch: 20).
constexpr int MaximumPatchPoints = 20;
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

bool vtkFFDLimitPatches::Build(bool loop, vtkIdType numberOfControlPoints,
  const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& points)
{
  this->Loop = loop;
  this->NumberOfControlPoints = numberOfControlPoints;
  this->IsolationLevel = Isolation;
  // OpenSubdiv wants the used points only, numbered compactly.
  std::vector<int> compact(numberOfControlPoints, -1), sizes, corners;
  std::vector<vtkIdType> original;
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
  for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
  {
    const vtkIdType* face = points.data() + offsets[f];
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
  Far::PatchTableFactory::Options patchOptions(Isolation);
  patchOptions.SetPatchPrecision<double>();
  patchOptions.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
  patchOptions.generateVaryingTables = false;
  internals.Refiner->RefineAdaptive(patchOptions.GetRefineAdaptiveOptions());
  internals.Patches.reset(Far::PatchTableFactory::Create(*internals.Refiner, patchOptions));
  internals.Map.reset(new Far::PatchMap(*internals.Patches));

  // One table of every patch point over the control points, in OpenSubdiv's point order.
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

  internals.Handles.clear();
  this->PatchFaces.clear();
  this->BSpline.clear();
  this->PatchCorner.clear();
  this->PatchSize.clear();
  this->FirstPatchVertex.clear();
  this->BSplineVertices.clear();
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
        !loop && param.GetBoundary() == 0;
      this->BSpline.push_back(bspline ? 1 : 0);
      this->FirstPatchVertex.push_back(static_cast<int>(this->BSplineVertices.size()));
      if (bspline)
      {
        const Far::ConstIndexArray cvs = internals.Patches->GetPatchVertices(a, p);
        this->BSplineVertices.insert(this->BSplineVertices.end(), cvs.begin(), cvs.end());
      }
      const double fraction = param.GetParamFraction();
      this->PatchCorner.push_back(param.GetU() * fraction);
      this->PatchCorner.push_back(param.GetV() * fraction);
      this->PatchSize.push_back(fraction);
    }
  }
  return true;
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
  description << (this->Loop ? "Loop" : "CatmullClark") << " limit patches: "
              << this->GetNumberOfPtexFaces() << " ptex faces, " << this->GetNumberOfPatches()
              << " patches, " << this->RowOffsets.size() - 1 << " patch points, isolation "
              << this->IsolationLevel;
  return description.str();
}

int vtkFFDLimitPatches::GetPatchOf(int face, double s, double t) const
{
  const Far::PatchTable::PatchHandle* handle = this->Internals->Map->FindPatch(face, s, t);
  return handle ? handle->patchIndex : -1;
}

bool vtkFFDLimitPatches::Clamp(double& s, double& t) const
{
  const double s0 = s, t0 = t;
  s = std::min(1.0, std::max(0.0, s));
  t = std::min(1.0, std::max(0.0, t));
  if (this->Loop && s + t > 1.0)
  {
    // The nearest point of the hypotenuse, inside its ends.
    const double excess = 0.5 * (s + t - 1.0);
    s = std::min(1.0, std::max(0.0, s - excess));
    t = 1.0 - s;
  }
  return s != s0 || t != t0;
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
}

namespace
{
/// The uniform cubic B-spline's four weights at u and their first and second derivatives.
__attribute__((always_inline)) inline void CubicBSpline(
  double u, double w[4], double d[4], double dd[4])
{
  const double v = 1.0 - u, u2 = u * u, u3 = u2 * u;
  w[0] = v * v * v / 6.0;
  w[1] = (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0;
  w[2] = (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0;
  w[3] = u3 / 6.0;
  d[0] = -0.5 * v * v;
  d[1] = 1.5 * u2 - 2.0 * u;
  d[2] = -1.5 * u2 + u + 0.5;
  d[3] = 0.5 * u2;
  dd[0] = v;
  dd[1] = 3.0 * u - 2.0;
  dd[2] = 1.0 - 3.0 * u;
  dd[3] = u;
}
}

template <bool Second>
__attribute__((always_inline)) inline void vtkFFDLimitPatches::EvaluateBSpline(
  const double* patchPoints, int patch, double s, double t, Sample& sample) const
{
  const double size = this->PatchSize[patch];
  const double u = (s - this->PatchCorner[2 * patch]) / size;
  const double v = (t - this->PatchCorner[2 * patch + 1]) / size;
  double wu[4], du[4], ddu[4], wv[4], dv[4], ddv[4];
  CubicBSpline(u, wu, du, ddu);
  CubicBSpline(v, wv, dv, ddv);
  const int* cvs = this->BSplineVertices.data() + this->FirstPatchVertex[patch];
  // Rows along t, points along s within a row; derivatives in ptex units.
  const double scale = 1.0 / size, scale2 = scale * scale;
  double P[3] = { 0.0, 0.0, 0.0 }, Ds[3] = { 0.0, 0.0, 0.0 }, Dt[3] = { 0.0, 0.0, 0.0 };
  double Dss[3] = { 0.0, 0.0, 0.0 }, Dst[3] = { 0.0, 0.0, 0.0 }, Dtt[3] = { 0.0, 0.0, 0.0 };
  for (int row = 0; row < 4; ++row)
  {
    double p[3] = { 0.0, 0.0, 0.0 }, ps[3] = { 0.0, 0.0, 0.0 }, pss[3] = { 0.0, 0.0, 0.0 };
    for (int col = 0; col < 4; ++col)
    {
      const double* c = patchPoints + 3 * cvs[4 * row + col];
      for (int i = 0; i < 3; ++i)
      {
        p[i] += wu[col] * c[i];
        ps[i] += du[col] * c[i];
        if (Second)
        {
          pss[i] += ddu[col] * c[i];
        }
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      P[i] += wv[row] * p[i];
      Ds[i] += wv[row] * ps[i];
      Dt[i] += dv[row] * p[i];
      if (Second)
      {
        Dss[i] += wv[row] * pss[i];
        Dst[i] += dv[row] * ps[i];
        Dtt[i] += ddv[row] * p[i];
      }
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    sample.P[i] = P[i];
    sample.Ds[i] = scale * Ds[i];
    sample.Dt[i] = scale * Dt[i];
    if (Second)
    {
      sample.Dss[i] = scale2 * Dss[i];
      sample.Dst[i] = scale2 * Dst[i];
      sample.Dtt[i] = scale2 * Dtt[i];
    }
  }
}

FFD_HEAVY_LOOP void vtkFFDLimitPatches::Evaluate(const double* patchPoints, int patch, double s,
  double t, Sample& sample, bool second) const
{
  if (this->BSpline[patch])
  {
    if (second)
    {
      this->EvaluateBSpline<true>(patchPoints, patch, s, t, sample);
    }
    else
    {
      this->EvaluateBSpline<false>(patchPoints, patch, s, t, sample);
    }
    return;
  }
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
