// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDPrimitiveControlMesh.h"

#include "vtkAlgorithm.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataSet.h"
#include "vtkFFDControlMeshBuilder.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkFFDPrimitiveControlMesh);

namespace
{
/// A box lattice of quads on the sides of `bounds`, outward.
void BuildBox(const int resolution[3], const double bounds[6], vtkFFDBuiltMesh& mesh)
{
  const int n[3] = { resolution[0], resolution[1], resolution[2] };
  std::vector<vtkIdType> ids((n[0] + 1) * (n[1] + 1) * (n[2] + 1), -1);
  auto point = [&](const int index[3]) -> vtkIdType
  {
    vtkIdType& id = ids[(index[2] * (n[1] + 1) + index[1]) * (n[0] + 1) + index[0]];
    if (id < 0)
    {
      double p[3];
      for (int k = 0; k < 3; ++k)
      {
        // Exact end values, so the bounds are met exactly.
        p[k] = index[k] == n[k]
          ? bounds[2 * k + 1]
          : bounds[2 * k] + (bounds[2 * k + 1] - bounds[2 * k]) * index[k] / n[k];
      }
      id = mesh.AddPoint(p);
    }
    return id;
  };
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      for (int i = 0; i < n[b]; ++i)
      {
        for (int j = 0; j < n[c]; ++j)
        {
          // Corners in (b, c) counter-clockwise: normal e_b x e_c = +e_a.
          const int db[4] = { 0, 1, 1, 0 }, dc[4] = { 0, 0, 1, 1 };
          vtkIdType corner[4];
          for (int q = 0; q < 4; ++q)
          {
            int index[3];
            index[a] = side * n[a];
            index[b] = i + db[q];
            index[c] = j + dc[q];
            corner[q] = point(index);
          }
          if (side == 1)
          {
            mesh.AddFace({ corner[0], corner[1], corner[2], corner[3] });
          }
          else
          {
            mesh.AddFace({ corner[0], corner[3], corner[2], corner[1] });
          }
        }
      }
    }
  }
}

/// The unit UV sphere about local z, outward.
void BuildSphere(int longitude, int latitude, vtkFFDBuiltMesh& mesh)
{
  const double north[3] = { 0.0, 0.0, 1.0 }, south[3] = { 0.0, 0.0, -1.0 };
  const vtkIdType top = mesh.AddPoint(north);
  std::vector<std::vector<vtkIdType>> rings(latitude - 1);
  for (int j = 1; j < latitude; ++j)
  {
    const double theta = vtkMath::Pi() * j / latitude;
    for (int i = 0; i < longitude; ++i)
    {
      const double phi = 2.0 * vtkMath::Pi() * i / longitude;
      const double p[3] = { std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
        std::cos(theta) };
      rings[j - 1].push_back(mesh.AddPoint(p));
    }
  }
  const vtkIdType bottom = mesh.AddPoint(south);
  for (int i = 0; i < longitude; ++i)
  {
    const int next = (i + 1) % longitude;
    mesh.AddFace({ top, rings.front()[i], rings.front()[next] });
    for (int j = 0; j + 1 < latitude - 1; ++j)
    {
      mesh.AddFace({ rings[j][i], rings[j + 1][i], rings[j + 1][next], rings[j][next] });
    }
    mesh.AddFace({ bottom, rings.back()[next], rings.back()[i] });
  }
}

/// The cylinder of radius 1 about local z from -1 to 1, capped by fans, outward.
void BuildCylinder(int around, int along, vtkFFDBuiltMesh& mesh)
{
  std::vector<std::vector<vtkIdType>> rings(along + 1);
  for (int k = 0; k <= along; ++k)
  {
    for (int i = 0; i < around; ++i)
    {
      const double phi = 2.0 * vtkMath::Pi() * i / around;
      const double p[3] = { std::cos(phi), std::sin(phi), -1.0 + 2.0 * k / along };
      rings[k].push_back(mesh.AddPoint(p));
    }
  }
  const double low[3] = { 0.0, 0.0, -1.0 }, high[3] = { 0.0, 0.0, 1.0 };
  const vtkIdType bottom = mesh.AddPoint(low), top = mesh.AddPoint(high);
  for (int i = 0; i < around; ++i)
  {
    const int next = (i + 1) % around;
    for (int k = 0; k < along; ++k)
    {
      mesh.AddFace({ rings[k][i], rings[k][next], rings[k + 1][next], rings[k + 1][i] });
    }
    mesh.AddFace({ bottom, rings.front()[next], rings.front()[i] });
    mesh.AddFace({ top, rings.back()[i], rings.back()[next] });
  }
}

