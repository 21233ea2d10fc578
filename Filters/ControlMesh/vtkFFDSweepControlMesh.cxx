// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDSweepControlMesh.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFFDControlMeshBuilder.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkFFDSweepControlMesh);

namespace
{
using Vector = std::array<double, 3>;

Vector Minus(const Vector& a, const Vector& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

/// `r` turned about the unit axis `t` by `angle` (r need not be perpendicular to t).
Vector Rotate(const Vector& r, const Vector& t, double angle)
{
  Vector across;
  vtkMath::Cross(t.data(), r.data(), across.data());
  const double c = std::cos(angle), s = std::sin(angle), along = vtkMath::Dot(t.data(), r.data());
  Vector result;
  for (int k = 0; k < 3; ++k)
  {
    result[k] = r[k] * c + across[k] * s + t[k] * along * (1.0 - c);
  }
  return result;
}

/// A unit vector perpendicular to the unit vector `t`.
Vector AnyPerpendicular(const Vector& t)
{
  int smallest = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(t[k]) < std::abs(t[smallest]))
    {
      smallest = k;
    }
  }
  Vector e = { 0.0, 0.0, 0.0 }, r;
  e[smallest] = 1.0;
  vtkMath::Cross(t.data(), e.data(), r.data());
  vtkMath::Normalize(r.data());
  return r;
}

/// Tangents and rotation-minimizing normals along `x` by double reflection (Wang et al. 2008).
bool Frames(const std::vector<Vector>& x, bool closed, const double initial[3],
  std::vector<Vector>& tangents, std::vector<Vector>& normals, std::string& error)
{
  const std::size_t m = x.size();
  std::ostringstream why;
  if (m < (closed ? 3u : 2u))
  {
    why << "the path has " << m << " distinct points; " << (closed ? "a closed" : "an open")
        << " path needs at least " << (closed ? 3 : 2);
    error = why.str();
    return false;
  }
  const std::size_t segments = closed ? m : m - 1;
  std::vector<Vector> direction(segments);
  std::vector<double> length(segments);
  for (std::size_t k = 0; k < segments; ++k)
  {
    direction[k] = Minus(x[(k + 1) % m], x[k]);
    length[k] = vtkMath::Normalize(direction[k].data());
    if (!(length[k] > 0.0))
    {
      why << "path points " << k << " and " << (k + 1) % m << " coincide";
      error = why.str();
      return false;
    }
  }
  tangents.assign(m, Vector{ 0.0, 0.0, 0.0 });
  for (std::size_t k = 0; k < m; ++k)
  {
    const bool first = k == 0 && !closed, last = k == m - 1 && !closed;
    const Vector& before = direction[first ? 0 : (k + segments - 1) % segments];
    const Vector& after = direction[last ? segments - 1 : k];
    for (int c = 0; c < 3; ++c)
    {
      tangents[k][c] = before[c] + after[c];
    }
    if (vtkMath::Normalize(tangents[k].data()) < 1e-8)
    {
      why << "the path turns back on itself at point " << k
          << " (its two segments there point in opposite directions)";
      error = why.str();
      return false;
    }
  }

  normals.assign(m, Vector{ 0.0, 0.0, 0.0 });
  Vector r = { initial[0], initial[1], initial[2] };
  const double along = vtkMath::Dot(r.data(), tangents[0].data());
  for (int c = 0; c < 3; ++c)
  {
    r[c] -= along * tangents[0][c];
  }
  if (vtkMath::Normalize(r.data()) < 1e-8 || !vtkMath::IsFinite(r[0]))
  {
    r = AnyPerpendicular(tangents[0]);
  }
  normals[0] = r;
  Vector back = r; // the normal carried round a closed path back to the start
  for (std::size_t k = 0; k < segments; ++k)
  {
    const std::size_t next = (k + 1) % m;
    const Vector v1 = Minus(x[next], x[k]);
    const double c1 = vtkMath::Dot(v1.data(), v1.data());
    const Vector& t = tangents[k];
    const Vector& current = normals[k];
    Vector rL, tL;
    const double rv = 2.0 / c1 * vtkMath::Dot(v1.data(), current.data());
    const double tv = 2.0 / c1 * vtkMath::Dot(v1.data(), t.data());
    for (int c = 0; c < 3; ++c)
    {
      rL[c] = current[c] - rv * v1[c];
      tL[c] = t[c] - tv * v1[c];
    }
    const Vector v2 = Minus(tangents[next], tL);
    const double c2 = vtkMath::Dot(v2.data(), v2.data());
    Vector carried = rL;
    if (c2 > 1e-30)
    {
      const double rv2 = 2.0 / c2 * vtkMath::Dot(v2.data(), rL.data());
      for (int c = 0; c < 3; ++c)
      {
        carried[c] = rL[c] - rv2 * v2[c];
      }
    }
    // Remove the rounding drift: perpendicular to the tangent, unit length.
    const double drift = vtkMath::Dot(carried.data(), tangents[next].data());
    for (int c = 0; c < 3; ++c)
    {
      carried[c] -= drift * tangents[next][c];
    }
    vtkMath::Normalize(carried.data());
    if (next == 0)
    {
      back = carried;
    }
    else
    {
      normals[next] = carried;
    }
  }
  if (closed)
  {
    // Residual twist at closure, spread in proportion to arc length.
    Vector cross;
    vtkMath::Cross(back.data(), normals[0].data(), cross.data());
    const double residual = std::atan2(
      vtkMath::Dot(cross.data(), tangents[0].data()), vtkMath::Dot(back.data(), normals[0].data()));
    double total = 0.0;
    for (double l : length)
    {
      total += l;
    }
    double arc = 0.0;
    for (std::size_t k = 1; k < m; ++k)
    {
      arc += length[k - 1];
      normals[k] = Rotate(normals[k], tangents[k], residual * arc / total);
    }
  }
  return true;
}

