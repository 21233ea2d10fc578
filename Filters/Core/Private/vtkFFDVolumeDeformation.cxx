// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDVolumeDeformation.h"

#include "vtkFFDBindingArrays.h"
#include "vtkFFDBindingKind.h"
#include "vtkFFDDeform.h"
#include "vtkFFDOwnedFilterMessages.h"
#include "vtkFFDTricubicRead.h"
#include "vtkFFDVolumeBinding.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <sstream>

namespace
{
/// The node arrays of `object`'s field data for nearest kind `kind`, all present, or none.
std::vector<vtkDataArray*> NodeArrays(vtkPointSet* object, int kind)
{
  std::vector<vtkDataArray*> arrays;
  for (int a = 0; a < vtkFFDBindingKind::GetNumberOfArrays(kind); ++a)
  {
    const std::string name =
      vtkFFDVolumeBinding::NodeArrayName(vtkFFDBindingKind::GetArrayName(kind, a));
    vtkDataArray* array = object->GetFieldData()->GetArray(name.c_str());
    if (!array)
    {
      return {};
    }
    arrays.push_back(array);
  }
  return arrays;
}

/// The arrays a volume binding is read from: the deep mask, then the node binding's (a limit
/// binding's if there is one). Null entries stand for missing arrays.
std::vector<vtkAbstractArray*> SourceArrays(vtkPointSet* object)
{
  std::vector<vtkAbstractArray*> sources{ object->GetFieldData()->GetAbstractArray(
    vtkFFDVolumeBinding::DeepName) };
  std::vector<vtkDataArray*> nodes = NodeArrays(object, vtkFFDBindingKind::NEAREST_LIMIT);
  if (nodes.empty())
  {
    nodes = NodeArrays(object, vtkFFDBindingKind::NEAREST);
  }
  sources.insert(sources.end(), nodes.begin(), nodes.end());
  return sources;
}
}

vtkFFDVolumeDeformation::vtkFFDVolumeDeformation()
{
  this->Messages->Watch(this->NodeDeform, "the volume grid's nodes");
}

vtkFFDVolumeDeformation::~vtkFFDVolumeDeformation() = default;

