// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDSurfaceInputAlgorithm.h"

#include "vtkFFDEmptyOnFailurePipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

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
  using SDDP = vtkStreamingDemandDrivenPipeline;
  // The executive copied port 0's time information to the output; make it the union of both.
  std::vector<double> steps;
  double range[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* in = inputVector[port]->GetInformationObject(0);
    if (!in)
    {
      continue;
    }
    if (in->Has(SDDP::TIME_STEPS()))
    {
      const double* values = in->Get(SDDP::TIME_STEPS());
      steps.insert(steps.end(), values, values + in->Length(SDDP::TIME_STEPS()));
    }
    if (in->Has(SDDP::TIME_RANGE()) && in->Length(SDDP::TIME_RANGE()) == 2)
    {
      const double* values = in->Get(SDDP::TIME_RANGE());
      range[0] = std::min(range[0], values[0]);
      range[1] = std::max(range[1], values[1]);
    }
  }
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (!steps.empty())
  {
    std::sort(steps.begin(), steps.end());
    steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
    out->Set(SDDP::TIME_STEPS(), steps.data(), static_cast<int>(steps.size()));
    range[0] = std::min(range[0], steps.front());
    range[1] = std::max(range[1], steps.back());
  }
  else
  {
    out->Remove(SDDP::TIME_STEPS());
  }
  if (range[0] <= range[1])
  {
    out->Set(SDDP::TIME_RANGE(), range, 2);
  }
  else
  {
    out->Remove(SDDP::TIME_RANGE());
  }
  return 1;
}

int vtkFFDSurfaceInputAlgorithm::ComputeInputUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* out = outputVector->GetInformationObject(0);
  vtkInformation* surface = inputVector[1]->GetInformationObject(0);
  if (surface)
  {
    surface->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
    surface->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
    surface->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  // The time asked of the output is asked of both inputs (the executive's default copies it
  // too; said here so that it holds whatever the executive).
  for (int port = 0; port < 2 && out && out->Has(SDDP::UPDATE_TIME_STEP()); ++port)
  {
    vtkInformation* in = inputVector[port]->GetInformationObject(0);
    if (in)
    {
      in->Set(SDDP::UPDATE_TIME_STEP(), out->Get(SDDP::UPDATE_TIME_STEP()));
    }
  }
  return 1;
}

int vtkFFDSurfaceInputAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int result = this->Superclass::ProcessRequest(request, inputVector, outputVector);
  if (result && request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    // The output holds the time of the data it was made from: port 0's, else port 1's (a
    // static object deformed by a time-varying control mesh).
    vtkDataObject* output = vtkDataObject::GetData(outputVector);
    for (int port = 0; port < 2 && output; ++port)
    {
      vtkDataObject* input = vtkDataObject::GetData(inputVector[port]);
      if (input && input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
      {
        output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
          input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
        break;
      }
    }
  }
  return result;
}

void vtkFFDSurfaceInputAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
