// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDAutoControlMesh.h"

#include "vtkFFDCGALMeshing.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataSet.h"
#include "vtkGeometryFilter.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkFFDAutoControlMesh);

namespace
{
/// The triangles of `surface` (polygons split into fans, strips into triangles, faces with a
/// repeated point left out) and the points that belong to none of them.
void CollectTriangles(vtkPolyData* surface, vtkFFDCGALMeshing::WrapInput& input)
{
  const vtkIdType n = surface->GetNumberOfPoints();
  input.Points.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    surface->GetPoint(i, input.Points[static_cast<std::size_t>(i)].data());
  }
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
    if (a != b && b != c && a != c)
    {
      input.Triangles.push_back({ a, b, c });
      used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] =
        used[static_cast<std::size_t>(c)] = 1;
    }
  };
  auto polys = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* ids;
    polys->GetCurrentCell(npts, ids);
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      add(ids[0], ids[k], ids[k + 1]);
    }
  }
  auto strips = vtk::TakeSmartPointer(surface->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* ids;
    strips->GetCurrentCell(npts, ids);
    for (vtkIdType k = 0; k + 2 < npts; ++k)
    {
      add(ids[k], ids[k + 1], ids[k + 2]);
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!used[static_cast<std::size_t>(i)])
    {
      input.LoosePoints.push_back(i);
    }
  }
}
}

vtkFFDAutoControlMesh::vtkFFDAutoControlMesh() = default;

vtkFFDAutoControlMesh::~vtkFFDAutoControlMesh() = default;

int vtkFFDAutoControlMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkFFDAutoControlMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->AlphaUsed = 0.0;
  this->NumberOfAttempts = 0;
  this->WrapVertexCount = 0;
  this->ObjectDistance = 0.0;
  this->NumberOfPointsOutside = 0;

  if (this->TargetVertexCount < 4)
  {
    vtkErrorMacro("TargetVertexCount is " << this->TargetVertexCount
                                          << "; a closed control mesh needs at least 4 vertices");
    return 0;
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  vtkFFDCGALMeshing::WrapInput wrapInput;
  std::vector<std::array<double, 3>> objectPoints(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double* p = objectPoints[static_cast<std::size_t>(i)].data();
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      vtkErrorMacro("the object has a non-finite coordinate at point "
        << i << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")");
      return 0;
    }
  }
  double bounds[6];
  input->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(diagonal > 0.0))
  {
    vtkErrorMacro("all " << n << " points of the object coincide: nothing to wrap");
    return 0;
  }

  // The object's polygons: a polydata as it is, any other dataset through its outer surface
  // (faces of 3D cells, 2D cells, and lines and vertices kept as such).
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(input);
  if (!surface)
  {
    vtkNew<vtkGeometryFilter> geometry;
    geometry->SetInputData(input);
    geometry->Update();
    surface = geometry->GetOutput();
    wrapInput.ObjectPoints = objectPoints;
  }
  CollectTriangles(surface, wrapInput);
  if (!wrapInput.ObjectPoints.empty())
  {
    // Points of a dataset that are on no surface cell (say, a cell-less point set) are wrapped
    // as points.
    if (wrapInput.Triangles.empty() && surface->GetNumberOfCells() == 0)
    {
      wrapInput.Points = objectPoints;
      wrapInput.LoosePoints.resize(objectPoints.size());
      for (vtkIdType i = 0; i < n; ++i)
      {
        wrapInput.LoosePoints[static_cast<std::size_t>(i)] = i;
      }
    }
  }
  this->UpdateProgress(0.1);

  vtkFFDCGALMeshing::WrapSettings settings;
  settings.Alpha = this->RelativeAlpha * diagonal;
  settings.Offset = this->RelativeOffset * diagonal;
  settings.TargetVertexCount = this->TargetVertexCount;
  settings.MaximumAttempts = this->MaximumAttempts;
  settings.SingleComponent = this->SingleComponent;
  vtkFFDCGALMeshing::WrapReport report;
  vtkFFDCGALMeshing::Mesh result;
  const bool ok = vtkFFDCGALMeshing::Wrap(wrapInput, settings, result, report);
  for (const std::string& warning : report.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  this->NumberOfAttempts = report.Attempts;
  if (!ok)
  {
    vtkErrorMacro(<< report.Error);
    output->Initialize();
    return 0;
  }
  this->AlphaUsed = report.Alpha;
  this->WrapVertexCount = report.WrapVertexCount;
  this->ObjectDistance = report.ObjectDistance;
  this->NumberOfPointsOutside = report.PointsOutside;
  vtkFFDCGALMeshing::ToPolyData(result, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFFDAutoControlMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetVertexCount: " << this->TargetVertexCount << "\n";
  os << indent << "RelativeAlpha: " << this->RelativeAlpha << "\n";
  os << indent << "RelativeOffset: " << this->RelativeOffset << "\n";
  os << indent << "MaximumAttempts: " << this->MaximumAttempts << "\n";
  os << indent << "SingleComponent: " << (this->SingleComponent ? "On" : "Off") << "\n";
  os << indent << "AlphaUsed: " << this->AlphaUsed << "\n";
  os << indent << "NumberOfAttempts: " << this->NumberOfAttempts << "\n";
  os << indent << "WrapVertexCount: " << this->WrapVertexCount << "\n";
  os << indent << "ObjectDistance: " << this->ObjectDistance << "\n";
  os << indent << "NumberOfPointsOutside: " << this->NumberOfPointsOutside << "\n";
}
