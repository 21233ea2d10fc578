// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDCheckControlMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFFDControlMeshTopology.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <vector>

vtkStandardNewMacro(vtkFFDCheckControlMesh);

namespace
{
void Fill(vtkIdTypeArray* array, const std::vector<vtkIdType>& ids)
{
  array->SetNumberOfComponents(1);
  array->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), ids[i]);
  }
}

/// A 0/1 array of `size` tuples with 1 at `ids` (ids outside the range are skipped).
vtkNew<vtkUnsignedCharArray> Flags(
  const char* name, vtkIdType size, const std::vector<vtkIdType>& ids)
{
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName(name);
  flags->SetNumberOfTuples(size);
  flags->FillValue(0);
  for (vtkIdType id : ids)
  {
    if (id >= 0 && id < size)
    {
      flags->SetValue(id, 1);
    }
  }
  return flags;
}
}

vtkFFDCheckControlMesh::vtkFFDCheckControlMesh()
{
  this->NonManifoldEdges->SetNumberOfComponents(2);
}

vtkFFDCheckControlMesh::~vtkFFDCheckControlMesh() = default;

vtkIdType vtkFFDCheckControlMesh::GetNumberOfNonManifoldEdges() const
{
  return this->NonManifoldEdges->GetNumberOfTuples();
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfBowTieVertices() const
{
  return this->BowTieVertices->GetNumberOfTuples();
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfInconsistentFaces() const
{
  return this->InconsistentFaces->GetNumberOfTuples();
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfDegenerateFaces() const
{
  return this->DegenerateFaces->GetNumberOfTuples();
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfNonFinitePoints() const
{
  return this->NonFinitePoints->GetNumberOfTuples();
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfDuplicatePoints() const
{
  return this->DuplicatePoints->GetNumberOfTuples();
}

int vtkFFDCheckControlMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(input);

  const vtkFFDControlMeshDiagnosis diagnosis = vtkFFDControlMeshTopology::Diagnose(input);
  this->Report = diagnosis.Report();
  this->Valid = diagnosis.Ok();
  this->Closed = diagnosis.Closed;
  this->EulerCharacteristic = diagnosis.EulerCharacteristic;
  this->NumberOfFaces = diagnosis.NumberOfFaces;
  this->NumberOfEdges = diagnosis.NumberOfEdges;
  this->NumberOfUsedPoints = diagnosis.NumberOfUsedPoints;
  this->NumberOfBoundaryEdges = diagnosis.NumberOfBoundaryEdges;
  this->NumberOfPieces = diagnosis.NumberOfPieces;
  this->NumberOfInwardPieces = diagnosis.NumberOfInwardPieces;

  this->NonManifoldEdges->SetNumberOfComponents(2);
  this->NonManifoldEdges->SetNumberOfTuples(
    static_cast<vtkIdType>(diagnosis.NonManifoldEdges.size()));
  for (std::size_t i = 0; i < diagnosis.NonManifoldEdges.size(); ++i)
  {
    this->NonManifoldEdges->SetTypedComponent(
      static_cast<vtkIdType>(i), 0, diagnosis.NonManifoldEdges[i][0]);
    this->NonManifoldEdges->SetTypedComponent(
      static_cast<vtkIdType>(i), 1, diagnosis.NonManifoldEdges[i][1]);
  }
  Fill(this->BowTieVertices, diagnosis.BowTieVertices);
  Fill(this->InconsistentFaces, diagnosis.InconsistentFaces);
  Fill(this->DegenerateFaces, diagnosis.DegenerateFaces);
  Fill(this->NonFinitePoints, diagnosis.NonFinitePoints);
  Fill(this->DuplicatePoints, diagnosis.DuplicatePoints);
  Fill(this->InwardFaces, diagnosis.InwardFaces);

  // Faces on a non-manifold edge, and points on a boundary edge, from the polygons.
  const vtkIdType cells = input->GetNumberOfCells();
  const vtkIdType points = input->GetNumberOfPoints();
  std::vector<vtkIdType> nonManifoldFaces, boundaryPoints;
  if (input->GetPolys() && input->GetPolys()->GetNumberOfCells() > 0)
  {
    std::vector<std::vector<vtkIdType>> faceIdsOfEdge; // unused when no non-manifold edge
    const vtkIdType firstFace = input->GetNumberOfVerts() + input->GetNumberOfLines();
    std::vector<std::array<vtkIdType, 3>> edges; // (low, high, cell)
    vtkIdType cell = firstFace;
    vtkCellArray* polys = input->GetPolys();
    vtkIdType size;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(size, ids); ++cell)
    {
      for (vtkIdType k = 0; k < size; ++k)
      {
        const vtkIdType a = ids[k], b = ids[(k + 1) % size];
        edges.push_back({ std::min(a, b), std::max(a, b), cell });
      }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size();)
    {
      std::size_t j = i + 1;
      while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1])
      {
        ++j;
      }
      if (edges[i][0] != edges[i][1])
      {
        if (j - i == 1)
        {
          boundaryPoints.push_back(edges[i][0]);
          boundaryPoints.push_back(edges[i][1]);
        }
        else if (j - i > 2)
        {
          for (std::size_t k = i; k < j; ++k)
          {
            nonManifoldFaces.push_back(edges[k][2]);
          }
        }
      }
      i = j;
    }
  }

  output->GetCellData()->AddArray(Flags("FFDNonManifold", cells, nonManifoldFaces));
  output->GetCellData()->AddArray(Flags("FFDInconsistent", cells, diagnosis.InconsistentFaces));
  output->GetCellData()->AddArray(Flags("FFDDegenerate", cells, diagnosis.DegenerateFaces));
  output->GetCellData()->AddArray(Flags("FFDInward", cells, diagnosis.InwardFaces));
  output->GetPointData()->AddArray(Flags("FFDBowTie", points, diagnosis.BowTieVertices));
  output->GetPointData()->AddArray(Flags("FFDNonFinite", points, diagnosis.NonFinitePoints));
  output->GetPointData()->AddArray(Flags("FFDDuplicate", points, diagnosis.DuplicatePoints));
  output->GetPointData()->AddArray(Flags("FFDBoundary", points, boundaryPoints));
  return 1;
}

void vtkFFDCheckControlMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Valid: " << this->Valid << "\n";
  os << indent << "Report: " << this->Report << "\n";
}
