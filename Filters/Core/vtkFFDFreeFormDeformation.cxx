// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDFreeFormDeformation.h"

#include "vtkFFDBind.h"
#include "vtkFFDBindingArrays.h"
#include "vtkFFDDeform.h"
#include "vtkFFDEmptyOnFailurePipeline.h"
#include "vtkFFDOwnedFilterMessages.h"
#include "vtkFFDPipelineRequests.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

vtkStandardNewMacro(vtkFFDFreeFormDeformation);

namespace
{
/**
 * One input handed to the owned pipeline: a shallow copy, renewed only when the input is
 * another data object or was modified. An unchanged input leaves the owned filters downstream of
 * it up to date, so they do not run again.
 */
class StagedInput
{
public:
  vtkDataObject* Stage(vtkDataObject* input)
  {
    if (!this->Copy || !this->Copy->IsA(input->GetClassName()))
    {
      this->Copy.TakeReference(input->NewInstance());
    }
    else if (input == this->Source && input->GetMTime() == this->SourceTime)
    {
      return this->Copy;
    }
    this->Copy->ShallowCopy(input);
    this->Source = input;
    this->SourceTime = input->GetMTime();
    return this->Copy;
  }

private:
  vtkSmartPointer<vtkDataObject> Copy;
  const vtkDataObject* Source = nullptr; // compared by address only, never dereferenced
  vtkMTimeType SourceTime = 0;
};

/// Passes an owned filter's progress on as a part [first, first + share] of the owner's.
class ProgressShare : public vtkCommand
{
public:
  static ProgressShare* New() { return new ProgressShare; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    this->Owner->UpdateProgress(this->First + this->Share * *static_cast<double*>(callData));
  }
  vtkAlgorithm* Owner = nullptr;
  double First = 0.0;
  double Share = 0.0;
};
}

struct vtkFFDFreeFormDeformation::vtkInternals
{
  StagedInput Object, ControlMesh, MovedControlMesh;
  vtkNew<vtkFFDControlSurface> Surface;
  vtkNew<vtkFFDControlSurface> MovedSurface;
  vtkNew<vtkFFDBind> Bind;
  vtkNew<vtkFFDDeform> Deform;
  vtkNew<vtkFFDOwnedFilterMessages> Messages;
  vtkNew<ProgressShare> Progress[4];

  explicit vtkInternals(vtkAlgorithm* owner)
  {
    this->Bind->SetSurfaceConnection(this->Surface->GetOutputPort());
    this->Deform->SetInputConnection(this->Bind->GetOutputPort());
    this->Deform->SetSurfaceConnection(this->MovedSurface->GetOutputPort());
    this->Messages->Watch(this->Surface, "the Control Mesh");
    this->Messages->Watch(this->Bind, "the Object");
    this->Messages->Watch(this->MovedSurface, "the Moved Control Mesh");
    this->Messages->Watch(this->Deform, "the Moved Control Mesh");
    // Binding is the long step; the others take a few percent.
    vtkAlgorithm* filters[4] = { this->Surface, this->Bind, this->MovedSurface, this->Deform };
    const double shares[4] = { 0.1, 0.8, 0.05, 0.05 };
    double first = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      this->Progress[i]->Owner = owner;
      this->Progress[i]->First = first;
      this->Progress[i]->Share = shares[i];
      filters[i]->AddObserver(vtkCommand::ProgressEvent, this->Progress[i]);
      first += shares[i];
    }
  }
};

vtkFFDFreeFormDeformation::vtkFFDFreeFormDeformation()
  : Internals(new vtkInternals(this))
{
  this->SetNumberOfInputPorts(3);
}

vtkFFDFreeFormDeformation::~vtkFFDFreeFormDeformation() = default;

vtkExecutive* vtkFFDFreeFormDeformation::CreateDefaultExecutive()
{
  // A failed update, here or upstream, leaves an empty output rather than a stale one.
  return vtkFFDEmptyOnFailurePipeline::New();
}

void vtkFFDFreeFormDeformation::SetControlMeshConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkFFDFreeFormDeformation::SetControlMeshData(vtkPolyData* controlMesh)
{
  this->SetInputData(1, controlMesh);
}

void vtkFFDFreeFormDeformation::SetMovedControlMeshConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

void vtkFFDFreeFormDeformation::SetMovedControlMeshData(vtkPolyData* movedControlMesh)
{
  this->SetInputData(2, movedControlMesh);
}

vtkIdType vtkFFDFreeFormDeformation::GetNumberOfBindings()
{
  return this->Internals->Bind->GetNumberOfBindings();
}

int vtkFFDFreeFormDeformation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port > 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

int vtkFFDFreeFormDeformation::ExecuteInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkFFDPipelineRequests::UnionOfInputTimes(inputVector, 3, outputVector);
  return 1;
}

int vtkFFDFreeFormDeformation::ComputeInputUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkFFDPipelineRequests::RequestWholeControlData(inputVector, 3, outputVector);
  return 1;
}

