// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDBlendedDeformation.h"

#include "vtkFFDBindingArrays.h"
#include "vtkFFDSurfacePatches.h"
#include "vtkFFDThreading.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace
{
/// The field arrays of a surface's patches: corner offsets and corner point ids.
struct PatchCornerArrays
{
  vtkDataArray* Offsets;
  vtkDataArray* Corners;

  explicit PatchCornerArrays(vtkPolyData* surface)
    : Offsets(vtkDataArray::SafeDownCast(
        surface->GetFieldData()->GetAbstractArray(vtkFFDBindingArrays::PatchOffsetsName)))
    , Corners(vtkDataArray::SafeDownCast(
        surface->GetFieldData()->GetAbstractArray(vtkFFDBindingArrays::PatchCornersName)))
  {
  }

  vtkIdType GetNumberOfPatches() const { return this->Offsets->GetNumberOfTuples() - 1; }

  /** The surface point ids of patch p's first, second and last corners: its frame's. */
  void FrameCorners(vtkIdType p, vtkIdType ids[3]) const
  {
    const vtkIdType begin = static_cast<vtkIdType>(this->Offsets->GetComponent(p, 0));
    const vtkIdType end = static_cast<vtkIdType>(this->Offsets->GetComponent(p + 1, 0));
    ids[0] = static_cast<vtkIdType>(this->Corners->GetComponent(begin, 0));
    ids[1] = static_cast<vtkIdType>(this->Corners->GetComponent(begin + 1, 0));
    ids[2] = static_cast<vtkIdType>(this->Corners->GetComponent(end - 1, 0));
  }
};
}

FFD_HEAVY_LOOP void vtkFFDBlendedDeformation::MoveRange(const Surface& surface,
  const Binding& binding, vtkIdType first, vtkIdType last, double* moved, Problems& problems)
{
  const double* points = surface.Points;
  const vtkIdType* corners = surface.Corners;
  const int anchors = binding.Anchors;
  for (vtkIdType i = first; i < last; ++i)
  {
    const vtkIdType* triangle = binding.Triangle + anchors * i;
    const double* barycentric = binding.Barycentric + 2 * anchors * i;
    const double* local = binding.Local + 3 * anchors * i;
    const double* weight = binding.Weight + anchors * i;
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (int j = 0; j < anchors && triangle[j] != -1; ++j)
    {
      const vtkIdType t = triangle[j];
      if (t < 0 || t >= surface.NumberOfTriangles)
      {
        ++problems.BadTriangles;
        break;
      }
      const vtkIdType* corner = corners + 3 * t;
      const double* frame = surface.PatchFrames + 9 * surface.TrianglePatch[t];
      const double b0 = barycentric[2 * j], b1 = barycentric[2 * j + 1], b2 = 1.0 - b0 - b1;
      const double* l = local + 3 * j;
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += weight[j] *
          (b0 * points[3 * corner[0] + c] + b1 * points[3 * corner[1] + c] +
            b2 * points[3 * corner[2] + c] + l[0] * frame[c] + l[1] * frame[3 + c] +
            l[2] * frame[6 + c]);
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

vtkFFDBlendedDeformation::Problems vtkFFDBlendedDeformation::Move(
  const Surface& surface, const Binding& binding, vtkIdType count, double* moved)
{
  std::atomic<vtkIdType> badTriangles{ 0 }, nonFinite{ 0 };
  // A point costs about K times a nearest one: threads pay off from fewer points.
  vtkFFDThreading::For(0, count,
    [&](vtkIdType first, vtkIdType last)
    {
      Problems local;
      MoveRange(surface, binding, first, last, moved, local);
      badTriangles += local.BadTriangles;
      nonFinite += local.NonFinite;
    });
  Problems problems;
  problems.BadTriangles = badTriangles;
  problems.NonFinite = nonFinite;
  return problems;
}

void vtkFFDBlendedDeformation::PatchFrames(
  vtkPolyData* surface, std::vector<double>& frames, std::vector<vtkIdType>& patch)
{
  const PatchCornerArrays patches(surface);
  frames.assign(9 * patches.GetNumberOfPatches(), 0.0);
  for (vtkIdType p = 0; p < patches.GetNumberOfPatches(); ++p)
  {
    vtkIdType ids[3];
    patches.FrameCorners(p, ids);
    double c0[3], c1[3], cLast[3];
    surface->GetPoint(ids[0], c0);
    surface->GetPoint(ids[1], c1);
    surface->GetPoint(ids[2], cLast);
    vtkFFDSurfacePatches::Frame(c0, c1, cLast, &frames[9 * p]);
  }
  vtkDataArray* cellPatch = surface->GetCellData()->GetArray(vtkFFDBindingArrays::PatchName);
  patch.resize(cellPatch->GetNumberOfTuples());
  for (vtkIdType t = 0; t < cellPatch->GetNumberOfTuples(); ++t)
  {
    patch[t] = static_cast<vtkIdType>(cellPatch->GetComponent(t, 0));
  }
}

void vtkFFDBlendedDeformation::AnchorVertices(vtkPolyData* surface,
  const vtkIdType* triangleCorners, const std::vector<vtkIdType>& trianglePatch,
  std::vector<vtkIdType>& vertices)
{
  const PatchCornerArrays patches(surface);
  std::vector<vtkIdType> frameCorners(3 * patches.GetNumberOfPatches());
  for (vtkIdType p = 0; p < patches.GetNumberOfPatches(); ++p)
  {
    patches.FrameCorners(p, &frameCorners[3 * p]);
  }
  vertices.resize(6 * trianglePatch.size());
  for (std::size_t t = 0; t < trianglePatch.size(); ++t)
  {
    std::copy(triangleCorners + 3 * t, triangleCorners + 3 * t + 3, &vertices[6 * t]);
    std::copy_n(&frameCorners[3 * trianglePatch[t]], 3, &vertices[6 * t + 3]);
  }
}
