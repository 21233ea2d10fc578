// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDVolumeBinding.h"

#include "vtkFFDAvailableMemory.h"
#include "vtkFFDBind.h"
#include "vtkFFDBindingArrays.h"
#include "vtkFFDBindingKind.h"
#include "vtkFFDOwnedFilterMessages.h"
#include "vtkFFDThreading.h"
#include "vtkFFDTricubicRead.h"

#include "vtkCallbackCommand.h"

#include "vtkDoubleArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>

const char* const vtkFFDVolumeBinding::DeepName = "FFDVolumeDeep";

namespace
{
// Cells beyond the surface's bounds: the B-spline's reach, so every point within the bounds
// reads nodes that exist.
constexpr int Padding = 2;

// The share of a volume bind's progress reached when the nodes are classified; the nodes'
// nearest binding takes the rest.
constexpr double ClassifiedProgress = 0.4;

/// A ProgressEvent of the nodes' binding, reported by the algorithm in `clientData` as its own
/// progress past the classification.
void ForwardNodeProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  const double fraction = *static_cast<double*>(callData);
  vtkFFDThreading::ReportProgress(static_cast<vtkAlgorithm*>(clientData),
    ClassifiedProgress + (1.0 - ClassifiedProgress) * fraction);
}
}

std::string vtkFFDVolumeBinding::NodeArrayName(const char* name)
{
  const std::string full(name);
  return "FFDVolumeNode" + (full.rfind("FFD", 0) == 0 ? full.substr(3) : full);
}

vtkFFDVolumeBinding::vtkFFDVolumeBinding()
{
  this->Messages->Watch(this->NodeBind, "the volume grid's nodes");
}

vtkFFDVolumeBinding::~vtkFFDVolumeBinding() = default;

bool vtkFFDVolumeBinding::IsClosed(vtkPolyData* surface)
{
  if (surface->GetNumberOfPolys() == 0)
  {
    return false;
  }
  // Edges of one polygon or of more than two: VTK's boundary and non-manifold edges.
  vtkNew<vtkFeatureEdges> open;
  open->SetInputData(surface);
  open->BoundaryEdgesOn();
  open->NonManifoldEdgesOn();
  open->FeatureEdgesOff();
  open->ManifoldEdgesOff();
  open->Update();
  return open->GetOutput()->GetNumberOfLines() == 0;
}

std::string vtkFFDVolumeBinding::AddInfluence(vtkPointSet* output, vtkIdType controlPoint)
{
  this->Messages->Clear();
  this->NodeBind->SetInfluenceControlPoint(controlPoint);
  this->NodeBind->Update();
  this->NodeBind->SetInfluenceControlPoint(-1);
  if (!this->Messages->FirstError().empty())
  {
    return this->Messages->FirstError();
  }
  vtkPointSet* nodes = vtkPointSet::SafeDownCast(this->NodeBind->GetOutputDataObject(0));
  vtkDataArray* nodeInfluence = nodes->GetPointData()->GetArray(vtkFFDBindingArrays::InfluenceName);
  if (!this->Field)
  {
    this->Field = std::make_unique<vtkFFDHarmonicField>();
    const std::string problem = this->Field->Factorize(this->Lattice, this->Deep->GetPointer(0));
    if (!problem.empty())
    {
      return problem;
    }
  }
  // The influence as the first of three fields on the grid, the others zero.
  std::vector<double> field(3 * this->Lattice.GetNumberOfNodes(), 0.0);
  const unsigned char* deep = this->Deep->GetPointer(0);
  vtkIdType next = 0;
  for (vtkIdType n = 0; n < this->Lattice.GetNumberOfNodes(); ++n)
  {
    if (!deep[n])
    {
      field[3 * n] = nodeInfluence->GetComponent(next++, 0);
    }
  }
  const std::string unsolved = this->Field->Solve(field.data());
  if (!unsolved.empty())
  {
    return unsolved;
  }
  const vtkIdType count = output->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> rest;
  rest->DeepCopy(output->GetPoints()->GetData());
  // Read as a displacement of points at the origin, so that the read is the field itself.
  std::vector<double> read(3 * count, 0.0);
  vtkFFDTricubicRead::Read(this->Lattice, field.data(), rest->GetPointer(0), count, read.data());
  vtkNew<vtkDoubleArray> influence;
  influence->SetName(vtkFFDBindingArrays::InfluenceName);
  influence->SetNumberOfValues(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    influence->SetValue(i, read[3 * i]);
  }
  output->GetPointData()->AddArray(influence);
  return "";
}

