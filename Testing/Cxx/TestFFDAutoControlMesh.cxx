// SPDX-License-Identifier: BSD-3-Clause
// vtkFFDAutoControlMesh: for the Utah teapot (../shared/data/teapot.obj, several open pieces;
// with the argument shared-data, Cxx.TestFFDAutoControlMesh.SharedData, which CTest reports as
// skipped when the file is absent), for an object of three separate pieces
// (two spheres and a box), for the same object as a point cloud without cells and as a volume
// mesh, the output is a valid closed control mesh (no boundary or non-manifold edge,
// consistent outward orientation, shared points) with at most the requested vertex count, the
// Euler characteristic of its components (2 each for genus-0 wraps), every object point within
// a bounded distance of it (measured here with vtkCellLocator and compared with the filter's
// own figure), and binding and deforming through it (Loop, level 2) leaves the object in place
// without an edit and translates it with a translated control mesh. Bad input: a target below
// 4, NaN coordinates (errors, empty output), an empty object (empty output, no error).
// Timings (teapot, a 100k-triangle sphere) are printed, not checked.

#include "FFDTestControlMeshChecks.h"

#include "vtkAppendPolyData.h"
#include "vtkCubeSource.h"
#include "vtkDelaunay3D.h"
#include "vtkFFDAutoControlMesh.h"
#include "vtkOBJReader.h"
#include "vtkSphereSource.h"
#include "vtkTesting.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cstdlib>
#include <limits>

namespace
{
using ffdtest::Check;
using ffdtest::Format;

struct Run
{
  int Status = 0;
  vtkSmartPointer<vtkPolyData> Mesh;
  double Seconds = 0.0;
  double FilterDistance = 0.0;
  vtkIdType Outside = 0;
  int Attempts = 0;
  vtkIdType WrapVertices = 0;
};

Run AutoControl(vtkDataObject* object, vtkIdType target, bool single,
  ffdtest::MessageObserver* observer, double alpha = 0.05)
{
  vtkNew<vtkFFDAutoControlMesh> control;
  control->SetInputData(object);
  control->SetTargetVertexCount(target);
  control->SetSingleComponent(single);
  control->SetRelativeAlpha(alpha);
  observer->Clear();
  observer->Watch(control);
  Run run;
  const auto start = std::chrono::steady_clock::now();
  run.Status = control->GetExecutive()->Update();
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.Mesh = control->GetOutput();
  run.FilterDistance = control->GetObjectDistance();
  run.Outside = control->GetNumberOfPointsOutside();
  run.Attempts = control->GetNumberOfAttempts();
  run.WrapVertices = control->GetWrapVertexCount();
  return run;
}

vtkSmartPointer<vtkPolyData> Sphere(double radius, double x, double y, double z, int resolution)
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(radius);
  source->SetCenter(x, y, z);
  source->SetThetaResolution(resolution);
  source->SetPhiResolution(resolution);
  source->Update();
  return source->GetOutput();
}

/// Checks a control mesh made for `object`: valid, at most `target` vertices, `components`
/// components and Euler characteristic `euler`, every object point within `fraction` of the
/// diagonal, bind and deform work.
bool CheckAutoMesh(const Run& run, vtkPointSet* object, vtkIdType target, int components, int euler,
  double fraction, const std::string& what)
{
  bool ok = Check(run.Status == 1, what + ": Update succeeds");
  if (!ok)
  {
    return false;
  }
  vtkPolyData* mesh = run.Mesh;
  ok &= ffdtest::CheckClosedControlMesh(mesh, what);
  ok &= Check(mesh->GetNumberOfPoints() <= target && mesh->GetNumberOfPoints() >= 4,
    what + ": " + std::to_string(mesh->GetNumberOfPoints()) + " vertices, at most " +
      std::to_string(target));
  ok &= Check(ffdtest::CountComponents(mesh) == components,
    what + ": " + std::to_string(ffdtest::CountComponents(mesh)) + " components, expected " +
      std::to_string(components));
  ok &= Check(ffdtest::EulerCharacteristic(mesh) == euler,
    what + ": Euler characteristic " + std::to_string(ffdtest::EulerCharacteristic(mesh)) +
      ", expected " + std::to_string(euler));
  const double diagonal = ffdtest::Diagonal(object);
  const double distance = ffdtest::DistanceToSurface(object, mesh);
  std::cout << "  " << what << ": " << mesh->GetNumberOfPoints() << " vertices (wrap "
            << run.WrapVertices << ", " << run.Attempts << " attempt(s)), " << run.Seconds
            << " s, object-to-mesh distance " << distance / diagonal << " x diagonal, "
            << run.Outside << " of " << object->GetNumberOfPoints() << " object points outside"
            << std::endl;
  ok &= Check(distance <= fraction * diagonal,
    what + ": every object point within " + Format(fraction) + " x diagonal of the mesh (" +
      Format(distance / diagonal) + ")");
  ok &= Check(std::abs(distance - run.FilterDistance) <= 1e-6 * diagonal,
    what + ": the filter's ObjectDistance agrees with vtkCellLocator");
  const double shift[3] = { 0.1 * diagonal, -0.05 * diagonal, 0.2 * diagonal };
  ok &= ffdtest::CheckBindAndDeform(mesh, object, shift, what);
  return ok;
}

