// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDMoveControlPoints.h"

#include "vtkFFDSelectedPoints.h"
#include "vtkFFDThreading.h"

#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSelection.h"
#include "vtkStaticPointLocator.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkFFDMoveControlPoints);

namespace
{
bool IsFinite(const double v[3])
{
  return vtkMath::IsFinite(v[0]) && vtkMath::IsFinite(v[1]) && vtkMath::IsFinite(v[2]);
}
}

vtkFFDMoveControlPoints::vtkFFDMoveControlPoints()
{
  this->SetNumberOfInputPorts(2);
}

vtkFFDMoveControlPoints::~vtkFFDMoveControlPoints() = default;

void vtkFFDMoveControlPoints::SetSelectionConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkFFDMoveControlPoints::SetSelectionData(vtkSelection* selection)
{
  this->SetInputData(1, selection);
}

int vtkFFDMoveControlPoints::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSelection");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return this->Superclass::FillInputPortInformation(port, info);
}

void vtkFFDMoveControlPoints::AddPointId(vtkIdType id)
{
  this->PointIds->InsertNextId(id);
  this->Modified();
}

void vtkFFDMoveControlPoints::SetPointIds(vtkIdList* ids)
{
  if (ids == this->PointIds.Get())
  {
    return;
  }
  if (ids)
  {
    this->PointIds->DeepCopy(ids);
  }
  else
  {
    this->PointIds->Reset();
  }
  this->Modified();
}

void vtkFFDMoveControlPoints::RemoveAllPointIds()
{
  if (this->PointIds->GetNumberOfIds() > 0)
  {
    this->PointIds->Reset();
    this->Modified();
  }
}

vtkIdList* vtkFFDMoveControlPoints::GetPointIds()
{
  return this->PointIds;
}

vtkIdType vtkFFDMoveControlPoints::GetNumberOfPointIds()
{
  return this->PointIds->GetNumberOfIds();
}

void vtkFFDMoveControlPoints::GetDisplacement(double displacement[3])
{
  for (int k = 0; k < 3; ++k)
  {
    displacement[k] = this->Translation[k] + this->HandlePosition[k] - this->HandleOrigin[k];
  }
}

double vtkFFDMoveControlPoints::FalloffWeight(double t)
{
  if (!(t < 1.0))
  {
    return 0.0;
  }
  const double s = 1.0 - t * t;
  return t <= 0.0 ? 1.0 : s * s;
}

bool vtkFFDMoveControlPoints::CheckSettings()
{
  const struct
  {
    const char* Name;
    const double* Value;
  } vectors[] = { { "Translation", this->Translation }, { "HandlePosition", this->HandlePosition },
    { "HandleOrigin", this->HandleOrigin } };
  for (const auto& vector : vectors)
  {
    if (!IsFinite(vector.Value))
    {
      vtkErrorMacro(<< vector.Name << " is (" << vector.Value[0] << ", " << vector.Value[1] << ", "
                    << vector.Value[2] << "): NaN or infinite; nothing was moved");
      return false;
    }
  }
  if (!(this->FalloffRadius >= 0.0) || !vtkMath::IsFinite(this->FalloffRadius))
  {
    vtkErrorMacro(
      "FalloffRadius is " << this->FalloffRadius << ": it must be a finite number, 0 or more");
    return false;
  }
  return true;
}

bool vtkFFDMoveControlPoints::ChoosePoints(vtkPolyData* input, vtkSelection* selection,
  std::vector<char>& chosen, std::vector<vtkIdType>& ids)
{
  const vtkIdType n = input->GetNumberOfPoints();
  chosen.assign(n, 0);
  if (selection)
  {
    const std::string problem = vtkFFDSelectedPoints::Mark(input, selection, chosen);
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      return false;
    }
  }
  for (vtkIdType i = 0; i < this->PointIds->GetNumberOfIds(); ++i)
  {
    const vtkIdType id = this->PointIds->GetId(i);
    if (id < 0 || id >= n)
    {
      vtkErrorMacro("point id " << id << " (entry " << i << " of PointIds) is outside the " << n
                                << " points of the control mesh (0 to " << n - 1 << ")");
      return false;
    }
    chosen[id] = 1;
  }
  ids.clear();
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (chosen[i])
    {
      ids.push_back(i);
    }
  }
  return true;
}

