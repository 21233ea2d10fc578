#include "vtkFFDSurfaceInputAlgorithm.h"

#include "vtkFFDEmptyOnFailurePipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkFFDSurfaceInputAlgorithm::vtkFFDSurfaceInputAlgorithm()
{
  this->SetNumberOfInputPorts(2);
  // A failed update, here or upstream, leaves an empty output rather than a stale one.
  this->SetExecutive(vtkSmartPointer<vtkFFDEmptyOnFailurePipeline>::New());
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

int vtkFFDSurfaceInputAlgorithm::ComputeInputUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* surface = inputVector[1]->GetInformationObject(0);
  if (surface)
  {
    surface->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    surface->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
    surface->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  return 1;
}

void vtkFFDSurfaceInputAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
