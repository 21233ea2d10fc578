// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDBooleanUnion.h"

#include "vtkFFDCGALMeshing.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <array>
#include <string>

vtkStandardNewMacro(vtkFFDBooleanUnion);

vtkFFDBooleanUnion::vtkFFDBooleanUnion()
{
  this->SetNumberOfInputPorts(2);
}

vtkFFDBooleanUnion::~vtkFFDBooleanUnion() = default;

int vtkFFDBooleanUnion::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkFFDBooleanUnion::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* inputs[2] = { vtkPolyData::GetData(inputVector[0]),
    vtkPolyData::GetData(inputVector[1]) };
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->NumberOfIntersectionEdges = 0;
  const std::array<std::string, 2> names = { "the first input (port 0)",
    "the second input (port 1)" };

  vtkFFDCGALMeshing::Mesh meshes[2];
  bool empty[2];
  for (int k = 0; k < 2; ++k)
  {
    empty[k] = !inputs[k] || inputs[k]->GetNumberOfPoints() == 0;
    if (empty[k])
    {
      continue;
    }
    const vtkIdType bad = vtkFFDCGALMeshing::FirstNonFinitePoint(inputs[k]->GetPoints());
    if (bad >= 0)
    {
      double p[3];
      inputs[k]->GetPoint(bad, p);
      vtkErrorMacro(<< names[k] << " has a non-finite coordinate at point " << bad << " (" << p[0]
                    << ", " << p[1] << ", " << p[2] << ")");
      return 0;
    }
    vtkIdType ignored = 0;
    vtkFFDCGALMeshing::FromPolyData(inputs[k], meshes[k], ignored);
    if (ignored > 0)
    {
      vtkWarningMacro(<< names[k] << ": ignoring " << ignored
                      << " vertex and line cells; only polygons bound the volume");
    }
  }
  if (empty[0] && empty[1])
  {
    return 1;
  }

  vtkFFDCGALMeshing::UnionSettings settings;
  settings.RemoveSlivers = this->RemoveSlivers;
  vtkFFDCGALMeshing::UnionReport report;
  vtkFFDCGALMeshing::Mesh result;
  bool ok;
  if (empty[0] || empty[1])
  {
    // The union with nothing is the other mesh, checked and triangulated like any input.
    const int k = empty[0] ? 1 : 0;
    ok = vtkFFDCGALMeshing::CheckClosed(meshes[k], names[k], result, report);
  }
  else
  {
    ok = vtkFFDCGALMeshing::Union(meshes[0], meshes[1], names, settings, result, report);
  }
  for (const std::string& warning : report.Warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!ok)
  {
    vtkErrorMacro(<< report.Error);
    output->Initialize();
    return 0;
  }
  this->NumberOfIntersectionEdges = report.IntersectionEdges;
  vtkFFDCGALMeshing::ToPolyData(result, output);
  return 1;
}

void vtkFFDBooleanUnion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RemoveSlivers: " << (this->RemoveSlivers ? "On" : "Off") << "\n";
  os << indent << "NumberOfIntersectionEdges: " << this->NumberOfIntersectionEdges << "\n";
}