/// The Utah teapot (lid, body, spout and handle, open pieces): EXIT_SUCCESS, EXIT_FAILURE or
/// VTK_SKIP_RETURN_CODE (no file).
int TeapotCases(ffdtest::MessageObserver* observer)
{
  const std::string teapotFile = ffdtest::SharedDataFile("teapot.obj");
  if (teapotFile.empty())
  {
    return VTK_SKIP_RETURN_CODE;
  }
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(teapotFile.c_str());
  reader->Update();
  vtkPolyData* teapot = reader->GetOutput();
  // At alpha 0.05 the handle's hole is closed over (genus 0); at 0.03 it stays (genus 1).
  bool ok =
    CheckAutoMesh(AutoControl(teapot, 200, false, observer), teapot, 200, 1, 2, 0.1, "teapot");
  ok &= CheckAutoMesh(
    AutoControl(teapot, 200, false, observer, 0.03), teapot, 200, 1, 0, 0.1, "teapot, alpha 0.03");
  ok &= CheckAutoMesh(
    AutoControl(teapot, 40, false, observer), teapot, 40, 1, 2, 0.15, "teapot, 40 vertices");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

int TestFFDAutoControlMesh(int argc, char* argv[])
{
  bool ok = true;
  vtkNew<ffdtest::MessageObserver> observer;
  if (ffdtest::SharedDataCases(argc, argv))
  {
    return TeapotCases(observer);
  }

  // Three separate pieces in a row: two spheres and a box between them, gaps (0.8 and 0.9)
  // wider than alpha plus twice the offset (0.07 x a diagonal of 5.3); united, they wrap to
  // one genus-0 surface.
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(2.0, 0.0, 0.0);
  cube->SetXLength(1.2);
  cube->SetYLength(0.6);
  cube->SetZLength(0.8);
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(Sphere(0.6, 0.0, 0.0, 0.0, 24));
  append->AddInputData(Sphere(0.5, 4.0, 0.0, 0.0, 24));
  append->AddInputConnection(cube->GetOutputPort());
  append->Update();
  vtkPolyData* pieces = append->GetOutput();
  ok &= CheckAutoMesh(
    AutoControl(pieces, 150, false, observer), pieces, 150, 3, 6, 0.05, "three pieces");
  ok &= CheckAutoMesh(AutoControl(pieces, 150, true, observer), pieces, 150, 1, 2, 0.15,
    "three pieces, single component");

  // The same points without cells, and as a tetrahedral volume mesh.
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(pieces->GetPoints());
  ok &=
    CheckAutoMesh(AutoControl(cloud, 100, true, observer), cloud, 100, 1, 2, 0.15, "point cloud");
  vtkNew<vtkDelaunay3D> delaunay;
  delaunay->SetInputData(Sphere(1.0, 0.0, 0.0, 0.0, 16));
  delaunay->Update();
  vtkUnstructuredGrid* volume = delaunay->GetOutput();
  ok &= Check(volume->GetNumberOfCells() > 100, "volume mesh: a tetrahedral grid");
  ok &=
    CheckAutoMesh(AutoControl(volume, 60, false, observer), volume, 60, 1, 2, 0.05, "volume mesh");

  // A 100k-triangle object: timing only.
  auto big = Sphere(1.0, 0.0, 0.0, 0.0, 225);
  const Run bigRun = AutoControl(big, 200, false, observer);
  std::cout << "100k-triangle sphere (" << big->GetNumberOfCells()
            << " triangles): " << bigRun.Mesh->GetNumberOfPoints() << " vertices in "
            << bigRun.Seconds << " s" << std::endl;
  ok &= Check(
    bigRun.Status == 1 && bigRun.Mesh->GetNumberOfPoints() <= 200, "100k-triangle sphere: done");

  // Bad input.
  Run bad = AutoControl(pieces, 3, false, observer);
  ok &= Check(bad.Status == 0 && observer->ErrorSays("TargetVertexCount is 3") &&
      bad.Mesh->GetNumberOfPoints() == 0,
    "target 3: an error naming the count, empty output");
  auto nan = vtkSmartPointer<vtkPolyData>::New();
  nan->DeepCopy(pieces);
  nan->GetPoints()->SetPoint(7, 0.0, std::numeric_limits<double>::infinity(), 0.0);
  bad = AutoControl(nan, 100, false, observer);
  ok &= Check(bad.Status == 0 && observer->ErrorSays("non-finite") &&
      observer->ErrorSays("point 7") && bad.Mesh->GetNumberOfPoints() == 0,
    "infinite coordinate: an error naming the point, empty output");
  vtkNew<vtkPolyData> empty;
  const Run none = AutoControl(empty, 100, false, observer);
  ok &= Check(none.Status == 1 && observer->Errors.empty() && none.Mesh->GetNumberOfPoints() == 0,
    "empty object: empty output, no error");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
