// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDVolumeLattice.h"

#include "vtkFFDSurfaceLocator.h"
#include "vtkFFDThreading.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

const char* const vtkFFDVolumeLattice::GridName = "FFDVolumeGrid";

void vtkFFDVolumeLattice::Place(const double bounds[6], int resolution, int padding)
{
  double longest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    longest = std::max(longest, bounds[2 * a + 1] - bounds[2 * a]);
  }
  this->Spacing = longest > 0.0 ? longest / (resolution - 1) : 1.0;
  for (int a = 0; a < 3; ++a)
  {
    const double side = bounds[2 * a + 1] - bounds[2 * a];
    const int cells = static_cast<int>(std::ceil(side / this->Spacing - 1e-9));
    // Centre the grid on the bounds, `padding` cells beyond them on both sides.
    this->Origin[a] =
      0.5 * (bounds[2 * a] + bounds[2 * a + 1]) - this->Spacing * (0.5 * cells + padding);
    this->Dimensions[a] = cells + 2 * padding + 1;
  }
}

void vtkFFDVolumeLattice::GetNode(vtkIdType id, double p[3]) const
{
  const vtkIdType i = id % this->Dimensions[0];
  const vtkIdType jk = id / this->Dimensions[0];
  const vtkIdType j = jk % this->Dimensions[1];
  const vtkIdType k = jk / this->Dimensions[1];
  p[0] = this->Origin[0] + this->Spacing * static_cast<double>(i);
  p[1] = this->Origin[1] + this->Spacing * static_cast<double>(j);
  p[2] = this->Origin[2] + this->Spacing * static_cast<double>(k);
}

namespace
{
/// A triangle projected along a grid axis onto the plane of the other two (b, c), and where a
/// line of that axis through (qb, qc) meets it.
struct ProjectedTriangle
{
  double B[3], C[3], Along[3];
  vtkIdType Ids[3];
  double Area2 = 0.0; // twice the signed projected area

  /// The edge function of edge (u, v), computed from its lower id to its higher one so that
  /// the two triangles sharing an edge compute the same number; `sign` then gives this
  /// triangle's side: the function times `sign` is positive inside.
  double Edge(int u, int v, double qb, double qc, double& sign) const
  {
    const bool forward = this->Ids[u] < this->Ids[v];
    const int from = forward ? u : v;
    const int to = forward ? v : u;
    sign = (forward ? 1.0 : -1.0) * (this->Area2 > 0.0 ? 1.0 : -1.0);
    return (this->B[to] - this->B[from]) * (qc - this->C[from]) -
      (this->C[to] - this->C[from]) * (qb - this->B[from]);
  }

  /// Whether the line meets the triangle; `along` is where. A point on an edge belongs to the
  /// triangle on the positive side of the edge's function: to one of two neighbours, once.
  bool Crossing(double qb, double qc, double& along) const
  {
    double weight[3];
    for (int e = 0; e < 3; ++e)
    {
      double sign;
      const double value = this->Edge(e, (e + 1) % 3, qb, qc, sign);
      if (sign * value < 0.0 || (value == 0.0 && sign < 0.0))
      {
        return false;
      }
      weight[(e + 2) % 3] = sign * value;
    }
    const double total = weight[0] + weight[1] + weight[2];
    if (!(total > 0.0))
    {
      return false;
    }
    along = (weight[0] * this->Along[0] + weight[1] * this->Along[1] + weight[2] * this->Along[2]) /
      total;
    return true;
  }
};
}

