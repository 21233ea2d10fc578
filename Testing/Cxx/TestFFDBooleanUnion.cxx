// SPDX-License-Identifier: BSD-3-Clause
// vtkFFDBooleanUnion: the union of two overlapping polyhedral spheres is a valid closed control
// mesh (no boundary or non-manifold edge, consistent outward orientation, shared points, Euler
// characteristic 2) whose volume lies within the bounds set by the two balls (the polyhedra are
// inscribed: union volume <= volume of the union of the balls, and >= that minus the two
// polyhedra's volume deficits) and whose bounds are the union of the inputs' bounds. Sliver
// removal changes the volume by less than 0.2 percent and raises the smallest angle. Disjoint
// spheres give two components (Euler characteristic 4, volume the sum); quad boxes are
// triangulated and united; an empty input gives the other one. Bad input: an open mesh, a
// self-intersecting one, a non-manifold edge, NaN coordinates, inputs touching along an edge
// only: each an error naming the input and the problem, with an empty output. Each result runs
// through vtkFFDControlSurface, vtkFFDBind and vtkFFDDeform.

#include "FFDTestControlMeshChecks.h"

#include "vtkAppendPolyData.h"
#include "vtkCleanPolyData.h"
#include "vtkFFDBooleanUnion.h"
#include "vtkSphereSource.h"

#include <chrono>
#include <cstdlib>
#include <limits>

namespace
{
using ffdtest::Check;
using ffdtest::Format;

vtkSmartPointer<vtkPolyData> Sphere(double radius, double x, double y, double z, int resolution)
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(radius);
  source->SetCenter(x, y, z);
  source->SetThetaResolution(resolution);
  source->SetPhiResolution(resolution * 2 / 3);
  source->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(source->GetOutputPort());
  clean->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  clean->Update();
  return clean->GetOutput();
}

vtkSmartPointer<vtkPolyData> Shifted(vtkPolyData* mesh, double x, double y, double z)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
  {
    double p[3];
    copy->GetPoint(i, p);
    copy->GetPoints()->SetPoint(i, p[0] + x, p[1] + y, p[2] + z);
  }
  return copy;
}

/// Volume of the union of two balls of radii r1, r2 whose centres are d apart (d < r1 + r2).
double BallUnionVolume(double r1, double r2, double d)
{
  const double pi = vtkMath::Pi();
  const double lens = pi * (r1 + r2 - d) * (r1 + r2 - d) *
    (d * d + 2 * d * r2 - 3 * r2 * r2 + 2 * d * r1 + 6 * r1 * r2 - 3 * r1 * r1) / (12 * d);
  return 4.0 / 3.0 * pi * (r1 * r1 * r1 + r2 * r2 * r2) - lens;
}

/// Smallest angle of the triangles of `mesh`, in degrees.
double SmallestAngle(vtkPolyData* mesh)
{
  double smallest = 180.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      double a[3], b[3], d[3], u[3], v[3];
      mesh->GetPoint(ids[k], a);
      mesh->GetPoint(ids[(k + 1) % npts], b);
      mesh->GetPoint(ids[(k + npts - 1) % npts], d);
      vtkMath::Subtract(b, a, u);
      vtkMath::Subtract(d, a, v);
      smallest =
        std::min(smallest, vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(u, v)));
    }
  }
  return smallest;
}

struct Result
{
  int Status = 0;
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkIdType CurveEdges = 0;
};

Result Unite(vtkPolyData* a, vtkPolyData* b, bool slivers, ffdtest::MessageObserver* observer)
{
  vtkNew<vtkFFDBooleanUnion> unite;
  unite->SetInputData(0, a);
  unite->SetSourceData(b);
  unite->SetRemoveSlivers(slivers);
  observer->Clear();
  observer->Watch(unite);
  Result result;
  result.Status = unite->GetExecutive()->Update();
  result.Mesh = unite->GetOutput();
  result.CurveEdges = unite->GetNumberOfIntersectionEdges();
  return result;
}

bool ExpectError(vtkPolyData* a, vtkPolyData* b, const std::vector<std::string>& words,
  const std::string& what, ffdtest::MessageObserver* observer)
{
  const Result result = Unite(a, b, true, observer);
  bool ok = Check(result.Status == 0, what + ": Update fails");
  for (const std::string& word : words)
  {
    ok &= Check(observer->ErrorSays(word), what + ": the error says '" + word + "'");
  }
  ok &= Check(result.Mesh->GetNumberOfPoints() == 0 && result.Mesh->GetNumberOfCells() == 0,
    what + ": the output is empty");
  if (!ok)
  {
    std::cout << "  the errors were: " << observer->Errors << std::endl;
  }
  return ok;
}
}

