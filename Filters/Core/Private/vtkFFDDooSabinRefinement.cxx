// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDDooSabinRefinement.h"

#include "vtkFFDPolygons.h"
#include "vtkFFDSparseRows.h"
#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace
{
/// The corner points: one child point per (face, corner), numbered like the parent's corners.
void AddCornerPoints(const vtkFFDPolygons& parent, vtkFFDSparseRows& step)
{
  step.Clear();
  for (vtkIdType f = 0; f < parent.GetNumberOfFaces(); ++f)
  {
    const vtkIdType n = parent.GetSize(f);
    for (vtkIdType i = 0; i < n; ++i)
    {
      step.BeginRow();
      for (vtkIdType k = 0; k < n; ++k)
      {
        const double weight = k == 0
          ? (n + 5.0) / (4.0 * n)
          : (3.0 + 2.0 * std::cos(2.0 * vtkMath::Pi() * k / n)) / (4.0 * n);
        step.AddWeight(parent.GetCorner(f, i + k), weight);
      }
    }
  }
}

/// Directed edge key (from, to) -> the child point of the face corner at `from`.
using CornerOfEdge = std::unordered_map<unsigned long long, vtkIdType>;

unsigned long long Key(vtkIdType from, vtkIdType to)
{
  return (static_cast<unsigned long long>(from) << 32) ^ static_cast<unsigned long long>(to);
}
}

void vtkFFDDooSabinRefinement::Refine(
  const vtkFFDPolygons& parent, vtkFFDPolygons& child, vtkFFDSparseRows& step)
{
  AddCornerPoints(parent, step);
  child = vtkFFDPolygons();
  child.NumberOfPoints = step.GetNumberOfRows();

  // Face faces, and for every directed edge the child points at both of its ends.
  CornerOfEdge atStart, atEnd;
  for (vtkIdType f = 0; f < parent.GetNumberOfFaces(); ++f)
  {
    std::vector<vtkIdType> corners;
    for (vtkIdType i = 0; i < parent.GetSize(f); ++i)
    {
      const vtkIdType point = parent.Offsets[f] + i;
      corners.push_back(point);
      const unsigned long long edge = Key(parent.GetCorner(f, i), parent.GetCorner(f, i + 1));
      atStart[edge] = point;
      atEnd[edge] = parent.Offsets[f] + (i + 1) % parent.GetSize(f);
    }
    child.AddFace(corners);
  }

  // Edge faces: for an interior edge a -> b of one face (and b -> a of the other).
  for (vtkIdType f = 0; f < parent.GetNumberOfFaces(); ++f)
  {
    for (vtkIdType i = 0; i < parent.GetSize(f); ++i)
    {
      const vtkIdType a = parent.GetCorner(f, i), b = parent.GetCorner(f, i + 1);
      const auto other = atStart.find(Key(b, a));
      if (a < b && other != atStart.end())
      {
        child.AddFace(
          { atEnd.at(Key(a, b)), atStart.at(Key(a, b)), atEnd.at(Key(b, a)), other->second });
      }
    }
  }

  // Vertex faces: around an interior vertex v, the face across edge v -> x (which walks
  // x -> v) comes just before the face that walks v -> x.
  std::unordered_map<vtkIdType, std::vector<vtkIdType>> outgoing; // v -> edges leaving it
  for (vtkIdType f = 0; f < parent.GetNumberOfFaces(); ++f)
  {
    for (vtkIdType i = 0; i < parent.GetSize(f); ++i)
    {
      outgoing[parent.GetCorner(f, i)].push_back(parent.GetCorner(f, i + 1));
    }
  }
  std::vector<vtkIdType> vertices;
  for (const auto& entry : outgoing)
  {
    vertices.push_back(entry.first);
  }
  std::sort(vertices.begin(), vertices.end());
  for (vtkIdType v : vertices)
  {
    const auto& ends = outgoing[v];
    const bool interior = std::all_of(
      ends.begin(), ends.end(), [&](vtkIdType x) { return atStart.count(Key(x, v)) > 0; });
    if (!interior || ends.size() < 3)
    {
      continue;
    }
    // Start at the smallest neighbour. Consecutive faces F, F' around v share the edge that F
    // walks into v; walking so gives the vertex face the orientation of its neighbours.
    std::vector<vtkIdType> corners;
    vtkIdType x = *std::min_element(ends.begin(), ends.end());
    for (std::size_t k = 0; k < ends.size(); ++k)
    {
      // The face walking v -> x has its corner point at v; the next face around walks v -> y,
      // where y comes before v in the current face.
      corners.push_back(atStart.at(Key(v, x)));
      const vtkIdType face =
        std::upper_bound(parent.Offsets.begin(), parent.Offsets.end(), atStart.at(Key(v, x))) -
        parent.Offsets.begin() - 1;
      const vtkIdType size = parent.GetSize(face);
      const vtkIdType at = atStart.at(Key(v, x)) - parent.Offsets[face];
      x = parent.GetCorner(face, at + size - 1); // the point before v in this face
    }
    child.AddFace(corners);
  }
}
