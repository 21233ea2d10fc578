// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDButterflyRefinement.h"

#include "vtkFFDPolygons.h"
#include "vtkFFDSparseRows.h"
#include "vtkMath.h"

#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace
{
unsigned long long Key(vtkIdType from, vtkIdType to)
{
  return (static_cast<unsigned long long>(from) << 32) ^ static_cast<unsigned long long>(to);
}

/// Triangles with their directed edges, valences and boundary neighbours.
class TriangleMesh
{
public:
  explicit TriangleMesh(const vtkFFDPolygons& triangles)
    : Triangles(triangles)
    , Valence(triangles.NumberOfPoints, 0)
    , BoundaryNeighbours(triangles.NumberOfPoints)
  {
    for (vtkIdType t = 0; t < triangles.GetNumberOfFaces(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->Walking[Key(this->Corner(t, k), this->Corner(t, k + 1))] = t;
        ++this->Valence[this->Corner(t, k)];
      }
    }
    for (vtkIdType t = 0; t < triangles.GetNumberOfFaces(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType u = this->Corner(t, k), w = this->Corner(t, k + 1);
        if (!this->Walking.count(Key(w, u)))
        {
          this->BoundaryNeighbours[u].push_back(w);
          this->BoundaryNeighbours[w].push_back(u);
        }
      }
    }
  }

  vtkIdType Corner(vtkIdType t, int k) const { return this->Triangles.GetCorner(t, k); }
  int GetValence(vtkIdType v) const { return this->Valence[v]; }

  /** The triangle walking from -> to, or -1. */
  vtkIdType Walk(vtkIdType from, vtkIdType to) const
  {
    const auto found = this->Walking.find(Key(from, to));
    return found == this->Walking.end() ? -1 : found->second;
  }

  /** The point of triangle t that is neither u nor w. */
  vtkIdType Third(vtkIdType t, vtkIdType u, vtkIdType w) const
  {
    for (int k = 0; k < 3; ++k)
    {
      if (this->Corner(t, k) != u && this->Corner(t, k) != w)
      {
        return this->Corner(t, k);
      }
    }
    return -1;
  }

  /** The point across edge (u, w) from triangle t, or -1 on the boundary. */
  vtkIdType Across(vtkIdType t, vtkIdType u, vtkIdType w) const
  {
    const vtkIdType other = this->Walk(u, w) == t ? this->Walk(w, u) : this->Walk(u, w);
    return other < 0 ? -1 : this->Third(other, u, w);
  }

  /** The boundary neighbour of v other than `not` (v itself if there is none). */
  vtkIdType OtherBoundaryNeighbour(vtkIdType v, vtkIdType notThis) const
  {
    for (vtkIdType w : this->BoundaryNeighbours[v])
    {
      if (w != notThis)
      {
        return w;
      }
    }
    return v;
  }

private:
  const vtkFFDPolygons& Triangles;
  std::unordered_map<unsigned long long, vtkIdType> Walking;
  std::vector<int> Valence;
  std::vector<std::vector<vtkIdType>> BoundaryNeighbours;
};

using Stencil = std::vector<std::pair<vtkIdType, double>>;

/// The 8-point butterfly for the interior edge (p1, p2).
Stencil Butterfly(const TriangleMesh& mesh, vtkIdType p1, vtkIdType p2)
{
  const vtkIdType t0 = mesh.Walk(p1, p2), t1 = mesh.Walk(p2, p1);
  const vtkIdType cell0 = std::min(t0, t1), cell1 = std::max(t0, t1);
  const vtkIdType p3 = mesh.Third(cell0, p1, p2), p4 = mesh.Third(cell1, p1, p2);
  const auto wing = [&](vtkIdType t, vtkIdType u, vtkIdType w, vtkIdType missing)
  {
    const vtkIdType p = mesh.Across(t, u, w);
    return p >= 0 ? p : missing;
  };
  return { { p1, 0.5 }, { p2, 0.5 }, { p3, 0.125 }, { p4, 0.125 },
    { wing(cell0, p1, p3, p4), -0.0625 }, { wing(cell0, p2, p3, p4), -0.0625 },
    { wing(cell1, p1, p4, p3), -0.0625 }, { wing(cell1, p2, p4, p3), -0.0625 } };
}

/// Zorin's stencil around the extraordinary end e of the edge (e, other); falls back to the
/// butterfly when the ring around e meets the boundary.
Stencil AroundExtraordinary(const TriangleMesh& mesh, vtkIdType e, vtkIdType other)
{
  std::vector<vtkIdType> ring{ other };
  for (vtkIdType current = other;;)
  {
    const vtkIdType t = mesh.Walk(e, current);
    if (t < 0 || static_cast<int>(ring.size()) > mesh.GetValence(e))
    {
      return Butterfly(mesh, e, other);
    }
    current = mesh.Third(t, e, current);
    if (current == other)
    {
      break;
    }
    ring.push_back(current);
  }
  const int k = static_cast<int>(ring.size());
  Stencil stencil;
  for (int j = 0; j < k; ++j)
  {
    double weight;
    if (k >= 5)
    {
      weight = (0.25 + std::cos(2.0 * vtkMath::Pi() * j / k) +
                 0.5 * std::cos(4.0 * vtkMath::Pi() * j / k)) /
        k;
    }
    else if (k == 4)
    {
      const double weights[4] = { 3.0 / 8.0, 0.0, -1.0 / 8.0, 0.0 };
      weight = weights[j];
    }
    else
    {
      weight = j == 0 ? 5.0 / 12.0 : -1.0 / 12.0;
    }
    stencil.emplace_back(ring[j], weight);
  }
  stencil.emplace_back(e, 0.75);
  return stencil;
}

Stencil EdgeStencil(const TriangleMesh& mesh, vtkIdType p1, vtkIdType p2)
{
  if (mesh.Walk(p1, p2) < 0 || mesh.Walk(p2, p1) < 0)
  {
    return { { mesh.OtherBoundaryNeighbour(p1, p2), -0.0625 }, { p1, 0.5625 }, { p2, 0.5625 },
      { mesh.OtherBoundaryNeighbour(p2, p1), -0.0625 } };
  }
  const bool regular1 = mesh.GetValence(p1) == 6, regular2 = mesh.GetValence(p2) == 6;
  if (regular1 && regular2)
  {
    return Butterfly(mesh, p1, p2);
  }
  if (regular1 != regular2)
  {
    return regular1 ? AroundExtraordinary(mesh, p2, p1) : AroundExtraordinary(mesh, p1, p2);
  }
  Stencil both = AroundExtraordinary(mesh, p2, p1);
  for (const auto& entry : AroundExtraordinary(mesh, p1, p2))
  {
    both.push_back(entry);
  }
  for (auto& entry : both)
  {
    entry.second *= 0.5;
  }
  return both;
}
}