int vtkFFDFreeFormDeformation::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const int result = this->Superclass::ProcessRequest(request, inputVector, outputVector);
  if (result && request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    vtkFFDPipelineRequests::CopyInputDataTime(inputVector, 3, outputVector);
  }
  return result;
}

void vtkFFDFreeFormDeformation::ConfigureOwnedFilters()
{
  // Set-macros: an unchanged setting leaves the owned filter up to date.
  for (vtkFFDControlSurface* surface :
    { this->Internals->Surface.Get(), this->Internals->MovedSurface.Get() })
  {
    surface->SetScheme(this->Scheme);
    surface->SetLevel(this->Level);
    surface->SetLimit(this->Limit);
  }
  vtkFFDBind* bind = this->Internals->Bind;
  bind->SetBindingMode(this->BindingMode);
  bind->SetBlendWidth(this->BlendWidth);
  bind->SetMaximumAnchors(this->MaximumAnchors);
  bind->SetVolumeResolution(this->VolumeResolution);
  bind->SetVolumeBand(this->VolumeBand);
}

bool vtkFFDFreeFormDeformation::CheckSettings()
{
  const bool limitScheme = this->Scheme == vtkFFDControlSurface::LOOP ||
    this->Scheme == vtkFFDControlSurface::CATMULL_CLARK;
  if (this->Limit && !limitScheme)
  {
    vtkErrorMacro("Limit (exact limit positions and normals) applies to Loop and Catmull-Clark, "
                  "not to "
      << vtkFFDControlSurface::GetSchemeName(this->Scheme)
      << "; turn it off or choose one of those schemes");
    return false;
  }
  return true;
}

bool vtkFFDFreeFormDeformation::CheckMovedPointCount(vtkPolyData* control, vtkPolyData* moved)
{
  if (control->GetNumberOfPoints() != moved->GetNumberOfPoints())
  {
    vtkErrorMacro("the Moved Control Mesh has " << moved->GetNumberOfPoints()
                                                << " points and the Control Mesh "
                                                << control->GetNumberOfPoints()
                                                << ": the moved mesh must be the control mesh "
                                                   "with moved points (same points, same faces)");
    return false;
  }
  return true;
}

bool vtkFFDFreeFormDeformation::RunOwnedFilter(vtkAlgorithm* filter)
{
  vtkFFDOwnedFilterMessages* messages = this->Internals->Messages;
  messages->Clear();
  const bool done = filter->GetExecutive()->Update() != 0;
  for (const std::string& warning : messages->Warnings())
  {
    vtkWarningMacro(<< warning);
  }
  if (!done)
  {
    const std::string& error = messages->FirstError();
    vtkErrorMacro(<< (error.empty() ? std::string("the deformation failed") : error));
  }
  return done;
}

bool vtkFFDFreeFormDeformation::RunOwnedPipeline()
{
  vtkInternals& owned = *this->Internals;
  if (!this->RunOwnedFilter(owned.Bind) || !this->RunOwnedFilter(owned.MovedSurface))
  {
    return false;
  }
  const std::string rest = vtkFFDBindingArrays::GetSignature(owned.Surface->GetOutput());
  const std::string moved = vtkFFDBindingArrays::GetSignature(owned.MovedSurface->GetOutput());
  if (rest != moved)
  {
    vtkErrorMacro("the Moved Control Mesh has other faces than the Control Mesh (surface "
                  "signatures '"
      << moved << "' and '" << rest
      << "'): the moved mesh must be the control mesh with moved points (same points, same "
         "faces)");
    return false;
  }
  return this->RunOwnedFilter(owned.Deform);
}

int vtkFFDFreeFormDeformation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* object = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* control = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* moved = vtkPolyData::GetData(inputVector[2]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  // Let go of the last points first, so the owned vtkFFDDeform can refill them in place.
  output->Initialize();
  if (!this->CheckSettings() || !this->CheckMovedPointCount(control, moved))
  {
    return 0;
  }

  vtkInternals& owned = *this->Internals;
  owned.Bind->SetInputData(owned.Object.Stage(object));
  owned.Surface->SetInputData(owned.ControlMesh.Stage(control));
  owned.MovedSurface->SetInputData(owned.MovedControlMesh.Stage(moved));
  this->ConfigureOwnedFilters();
  if (!this->RunOwnedPipeline())
  {
    return 0;
  }

  // The object itself with the moved points: no binding arrays.
  output->ShallowCopy(object);
  output->SetPoints(owned.Deform->GetOutput()->GetPoints());
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFFDFreeFormDeformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scheme: " << vtkFFDControlSurface::GetSchemeName(this->Scheme) << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "Limit: " << (this->Limit ? "On" : "Off") << "\n";
  os << indent << "BindingMode: " << this->BindingMode << "\n";
  os << indent << "BlendWidth: " << this->BlendWidth << "\n";
  os << indent << "MaximumAnchors: " << this->MaximumAnchors << "\n";
  os << indent << "VolumeResolution: " << this->VolumeResolution << "\n";
  os << indent << "VolumeBand: " << this->VolumeBand << "\n";
  os << indent << "NumberOfBindings: " << this->GetNumberOfBindings() << "\n";
}