void vtkFFDMoveControlPoints::MovePoints(double* xyz, vtkIdType n, const std::vector<char>& chosen,
  const std::vector<vtkIdType>& ids, const double displacement[3])
{
  const double radius = this->FalloffRadius;
  if (radius == 0.0)
  {
    for (vtkIdType id : ids)
    {
      for (int k = 0; k < 3; ++k)
      {
        xyz[3 * id + k] += displacement[k];
      }
    }
    return;
  }
  // Weights from the rest positions, so read them all before moving any point.
  vtkNew<vtkPoints> chosenPoints;
  chosenPoints->SetDataTypeToDouble();
  chosenPoints->SetNumberOfPoints(static_cast<vtkIdType>(ids.size()));
  for (std::size_t c = 0; c < ids.size(); ++c)
  {
    chosenPoints->SetPoint(static_cast<vtkIdType>(c), xyz + 3 * ids[c]);
  }
  vtkNew<vtkPolyData> chosenSet;
  chosenSet->SetPoints(chosenPoints);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(chosenSet);
  locator->BuildLocator();

  std::vector<double> weight(n, 0.0);
  vtkFFDThreading::For(0, n,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType i = first; i < last; ++i)
      {
        if (chosen[i])
        {
          weight[i] = 1.0;
          continue;
        }
        double distance2 = 0.0;
        if (locator->FindClosestPointWithinRadius(radius, xyz + 3 * i, distance2) >= 0)
        {
          weight[i] = FalloffWeight(std::sqrt(distance2) / radius);
        }
      }
    });
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      xyz[3 * i + k] += weight[i] * displacement[k];
    }
  }
}

int vtkFFDMoveControlPoints::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkSelection* selection = vtkSelection::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  this->ChosenCenter[0] = this->ChosenCenter[1] = this->ChosenCenter[2] = 0.0;
  this->NumberOfChosenPoints = 0;
  if (!this->CheckSettings())
  {
    return 0;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  std::vector<char> chosen;
  std::vector<vtkIdType> ids;
  if (!this->ChoosePoints(input, selection, chosen, ids))
  {
    return 0;
  }
  this->NumberOfChosenPoints = static_cast<vtkIdType>(ids.size());

  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->DeepCopy(input->GetPoints()->GetData());
  if (coordinates->GetNumberOfComponents() != 3)
  {
    vtkErrorMacro(
      "the input points have " << coordinates->GetNumberOfComponents() << " components, not 3");
    return 0;
  }
  double* xyz = coordinates->GetPointer(0);
  for (vtkIdType id : ids)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->ChosenCenter[k] += xyz[3 * id + k];
    }
  }
  for (int k = 0; ids.size() > 0 && k < 3; ++k)
  {
    this->ChosenCenter[k] /= static_cast<double>(ids.size());
  }

  double displacement[3];
  this->GetDisplacement(displacement);
  if (!ids.empty() && (displacement[0] != 0.0 || displacement[1] != 0.0 || displacement[2] != 0.0))
  {
    this->MovePoints(xyz, n, chosen, ids, displacement);
  }

  output->ShallowCopy(input);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkFFDMoveControlPoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfPointIds: " << this->PointIds->GetNumberOfIds() << "\n";
  os << indent << "Translation: (" << this->Translation[0] << ", " << this->Translation[1] << ", "
     << this->Translation[2] << ")\n";
  os << indent << "HandlePosition: (" << this->HandlePosition[0] << ", " << this->HandlePosition[1]
     << ", " << this->HandlePosition[2] << ")\n";
  os << indent << "HandleOrigin: (" << this->HandleOrigin[0] << ", " << this->HandleOrigin[1]
     << ", " << this->HandleOrigin[2] << ")\n";
  os << indent << "FalloffRadius: " << this->FalloffRadius << "\n";
  os << indent << "NumberOfChosenPoints: " << this->NumberOfChosenPoints << "\n";
  os << indent << "ChosenCenter: (" << this->ChosenCenter[0] << ", " << this->ChosenCenter[1]
     << ", " << this->ChosenCenter[2] << ")\n";
}
