// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDLocalPlacement.h"

#include "vtkFFDRecycledArray.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"

#include <cstring>

bool vtkFFDLocalPlacement::SameBinding(const Binding& binding) const
{
  if (binding.NumberOfPoints != this->NumberOfPoints ||
    binding.AnchorsPerPoint != this->AnchorsPerPoint ||
    binding.Arrays.size() != this->BindingArrays.size())
  {
    return false;
  }
  for (std::size_t k = 0; k < binding.Arrays.size(); ++k)
  {
    vtkDataArray* array = binding.Arrays[k];
    if (!array || array != this->BindingArrays[k] || array->GetMTime() != this->BindingTimes[k])
    {
      return false;
    }
  }
  return true;
}

void vtkFFDLocalPlacement::RememberBinding(const Binding& binding)
{
  this->NumberOfPoints = binding.NumberOfPoints;
  this->AnchorsPerPoint = binding.AnchorsPerPoint;
  this->BindingArrays.assign(binding.Arrays.begin(), binding.Arrays.end());
  this->BindingTimes.clear();
  for (vtkDataArray* array : binding.Arrays)
  {
    this->BindingTimes.push_back(array ? array->GetMTime() : 0);
  }
  this->Index.Clear();
  this->ChangedPoints.Reset(binding.NumberOfPoints);
}

bool vtkFFDLocalPlacement::SameConnectivity(const Surface& surface) const
{
  return surface.Connectivity && surface.Connectivity == this->Connectivity &&
    surface.Connectivity->GetMTime() == this->ConnectivityTime &&
    surface.NumberOfVertices == this->NumberOfVertices &&
    surface.NumberOfAnchors == this->NumberOfAnchors;
}

void vtkFFDLocalPlacement::RememberConnectivity(const Surface& surface)
{
  this->Connectivity = surface.Connectivity;
  this->ConnectivityTime = surface.Connectivity ? surface.Connectivity->GetMTime() : 0;
  this->NumberOfVertices = surface.NumberOfVertices;
  this->NumberOfAnchors = surface.NumberOfAnchors;
  this->VertexAnchorOffsets.clear();
  this->VertexAnchors.clear();
  this->Index.Clear();
  this->LastPoints.assign(3 * surface.NumberOfVertices, 0.0);
  this->LastNormals.assign(3 * surface.NumberOfVertices, 0.0);
  this->ChangedVertices.Reset(surface.NumberOfVertices);
  this->ChangedAnchors.Reset(surface.NumberOfAnchors);
}

void vtkFFDLocalPlacement::CompareVertices(const Surface& surface, bool mark)
{
  const std::size_t values = 3 * static_cast<std::size_t>(surface.NumberOfVertices);
  if (!mark)
  {
    std::copy(surface.Points, surface.Points + values, this->LastPoints.begin());
    std::copy(surface.Normals, surface.Normals + values, this->LastNormals.begin());
    return;
  }
  // Bit for bit: a vertex whose point and normal hold the same doubles places its points the
  // same way. An edit moves few vertices, so blocks of them are compared first (one memcmp of a
  // block costs far less than one per vertex), and only a block that differs vertex by vertex.
  constexpr vtkIdType block = 64;
  for (vtkIdType first = 0; first < surface.NumberOfVertices; first += block)
  {
    const vtkIdType last = std::min(surface.NumberOfVertices, first + block);
    const std::size_t at = 3 * static_cast<std::size_t>(first);
    const std::size_t bytes = 3 * sizeof(double) * static_cast<std::size_t>(last - first);
    if (std::memcmp(surface.Points + at, this->LastPoints.data() + at, bytes) != 0 ||
      std::memcmp(surface.Normals + at, this->LastNormals.data() + at, bytes) != 0)
    {
      this->CompareRange(surface, first, last);
    }
  }
}

void vtkFFDLocalPlacement::CompareRange(const Surface& surface, vtkIdType first, vtkIdType last)
{
  double* lastPoints = this->LastPoints.data();
  double* lastNormals = this->LastNormals.data();
  for (vtkIdType v = first; v < last; ++v)
  {
    const std::size_t at = 3 * static_cast<std::size_t>(v);
    const std::size_t bytes = 3 * sizeof(double);
    if (std::memcmp(surface.Points + at, lastPoints + at, bytes) != 0 ||
      std::memcmp(surface.Normals + at, lastNormals + at, bytes) != 0)
    {
      this->ChangedVertices.Insert(v);
      std::memcpy(lastPoints + at, surface.Points + at, bytes);
      std::memcpy(lastNormals + at, surface.Normals + at, bytes);
    }
  }
}

