// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDLocalSurfaceUpdate.h"

#include "vtkFFDRecycledArray.h"
#include "vtkFFDSparseRows.h"
#include "vtkFFDSubdivisionStencils.h"

#include "vtkDoubleArray.h"

#include <cstring>

void vtkFFDLocalSurfaceUpdate::Columns::Build(
  const vtkIdType* offsets, const vtkIdType* indices, vtkIdType rows, vtkIdType sources)
{
  this->Offsets.assign(sources + 1, 0);
  for (vtkIdType e = 0; e < offsets[rows]; ++e)
  {
    ++this->Offsets[indices[e] + 1];
  }
  for (vtkIdType s = 0; s < sources; ++s)
  {
    this->Offsets[s + 1] += this->Offsets[s];
  }
  this->Rows.resize(this->Offsets[sources]);
  std::vector<vtkIdType> next(this->Offsets.begin(), this->Offsets.end() - 1);
  for (vtkIdType r = 0; r < rows; ++r)
  {
    for (vtkIdType e = offsets[r]; e < offsets[r + 1]; ++e)
    {
      this->Rows[next[indices[e]]++] = r;
    }
  }
}

void vtkFFDLocalSurfaceUpdate::Columns::InsertRows(
  const vtkFFDChangedIds& sources, vtkFFDChangedIds& rows) const
{
  sources.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType k = this->Offsets[first]; k < this->Offsets[last]; ++k)
      {
        rows.Insert(this->Rows[k]);
      }
    });
}

void vtkFFDLocalSurfaceUpdate::Reset()
{
  this->Valid = false;
  this->LastControlPoints.clear();
  this->StepColumns.clear();
  this->LimitColumns = Columns();
  this->Changed.clear();
  this->Points = nullptr;
  this->Normals = nullptr;
}

void vtkFFDLocalSurfaceUpdate::Remember(const std::vector<double>& controlPoints)
{
  this->LastControlPoints = controlPoints;
  this->Valid = true;
}

void vtkFFDLocalSurfaceUpdate::BuildColumns(const vtkFFDSubdivisionStencils& stencils)
{
  const std::vector<vtkFFDSparseRows>& steps = stencils.LevelSteps;
  vtkIdType sources = static_cast<vtkIdType>(this->LastControlPoints.size() / 3);
  this->StepColumns.resize(steps.size());
  this->Changed.resize(steps.size() + 1);
  this->Changed[0].Reset(sources);
  for (std::size_t k = 0; k < steps.size(); ++k)
  {
    const vtkIdType rows = steps[k].GetNumberOfRows();
    this->StepColumns[k].Build(steps[k].GetOffsets(), steps[k].GetIndices(), rows, sources);
    this->Changed[k + 1].Reset(rows);
    sources = rows;
  }
  const vtkIdType vertices = stencils.GetNumberOfVertices();
  if (stencils.UseLimitNormals)
  {
    this->LimitColumns.Build(
      stencils.LimitOffsets.data(), stencils.LimitIndices.data(), vertices, vertices);
  }
  this->Triangles.Reset(static_cast<vtkIdType>(stencils.Triangles.size() / 3));
  this->Updated.Reset(vertices);
  this->Ring.Reset(vertices);
}

bool vtkFFDLocalSurfaceUpdate::FindChangedControlPoints(const std::vector<double>& controlPoints)
{
  // Bit for bit: a control point holding the same doubles changes nothing it weighs in.
  vtkFFDChangedIds& changed = this->Changed[0];
  const vtkIdType numberOfPoints = static_cast<vtkIdType>(controlPoints.size() / 3);
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    if (std::memcmp(&controlPoints[3 * i], &this->LastControlPoints[3 * i], 3 * sizeof(double)))
    {
      changed.Insert(i);
      ++count;
    }
  }
  if (2 * count > numberOfPoints)
  {
    changed.Clear();
    return false;
  }
  return true;
}

bool vtkFFDLocalSurfaceUpdate::Update(const vtkFFDSubdivisionStencils& stencils,
  const std::vector<double>& controlPoints, vtkFFDRecycledArray& points,
  vtkFFDRecycledArray& normals, const char* normalsName)
{
  this->Points = nullptr;
  this->Normals = nullptr;
  this->Updated.Clear();
  if (!this->Valid || controlPoints.size() != this->LastControlPoints.size())
  {
    return false;
  }
  if (this->StepColumns.empty())
  {
    this->BuildColumns(stencils);
  }
  if (!this->FindChangedControlPoints(controlPoints))
  {
    return false;
  }
  const vtkIdType vertices = stencils.GetNumberOfVertices();
  this->Points = points.GetWithLastValues(vertices, 3);
  this->Normals =
    this->Points ? normals.GetWithLastValues(vertices, 3, nullptr, normalsName) : nullptr;
  if (!this->Points || !this->Normals)
  {
    this->Changed[0].Clear();
    this->Points = nullptr;
    this->Normals = nullptr;
    return false;
  }
  this->RefineChanged(stencils, controlPoints.data());
  if (stencils.UseLimitNormals)
  {
    this->UpdateLimit(stencils);
  }
  else
  {
    this->UpdateAverageNormals(stencils);
  }
  this->Changed.back().Clear();
  this->LastControlPoints = controlPoints;
  return true;
}

