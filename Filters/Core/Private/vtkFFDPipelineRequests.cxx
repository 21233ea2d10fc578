// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDPipelineRequests.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

namespace vtkFFDPipelineRequests
{
using SDDP = vtkStreamingDemandDrivenPipeline;

void UnionOfInputTimes(
  vtkInformationVector** inputVector, int ports, vtkInformationVector* outputVector)
{
  // The executive copied port 0's time information to the output; make it the union of all.
  std::vector<double> steps;
  double range[2] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (int port = 0; port < ports; ++port)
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
}

void RequestWholeControlData(
  vtkInformationVector** inputVector, int ports, vtkInformationVector* outputVector)
{
  vtkInformation* out = outputVector->GetInformationObject(0);
  for (int port = 1; port < ports; ++port)
  {
    if (vtkInformation* control = inputVector[port]->GetInformationObject(0))
    {
      control->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
      control->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
      control->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    }
  }
  // The time asked of the output is asked of every input (the executive's default copies it
  // too; said here so that it holds whatever the executive).
  for (int port = 0; port < ports && out && out->Has(SDDP::UPDATE_TIME_STEP()); ++port)
  {
    if (vtkInformation* in = inputVector[port]->GetInformationObject(0))
    {
      in->Set(SDDP::UPDATE_TIME_STEP(), out->Get(SDDP::UPDATE_TIME_STEP()));
    }
  }
}

void CopyInputDataTime(
  vtkInformationVector** inputVector, int ports, vtkInformationVector* outputVector)
{
  // The output holds the time of the data it was made from: port 0's, else the next port's
  // (a static object deformed by a time-varying control mesh).
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  for (int port = 0; port < ports && output; ++port)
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
}
