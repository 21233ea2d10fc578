// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDExtrudeFaces.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFFDControlMeshBuilder.h"
#include "vtkFFDControlMeshTopology.h"
#include "vtkFFDDisjointSets.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkFFDExtrudeFaces);

vtkFFDExtrudeFaces::vtkFFDExtrudeFaces() = default;

vtkFFDExtrudeFaces::~vtkFFDExtrudeFaces()
{
  this->SetSelectionArrayName(nullptr);
}

void vtkFFDExtrudeFaces::AddFaceId(vtkIdType id)
{
  this->FaceIds->InsertNextId(id);
  this->Modified();
}

void vtkFFDExtrudeFaces::SetFaceIds(vtkIdList* ids)
{
  this->FaceIds->Reset();
  if (ids)
  {
    this->FaceIds->DeepCopy(ids);
  }
  this->Modified();
}

void vtkFFDExtrudeFaces::RemoveAllFaceIds()
{
  this->FaceIds->Reset();
  this->Modified();
}

vtkMTimeType vtkFFDExtrudeFaces::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->FaceIds->GetMTime());
}

int vtkFFDExtrudeFaces::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkFFDExtrudeFaces::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  if (!input || (input->GetNumberOfPoints() == 0 && this->FaceIds->GetNumberOfIds() == 0))
  {
    return 1;
  }
  if (this->NumberOfSegments < 1)
  {
    vtkErrorMacro("NumberOfSegments is " << this->NumberOfSegments << "; it must be at least 1");
    return 0;
  }
  if (!vtkMath::IsFinite(this->Distance) || this->Distance == 0.0)
  {
    vtkErrorMacro("Distance is " << this->Distance
                                 << "; it must be finite and non-zero (zero would make the side "
                                 << "faces degenerate)");
    return 0;
  }
  double direction[3] = { this->Direction[0], this->Direction[1], this->Direction[2] };
  if (this->DirectionMode == DIRECTION)
  {
    const double length = vtkMath::Normalize(direction);
    if (!(length > 0.0) || !vtkMath::IsFinite(length))
    {
      vtkErrorMacro("Direction is (" << this->Direction[0] << ", " << this->Direction[1] << ", "
                                     << this->Direction[2]
                                     << "); DIRECTION mode needs a finite, non-zero vector");
      return 0;
    }
  }

  const vtkIdType cells = input->GetNumberOfCells();
  const vtkIdType firstFace = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType faces = input->GetNumberOfPolys();
  std::vector<char> selected(faces, 0);
  for (vtkIdType i = 0; i < this->FaceIds->GetNumberOfIds(); ++i)
  {
    const vtkIdType id = this->FaceIds->GetId(i);
    if (id < 0 || id >= cells)
    {
      vtkErrorMacro("face id " << id << " is out of range: the mesh has " << cells
                               << " cells (ids 0 to " << cells - 1 << ")");
      return 0;
    }
    if (id < firstFace || id >= firstFace + faces)
    {
      vtkErrorMacro("cell " << id << " is not a polygon (the polygons are cells " << firstFace
                            << " to " << firstFace + faces - 1 << ")");
      return 0;
    }
    selected[id - firstFace] = 1;
  }
  if (this->SelectionArrayName && *this->SelectionArrayName)
  {
    vtkDataArray* array = input->GetCellData()->GetArray(this->SelectionArrayName);
    if (!array)
    {
      vtkErrorMacro("the input has no cell array named \"" << this->SelectionArrayName
                                                           << "\" to choose faces by");
      return 0;
    }
    for (vtkIdType f = 0; f < faces; ++f)
    {
      if (array->GetComponent(firstFace + f, 0) != 0.0)
      {
        selected[f] = 1;
      }
    }
  }
  if (faces == 0)
  {
    return 1;
  }
  const vtkFFDControlMeshDiagnosis diagnosis = vtkFFDControlMeshTopology::Diagnose(input);
  if (!diagnosis.Ok())
  {
    vtkErrorMacro("the input is not a valid control mesh: " << diagnosis.Report());
    return 0;
  }

  // The polygons, and the number of chosen faces on every edge.
  std::vector<vtkIdType> offsets{ 0 }, corners;
  {
    vtkIdType size;
    const vtkIdType* ids;
    vtkCellArray* polys = input->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
    {
      corners.insert(corners.end(), ids, ids + size);
      offsets.push_back(static_cast<vtkIdType>(corners.size()));
    }
  }
  auto corner = [&](vtkIdType f, vtkIdType k)
  {
    const vtkIdType size = offsets[f + 1] - offsets[f];
    return corners[offsets[f] + ((k % size) + size) % size];
  };
  std::map<std::pair<vtkIdType, vtkIdType>, int> regionUses;
  auto key = [](vtkIdType a, vtkIdType b)
  { return std::make_pair(std::min(a, b), std::max(a, b)); };
  for (vtkIdType f = 0; f < faces; ++f)
  {
    if (selected[f])
    {
      for (vtkIdType k = 0; k < offsets[f + 1] - offsets[f]; ++k)
      {
        ++regionUses[key(corner(f, k), corner(f, k + 1))];
      }
    }
  }
  auto interior = [&](vtkIdType a, vtkIdType b) { return regionUses[key(a, b)] == 2; };

  // Fans: the chosen corners around a vertex joined across interior edges of the region.
  struct Corner
  {
    vtkIdType Vertex, Face, Index;
  };
  std::vector<Corner> chosen;
  for (vtkIdType f = 0; f < faces; ++f)
  {
    if (selected[f])
    {
      for (vtkIdType k = 0; k < offsets[f + 1] - offsets[f]; ++k)
      {
        chosen.push_back({ corner(f, k), f, k });
      }
    }
  }
  std::stable_sort(chosen.begin(), chosen.end(),
    [](const Corner& a, const Corner& b) { return a.Vertex < b.Vertex; });
  std::vector<vtkIdType> cornerFan(corners.size(), -1); // indexed like `corners`
  struct Fan
  {
    vtkIdType Vertex;
    bool Border = false;
    double Normal[3] = { 0.0, 0.0, 0.0 };
    std::vector<vtkIdType> Layers;
  };
  std::vector<Fan> fans;
  for (std::size_t i = 0; i < chosen.size();)
  {
    std::size_t j = i;
    while (j < chosen.size() && chosen[j].Vertex == chosen[i].Vertex)
    {
      ++j;
    }
    const int count = static_cast<int>(j - i);
    const vtkIdType v = chosen[i].Vertex;
    std::vector<std::pair<vtkIdType, int>> spokes;
    std::vector<char> border(count, 0);
    for (int c = 0; c < count; ++c)
    {
      const Corner& at = chosen[i + c];
      for (vtkIdType w : { corner(at.Face, at.Index - 1), corner(at.Face, at.Index + 1) })
      {
        if (interior(v, w))
        {
          spokes.emplace_back(w, c);
        }
        else
        {
          border[c] = 1;
        }
      }
    }
    std::sort(spokes.begin(), spokes.end());
    vtkFFDDisjointSets groups(count);
    for (std::size_t s = 1; s < spokes.size(); ++s)
    {
      if (spokes[s].first == spokes[s - 1].first)
      {
        groups.Unite(spokes[s].second, spokes[s - 1].second);
      }
    }
    std::map<int, vtkIdType> fanOfGroup;
    for (int c = 0; c < count; ++c)
    {
      const int root = groups.Find(c);
      auto found = fanOfGroup.find(root);
      if (found == fanOfGroup.end())
      {
        found = fanOfGroup.emplace(root, static_cast<vtkIdType>(fans.size())).first;
        fans.emplace_back();
        fans.back().Vertex = v;
      }
      const Corner& at = chosen[i + c];
      cornerFan[offsets[at.Face] + at.Index] = found->second;
      fans[found->second].Border = fans[found->second].Border || border[c];
    }
    i = j;
  }

  // Area-weighted normals of the chosen faces, summed per fan.
  for (vtkIdType f = 0; f < faces; ++f)
  {
    if (!selected[f])
    {
      continue;
    }
    const vtkIdType size = offsets[f + 1] - offsets[f];
    double area[3] = { 0.0, 0.0, 0.0 }, origin[3];
    input->GetPoint(corner(f, 0), origin);
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      double a[3], b[3], u[3], w[3], cross[3];
      input->GetPoint(corner(f, k), a);
      input->GetPoint(corner(f, k + 1), b);
      vtkMath::Subtract(a, origin, u);
      vtkMath::Subtract(b, origin, w);
      vtkMath::Cross(u, w, cross);
      vtkMath::Add(area, cross, area);
    }
    for (vtkIdType k = 0; k < size; ++k)
    {
      vtkMath::Add(
        fans[cornerFan[offsets[f] + k]].Normal, area, fans[cornerFan[offsets[f] + k]].Normal);
    }
  }

  // Points: the input's, interior vertices moved, border vertices copied per segment.
  const vtkIdType inputPoints = input->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataType(input->GetPoints()->GetDataType());
  points->DeepCopy(input->GetPoints());
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, inputPoints);
  for (vtkIdType i = 0; i < inputPoints; ++i)
  {
    outPD->CopyData(inPD, i, i);
  }
  const int segments = this->NumberOfSegments;
  for (Fan& fan : fans)
  {
    double move[3] = { direction[0], direction[1], direction[2] };
    if (this->DirectionMode == NORMAL)
    {
      std::copy(fan.Normal, fan.Normal + 3, move);
      const double length = vtkMath::Normalize(move);
      if (!(length > 1e-300) || !vtkMath::IsFinite(length))
      {
        output->Initialize();
        vtkErrorMacro("the normals of the chosen faces around point "
          << fan.Vertex << " cancel out: no direction to extrude it along (use DIRECTION mode)");
        return 0;
      }
    }
    double p[3];
    input->GetPoint(fan.Vertex, p);
    fan.Layers.assign(segments + 1, fan.Vertex);
    for (int s = fan.Border ? 1 : segments; s <= segments; ++s)
    {
      const double t = this->Distance * s / segments;
      const double q[3] = { p[0] + t * move[0], p[1] + t * move[1], p[2] + t * move[2] };
      if (fan.Border)
      {
        fan.Layers[s] = points->InsertNextPoint(q);
        outPD->CopyData(inPD, fan.Vertex, fan.Layers[s]);
      }
      else
      {
        points->SetPoint(fan.Vertex, q);
      }
    }
  }

  // Faces: the input's polygons (chosen ones on the top layer), then the side walls.
  vtkNew<vtkCellArray> polys;
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, faces);
  std::vector<vtkIdType> face;
  for (vtkIdType f = 0; f < faces; ++f)
  {
    face.assign(corners.begin() + offsets[f], corners.begin() + offsets[f + 1]);
    if (selected[f])
    {
      for (std::size_t k = 0; k < face.size(); ++k)
      {
        face[k] = fans[cornerFan[offsets[f] + k]].Layers[segments];
      }
    }
    outCD->CopyData(
      inCD, firstFace + f, polys->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data()));
  }
  for (vtkIdType f = 0; f < faces; ++f)
  {
    if (!selected[f])
    {
      continue;
    }
    const vtkIdType size = offsets[f + 1] - offsets[f];
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (interior(corner(f, k), corner(f, k + 1)))
      {
        continue;
      }
      const Fan& a = fans[cornerFan[offsets[f] + k]];
      const Fan& b = fans[cornerFan[offsets[f] + (k + 1) % size]];
      for (int s = 0; s < segments; ++s)
      {
        const vtkIdType quad[4] = { a.Layers[s], b.Layers[s], b.Layers[s + 1], a.Layers[s + 1] };
        outCD->CopyData(inCD, firstFace + f, polys->InsertNextCell(4, quad));
      }
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);

  std::string error;
  if (!vtkFFDControlMeshBuilder::CheckOutput(output, error))
  {
    output->Initialize();
    // Chosen faces that touch only at a vertex and move the same way put their copies of it
    // in one place.
    vtkIdType touching = -1;
    for (std::size_t i = 1; i < fans.size() && touching < 0; ++i)
    {
      if (fans[i].Vertex == fans[i - 1].Vertex)
      {
        touching = fans[i].Vertex;
      }
    }
    std::ostringstream hint;
    if (touching >= 0 && error.find("duplicate") != std::string::npos)
    {
      hint << " (chosen faces touch only at point " << touching
           << "; when they move the same way their copies of it coincide: choose faces that "
           << "share edges)";
    }
    vtkErrorMacro(
      "extruding the chosen faces by " << this->Distance << ": " << error << hint.str());
    return 0;
  }
  return 1;
}

void vtkFFDExtrudeFaces::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FaceIds: " << this->FaceIds->GetNumberOfIds() << " ids\n";
  os << indent
     << "SelectionArrayName: " << (this->SelectionArrayName ? this->SelectionArrayName : "(none)")
     << "\n";
  os << indent << "DirectionMode: " << (this->DirectionMode == NORMAL ? "Normal" : "Direction")
     << "\n";
  os << indent << "Direction: (" << this->Direction[0] << ", " << this->Direction[1] << ", "
     << this->Direction[2] << ")\n";
  os << indent << "Distance: " << this->Distance << "\n";
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
}
