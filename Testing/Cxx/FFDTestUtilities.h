// SPDX-License-Identifier: BSD-3-Clause
// Shared pieces of the C++ tests: control meshes built by hand, sample objects, an error
// observer and distance measures. Header-only, test code only.

#ifndef FFDTestUtilities_h
#define FFDTestUtilities_h

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFFDControlSurface.h"
#include "vtkFeatureEdges.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtksys/SystemTools.hxx"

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

/// The cube of MakeCube() with face `face` replaced by `points` (bad ids, repeated points, a
/// flipped or rotated face: the bad-input tests' control meshes).
inline vtkSmartPointer<vtkPolyData> CubeWithFace(
  vtkIdType face, const std::vector<vtkIdType>& points)
{
  auto cube = MakeCube();
  vtkNew<vtkCellArray> polys;
  for (vtkIdType f = 0; f < cube->GetNumberOfPolys(); ++f)
  {
    vtkNew<vtkIdList> ids;
    cube->GetCellPoints(f, ids);
    if (f == face)
    {
      polys->InsertNextCell(static_cast<vtkIdType>(points.size()), points.data());
    }
    else
    {
      polys->InsertNextCell(ids);
    }
  }
  cube->SetPolys(polys);
  return cube;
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

/// A scheme and the Limit setting (Limit applies to Loop and Catmull-Clark only).
struct Setting
{
  int Scheme;
  bool Limit;
  std::string Name() const
  {
    return std::string(vtkFFDControlSurface::GetSchemeName(this->Scheme)) +
      (this->Limit ? "+Limit" : "");
  }
};

/// Every scheme, and Loop and Catmull-Clark with Limit.
const Setting AllSettings[] = { { vtkFFDControlSurface::LOOP, false },
  { vtkFFDControlSurface::CATMULL_CLARK, false }, { vtkFFDControlSurface::DOO_SABIN, false },
  { vtkFFDControlSurface::MODIFIED_BUTTERFLY, false }, { vtkFFDControlSurface::LOOP, true },
  { vtkFFDControlSurface::CATMULL_CLARK, true } };

/// A vtkFFDControlSurface of `control` with `setting` at `level`, updated.
inline vtkSmartPointer<vtkFFDControlSurface> MakeSurface(
  vtkPolyData* control, const Setting& setting, int level)
{
  auto surface = vtkSmartPointer<vtkFFDControlSurface>::New();
  surface->SetInputData(control);
  surface->SetScheme(setting.Scheme);
  surface->SetLimit(setting.Limit);
  surface->SetLevel(level);
  surface->Update();
  return surface;
}

/// `data` moved by `motion`, in double precision (the rigid-motion tests).
inline vtkSmartPointer<vtkPointSet> Transformed(vtkPointSet* data, vtkTransform* motion)
{
  vtkNew<vtkTransformFilter> filter;
  filter->SetInputData(data);
  filter->SetTransform(motion);
  filter->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  filter->Update();
  return filter->GetOutput();
}

/// Whether `data` is an empty data set: what a filter that refused its input must output.
inline bool IsEmpty(vtkDataObject* data)
{
  auto* set = vtkDataSet::SafeDownCast(data);
  return set && set->GetNumberOfPoints() == 0 && set->GetNumberOfCells() == 0;
}

/// Report a check; returns whether it held.
inline bool Check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok:     " : "FAILED: ") << what << std::endl;
  return ok;
}

/// The boundary edges (`boundary`) or the non-manifold edges of `mesh`, as vtkFeatureEdges
/// finds them: an independent check of the project's own mesh check.
inline vtkIdType CountFeatureEdges(vtkPolyData* mesh, bool boundary)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(mesh);
  edges->SetBoundaryEdges(boundary);
  edges->SetNonManifoldEdges(!boundary);
  edges->SetFeatureEdges(false);
  edges->SetManifoldEdges(false);
  edges->Update();
  return edges->GetOutput()->GetNumberOfCells();
}

/// The cases of a test that read the public meshes (SUBDIVFFD_DATA_DIR, a CMake cache variable)
/// run on their own when the test's first argument is "shared-data": CTest runs them as
/// Cxx.<Test>.SharedData (Testing/Cxx/CMakeLists.txt), which it reports as skipped when the
/// folder or the file is absent.
inline bool SharedDataCases(int argc, char* argv[])
{
  return argc > 1 && std::string(argv[1]) == "shared-data";
}

/// The path of `name` in the shared data folder, or an empty string, with a line saying that
/// the cases are skipped, when the file is absent.
inline std::string SharedDataFile(const std::string& name)
{
  const std::string path = std::string(SUBDIVFFD_DATA_DIR) + "/" + name;
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    std::cout << "skipped: " << path << " is absent" << std::endl;
    return std::string();
  }
  return path;
}
}

// Helpers added for the tests of the Doo-Sabin, Modified Butterfly and Limit settings.

#include "vtkStaticPointLocator.h"

#include <algorithm>

