// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDSurfaceInputAlgorithm.h"

#include "vtkFFDEmptyOnFailurePipeline.h"
#include "vtkFFDPipelineRequests.h"
#include "vtkInformation.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkFFDSurfaceInputAlgorithm::vtkFFDSurfaceInputAlgorithm()
{
  this->SetNumberOfInputPorts(2);
}

vtkExecutive* vtkFFDSurfaceInputAlgorithm::CreateDefaultExecutive()
{
  // A failed update, here or upstream, leaves an empty output rather than a stale one.
  return vtkFFDEmptyOnFailurePipeline::New();
}

void vtkFFDSurfaceInputAlgorithm::SetSurfaceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkFFDSurfaceInputAlgorithm::SetSurfaceData(vtkPolyData* surface)
{
  this->SetInputData(1, surface);
}

int vtkFFDSurfaceInputAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkFFDSurfaceInputAlgorithm::ExecuteInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkFFDPipelineRequests::UnionOfInputTimes(inputVector, 2, outputVector);
  return 1;
}

int vtkFFDSurfaceInputAlgorithm::ComputeInputUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkFFDPipelineRequests::RequestWholeControlData(inputVector, 2, outputVector);
  return 1;
}

int vtkFFDSurfaceInputAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int result = this->Superclass::ProcessRequest(request, inputVector, outputVector);
  if (result && request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    vtkFFDPipelineRequests::CopyInputDataTime(inputVector, 2, outputVector);
  }
  return result;
}

void vtkFFDSurfaceInputAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