std::vector<unsigned char> vtkFFDVolumeLattice::InsideAlong(int axis, vtkPolyData* surface) const
{
  const int b = (axis + 1) % 3;
  const int c = (axis + 2) % 3;
  const int nb = this->Dimensions[b];
  const int nc = this->Dimensions[c];
  const double h = this->Spacing;
  std::vector<std::vector<double>> crossings(static_cast<size_t>(nb) * nc);
  vtkPoints* points = surface->GetPoints();
  auto cells = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    cells->GetCurrentCell(size, ids);
    if (size != 3)
    {
      continue;
    }
    ProjectedTriangle t;
    for (int v = 0; v < 3; ++v)
    {
      double p[3];
      points->GetPoint(ids[v], p);
      t.Ids[v] = ids[v];
      t.B[v] = (p[b] - this->Origin[b]) / h;
      t.C[v] = (p[c] - this->Origin[c]) / h;
      t.Along[v] = p[axis];
    }
    t.Area2 = (t.B[1] - t.B[0]) * (t.C[2] - t.C[0]) - (t.C[1] - t.C[0]) * (t.B[2] - t.B[0]);
    if (t.Area2 == 0.0 || !std::isfinite(t.Area2))
    {
      continue; // seen edge-on: its neighbours carry the crossing
    }
    const auto [bLow, bHigh] = std::minmax({ t.B[0], t.B[1], t.B[2] });
    const auto [cLow, cHigh] = std::minmax({ t.C[0], t.C[1], t.C[2] });
    const int jFirst = std::max(0, static_cast<int>(std::ceil(bLow)));
    const int jLast = std::min(nb - 1, static_cast<int>(std::floor(bHigh)));
    const int kFirst = std::max(0, static_cast<int>(std::ceil(cLow)));
    const int kLast = std::min(nc - 1, static_cast<int>(std::floor(cHigh)));
    for (int k = kFirst; k <= kLast; ++k)
    {
      for (int j = jFirst; j <= jLast; ++j)
      {
        double along;
        if (t.Crossing(j, k, along))
        {
          crossings[j + static_cast<size_t>(nb) * k].push_back(along);
        }
      }
    }
  }
  std::vector<unsigned char> inside(this->GetNumberOfNodes(), 0);
  int index[3];
  for (int k = 0; k < nc; ++k)
  {
    for (int j = 0; j < nb; ++j)
    {
      std::vector<double>& line = crossings[j + static_cast<size_t>(nb) * k];
      std::sort(line.begin(), line.end());
      index[b] = j;
      index[c] = k;
      size_t passed = 0;
      for (int i = 0; i < this->Dimensions[axis]; ++i)
      {
        const double at = this->Origin[axis] + h * i;
        while (passed < line.size() && line[passed] < at)
        {
          ++passed;
        }
        index[axis] = i;
        inside[this->GetNodeId(index[0], index[1], index[2])] = passed % 2;
      }
    }
  }
  return inside;
}

std::vector<unsigned char> vtkFFDVolumeLattice::ClassifyDeep(
  vtkPolyData* surface, const vtkFFDSurfaceLocator& locator, double band) const
{
  std::vector<unsigned char> deep(this->GetNumberOfNodes(), 0);
  for (int axis = 0; axis < 3; ++axis)
  {
    const std::vector<unsigned char> inside = this->InsideAlong(axis, surface);
    for (size_t n = 0; n < deep.size(); ++n)
    {
      deep[n] += inside[n];
    }
  }
  const double reach2 = band * band * this->Spacing * this->Spacing;
  vtkFFDThreading::For(
    0, this->GetNumberOfNodes(),
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType n = first; n < last; ++n)
      {
        if (deep[n] < 2)
        {
          deep[n] = 0;
          continue;
        }
        double p[3];
        this->GetNode(n, p);
        vtkFFDSurfaceLocator::Nearest nearest;
        deep[n] = locator.FindNearest(p, -1, nearest) && nearest.Distance2 > reach2 ? 1 : 0;
      }
    },
    1024);
  return deep;
}

void vtkFFDVolumeLattice::Write(vtkDataObject* data) const
{
  vtkNew<vtkDoubleArray> grid;
  grid->SetName(GridName);
  grid->SetNumberOfValues(7);
  for (int a = 0; a < 3; ++a)
  {
    grid->SetValue(a, this->Origin[a]);
    grid->SetValue(4 + a, this->Dimensions[a]);
  }
  grid->SetValue(3, this->Spacing);
  data->GetFieldData()->AddArray(grid);
}

std::string vtkFFDVolumeLattice::Read(vtkDataObject* data)
{
  vtkFieldData* field = data ? data->GetFieldData() : nullptr;
  vtkDataArray* grid = field ? field->GetArray(GridName) : nullptr;
  if (!grid || grid->GetNumberOfValues() != 7)
  {
    return std::string("field array '") + GridName + "' is missing or does not hold 7 values";
  }
  double value[7];
  for (int v = 0; v < 7; ++v)
  {
    value[v] =
      grid->GetComponent(v / grid->GetNumberOfComponents(), v % grid->GetNumberOfComponents());
    if (!std::isfinite(value[v]))
    {
      return std::string("field array '") + GridName + "' holds a value that is not finite";
    }
  }
  if (!(value[3] > 0.0))
  {
    return std::string("field array '") + GridName + "': the spacing must be positive";
  }
  for (int a = 0; a < 3; ++a)
  {
    if (value[4 + a] < 4 || value[4 + a] > 4096 || value[4 + a] != std::floor(value[4 + a]))
    {
      return std::string("field array '") + GridName +
        "': the node counts must be whole numbers from 4 to 4096";
    }
    this->Origin[a] = value[a];
    this->Dimensions[a] = static_cast<int>(value[4 + a]);
  }
  this->Spacing = value[3];
  return "";
}