void ToArray(const std::vector<Vector>& vectors, vtkDoubleArray* array)
{
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(static_cast<vtkIdType>(vectors.size()));
  for (std::size_t k = 0; k < vectors.size(); ++k)
  {
    array->SetTypedTuple(static_cast<vtkIdType>(k), vectors[k].data());
  }
}

std::vector<Vector> Binormals(
  const std::vector<Vector>& tangents, const std::vector<Vector>& normals)
{
  std::vector<Vector> binormals(tangents.size());
  for (std::size_t k = 0; k < tangents.size(); ++k)
  {
    vtkMath::Cross(tangents[k].data(), normals[k].data(), binormals[k].data());
  }
  return binormals;
}
}

vtkFFDSweepControlMesh::vtkFFDSweepControlMesh()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

int vtkFFDSweepControlMesh::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

bool vtkFFDSweepControlMesh::ComputeRotationMinimizingFrames(vtkPoints* path, bool closed,
  const double initialNormal[3], vtkDoubleArray* tangents, vtkDoubleArray* normals,
  vtkDoubleArray* binormals)
{
  if (!path || !tangents || !normals || !binormals)
  {
    return false;
  }
  std::vector<Vector> x(path->GetNumberOfPoints());
  for (vtkIdType k = 0; k < path->GetNumberOfPoints(); ++k)
  {
    path->GetPoint(k, x[k].data());
  }
  std::vector<Vector> t, r;
  std::string error;
  const double zero[3] = { 0.0, 0.0, 0.0 };
  if (!Frames(x, closed, initialNormal ? initialNormal : zero, t, r, error))
  {
    return false;
  }
  ToArray(t, tangents);
  ToArray(r, normals);
  ToArray(Binormals(t, r), binormals);
  return true;
}

int vtkFFDSweepControlMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* profileInput = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* pathInput = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* framesOutput = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  framesOutput->Initialize();
  if (!profileInput || !pathInput || profileInput->GetNumberOfPoints() == 0 ||
    pathInput->GetNumberOfPoints() == 0)
  {
    return 1;
  }

  vtkFFDPolyline profile, path;
  std::string error;
  if (!vtkFFDControlMeshBuilder::ReadPolyline(profileInput, "profile", true, profile, error) ||
    !vtkFFDControlMeshBuilder::ReadPolyline(pathInput, "path", false, path, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const std::size_t n = profile.Points.size();
  if (!profile.Closed)
  {
    vtkErrorMacro("the profile is an open polyline (its last point differs from its first); "
                  "close it by repeating its first point id at the end, or give a polygon");
    return 0;
  }
  if (n < 3)
  {
    vtkErrorMacro("the profile has " << n << " distinct points; it needs at least 3");
    return 0;
  }

  // The profile's plane: centroid, Newell normal, in-plane axes.
  Vector centre = { 0.0, 0.0, 0.0 }, normal = { 0.0, 0.0, 0.0 };
  double size2 = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      centre[c] += profile.Points[i][c] / n;
    }
    const Vector& a = profile.Points[i];
    const Vector& b = profile.Points[(i + 1) % n];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
    for (std::size_t j = 0; j < i; ++j)
    {
      size2 = std::max(
        size2, vtkMath::Distance2BetweenPoints(profile.Points[i].data(), profile.Points[j].data()));
    }
  }
  const double size = std::sqrt(size2);
  if (vtkMath::Normalize(normal.data()) <= 1e-12 * size2)
  {
    vtkErrorMacro("the profile encloses no area (its points are collinear); it must be a "
                  "closed planar polygon");
    return 0;
  }
  std::size_t farthest = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double off =
      std::abs(vtkMath::Dot(Minus(profile.Points[i], centre).data(), normal.data()));
    if (off > worst)
    {
      worst = off;
      farthest = i;
    }
  }
  if (worst > this->PlanarityTolerance * size)
  {
    vtkErrorMacro("the profile is not planar: its point "
      << farthest << " is " << worst << " from its plane (tolerance "
      << this->PlanarityTolerance * size << ", PlanarityTolerance times its size)");
    return 0;
  }

  std::vector<Vector> tangents, normals;
  // First pass only for the first tangent; the initial normal depends on it.
  if (!Frames(path.Points, path.Closed, normal.data(), tangents, normals, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const Vector t0 = tangents[0];
  if (vtkMath::Dot(normal.data(), t0.data()) < 0.0)
  {
    for (double& c : normal)
    {
      c = -c;
    }
  }
  Vector u = Minus(profile.Points[0], centre);
  const double inPlane = vtkMath::Dot(u.data(), normal.data());
  for (int c = 0; c < 3; ++c)
  {
    u[c] -= inPlane * normal[c];
  }
  if (vtkMath::Normalize(u.data()) <= 1e-12 * size)
  {
    u = AnyPerpendicular(normal);
  }
  Vector v;
  vtkMath::Cross(normal.data(), u.data(), v.data());
  std::vector<double> a(n), b(n);
  double area = 0.0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vector d = Minus(profile.Points[i], centre);
    a[i] = vtkMath::Dot(d.data(), u.data());
    b[i] = vtkMath::Dot(d.data(), v.data());
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    area += a[i] * b[(i + 1) % n] - a[(i + 1) % n] * b[i];
  }
  if (area < 0.0)
  {
    // Counter-clockwise about the tangent, so that the quads face outward.
    std::reverse(a.begin() + 1, a.end());
    std::reverse(b.begin() + 1, b.end());
  }
  const bool caps = this->Capping && !path.Closed;
  if (caps)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t j = (i + 1) % n;
      if (a[i] * b[j] - a[j] * b[i] <= 1e-12 * size2)
      {
        vtkErrorMacro("the cap fan would fold at profile edge " << i << "-" << j
                                                                << ": the profile is not "
                                                                << "star-shaped about its centre; "
                                                                << "turn Capping off");
        return 0;
      }
    }
  }

  // The profile's u axis turned by the smallest rotation taking its normal to the first tangent.
  Vector axis;
  vtkMath::Cross(normal.data(), t0.data(), axis.data());
  const double sine = vtkMath::Normalize(axis.data());
  Vector first = u;
  if (sine > 1e-12)
  {
    first = Rotate(u, axis, std::atan2(sine, vtkMath::Dot(normal.data(), t0.data())));
  }
  if (!Frames(path.Points, path.Closed, first.data(), tangents, normals, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const std::vector<Vector> binormals = Binormals(tangents, normals);

  const std::size_t m = path.Points.size();
  vtkFFDBuiltMesh mesh;
  std::vector<std::vector<vtkIdType>> copy(m);
  for (std::size_t k = 0; k < m; ++k)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      double p[3];
      for (int c = 0; c < 3; ++c)
      {
        p[c] = path.Points[k][c] + a[i] * normals[k][c] + b[i] * binormals[k][c];
      }
      copy[k].push_back(mesh.AddPoint(p));
    }
  }
  const std::size_t steps = path.Closed ? m : m - 1;
  for (std::size_t k = 0; k < steps; ++k)
  {
    const std::size_t l = (k + 1) % m;
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t j = (i + 1) % n;
      mesh.AddFace({ copy[k][i], copy[k][j], copy[l][j], copy[l][i] });
    }
  }
  if (caps)
  {
    const vtkIdType start = mesh.AddPoint(path.Points.front().data());
    const vtkIdType end = mesh.AddPoint(path.Points.back().data());
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t j = (i + 1) % n;
      mesh.AddFace({ start, copy.front()[j], copy.front()[i] });
      mesh.AddFace({ end, copy.back()[i], copy.back()[j] });
    }
  }
  if ((caps || path.Closed) && mesh.SignedVolume() < 0.0)
  {
    mesh.Flip(); // a tube folded over itself; the check below has the last word
  }
  mesh.ToPolyData(output);
  if (!vtkFFDControlMeshBuilder::CheckOutput(output, error))
  {
    output->Initialize();
    vtkErrorMacro(<< error);
    return 0;
  }

  // The frames, on the path.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : path.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(m + (path.Closed ? 1 : 0)));
  for (std::size_t k = 0; k < m + (path.Closed ? 1 : 0); ++k)
  {
    lines->InsertCellPoint(static_cast<vtkIdType>(k % m));
  }
  framesOutput->SetPoints(points);
  framesOutput->SetLines(lines);
  const std::pair<const char*, const std::vector<Vector>*> arrays[] = { { "Tangent", &tangents },
    { "Normal", &normals }, { "Binormal", &binormals } };
  for (const auto& entry : arrays)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(entry.first);
    ToArray(*entry.second, array);
    framesOutput->GetPointData()->AddArray(array);
  }
  return 1;
}

void vtkFFDSweepControlMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Capping: " << this->Capping << "\n";
  os << indent << "PlanarityTolerance: " << this->PlanarityTolerance << "\n";
}
