// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDRevolutionControlMesh.h"

#include "vtkFFDControlMeshBuilder.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkFFDRevolutionControlMesh);

int vtkFFDRevolutionControlMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkFFDRevolutionControlMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return 1;
  }

  double axis[3] = { this->AxisDirection[0], this->AxisDirection[1], this->AxisDirection[2] };
  const double axisLength = vtkMath::Normalize(axis);
  if (!(axisLength > 0.0) || !vtkMath::IsFinite(axisLength) ||
    !vtkMath::IsFinite(this->AxisPoint[0]) || !vtkMath::IsFinite(this->AxisPoint[1]) ||
    !vtkMath::IsFinite(this->AxisPoint[2]))
  {
    vtkErrorMacro("the axis (point ("
      << this->AxisPoint[0] << ", " << this->AxisPoint[1] << ", " << this->AxisPoint[2]
      << "), direction (" << this->AxisDirection[0] << ", " << this->AxisDirection[1] << ", "
      << this->AxisDirection[2] << ")) needs a finite point and a non-zero direction");
    return 0;
  }
  const bool fullTurn = this->Angle >= 360.0;
  if (!(this->Angle > 0.0 && this->Angle <= 360.0))
  {
    vtkErrorMacro("Angle is " << this->Angle << " degrees; it must be in (0, 360]");
    return 0;
  }
  if (this->Resolution < (fullTurn ? 3 : 1))
  {
    vtkErrorMacro("Resolution is " << this->Resolution << " sections; a "
                                   << (fullTurn ? "full turn needs at least 3"
                                                : "partial turn "
                                                  "needs at least 1"));
    return 0;
  }
  if (!vtkMath::IsFinite(this->PoleTolerance) || this->PoleTolerance < 0.0)
  {
    vtkErrorMacro("PoleTolerance is " << this->PoleTolerance << "; it must be >= 0");
    return 0;
  }

  vtkFFDPolyline generatrix;
  std::string error;
  if (!vtkFFDControlMeshBuilder::ReadPolyline(input, "generatrix", false, generatrix, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const int n = static_cast<int>(generatrix.Points.size());
  if (n < (generatrix.Closed ? 3 : 2))
  {
    vtkErrorMacro("the generatrix has "
      << n << " distinct points; "
      << (generatrix.Closed ? "a closed one needs at least 3" : "it needs at least 2"));
    return 0;
  }

  // Meridian coordinates of every point: height along the axis, radial vector, radius.
  std::vector<double> height(n), radius(n);
  std::vector<std::array<double, 3>> radial(n);
  double diagonal = 0.0;
  for (int i = 0; i < n; ++i)
  {
    double d[3];
    vtkMath::Subtract(generatrix.Points[i].data(), this->AxisPoint, d);
    height[i] = vtkMath::Dot(d, axis);
    for (int k = 0; k < 3; ++k)
    {
      radial[i][k] = d[k] - height[i] * axis[k];
    }
    radius[i] = vtkMath::Norm(radial[i].data());
    for (int j = 0; j < i; ++j)
    {
      diagonal = std::max(diagonal,
        std::sqrt(vtkMath::Distance2BetweenPoints(
          generatrix.Points[i].data(), generatrix.Points[j].data())));
    }
  }
  const double tolerance = this->PoleTolerance * diagonal;
  std::vector<char> pole(n, 0);
  for (int i = 0; i < n; ++i)
  {
    const bool onAxis = radius[i] <= tolerance;
    const bool end = !generatrix.Closed && (i == 0 || i == n - 1);
    if (onAxis && !end)
    {
      vtkErrorMacro("point " << i << " of the " << (generatrix.Closed ? "closed " : "")
                             << "generatrix lies on the axis (distance " << radius[i]
                             << "); only the ends of an open generatrix may: the revolved "
                             << "mesh would pinch there");
      return 0;
    }
    pole[i] = onAxis ? 1 : 0;
  }
  if (!generatrix.Closed && pole[0] && pole[n - 1] &&
    std::abs(height[0] - height[n - 1]) <= tolerance)
  {
    vtkErrorMacro("both ends of the generatrix meet the axis at the same point; the mesh "
                  "would pinch there");
    return 0;
  }
  const int segments = generatrix.Closed ? n : n - 1;
  for (int i = 0; i < segments; ++i)
  {
    const int j = (i + 1) % n;
    if (std::hypot(radius[i] - radius[j], height[i] - height[j]) <= tolerance)
    {
      vtkErrorMacro("points " << i << " and " << j << " of the generatrix lie on the same circle "
                              << "about the axis: the faces between them would be degenerate");
      return 0;
    }
  }

  // Points: one per pole, one per section for the other generatrix points.
  const int sections = this->Resolution;
  const int copies = fullTurn ? sections : sections + 1;
  const double step =
    vtkMath::RadiansFromDegrees(fullTurn ? 360.0 / sections : this->Angle / sections);
  vtkFFDBuiltMesh mesh;
  std::vector<std::vector<vtkIdType>> ring(n);
  for (int i = 0; i < n; ++i)
  {
    double onAxis[3];
    for (int k = 0; k < 3; ++k)
    {
      onAxis[k] = this->AxisPoint[k] + height[i] * axis[k];
    }
    if (pole[i])
    {
      ring[i].assign(copies, mesh.AddPoint(onAxis));
      continue;
    }
    double across[3];
    vtkMath::Cross(axis, radial[i].data(), across);
    for (int s = 0; s < copies; ++s)
    {
      const double c = std::cos(s * step), t = std::sin(s * step);
      double p[3];
      for (int k = 0; k < 3; ++k)
      {
        p[k] = onAxis[k] + c * radial[i][k] + t * across[k];
      }
      ring[i].push_back(mesh.AddPoint(p));
    }
  }
  // Faces: (P(i, s), P(i + 1, s), P(i + 1, s + 1), P(i, s + 1)), a triangle at a pole.
  for (int i = 0; i < segments; ++i)
  {
    const int j = (i + 1) % n;
    for (int s = 0; s < sections; ++s)
    {
      const int t = (s + 1) % copies;
      if (pole[i])
      {
        mesh.AddFace({ ring[i][s], ring[j][s], ring[j][t] });
      }
      else if (pole[j])
      {
        mesh.AddFace({ ring[i][s], ring[j][s], ring[i][t] });
      }
      else
      {
        mesh.AddFace({ ring[i][s], ring[j][s], ring[j][t], ring[i][t] });
      }
    }
  }

  // Outward: by volume when closed, else by the flux of the normals away from the axis.
  const bool closed = fullTurn && (generatrix.Closed || (pole[0] && pole[n - 1]));
  double outward = 0.0;
  if (closed)
  {
    outward = mesh.SignedVolume();
  }
  else
  {
    for (vtkIdType f = 0; f < mesh.Faces.GetNumberOfFaces(); ++f)
    {
      const vtkIdType size = mesh.Faces.GetSize(f);
      double centre[3] = { 0.0, 0.0, 0.0 }, area[3] = { 0.0, 0.0, 0.0 };
      for (vtkIdType k = 0; k < size; ++k)
      {
        const double* a = mesh.Points[mesh.Faces.GetCorner(f, k)].data();
        const double* b = mesh.Points[mesh.Faces.GetCorner(f, k + 1)].data();
        double cross[3];
        vtkMath::Cross(a, b, cross);
        vtkMath::Add(area, cross, area);
        for (int c = 0; c < 3; ++c)
        {
          centre[c] += a[c] / size;
        }
      }
      double away[3];
      vtkMath::Subtract(centre, this->AxisPoint, away);
      const double along = vtkMath::Dot(away, axis);
      for (int c = 0; c < 3; ++c)
      {
        away[c] -= along * axis[c];
      }
      outward += vtkMath::Dot(area, away);
    }
  }
  if (outward < 0.0)
  {
    mesh.Flip();
  }

  mesh.ToPolyData(output);
  if (!vtkFFDControlMeshBuilder::CheckOutput(output, error))
  {
    output->Initialize();
    vtkErrorMacro(<< error);
    return 0;
  }
  return 1;
}

void vtkFFDRevolutionControlMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AxisPoint: (" << this->AxisPoint[0] << ", " << this->AxisPoint[1] << ", "
     << this->AxisPoint[2] << ")\n";
  os << indent << "AxisDirection: (" << this->AxisDirection[0] << ", " << this->AxisDirection[1]
     << ", " << this->AxisDirection[2] << ")\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Angle: " << this->Angle << "\n";
  os << indent << "PoleTolerance: " << this->PoleTolerance << "\n";
}
