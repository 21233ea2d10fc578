// SPDX-License-Identifier: BSD-3-Clause
// The VTK side of the CGAL control-mesh helpers: polydata to plain meshes and back.

#include "vtkFFDCGALMeshing.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>

vtkIdType vtkFFDCGALMeshing::FirstNonFinitePoint(vtkPoints* points)
{
  if (!points)
  {
    return -1;
  }
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return i;
    }
  }
  return -1;
}

void vtkFFDCGALMeshing::FromPolyData(vtkPolyData* polydata, Mesh& mesh, vtkIdType& ignored)
{
  mesh.Points.resize(static_cast<std::size_t>(polydata->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < polydata->GetNumberOfPoints(); ++i)
  {
    polydata->GetPoint(i, mesh.Points[static_cast<std::size_t>(i)].data());
  }
  mesh.Faces.clear();
  auto polys = vtk::TakeSmartPointer(polydata->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* ids;
    polys->GetCurrentCell(npts, ids);
    mesh.Faces.emplace_back(ids, ids + npts);
  }
  auto strips = vtk::TakeSmartPointer(polydata->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* ids;
    strips->GetCurrentCell(npts, ids);
    for (vtkIdType k = 0; k + 2 < npts; ++k)
    {
      // Every other triangle of a strip is reversed to keep one orientation.
      if (k % 2 == 0)
      {
        mesh.Faces.push_back({ ids[k], ids[k + 1], ids[k + 2] });
      }
      else
      {
        mesh.Faces.push_back({ ids[k + 1], ids[k], ids[k + 2] });
      }
    }
  }
  ignored = polydata->GetNumberOfVerts() + polydata->GetNumberOfLines();
}

void vtkFFDCGALMeshing::ToPolyData(const Mesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(mesh.Points.size()));
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    coordinates->SetTypedTuple(static_cast<vtkIdType>(i), mesh.Points[i].data());
  }
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);

  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(mesh.Faces.size() + 1));
  vtkIdType offset = 0;
  for (std::size_t f = 0; f < mesh.Faces.size(); ++f)
  {
    offsets->SetValue(static_cast<vtkIdType>(f), offset);
    offset += static_cast<vtkIdType>(mesh.Faces[f].size());
  }
  offsets->SetValue(static_cast<vtkIdType>(mesh.Faces.size()), offset);
  connectivity->SetNumberOfValues(offset);
  offset = 0;
  for (const auto& face : mesh.Faces)
  {
    for (vtkIdType id : face)
    {
      connectivity->SetValue(offset++, id);
    }
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetPolys(polys);
}
