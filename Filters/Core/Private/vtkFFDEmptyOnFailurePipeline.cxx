// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDEmptyOnFailurePipeline.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkFFDEmptyOnFailurePipeline);

vtkTypeBool vtkFFDEmptyOnFailurePipeline::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  const vtkTypeBool result = this->Superclass::ProcessRequest(request, inInfo, outInfo);
  if (!result && request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()) && this->Algorithm)
  {
    for (int port = 0; port < this->Algorithm->GetNumberOfOutputPorts(); ++port)
    {
      if (vtkDataObject* output = this->GetOutputData(port))
      {
        output->Initialize();
      }
    }
  }
  return result;
}