namespace ffdtest
{
/// A torus of around x tube quads, outward: every vertex has valence 4 (genus 1, no
/// extraordinary vertex).
inline vtkSmartPointer<vtkPolyData> MakeQuadTorus(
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
      faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return MakePolyData(xyz, faces);
}

/// The same points, every polygon split into a fan of triangles from its first vertex (the
/// split vtkFFDControlSurface makes when a triangle scheme is given polygons).
inline vtkSmartPointer<vtkPolyData> FanTriangulated(vtkPolyData* mesh)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(mesh);
  vtkNew<vtkCellArray> triangles;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      const vtkIdType triangle[3] = { ids[0], ids[k], ids[k + 1] };
      triangles->InsertNextCell(3, triangle);
    }
  }
  result->SetPolys(triangles);
  return result;
}

/// A torus triangulated regularly (the quad torus, each quad split from its first corner):
/// every vertex has valence 6.
inline vtkSmartPointer<vtkPolyData> MakeRegularTorus(
  int around, int tube, double major = 2.0, double minor = 0.7)
{
  return FanTriangulated(MakeQuadTorus(around, tube, major, minor));
}

/// A convex polyhedron with equilateral triangle faces, centred at the origin: its faces are
/// the triples of points at mutual distance `edge`, oriented outward.
inline vtkSmartPointer<vtkPolyData> MakeDeltahedron(const std::vector<double>& xyz, double edge)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  auto distance = [&](vtkIdType a, vtkIdType b)
  { return std::sqrt(vtkMath::Distance2BetweenPoints(&xyz[3 * a], &xyz[3 * b])); };
  std::vector<std::vector<vtkIdType>> faces;
  for (vtkIdType a = 0; a < n; ++a)
  {
    for (vtkIdType b = a + 1; b < n; ++b)
    {
      for (vtkIdType c = b + 1; c < n; ++c)
      {
        if (std::abs(distance(a, b) - edge) < 1e-9 * edge &&
          std::abs(distance(b, c) - edge) < 1e-9 * edge &&
          std::abs(distance(a, c) - edge) < 1e-9 * edge)
        {
          double u[3], v[3], normal[3];
          for (int k = 0; k < 3; ++k)
          {
            u[k] = xyz[3 * b + k] - xyz[3 * a + k];
            v[k] = xyz[3 * c + k] - xyz[3 * a + k];
          }
          vtkMath::Cross(u, v, normal);
          if (vtkMath::Dot(normal, &xyz[3 * a]) > 0.0)
          {
            faces.push_back({ a, b, c });
          }
          else
          {
            faces.push_back({ a, c, b });
          }
        }
      }
    }
  }
  return MakePolyData(xyz, faces);
}

/// Regular tetrahedron: 4 vertices of valence 3.
inline vtkSmartPointer<vtkPolyData> MakeTetrahedron()
{
  return MakeDeltahedron({ 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1 }, std::sqrt(8.0));
}

/// Regular octahedron: 6 vertices of valence 4.
inline vtkSmartPointer<vtkPolyData> MakeOctahedron()
{
  return MakeDeltahedron(
    { 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1 }, std::sqrt(2.0));
}

/// Regular icosahedron: 12 vertices of valence 5.
inline vtkSmartPointer<vtkPolyData> MakeIcosahedron()
{
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  std::vector<double> xyz;
  for (double s : { -1.0, 1.0 })
  {
    for (double t : { -phi, phi })
    {
      xyz.insert(xyz.end(), { 0.0, s, t, s, t, 0.0, t, 0.0, s });
    }
  }
  return MakeDeltahedron(xyz, 2.0);
}

/// Largest distance from a point of `from` to the nearest point of `to`.
inline double OneSidedPointDistance(vtkPointSet* from, vtkPointSet* to)
{
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(to);
  locator->BuildLocator();
  double worst = 0.0;
  for (vtkIdType i = 0; i < from->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    from->GetPoint(i, p);
    to->GetPoint(locator->FindClosestPoint(p), q);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  return worst;
}

/// Distance between two point sets of equal size, whatever their orderings: the largest
/// distance from a point of either to the nearest point of the other (VTK_DOUBLE_MAX when the
/// counts differ).
inline double PointSetDistance(vtkPointSet* a, vtkPointSet* b)
{
  return a->GetNumberOfPoints() != b->GetNumberOfPoints() || a->GetNumberOfPoints() == 0
    ? VTK_DOUBLE_MAX
    : std::max(OneSidedPointDistance(a, b), OneSidedPointDistance(b, a));
}

/// Largest absolute coordinate of a point set (the scale of its float rounding).
inline double LargestCoordinate(vtkPointSet* data)
{
  double b[6];
  data->GetBounds(b);
  double largest = 0.0;
  for (double c : b)
  {
    largest = std::max(largest, std::abs(c));
  }
  return largest;
}

/// Volume enclosed by the closed, outward polygons of a mesh (divergence theorem on the fans of
/// its polygons): positive for an outward orientation.
inline double SignedVolume(vtkPolyData* mesh)
{
  double volume = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    double a[3], b[3], d[3], cross[3];
    mesh->GetPoint(ids[0], a);
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      mesh->GetPoint(ids[k], b);
      mesh->GetPoint(ids[k + 1], d);
      vtkMath::Cross(b, d, cross);
      volume += vtkMath::Dot(a, cross) / 6.0;
    }
  }
  return volume;
}
}

#endif
