// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDBlendedLimit.h"

#include "vtkFFDLimitPatches.h"
#include "vtkFFDSurfacePatches.h"
#include "vtkFFDThreading.h"

#include <algorithm>
#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;

/// Solve a + s e1 + t e2 = x for (s, t) in 2D; false when e1, e2 are parallel.
bool Solve2D(const double a[2], const double e1[2], const double e2[2], const double x[2],
  double& s, double& t)
{
  const double det = e1[0] * e2[1] - e1[1] * e2[0];
  if (!(std::abs(det) > 0.0))
  {
    return false;
  }
  const double r[2] = { x[0] - a[0], x[1] - a[1] };
  s = (r[0] * e2[1] - r[1] * e2[0]) / det;
  t = (e1[0] * r[1] - e1[1] * r[0]) / det;
  return true;
}
}

void vtkFFDBlendedLimit::Build(const vtkFFDLimitPatches& patches)
{
  this->Patches = &patches;
  this->FaceSize = patches.GetBaseFaceSizes();
  this->FirstPtex.clear();
  // A Catmull-Clark quad and a Loop triangle are one ptex face, another n-gon n of them.
  std::vector<vtkIdType> faceOfPtex;
  for (std::size_t f = 0; f < this->FaceSize.size(); ++f)
  {
    const int size = this->FaceSize[f];
    this->FirstPtex.push_back(static_cast<int>(faceOfPtex.size()));
    faceOfPtex.insert(faceOfPtex.end(), (patches.IsTriangular() || size == 4) ? 1 : size,
      static_cast<vtkIdType>(f));
  }
  // The face of each patch, through its ptex face.
  this->PatchFace.resize(patches.GetNumberOfPatches());
  for (int p = 0; p < patches.GetNumberOfPatches(); ++p)
  {
    this->PatchFace[p] = faceOfPtex[patches.GetPtexFaceOfPatch(p)];
  }
}

void vtkFFDBlendedLimit::Corner(vtkIdType face, int k, int& ptex, double& s, double& t) const
{
  const int n = this->FaceSize[face];
  ptex = this->FirstPtex[face];
  s = t = 0.0;
  if (this->Patches->IsTriangular())
  {
    s = k == 1 ? 1.0 : 0.0;
    t = k == 2 ? 1.0 : 0.0;
  }
  else if (n == 4)
  {
    s = (k == 1 || k == 2) ? 1.0 : 0.0;
    t = (k == 2 || k == 3) ? 1.0 : 0.0;
  }
  else
  {
    ptex += k; // sub-face k has corner k at its origin
  }
}

int vtkFFDBlendedLimit::ToLimit(vtkIdType face, const double domain[2], double& s, double& t) const
{
  if (face < 0 || face >= this->GetNumberOfFaces())
  {
    return -1;
  }
  const int n = this->FaceSize[face];
  int ptex = this->FirstPtex[face];
  double c[3][2];
  if (this->Patches->IsTriangular() || n == 4)
  {
    // Affine: corner 0 at (0, 0), corner 1 at (1, 0), the last at (0, 1).
    vtkFFDSurfacePatches::RegularCorner(n, 0, c[0]);
    vtkFFDSurfacePatches::RegularCorner(n, 1, c[1]);
    vtkFFDSurfacePatches::RegularCorner(n, n - 1, c[2]);
    const double e1[2] = { c[1][0] - c[0][0], c[1][1] - c[0][1] };
    const double e2[2] = { c[2][0] - c[0][0], c[2][1] - c[0][1] };
    if (!Solve2D(c[0], e1, e2, domain, s, t))
    {
      return -1;
    }
  }
  else
  {
    // The sector of corner k (between the bisectors through the midpoints of edges k - 1 and
    // k) is sub-face k's kite A (corner k), B (edge k's midpoint), C (centre), D (edge k - 1's).
    const double turns = std::atan2(domain[1], domain[0]) / (2.0 * Pi) * n;
    int k = static_cast<int>(std::floor(turns + 0.5)) % n;
    k = k < 0 ? k + n : k;
    ptex += k;
    double a[2], next[2], previous[2];
    vtkFFDSurfacePatches::RegularCorner(n, k, a);
    vtkFFDSurfacePatches::RegularCorner(n, k + 1, next);
    vtkFFDSurfacePatches::RegularCorner(n, k + n - 1, previous);
    const double b[2] = { 0.5 * (a[0] + next[0]), 0.5 * (a[1] + next[1]) };
    const double d[2] = { 0.5 * (a[0] + previous[0]), 0.5 * (a[1] + previous[1]) };
    // X(s, t) = (1 - s)(1 - t) A + s (1 - t) B + s t C + (1 - s) t D, C = 0: Newton steps from
    // the parallelogram's solution (the kite is convex, the map one to one).
    const double e1[2] = { b[0] - a[0], b[1] - a[1] };
    const double e2[2] = { d[0] - a[0], d[1] - a[1] };
    const double cross[2] = { a[0] - b[0] - d[0], a[1] - b[1] - d[1] }; // the s t coefficient
    if (!Solve2D(a, e1, e2, domain, s, t))
    {
      return -1;
    }
    for (int step = 0; step < 30; ++step)
    {
      const double x[2] = { a[0] + s * e1[0] + t * e2[0] + s * t * cross[0],
        a[1] + s * e1[1] + t * e2[1] + s * t * cross[1] };
      const double ds[2] = { e1[0] + t * cross[0], e1[1] + t * cross[1] };
      const double dt[2] = { e2[0] + s * cross[0], e2[1] + s * cross[1] };
      const double zero[2] = { 0.0, 0.0 };
      const double r[2] = { domain[0] - x[0], domain[1] - x[1] };
      double hs, ht;
      if (!Solve2D(zero, ds, dt, r, hs, ht))
      {
        break;
      }
      s += hs;
      t += ht;
      if (std::abs(hs) + std::abs(ht) < 1e-15)
      {
        break;
      }
    }
  }
  if (!std::isfinite(s) || !std::isfinite(t))
  {
    return -1;
  }
  this->Patches->Clamp(s, t);
  return this->Patches->GetPatchOf(ptex, s, t);
}