std::string vtkFFDVolumeBinding::Bind(vtkPolyData* surface, const vtkFFDSurfaceLocator& locator,
  int resolution, double band, vtkAlgorithm* progress)
{
  this->Deep = nullptr;
  this->Field.reset();
  double bounds[6];
  surface->GetBounds(bounds);
  this->Lattice.Place(bounds, resolution, Padding);
  const double nodes = static_cast<double>(this->Lattice.GetNumberOfNodes());
  // A byte, a displacement and a node binding a node, and the Cholesky factor of the deep
  // nodes' Laplacian (fill of order n^(4/3) in three dimensions).
  const double bytes = 100.0 * nodes + 200.0 * std::pow(nodes, 4.0 / 3.0);
  if (bytes > vtkFFDAvailableMemory::Bytes())
  {
    std::ostringstream why;
    why << "the volume grid of " << this->Lattice.Dimensions[0] << " x "
        << this->Lattice.Dimensions[1] << " x " << this->Lattice.Dimensions[2]
        << " nodes would need about " << bytes / 1e9 << " GB, more than the "
        << vtkFFDAvailableMemory::Bytes() / 1e9 << " GB available: lower VolumeResolution";
    return why.str();
  }
  const std::vector<unsigned char> deep = this->Lattice.ClassifyDeep(surface, locator, band);
  vtkFFDThreading::ReportProgress(progress, ClassifiedProgress);
  vtkNew<vtkPoints> fixedNodes;
  fixedNodes->SetDataTypeToDouble();
  for (vtkIdType n = 0; n < this->Lattice.GetNumberOfNodes(); ++n)
  {
    if (!deep[n])
    {
      double p[3];
      this->Lattice.GetNode(n, p);
      fixedNodes->InsertNextPoint(p);
    }
  }
  vtkNew<vtkPolyData> nodeSet;
  nodeSet->SetPoints(fixedNodes);
  this->Messages->Clear();
  this->NodeBind->SetBindingModeToNearest();
  this->NodeBind->SetInputData(0, nodeSet);
  this->NodeBind->SetInputData(1, surface);
  vtkNew<vtkCallbackCommand> forward;
  forward->SetCallback(ForwardNodeProgress);
  forward->SetClientData(progress);
  const unsigned long observer = this->NodeBind->AddObserver(vtkCommand::ProgressEvent, forward);
  this->NodeBind->Update();
  this->NodeBind->RemoveObserver(observer);
  if (!this->Messages->FirstError().empty())
  {
    return this->Messages->FirstError();
  }
  this->Deep = vtkSmartPointer<vtkUnsignedCharArray>::New();
  this->Deep->SetName(DeepName);
  this->Deep->SetNumberOfValues(static_cast<vtkIdType>(deep.size()));
  std::copy(deep.begin(), deep.end(), this->Deep->GetPointer(0));
  return "";
}

void vtkFFDVolumeBinding::Remove(vtkDataObject* data)
{
  vtkFieldData* field = data->GetFieldData();
  field->RemoveArray(vtkFFDVolumeLattice::GridName);
  field->RemoveArray(DeepName);
  for (int kind : { vtkFFDBindingKind::NEAREST, vtkFFDBindingKind::NEAREST_LIMIT })
  {
    for (int a = 0; a < vtkFFDBindingKind::GetNumberOfArrays(kind); ++a)
    {
      field->RemoveArray(NodeArrayName(vtkFFDBindingKind::GetArrayName(kind, a)).c_str());
    }
  }
}

void vtkFFDVolumeBinding::Write(vtkPointSet* output) const
{
  vtkNew<vtkDoubleArray> rest;
  rest->DeepCopy(output->GetPoints()->GetData());
  rest->SetName(vtkFFDBindingKind::GetArrayName(vtkFFDBindingKind::VOLUME, 0));
  output->GetPointData()->AddArray(rest);
  this->Lattice.Write(output);
  vtkFieldData* field = output->GetFieldData();
  field->AddArray(this->Deep);
  vtkPointSet* nodes = vtkPointSet::SafeDownCast(this->NodeBind->GetOutputDataObject(0));
  const int kind = vtkFFDBindingKind::Find(nodes);
  for (int a = 0; a < vtkFFDBindingKind::GetNumberOfArrays(kind); ++a)
  {
    const char* name = vtkFFDBindingKind::GetArrayName(kind, a);
    vtkDataArray* array = nodes->GetPointData()->GetArray(name);
    vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(array->NewInstance());
    copy->ShallowCopy(array);
    copy->SetName(NodeArrayName(name).c_str());
    field->AddArray(copy);
  }
  if (vtkFFDBindingKind::IsLimit(kind))
  {
    vtkFFDBindingArrays::SetFieldString(output, vtkFFDBindingArrays::LimitSignatureName,
      vtkFFDBindingArrays::GetFieldString(nodes, vtkFFDBindingArrays::LimitSignatureName));
  }
}