void vtkFFDLocalSurfaceUpdate::RefineChanged(
  const vtkFFDSubdivisionStencils& stencils, const double* controlPoints)
{
  // Level by level, the rows that read a changed point of the level before, written over the
  // last evaluation's points of their level: the same rows a full evaluation runs.
  const std::vector<vtkFFDSparseRows>& steps = stencils.LevelSteps;
  const double* coarser = controlPoints;
  for (std::size_t k = 0; k < steps.size(); ++k)
  {
    this->StepColumns[k].InsertRows(this->Changed[k], this->Changed[k + 1]);
    this->Changed[k].Clear();
    const bool surface = k + 1 == steps.size() && !stencils.UseLimitNormals;
    double* finer = surface ? this->Points->GetPointer(0) : stencils.LevelPoints[k].data();
    this->Changed[k + 1].ForEachRun(
      [&](vtkIdType first, vtkIdType last) { steps[k].ApplyRange(coarser, finer, first, last); });
    coarser = finer;
  }
}

void vtkFFDLocalSurfaceUpdate::UpdateAverageNormals(const vtkFFDSubdivisionStencils& stencils)
{
  // The triangles around a moved vertex get their cross product anew; every corner of those
  // sums its triangles' again (one ring further than the moved vertices).
  const vtkFFDChangedIds& moved = this->Changed.back();
  moved.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        this->Updated.Insert(v);
        for (vtkIdType k = stencils.VertexTriangleOffsets[v];
             k < stencils.VertexTriangleOffsets[v + 1]; ++k)
        {
          this->Triangles.Insert(stencils.VertexTriangles[k]);
        }
      }
    });
  const double* surfacePoints = this->Points->GetPointer(0);
  this->Triangles.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      stencils.CrossTriangles(surfacePoints, first, last);
      for (vtkIdType corner = 3 * first; corner < 3 * last; ++corner)
      {
        this->Updated.Insert(stencils.Triangles[corner]);
      }
    });
  double* normals = this->Normals->GetPointer(0);
  this->Updated.ForEachRun(
    [&](vtkIdType first, vtkIdType last) { stencils.SumCrosses(normals, first, last); });
  this->NumberOfUpdatedVertices = this->Updated.Count();
  this->Triangles.Clear();
}

void vtkFFDLocalSurfaceUpdate::UpdateLimit(const vtkFFDSubdivisionStencils& stencils)
{
  // The limit rows that read a moved last-level vertex; then, where a limit normal vanishes (in
  // those rows or in the ring around them, whose average normal reads their points), the
  // average normal a full evaluation puts there.
  this->LimitColumns.InsertRows(this->Changed.back(), this->Updated);
  const double* lastLevel = stencils.LevelPoints.back().data();
  double* surfacePoints = this->Points->GetPointer(0);
  double* normals = this->Normals->GetPointer(0);
  this->Updated.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      stencils.EvaluateLimitRange(lastLevel, surfacePoints, normals, first, last);
      for (vtkIdType v = first; v < last; ++v)
      {
        const double* n = normals + 3 * v;
        stencils.VanishedLimitNormals[v] = n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0;
        for (vtkIdType k = stencils.VertexTriangleOffsets[v];
             k < stencils.VertexTriangleOffsets[v + 1]; ++k)
        {
          const vtkIdType* corner = &stencils.Triangles[3 * stencils.VertexTriangles[k]];
          this->Ring.Insert(corner[0]);
          this->Ring.Insert(corner[1]);
          this->Ring.Insert(corner[2]);
        }
      }
    });
  this->Ring.ForEachRun(
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType v = first; v < last; ++v)
      {
        if (stencils.VanishedLimitNormals[v])
        {
          stencils.AverageNormalAt(surfacePoints, v, normals + 3 * v);
          this->Updated.Insert(v);
        }
      }
    });
  this->NumberOfUpdatedVertices = this->Updated.Count();
  this->Ring.Clear();
}