std::string vtkFFDVolumeDeformation::ReadNodes(vtkPointSet* object)
{
  vtkFieldData* field = object->GetFieldData();
  auto* deep =
    vtkUnsignedCharArray::SafeDownCast(field->GetAbstractArray(vtkFFDVolumeBinding::DeepName));
  if (!deep || deep->GetNumberOfComponents() != 1 ||
    deep->GetNumberOfTuples() != this->Lattice.GetNumberOfNodes())
  {
    std::ostringstream why;
    why << "field array '" << vtkFFDVolumeBinding::DeepName
        << "' must be an unsigned char array with one value for each of the volume grid's "
        << this->Lattice.GetNumberOfNodes() << " nodes";
    return why.str();
  }
  const int kind = NodeArrays(object, vtkFFDBindingKind::NEAREST_LIMIT).empty()
    ? vtkFFDBindingKind::NEAREST
    : vtkFFDBindingKind::NEAREST_LIMIT;
  const std::vector<vtkDataArray*> arrays = NodeArrays(object, kind);
  if (arrays.empty())
  {
    return "the field arrays of the volume grid's node binding ('" +
      vtkFFDVolumeBinding::NodeArrayName(vtkFFDBindingKind::GetArrayName(kind, 0)) +
      "' and the rest) are missing";
  }
  const unsigned char* mask = deep->GetPointer(0);
  this->FixedNodes.clear();
  for (vtkIdType n = 0; n < this->Lattice.GetNumberOfNodes(); ++n)
  {
    if (mask[n] > 1)
    {
      return std::string("field array '") + vtkFFDVolumeBinding::DeepName +
        "' must hold only 0 and 1";
    }
    if (!mask[n])
    {
      this->FixedNodes.push_back(n);
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(this->FixedNodes.size()));
  for (size_t f = 0; f < this->FixedNodes.size(); ++f)
  {
    double p[3];
    this->Lattice.GetNode(this->FixedNodes[f], p);
    points->SetPoint(static_cast<vtkIdType>(f), p);
  }
  this->Nodes->Initialize();
  this->Nodes->SetPoints(points);
  for (int a = 0; a < static_cast<int>(arrays.size()); ++a)
  {
    vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(arrays[a]->NewInstance());
    copy->ShallowCopy(arrays[a]);
    copy->SetName(vtkFFDBindingKind::GetArrayName(kind, a));
    this->Nodes->GetPointData()->AddArray(copy);
  }
  for (const char* name :
    { vtkFFDBindingArrays::SignatureName, vtkFFDBindingArrays::LimitSignatureName })
  {
    if (vtkAbstractArray* value = field->GetAbstractArray(name))
    {
      this->Nodes->GetFieldData()->AddArray(value);
    }
  }
  const std::string problem = this->Field.Factorize(this->Lattice, mask);
  this->Source.clear();
  if (problem.empty())
  {
    for (vtkAbstractArray* array : SourceArrays(object))
    {
      this->Source.emplace_back(array, array->GetMTime());
    }
  }
  return problem;
}

std::string vtkFFDVolumeDeformation::Prepare(vtkPointSet* object)
{
  vtkFFDVolumeLattice lattice;
  const std::string problem = lattice.Read(object);
  if (!problem.empty())
  {
    this->Source.clear();
    return problem;
  }
  const bool sameLattice = std::equal(lattice.Origin, lattice.Origin + 3, this->Lattice.Origin) &&
    lattice.Spacing == this->Lattice.Spacing &&
    std::equal(lattice.Dimensions, lattice.Dimensions + 3, this->Lattice.Dimensions);
  // The last binding while the object's arrays are the ones read then, unmodified.
  const std::vector<vtkAbstractArray*> sources = SourceArrays(object);
  bool same = sameLattice && !this->Source.empty() && sources.size() == this->Source.size();
  for (size_t a = 0; same && a < sources.size(); ++a)
  {
    same = sources[a] && sources[a] == this->Source[a].first &&
      sources[a]->GetMTime() == this->Source[a].second;
  }
  if (same)
  {
    return "";
  }
  this->Lattice = lattice;
  return this->ReadNodes(object);
}

std::string vtkFFDVolumeDeformation::Move(vtkPointSet* object, vtkPolyData* surface, double* moved)
{
  const std::string problem = this->Prepare(object);
  if (!problem.empty())
  {
    return problem;
  }
  const vtkIdType count = object->GetNumberOfPoints();
  vtkDataArray* restArray =
    object->GetPointData()->GetArray(vtkFFDBindingKind::GetArrayName(vtkFFDBindingKind::VOLUME, 0));
  if (!restArray || restArray->GetNumberOfComponents() != 3 ||
    restArray->GetNumberOfTuples() != count)
  {
    std::ostringstream why;
    why << "point array '" << vtkFFDBindingKind::GetArrayName(vtkFFDBindingKind::VOLUME, 0)
        << "' must have 3 components and " << count << " tuples";
    return why.str();
  }
  vtkSmartPointer<vtkDoubleArray> rest = vtkDoubleArray::SafeDownCast(restArray);
  if (!rest)
  {
    rest = vtkSmartPointer<vtkDoubleArray>::New();
    rest->DeepCopy(restArray);
  }

  this->Messages->Clear();
  this->NodeDeform->SetInputData(0, this->Nodes);
  this->NodeDeform->SetInputData(1, surface);
  this->NodeDeform->Update();
  if (!this->Messages->FirstError().empty())
  {
    return this->Messages->FirstError();
  }
  vtkPoints* movedNodes =
    vtkPointSet::SafeDownCast(this->NodeDeform->GetOutputDataObject(0))->GetPoints();
  this->Displacement.assign(3 * this->Lattice.GetNumberOfNodes(), 0.0);
  for (size_t f = 0; f < this->FixedNodes.size(); ++f)
  {
    double at[3], from[3];
    movedNodes->GetPoint(static_cast<vtkIdType>(f), at);
    this->Lattice.GetNode(this->FixedNodes[f], from);
    double* u = &this->Displacement[3 * this->FixedNodes[f]];
    u[0] = at[0] - from[0];
    u[1] = at[1] - from[1];
    u[2] = at[2] - from[2];
  }
  const std::string unsolved = this->Field.Solve(this->Displacement.data());
  if (!unsolved.empty())
  {
    return unsolved;
  }
  vtkFFDTricubicRead::Move(
    this->Lattice, this->Displacement.data(), rest->GetPointer(0), count, moved);
  for (vtkIdType v = 0; v < 3 * count; ++v)
  {
    if (!std::isfinite(moved[v]))
    {
      std::ostringstream why;
      why << "point " << v / 3 << " would move to a NaN or infinite position: its '"
          << vtkFFDBindingKind::GetArrayName(vtkFFDBindingKind::VOLUME, 0)
          << "' value is not finite or lies too far outside the volume grid";
      return why.str();
    }
  }
  return "";
}
