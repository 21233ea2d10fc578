// Shared pieces of the C++ tests: control meshes built by hand, sample objects, an error
// observer and distance measures. Header-only, test code only.

#ifndef FFDTestUtilities_h
#define FFDTestUtilities_h

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <initializer_list>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ffdtest
{
/// Collects the error and warning messages of the objects it observes, so they do not print as
/// "ERROR:" lines and a test can check what they say.
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) += text;
  }
  /// Observe an algorithm and its executive (which reports the failed request).
  void Watch(vtkAlgorithm* algorithm)
  {
    algorithm->AddObserver(vtkCommand::ErrorEvent, this);
    algorithm->AddObserver(vtkCommand::WarningEvent, this);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  bool ErrorSays(const std::string& words) const
  {
    return this->Errors.find(words) != std::string::npos;
  }
  std::string Errors;
  std::string Warnings;
};

inline vtkSmartPointer<vtkPolyData> MakePolyData(
  const std::vector<double>& xyz, const std::vector<std::vector<vtkIdType>>& faces)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
  {
    points->InsertNextPoint(xyz[i], xyz[i + 1], xyz[i + 2]);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& face : faces)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// The cube [-1, 1]^3 as 6 outward quads sharing 8 points.
inline vtkSmartPointer<vtkPolyData> MakeCube(double half = 1.0)
{
  std::vector<double> xyz;
  for (int i = 0; i < 8; ++i)
  {
    xyz.push_back((i & 1) ? half : -half);
    xyz.push_back((i & 2) ? half : -half);
    xyz.push_back((i & 4) ? half : -half);
  }
  return MakePolyData(xyz,
    { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
      { 1, 3, 7, 5 } });
}

/// A box of n x n quads per side around [-half, half]^3, closed, outward (extraordinary
/// vertices of valence 3 at the corners).
inline vtkSmartPointer<vtkPolyData> MakeBox(int n, double half = 1.0)
{
  std::vector<double> xyz;
  std::vector<std::vector<vtkIdType>> faces;
  auto index = [&](int i, int j, int k) -> vtkIdType
  {
    // Points on the box surface only, found by search: small meshes, simple code.
    const double p[3] = { -half + 2.0 * half * i / n, -half + 2.0 * half * j / n,
      -half + 2.0 * half * k / n };
    for (std::size_t q = 0; q < xyz.size(); q += 3)
    {
      if (xyz[q] == p[0] && xyz[q + 1] == p[1] && xyz[q + 2] == p[2])
      {
        return static_cast<vtkIdType>(q / 3);
      }
    }
    xyz.insert(xyz.end(), p, p + 3);
    return static_cast<vtkIdType>(xyz.size() / 3 - 1);
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          int corner[4][3];
          const int da[4] = { 0, 1, 1, 0 }, db[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            corner[c][axis] = side * n;
            corner[c][(axis + 1) % 3] = a + da[c];
            corner[c][(axis + 2) % 3] = b + db[c];
          }
          std::vector<vtkIdType> face;
          for (int c = 0; c < 4; ++c)
          {
            face.push_back(index(corner[c][0], corner[c][1], corner[c][2]));
          }
          if (side == 0)
          {
            std::swap(face[1], face[3]);
          }
          faces.push_back(face);
        }
      }
    }
  }
  return MakePolyData(xyz, faces);
}

/// A torus triangulated regularly: every vertex has valence 6.
inline vtkSmartPointer<vtkPolyData> MakeRegularTorus(
  int around, int tube, double major = 2.0, double minor = 0.7)
{
  std::vector<double> xyz;
  std::vector<std::vector<vtkIdType>> faces;
  for (int i = 0; i < around; ++i)
  {
    const double u = 2.0 * vtkMath::Pi() * i / around;
    for (int j = 0; j < tube; ++j)
    {
      const double v = 2.0 * vtkMath::Pi() * j / tube;
      xyz.push_back((major + minor * std::cos(v)) * std::cos(u));
      xyz.push_back((major + minor * std::cos(v)) * std::sin(u));
      xyz.push_back(minor * std::sin(v));
    }
  }
  auto id = [&](int i, int j) { return static_cast<vtkIdType>((i % around) * tube + (j % tube)); };
  for (int i = 0; i < around; ++i)
  {
    for (int j = 0; j < tube; ++j)
    {
      faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      faces.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return MakePolyData(xyz, faces);
}

/// Random points in shells around the origin: at radius fractions of `scale`.
inline vtkSmartPointer<vtkPolyData> MakePointShells(
  std::initializer_list<double> radii, int perShell, double scale, unsigned seed = 7)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(static_cast<int>(seed));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (double radius : radii)
  {
    for (int k = 0; k < perShell; ++k)
    {
      double d[3];
      for (double& c : d)
      {
        c = random->GetNextRangeValue(-1.0, 1.0);
      }
      vtkMath::Normalize(d);
      const double r = radius * scale * random->GetNextRangeValue(0.9, 1.1);
      points->InsertNextPoint(r * d[0], r * d[1], r * d[2]);
    }
  }
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  return cloud;
}

inline double Diagonal(vtkPointSet* data)
{
  double b[6];
  data->GetBounds(b);
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}

/// Largest distance between corresponding points.
inline double MaxDistance(vtkPointSet* a, vtkPointSet* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return VTK_DOUBLE_MAX;
  }
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return worst;
}

/// A number as text, in scientific notation, for messages.
inline std::string Format(double value)
{
  std::ostringstream text;
  text << std::scientific << std::setprecision(3) << value;
  return text.str();
}

/// Report a check; returns whether it held.
inline bool Check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok:     " : "FAILED: ") << what << std::endl;
  return ok;
}
}

#endif