void vtkFFDButterflyRefinement::Refine(
  const vtkFFDPolygons& parent, vtkFFDPolygons& child, vtkFFDSparseRows& step)
{
  const TriangleMesh mesh(parent);
  step.Clear();
  for (vtkIdType v = 0; v < parent.NumberOfPoints; ++v)
  {
    step.AddIdentityRow(v);
  }
  std::unordered_map<unsigned long long, vtkIdType> edgePoint;
  const auto pointOn = [&](vtkIdType a, vtkIdType b)
  {
    const unsigned long long key = Key(std::min(a, b), std::max(a, b));
    const auto found = edgePoint.find(key);
    if (found != edgePoint.end())
    {
      return found->second;
    }
    step.BeginRow();
    for (const auto& entry : EdgeStencil(mesh, a, b))
    {
      step.AddWeight(entry.first, entry.second);
    }
    return edgePoint[key] = step.GetNumberOfRows() - 1;
  };
  child = vtkFFDPolygons();
  for (vtkIdType t = 0; t < parent.GetNumberOfFaces(); ++t)
  {
    const vtkIdType a = mesh.Corner(t, 0), b = mesh.Corner(t, 1), c = mesh.Corner(t, 2);
    const vtkIdType ab = pointOn(a, b), bc = pointOn(b, c), ca = pointOn(c, a);
    child.AddFace({ a, ab, ca });
    child.AddFace({ ab, b, bc });
    child.AddFace({ ca, bc, c });
    child.AddFace({ ab, bc, ca });
  }
  child.NumberOfPoints = step.GetNumberOfRows();
}
