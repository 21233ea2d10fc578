// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDControlMeshBuilder.h"

#include "vtkCellArray.h"
#include "vtkFFDControlMeshTopology.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStripper.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkIdType vtkFFDBuiltMesh::AddPoint(const double p[3])
{
  this->Points.push_back({ p[0], p[1], p[2] });
  this->Faces.NumberOfPoints = static_cast<vtkIdType>(this->Points.size());
  return this->Faces.NumberOfPoints - 1;
}

void vtkFFDBuiltMesh::AddFace(std::initializer_list<vtkIdType> corners)
{
  this->Faces.AddFace(std::vector<vtkIdType>(corners));
}

double vtkFFDBuiltMesh::SignedVolume() const
{
  if (this->Points.empty())
  {
    return 0.0;
  }
  const double* origin = this->Points[0].data();
  double volume = 0.0;
  for (vtkIdType f = 0; f < this->Faces.GetNumberOfFaces(); ++f)
  {
    double u[3], v[3], w[3], cross[3];
    vtkMath::Subtract(this->Points[this->Faces.GetCorner(f, 0)].data(), origin, u);
    for (vtkIdType k = 1; k + 1 < this->Faces.GetSize(f); ++k)
    {
      vtkMath::Subtract(this->Points[this->Faces.GetCorner(f, k)].data(), origin, v);
      vtkMath::Subtract(this->Points[this->Faces.GetCorner(f, k + 1)].data(), origin, w);
      vtkMath::Cross(v, w, cross);
      volume += vtkMath::Dot(u, cross) / 6.0;
    }
  }
  return volume;
}

void vtkFFDBuiltMesh::Flip()
{
  for (vtkIdType f = 0; f < this->Faces.GetNumberOfFaces(); ++f)
  {
    std::reverse(this->Faces.Points.begin() + this->Faces.Offsets[f],
      this->Faces.Points.begin() + this->Faces.Offsets[f + 1]);
  }
}

void vtkFFDBuiltMesh::ToPolyData(vtkPolyData* output) const
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(this->Points.size()));
  for (std::size_t i = 0; i < this->Points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), this->Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  for (vtkIdType f = 0; f < this->Faces.GetNumberOfFaces(); ++f)
  {
    polys->InsertNextCell(
      this->Faces.GetSize(f), this->Faces.Points.data() + this->Faces.Offsets[f]);
  }
  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
}

bool vtkFFDControlMeshBuilder::ReadPolyline(
  vtkPolyData* input, const char* role, bool allowPolygon, vtkFFDPolyline& line, std::string& error)
{
  line = vtkFFDPolyline();
  std::ostringstream why;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    why << "the " << role << " is empty: it needs a polyline";
    error = why.str();
    return false;
  }
  vtkSmartPointer<vtkPolyData> source = input;
  const vtkIdType lines = input->GetNumberOfLines();
  if (lines > 1)
  {
    // Segments (pyvista's lines_from_points, a reader's edges) joined into polylines.
    vtkNew<vtkStripper> stripper;
    stripper->SetInputData(input);
    stripper->JoinContiguousSegmentsOn();
    stripper->SetMaximumLength(VTK_INT_MAX);
    stripper->Update();
    source = stripper->GetOutput();
  }
  std::vector<vtkIdType> ids;
  bool closedById = false;
  if (source->GetNumberOfLines() == 1)
  {
    vtkIdType size;
    const vtkIdType* cell;
    source->GetLines()->InitTraversal();
    source->GetLines()->GetNextCell(size, cell);
    ids.assign(cell, cell + size);
    if (ids.size() > 2 && ids.front() == ids.back())
    {
      ids.pop_back();
      closedById = true;
    }
  }
  else if (source->GetNumberOfLines() == 0 && allowPolygon && input->GetNumberOfPolys() == 1)
  {
    vtkIdType size;
    const vtkIdType* cell;
    input->GetPolys()->InitTraversal();
    input->GetPolys()->GetNextCell(size, cell);
    ids.assign(cell, cell + size);
    closedById = true;
  }
  else
  {
    why << "the " << role << " must be one polyline, but it has " << lines << " line cells";
    if (lines > 1)
    {
      why << " that join into " << source->GetNumberOfLines() << " separate polylines";
    }
    if (allowPolygon)
    {
      why << " and " << input->GetNumberOfPolys() << " polygons (one polygon also works)";
    }
    error = why.str();
    return false;
  }

  double bounds[6];
  input->GetBounds(bounds);
  for (vtkIdType id : ids)
  {
    double p[3];
    source->GetPoint(id, p);
    if (!vtkMath::IsFinite(p[0]) || !vtkMath::IsFinite(p[1]) || !vtkMath::IsFinite(p[2]))
    {
      why << "point " << id << " of the " << role << " has a non-finite coordinate (" << p[0]
          << ", " << p[1] << ", " << p[2] << ")";
      error = why.str();
      return false;
    }
    line.Points.push_back({ p[0], p[1], p[2] });
  }
  double diagonal = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    diagonal += (bounds[2 * k + 1] - bounds[2 * k]) * (bounds[2 * k + 1] - bounds[2 * k]);
  }
  const double tolerance = 1e-9 * std::sqrt(diagonal);
  line.Closed = closedById;
  if (!closedById && line.Points.size() > 2 &&
    std::sqrt(vtkMath::Distance2BetweenPoints(
      line.Points.front().data(), line.Points.back().data())) <= tolerance)
  {
    line.Points.pop_back();
    ids.pop_back();
    line.Closed = true;
  }
  const std::size_t n = line.Points.size();
  for (std::size_t i = 0; i + 1 < n + (line.Closed ? 1 : 0); ++i)
  {
    const std::size_t j = (i + 1) % n;
    if (n > 1 &&
      std::sqrt(vtkMath::Distance2BetweenPoints(line.Points[i].data(), line.Points[j].data())) <=
        tolerance)
    {
      why << "points " << ids[i] << " and " << ids[j] << " of the " << role
          << " coincide (consecutive points of a polyline must differ)";
      error = why.str();
      return false;
    }
  }
  return true;
}

bool vtkFFDControlMeshBuilder::CheckOutput(vtkPolyData* mesh, std::string& error)
{
  const vtkFFDControlMeshDiagnosis diagnosis = vtkFFDControlMeshTopology::Diagnose(mesh);
  if (diagnosis.Ok())
  {
    return true;
  }
  error = "the result would not be a valid control mesh: " + diagnosis.Report();
  while (!error.empty() && error.back() == '\n')
  {
    error.pop_back();
  }
  return false;
}
