// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDCheckControlMesh.h"

#include "vtkCellData.h"
#include "vtkFFDControlMeshTopology.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkFFDCheckControlMesh);

namespace
{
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

struct vtkFFDCheckControlMesh::vtkInternals
{
  vtkFFDControlMeshDiagnosis Diagnosis;
  std::string Report;
  /// One array for each id list of the diagnosis (keyed by the list), refilled when asked for.
  std::map<const void*, vtkSmartPointer<vtkIdTypeArray>> Arrays;

  vtkIdTypeArray* ArrayFor(const void* list, int components, std::size_t tuples)
  {
    vtkSmartPointer<vtkIdTypeArray>& array = this->Arrays[list];
    if (!array)
    {
      array = vtkSmartPointer<vtkIdTypeArray>::New();
      array->SetNumberOfComponents(components);
    }
    array->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    return array;
  }

  vtkIdTypeArray* Ids(const std::vector<vtkIdType>& ids)
  {
    vtkIdTypeArray* array = this->ArrayFor(&ids, 1, ids.size());
    std::copy(ids.begin(), ids.end(), array->GetPointer(0));
    return array;
  }
};

vtkFFDCheckControlMesh::vtkFFDCheckControlMesh()
  : Internals(new vtkInternals)
{
}

vtkFFDCheckControlMesh::~vtkFFDCheckControlMesh() = default;

const char* vtkFFDCheckControlMesh::GetReport() const
{
  return this->Internals->Report.c_str();
}

bool vtkFFDCheckControlMesh::GetValid() const
{
  return this->Internals->Diagnosis.Ok();
}
bool vtkFFDCheckControlMesh::GetClosed() const
{
  return this->Internals->Diagnosis.Closed;
}
vtkIdType vtkFFDCheckControlMesh::GetEulerCharacteristic() const
{
  return this->Internals->Diagnosis.EulerCharacteristic;
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfFaces() const
{
  return this->Internals->Diagnosis.NumberOfFaces;
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfEdges() const
{
  return this->Internals->Diagnosis.NumberOfEdges;
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfUsedPoints() const
{
  return this->Internals->Diagnosis.NumberOfUsedPoints;
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfBoundaryEdges() const
{
  return this->Internals->Diagnosis.NumberOfBoundaryEdges;
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfPieces() const
{
  return this->Internals->Diagnosis.NumberOfPieces;
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfInwardPieces() const
{
  return this->Internals->Diagnosis.NumberOfInwardPieces;
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfNonManifoldEdges() const
{
  return static_cast<vtkIdType>(this->Internals->Diagnosis.NonManifoldEdges.size());
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfBowTieVertices() const
{
  return static_cast<vtkIdType>(this->Internals->Diagnosis.BowTieVertices.size());
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfInconsistentFaces() const
{
  return static_cast<vtkIdType>(this->Internals->Diagnosis.InconsistentFaces.size());
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfDegenerateFaces() const
{
  return static_cast<vtkIdType>(this->Internals->Diagnosis.DegenerateFaces.size());
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfNonFinitePoints() const
{
  return static_cast<vtkIdType>(this->Internals->Diagnosis.NonFinitePoints.size());
}
vtkIdType vtkFFDCheckControlMesh::GetNumberOfDuplicatePoints() const
{
  return static_cast<vtkIdType>(this->Internals->Diagnosis.DuplicatePoints.size());
}

vtkIdTypeArray* vtkFFDCheckControlMesh::GetNonManifoldEdges()
{
  const auto& edges = this->Internals->Diagnosis.NonManifoldEdges;
  vtkIdTypeArray* array = this->Internals->ArrayFor(&edges, 2, edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i)
  {
    array->SetTypedTuple(static_cast<vtkIdType>(i), edges[i].data());
  }
  return array;
}
vtkIdTypeArray* vtkFFDCheckControlMesh::GetBowTieVertices()
{
  return this->Internals->Ids(this->Internals->Diagnosis.BowTieVertices);
}
vtkIdTypeArray* vtkFFDCheckControlMesh::GetInconsistentFaces()
{
  return this->Internals->Ids(this->Internals->Diagnosis.InconsistentFaces);
}
vtkIdTypeArray* vtkFFDCheckControlMesh::GetDegenerateFaces()
{
  return this->Internals->Ids(this->Internals->Diagnosis.DegenerateFaces);
}
vtkIdTypeArray* vtkFFDCheckControlMesh::GetNonFinitePoints()
{
  return this->Internals->Ids(this->Internals->Diagnosis.NonFinitePoints);
}
vtkIdTypeArray* vtkFFDCheckControlMesh::GetDuplicatePoints()
{
  return this->Internals->Ids(this->Internals->Diagnosis.DuplicatePoints);
}
vtkIdTypeArray* vtkFFDCheckControlMesh::GetInwardFaces()
{
  return this->Internals->Ids(this->Internals->Diagnosis.InwardFaces);
}

int vtkFFDCheckControlMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(input);

  vtkFFDControlMeshDiagnosis& diagnosis = this->Internals->Diagnosis;
  diagnosis = vtkFFDControlMeshTopology::Diagnose(input);
  this->Internals->Report = diagnosis.Report();

  const vtkIdType cells = input->GetNumberOfCells();
  const vtkIdType points = input->GetNumberOfPoints();
  output->GetCellData()->AddArray(Flags("FFDNonManifold", cells, diagnosis.NonManifoldFaces));
  output->GetCellData()->AddArray(Flags("FFDInconsistent", cells, diagnosis.InconsistentFaces));
  output->GetCellData()->AddArray(Flags("FFDDegenerate", cells, diagnosis.DegenerateFaces));
  output->GetCellData()->AddArray(Flags("FFDInward", cells, diagnosis.InwardFaces));
  output->GetPointData()->AddArray(Flags("FFDBowTie", points, diagnosis.BowTieVertices));
  output->GetPointData()->AddArray(Flags("FFDNonFinite", points, diagnosis.NonFinitePoints));
  output->GetPointData()->AddArray(Flags("FFDDuplicate", points, diagnosis.DuplicatePoints));
  output->GetPointData()->AddArray(Flags("FFDBoundary", points, diagnosis.BoundaryPoints));
  return 1;
}

void vtkFFDCheckControlMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Valid: " << this->GetValid() << "\n";
  os << indent << "Report: " << this->Internals->Report << "\n";
}