void vtkFFDBlendedLimit::Point(
  const double* patchPoints, int patch, double s, double t, double q[3]) const
{
  vtkFFDLimitPatches::Sample sample;
  this->Patches->Evaluate(patchPoints, patch, s, t, sample, false);
  std::copy(sample.P, sample.P + 3, q);
}

void vtkFFDBlendedLimit::Frames(const double* patchPoints, std::vector<double>& frames) const
{
  const vtkIdType faces = this->GetNumberOfFaces();
  frames.assign(9 * faces, 0.0);
  for (vtkIdType f = 0; f < faces; ++f)
  {
    double corners[3][3];
    const int which[3] = { 0, 1, this->FaceSize[f] - 1 };
    for (int c = 0; c < 3; ++c)
    {
      int ptex;
      double s, t;
      this->Corner(f, which[c], ptex, s, t);
      const int patch = this->Patches->GetPatchOf(ptex, s, t);
      if (patch < 0)
      {
        std::fill_n(corners[c], 3, 0.0);
        continue;
      }
      this->Point(patchPoints, patch, s, t, corners[c]);
    }
    vtkFFDSurfacePatches::Frame(corners[0], corners[1], corners[2], &frames[9 * f]);
  }
}

void vtkFFDBlendedLimit::AnchorVertices(
  std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& vertices) const
{
  std::vector<vtkIdType> patchOffsets, patchVertices;
  this->Patches->GetPatchVertices(patchOffsets, patchVertices);
  // The patches of each face's three frame corners.
  std::vector<int> cornerPatches(3 * this->GetNumberOfFaces(), -1);
  for (vtkIdType f = 0; f < this->GetNumberOfFaces(); ++f)
  {
    const int which[3] = { 0, 1, this->FaceSize[f] - 1 };
    for (int c = 0; c < 3; ++c)
    {
      int ptex;
      double s, t;
      this->Corner(f, which[c], ptex, s, t);
      cornerPatches[3 * f + c] = this->Patches->GetPatchOf(ptex, s, t);
    }
  }
  offsets.assign(1, 0);
  vertices.clear();
  const auto append = [&](int patch)
  {
    if (patch >= 0)
    {
      vertices.insert(vertices.end(), patchVertices.begin() + patchOffsets[patch],
        patchVertices.begin() + patchOffsets[patch + 1]);
    }
  };
  for (std::size_t p = 0; p < this->PatchFace.size(); ++p)
  {
    append(static_cast<int>(p));
    for (int c = 0; c < 3; ++c)
    {
      append(cornerPatches[3 * this->PatchFace[p] + c]);
    }
    offsets.push_back(static_cast<vtkIdType>(vertices.size()));
  }
}

FFD_HEAVY_LOOP void vtkFFDBlendedLimit::MoveRange(const double* patchPoints, const double* frames,
  const Binding& binding, vtkIdType first, vtkIdType last, double* moved, Problems& problems) const
{
  const vtkIdType patches = static_cast<vtkIdType>(this->PatchFace.size());
  const int anchors = binding.Anchors;
  for (vtkIdType i = first; i < last; ++i)
  {
    const vtkIdType* patch = binding.Patch + anchors * i;
    const double* parameter = binding.Parameter + 2 * anchors * i;
    const double* local = binding.Local + 3 * anchors * i;
    const double* weight = binding.Weight + anchors * i;
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (int j = 0; j < anchors && patch[j] != -1; ++j)
    {
      if (patch[j] < 0 || patch[j] >= patches)
      {
        ++problems.BadPatches;
        break;
      }
      const double s = parameter[2 * j], t = parameter[2 * j + 1];
      if (!vtkFFDLimitPatches::IsStoredParameter(s, t))
      {
        ++problems.BadParameters;
        break;
      }
      vtkFFDLimitPatches::Sample sample;
      this->Patches->Evaluate(patchPoints, static_cast<int>(patch[j]), s, t, sample, false);
      const double* frame = frames + 9 * this->PatchFace[patch[j]];
      const double* l = local + 3 * j;
      for (int c = 0; c < 3; ++c)
      {
        sum[c] +=
          weight[j] * (sample.P[c] + l[0] * frame[c] + l[1] * frame[3 + c] + l[2] * frame[6 + c]);
      }
    }
    moved[3 * i] = sum[0];
    moved[3 * i + 1] = sum[1];
    moved[3 * i + 2] = sum[2];
    if (!std::isfinite(sum[0] + sum[1] + sum[2]))
    {
      ++problems.NonFinite;
    }
  }
}