/// Turn local z into `axis` (a cyclic permutation keeps the orientation), then scale and shift
/// every coordinate so that the points' bounds become `bounds`.
void FitToBounds(vtkFFDBuiltMesh& mesh, int axis, const double bounds[6])
{
  double low[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double high[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (auto& p : mesh.Points)
  {
    const std::array<double, 3> local = p;
    for (int k = 0; k < 3; ++k)
    {
      // World coordinate k takes local coordinate (k - axis + 2) mod 3: local z -> axis.
      p[k] = local[(k - axis + 5) % 3];
      low[k] = std::min(low[k], p[k]);
      high[k] = std::max(high[k], p[k]);
    }
  }
  for (auto& p : mesh.Points)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double t = (p[k] - low[k]) / (high[k] - low[k]);
      p[k] = t >= 1.0 ? bounds[2 * k + 1] : bounds[2 * k] + t * (bounds[2 * k + 1] - bounds[2 * k]);
    }
  }
}
}

vtkFFDPrimitiveControlMesh::vtkFFDPrimitiveControlMesh()
{
  this->SetNumberOfInputPorts(1);
}

int vtkFFDPrimitiveControlMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkFFDPrimitiveControlMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();

  double bounds[6];
  std::copy(this->Bounds, this->Bounds + 6, bounds);
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
    auto* dataSet = vtkDataSet::SafeDownCast(input);
    auto* composite = vtkCompositeDataSet::SafeDownCast(input);
    if ((dataSet && dataSet->GetNumberOfPoints() == 0) ||
      (composite && composite->GetNumberOfPoints() == 0) || (!dataSet && !composite))
    {
      return 1; // nothing to wrap
    }
    if (dataSet)
    {
      dataSet->GetBounds(bounds);
    }
    else
    {
      composite->GetBounds(bounds);
    }
    if (!vtkMath::IsFinite(this->Margin) || this->Margin < 0.0)
    {
      vtkErrorMacro("Margin is " << this->Margin << "; it must be a finite number >= 0");
      return 0;
    }
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] -= this->Margin * diagonal;
      bounds[2 * k + 1] += this->Margin * diagonal;
    }
  }
  static const char* const axes = "xyz";
  for (int k = 0; k < 3; ++k)
  {
    if (!vtkMath::IsFinite(bounds[2 * k]) || !vtkMath::IsFinite(bounds[2 * k + 1]) ||
      !(bounds[2 * k + 1] > bounds[2 * k]))
    {
      vtkErrorMacro("the target bounds along " << axes[k] << " are [" << bounds[2 * k] << ", "
                                               << bounds[2 * k + 1]
                                               << "]: they need a finite, positive extent"
                                               << " (a flat input needs Margin > 0; with no "
                                               << "input, set Bounds)");
      return 0;
    }
  }

  vtkFFDBuiltMesh mesh;
  switch (this->Shape)
  {
    case SPHERE:
      if (this->LongitudeResolution < 3 || this->LatitudeResolution < 2)
      {
        vtkErrorMacro("sphere resolutions are " << this->LongitudeResolution << " (longitude) and "
                                                << this->LatitudeResolution
                                                << " (latitude); they must be at least 3 and 2");
        return 0;
      }
      BuildSphere(this->LongitudeResolution, this->LatitudeResolution, mesh);
      FitToBounds(mesh, this->Axis, bounds);
      break;
    case CYLINDER:
      if (this->CircumferentialResolution < 3 || this->AxialResolution < 1)
      {
        vtkErrorMacro("cylinder resolutions are " << this->CircumferentialResolution
                                                  << " (around) and " << this->AxialResolution
                                                  << " (along); they must be at least 3 and 1");
        return 0;
      }
      BuildCylinder(this->CircumferentialResolution, this->AxialResolution, mesh);
      FitToBounds(mesh, this->Axis, bounds);
      break;
    default:
      if (this->Resolution[0] < 1 || this->Resolution[1] < 1 || this->Resolution[2] < 1)
      {
        vtkErrorMacro("box resolution is (" << this->Resolution[0] << ", " << this->Resolution[1]
                                            << ", " << this->Resolution[2]
                                            << "); every count must be at least 1");
        return 0;
      }
      BuildBox(this->Resolution, bounds, mesh);
      break;
  }
  mesh.ToPolyData(output);
  std::string error;
  if (!vtkFFDControlMeshBuilder::CheckOutput(output, error))
  {
    output->Initialize();
    vtkErrorMacro(<< error);
    return 0;
  }
  return 1;
}

void vtkFFDPrimitiveControlMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const names[] = { "Box", "Sphere", "Cylinder" };
  os << indent << "Shape: " << names[this->Shape] << "\n";
  os << indent << "Bounds: (" << this->Bounds[0] << ", " << this->Bounds[1] << ", "
     << this->Bounds[2] << ", " << this->Bounds[3] << ", " << this->Bounds[4] << ", "
     << this->Bounds[5] << ")\n";
  os << indent << "Margin: " << this->Margin << "\n";
  os << indent << "Resolution: (" << this->Resolution[0] << ", " << this->Resolution[1] << ", "
     << this->Resolution[2] << ")\n";
  os << indent << "LongitudeResolution: " << this->LongitudeResolution << "\n";
  os << indent << "LatitudeResolution: " << this->LatitudeResolution << "\n";
  os << indent << "CircumferentialResolution: " << this->CircumferentialResolution << "\n";
  os << indent << "AxialResolution: " << this->AxialResolution << "\n";
  os << indent << "Axis: " << this->Axis << "\n";
}