int TestFFDBooleanUnion(int, char*[])
{
  bool ok = true;
  vtkNew<ffdtest::MessageObserver> observer;
  const double shift[3] = { 0.3, -0.2, 0.5 };

  // Two overlapping spheres.
  const double r1 = 1.0, r2 = 0.8, c2[3] = { 1.0, 0.3, 0.1 };
  auto a = Sphere(r1, 0, 0, 0, 24);
  auto b = Sphere(r2, c2[0], c2[1], c2[2], 24);
  const auto start = std::chrono::steady_clock::now();
  const Result raw = Unite(a, b, false, observer);
  const Result clean = Unite(a, b, true, observer);
  std::cout << "two spheres united twice in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " s" << std::endl;
  ok &= Check(raw.Status == 1 && clean.Status == 1 && observer->Errors.empty(),
    "spheres: the unions succeed");
  ok &= ffdtest::CheckClosedControlMesh(raw.Mesh, "spheres, slivers kept");
  ok &= ffdtest::CheckClosedControlMesh(clean.Mesh, "spheres, slivers removed");
  ok &= Check(ffdtest::EulerCharacteristic(clean.Mesh) == 2, "spheres: Euler characteristic 2");
  ok &= Check(ffdtest::CountComponents(clean.Mesh) == 1, "spheres: one component");
  ok &= Check(clean.CurveEdges > 20,
    "spheres: an intersection curve (" + std::to_string(clean.CurveEdges) + " edges)");

  const double pi = vtkMath::Pi();
  const double d = std::sqrt(vtkMath::Dot(c2, c2));
  const double balls = BallUnionVolume(r1, r2, d);
  const double deficit = (4.0 / 3.0 * pi * r1 * r1 * r1 - ffdtest::MassVolume(a)) +
    (4.0 / 3.0 * pi * r2 * r2 * r2 - ffdtest::MassVolume(b));
  const double rawVolume = ffdtest::MassVolume(raw.Mesh),
               cleanVolume = ffdtest::MassVolume(clean.Mesh);
  std::cout << "  union of the balls " << balls << ", deficit of the polyhedra " << deficit
            << ", union volume " << rawVolume << " (slivers kept), " << cleanVolume << " (removed)"
            << std::endl;
  ok &= Check(rawVolume <= balls * (1 + 1e-12) && rawVolume >= balls - deficit,
    "spheres: the union volume is between the ball union minus the deficits and the ball union");
  ok &= Check(cleanVolume <= balls && cleanVolume >= balls - deficit,
    "spheres: so is the volume without slivers");
  ok &= Check(std::abs(cleanVolume - rawVolume) < 2e-3 * rawVolume,
    "spheres: removing slivers changes the volume by " +
      Format(std::abs(cleanVolume - rawVolume) / rawVolume) + " (< 2e-3)");
  ok &= Check(std::abs(ffdtest::SignedVolume(clean.Mesh) - cleanVolume) < 1e-9 * cleanVolume,
    "spheres: vtkMassProperties and the divergence theorem agree");
  const double rawAngle = SmallestAngle(raw.Mesh), cleanAngle = SmallestAngle(clean.Mesh);
  std::cout << "  smallest angle " << rawAngle << " degrees with slivers, " << cleanAngle
            << " without; input " << std::min(SmallestAngle(a), SmallestAngle(b)) << std::endl;
  ok &= Check(cleanAngle > rawAngle && cleanAngle > 5.0,
    "spheres: sliver removal raises the smallest angle above 5 degrees");
  double ab[6], bb[6], ub[6];
  a->GetBounds(ab);
  b->GetBounds(bb);
  clean.Mesh->GetBounds(ub);
  double bounds = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    bounds = std::max(bounds, std::abs(ub[2 * k] - std::min(ab[2 * k], bb[2 * k])));
    bounds = std::max(bounds, std::abs(ub[2 * k + 1] - std::max(ab[2 * k + 1], bb[2 * k + 1])));
  }
  ok &= Check(bounds < 1e-12,
    "spheres: bounds of the union are the union of the bounds (" + Format(bounds) + ")");
  auto inside = ffdtest::MakePointShells({ 0.3, 0.6, 0.9 }, 100, 1.0);
  ok &= ffdtest::CheckBindAndDeform(clean.Mesh, inside, shift, "spheres");

  // Disjoint spheres: two components.
  auto far = Sphere(r2, 4.0, 0.0, 0.0, 24);
  const Result apart = Unite(a, far, true, observer);
  ok &= Check(apart.Status == 1, "disjoint spheres: the union succeeds");
  ok &= ffdtest::CheckClosedControlMesh(apart.Mesh, "disjoint spheres");
  ok &= Check(
    ffdtest::EulerCharacteristic(apart.Mesh) == 4, "disjoint spheres: Euler characteristic 4");
  ok &= Check(ffdtest::CountComponents(apart.Mesh) == 2, "disjoint spheres: two components");
  const double sum = ffdtest::MassVolume(a) + ffdtest::MassVolume(far);
  ok &= Check(std::abs(ffdtest::MassVolume(apart.Mesh) - sum) < 1e-9 * sum,
    "disjoint spheres: the volume is the sum");
  ok &= Check(apart.CurveEdges == 0, "disjoint spheres: no intersection curve");

  // Quad boxes overlapping: triangulated, then united.
  auto box = ffdtest::MakeBox(2);
  auto other = Shifted(ffdtest::MakeBox(2, 0.75), 1.25, 1.25, 0.0);
  const Result boxes = Unite(box, other, true, observer);
  ok &= Check(boxes.Status == 1, "boxes: the union succeeds");
  ok &= ffdtest::CheckClosedControlMesh(boxes.Mesh, "boxes");
  ok &= Check(ffdtest::EulerCharacteristic(boxes.Mesh) == 2, "boxes: Euler characteristic 2");
  // [-1,1]^3 and [0.5,2]^2 x [-0.75,0.75] overlap in [0.5,1]^2 x [-0.75,0.75].
  const double boxVolume = 8.0 + 1.5 * 1.5 * 1.5 - 0.5 * 0.5 * 1.5;
  const double boxError = std::abs(ffdtest::MassVolume(boxes.Mesh) - boxVolume) / boxVolume;
  ok &= Check(boxError < 2e-3,
    "boxes: volume " + Format(ffdtest::MassVolume(boxes.Mesh)) + " against " + Format(boxVolume) +
      " (relative error " + Format(boxError) + ")");
  ok &= ffdtest::CheckBindAndDeform(boxes.Mesh, inside, shift, "boxes");

  // Boxes sharing a face: one box.
  const Result touching = Unite(box, Shifted(box, 2.0, 0.0, 0.0), true, observer);
  ok &= Check(touching.Status == 1, "boxes sharing a face: the union succeeds");
  ok &= ffdtest::CheckClosedControlMesh(touching.Mesh, "boxes sharing a face");
  ok &= Check(std::abs(ffdtest::MassVolume(touching.Mesh) - 16.0) < 1e-9 * 16.0,
    "boxes sharing a face: volume 16");

  // An empty input: the other one, triangulated; both empty: empty output, no error.
  vtkNew<vtkPolyData> empty;
  const Result one = Unite(empty, box, true, observer);
  ok &= Check(one.Status == 1 && observer->Errors.empty(), "empty first input: no error");
  ok &= ffdtest::CheckClosedControlMesh(one.Mesh, "empty first input");
  ok &= Check(std::abs(ffdtest::MassVolume(one.Mesh) - 8.0) < 1e-12, "empty first input: the box");
  const Result none = Unite(empty, empty, true, observer);
  ok &= Check(none.Status == 1 && observer->Errors.empty() && none.Mesh->GetNumberOfPoints() == 0,
    "both inputs empty: empty output, no error");

  // Bad input.
  auto open = vtkSmartPointer<vtkPolyData>::New();
  open->DeepCopy(box);
  open->BuildCells();
  open->DeleteCell(0);
  open->RemoveDeletedCells();
  ok &= ExpectError(
    box, open, { "second input", "not closed", "4 boundary edges" }, "open second input", observer);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(a);
  append->AddInputData(b);
  append->Update();
  ok &= ExpectError(append->GetOutput(), box, { "first input", "intersects itself" },
    "self-intersecting first input", observer);
  auto fin = ffdtest::MakeCube();
  fin->GetPoints()->InsertNextPoint(0.0, 0.0, 3.0);
  const vtkIdType extra[3] = { 0, 1, 8 };
  fin->GetPolys()->InsertNextCell(3, extra);
  ok &= ExpectError(box, fin, { "second input", "edge (0, 1)", "three or more faces" },
    "non-manifold edge", observer);
  auto nan = vtkSmartPointer<vtkPolyData>::New();
  nan->DeepCopy(box);
  nan->GetPoints()->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  ok &=
    ExpectError(nan, box, { "first input", "non-finite", "point 5" }, "NaN coordinate", observer);
  ok &= ExpectError(box, Shifted(box, 2.0, 2.0, 0.0), { "not a manifold surface" },
    "boxes touching along an edge", observer);

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
