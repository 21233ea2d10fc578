// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDSelectedPoints.h"

#include "vtkFFDOwnedFilterMessages.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkExtractSelection.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"

namespace
{
/// The first node selecting neither points nor cells, or -1.
int FirstNodeOfOtherElements(vtkSelection* selection)
{
  for (unsigned int i = 0; i < selection->GetNumberOfNodes(); ++i)
  {
    const int field = selection->GetNode(i)->GetFieldType();
    if (field != vtkSelectionNode::POINT && field != vtkSelectionNode::CELL)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

/// Mark the points of the selected cells; "" or the message naming a corner out of range.
std::string MarkPointsOfCells(vtkPolyData* mesh, vtkDataArray* inside, std::vector<char>& chosen)
{
  const vtkIdType n = static_cast<vtkIdType>(chosen.size());
  vtkNew<vtkIdList> corners;
  for (vtkIdType c = 0; c < inside->GetNumberOfTuples(); ++c)
  {
    if (!(inside->GetTuple1(c) > 0.0))
    {
      continue;
    }
    mesh->GetCellPoints(c, corners);
    for (vtkIdType k = 0; k < corners->GetNumberOfIds(); ++k)
    {
      const vtkIdType id = corners->GetId(k);
      if (id < 0 || id >= n)
      {
        return "the Selection picks cell " + std::to_string(c) + ", whose corner " +
          std::to_string(id) + " is outside the " + std::to_string(n) +
          " points of the control mesh";
      }
      chosen[id] = 1;
    }
  }
  return "";
}
}

namespace vtkFFDSelectedPoints
{
std::string Mark(vtkPolyData* mesh, vtkSelection* selection, std::vector<char>& chosen)
{
  if (selection->GetNumberOfNodes() == 0)
  {
    return "";
  }
  const int other = FirstNodeOfOtherElements(selection);
  if (other >= 0)
  {
    return std::string("the Selection picks ") +
      vtkSelectionNode::GetFieldTypeAsString(selection->GetNode(other)->GetFieldType()) +
      " elements (node " + std::to_string(other) + "): select points or cells of the control mesh";
  }
  vtkNew<vtkPolyData> marked;
  marked->ShallowCopy(mesh); // with its arrays: value and threshold selections read them
  vtkNew<vtkSelection> copy;
  copy->DeepCopy(selection);
  vtkNew<vtkExtractSelection> extract;
  vtkNew<vtkFFDOwnedFilterMessages> messages;
  messages->Watch(extract, "the Selection");
  extract->PreserveTopologyOn();
  extract->SetInputData(0, marked);
  extract->SetInputData(1, copy);
  if (!extract->GetExecutive()->Update())
  {
    return messages->FirstError().empty() ? std::string("the Selection cannot be evaluated")
                                          : messages->FirstError();
  }
  vtkPolyData* result = vtkPolyData::SafeDownCast(extract->GetOutput());
  vtkDataArray* points = result ? result->GetPointData()->GetArray("vtkInsidedness") : nullptr;
  vtkDataArray* cells = result ? result->GetCellData()->GetArray("vtkInsidedness") : nullptr;
  if (points && points->GetNumberOfTuples() == mesh->GetNumberOfPoints())
  {
    for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
    {
      if (points->GetTuple1(i) > 0.0)
      {
        chosen[i] = 1;
      }
    }
  }
  else if (cells && cells->GetNumberOfTuples() == mesh->GetNumberOfCells())
  {
    return MarkPointsOfCells(mesh, cells, chosen);
  }
  return "";
}
}