void vtkFFDLocalPlacement::BuildVertexAnchors(const Surface& surface)
{
  auto forEachVertex = [&](auto&& f)
  {
    for (vtkIdType a = 0; a < surface.NumberOfAnchors; ++a)
    {
      const vtkIdType begin = surface.AnchorVertexOffsets ? surface.AnchorVertexOffsets[a]
                                                          : surface.VerticesPerAnchor * a;
      const vtkIdType end = surface.AnchorVertexOffsets ? surface.AnchorVertexOffsets[a + 1]
                                                        : begin + surface.VerticesPerAnchor;
      for (vtkIdType k = begin; k < end; ++k)
      {
        f(surface.AnchorVertices[k], a);
      }
    }
  };
  this->VertexAnchorOffsets.assign(surface.NumberOfVertices + 1, 0);
  forEachVertex([&](vtkIdType v, vtkIdType) { ++this->VertexAnchorOffsets[v + 1]; });
  for (vtkIdType v = 0; v < surface.NumberOfVertices; ++v)
  {
    this->VertexAnchorOffsets[v + 1] += this->VertexAnchorOffsets[v];
  }
  this->VertexAnchors.resize(this->VertexAnchorOffsets.back());
  std::vector<vtkIdType> next(
    this->VertexAnchorOffsets.begin(), this->VertexAnchorOffsets.end() - 1);
  forEachVertex([&](vtkIdType v, vtkIdType a) { this->VertexAnchors[next[v]++] = a; });
}

bool vtkFFDLocalPlacement::FindChangedAnchors(const Surface& surface)
{
  if (this->VertexAnchorOffsets.empty())
  {
    this->BuildVertexAnchors(surface);
  }
  this->ChangedVertices.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        for (vtkIdType k = this->VertexAnchorOffsets[v]; k < this->VertexAnchorOffsets[v + 1]; ++k)
        {
          this->ChangedAnchors.Insert(this->VertexAnchors[k]);
        }
      }
    });
  this->ChangedVertices.Clear();
  return 2 * this->ChangedAnchors.Count() <= surface.NumberOfAnchors;
}

bool vtkFFDLocalPlacement::FindChangedPoints(const Binding& binding)
{
  if (!this->Index.IsBuilt())
  {
    this->Index.Build(
      binding.Anchors, binding.AnchorsPerPoint, binding.NumberOfPoints, this->NumberOfAnchors);
  }
  vtkIdType anchored = 0;
  this->ChangedAnchors.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType a = first; a < last; ++a)
      {
        anchored += this->Index.GetNumberOfPoints(a);
      }
    });
  if (2 * anchored > binding.NumberOfPoints * binding.AnchorsPerPoint)
  {
    return false;
  }
  this->ChangedAnchors.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType a = first; a < last; ++a)
      {
        this->Index.InsertPoints(a, this->ChangedPoints);
      }
    });
  return true;
}

vtkDoubleArray* vtkFFDLocalPlacement::Begin(
  const Surface& surface, const Binding& binding, vtkFFDRecycledArray& output)
{
  const bool valid = this->Valid;
  this->Valid = false; // until End(true)
  bool local = valid;
  if (!this->SameBinding(binding))
  {
    this->RememberBinding(binding);
    local = false;
  }
  if (!this->SameConnectivity(surface))
  {
    this->RememberConnectivity(surface);
    local = false;
  }
  this->CompareVertices(surface, local);
  if (!local)
  {
    this->ChangedVertices.Clear();
    return nullptr;
  }
  const bool few = this->FindChangedAnchors(surface) && this->FindChangedPoints(binding);
  this->ChangedAnchors.Clear();
  vtkDoubleArray* last =
    few ? output.GetWithLastValues(binding.NumberOfPoints, 3, &this->ChangedPoints) : nullptr;
  if (!last)
  {
    this->ChangedPoints.Clear();
  }
  return last;
}
