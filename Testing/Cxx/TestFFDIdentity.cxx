// SPDX-License-Identifier: BSD-3-Clause
// Identity: an unmoved control mesh gives every object point back, within 1e-9 of the object's
// bounding-box diagonal, for points on, inside, outside and far from the surface, with every
// scheme (Loop, Catmull-Clark, Doo-Sabin, Modified Butterfly, and Loop and Catmull-Clark with
// Limit) at levels 1 to 4 (1 and 2 with --small), on closed and open control meshes. Also: the
// output keeps the object's type, cells and arrays.

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkCellType.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace
{
/// Points on the surface itself: every vertex and one interior point per triangle.
vtkSmartPointer<vtkPolyData> PointsOnSurface(vtkPolyData* surface)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    points->InsertNextPoint(surface->GetPoint(i));
  }
  for (vtkIdType t = 0; t < surface->GetNumberOfCells(); ++t)
  {
    double a[3], b[3], c[3];
    vtkIdType npts;
    const vtkIdType* ids;
    surface->GetCellPoints(t, npts, ids);
    surface->GetPoint(ids[0], a);
    surface->GetPoint(ids[1], b);
    surface->GetPoint(ids[2], c);
    points->InsertNextPoint(0.2 * a[0] + 0.3 * b[0] + 0.5 * c[0],
      0.2 * a[1] + 0.3 * b[1] + 0.5 * c[1], 0.2 * a[2] + 0.3 * b[2] + 0.5 * c[2]);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

double IdentityError(
  vtkPolyData* control, vtkPointSet* object, const ffdtest::Setting& setting, int level)
{
  auto surface = ffdtest::MakeSurface(control, setting, level);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  // The default volume binding on a coarse grid: identity is exact at any resolution, and the
  // test also runs under valgrind.
  bind->SetVolumeResolution(16);
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(surface->GetOutputPort());
  deform->Update();
  return ffdtest::MaxDistance(object, deform->GetOutput()) / ffdtest::Diagonal(object);
}

bool CheckControlMesh(const char* name, vtkPolyData* control, int maximumLevel)
{
  bool ok = true;
  for (const ffdtest::Setting& setting : ffdtest::AllSettings)
  {
    for (int level = 1; level <= maximumLevel; ++level)
    {
      auto surface = ffdtest::MakeSurface(control, setting, level);
      auto onSurface = PointsOnSurface(surface->GetOutput());
      auto around = ffdtest::MakePointShells({ 0.3, 0.6, 0.95, 1.5, 3.0, 100.0 }, 200, 1.0);
      const bool made = surface->GetOutput()->GetNumberOfPolys() > 0;
      const double errorOn = IdentityError(control, onSurface, setting, level);
      const double errorAround = IdentityError(control, around, setting, level);
      ok &= ffdtest::Check(made && errorOn < 1e-9 && errorAround < 1e-9,
        std::string(name) + " " + setting.Name() + " level " + std::to_string(level) +
          ": identity error / diagonal " + ffdtest::Format(errorOn) + " (on the surface), " +
          ffdtest::Format(errorAround) + " (inside, outside, far)");
    }
  }
  return ok;
}

/// An unstructured grid of two tetrahedra with a point array: type, cells and arrays survive.
bool CheckPassThrough(vtkPolyData* control)
{
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  const double xyz[5][3] = { { 0, 0, 0 }, { 0.5, 0, 0 }, { 0, 0.5, 0 }, { 0, 0, 0.5 },
    { 0.4, 0.4, 0.4 } };
  for (const auto& p : xyz)
  {
    points->InsertNextPoint(p);
  }
  grid->SetPoints(points);
  const vtkIdType tet1[4] = { 0, 1, 2, 3 }, tet2[4] = { 1, 2, 3, 4 };
  grid->InsertNextCell(VTK_TETRA, 4, tet1);
  grid->InsertNextCell(VTK_TETRA, 4, tet2);
  vtkNew<vtkIntArray> tag;
  tag->SetName("Tag");
  for (int i = 0; i < 5; ++i)
  {
    tag->InsertNextValue(10 * i);
  }
  grid->GetPointData()->AddArray(tag);

  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(control);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(grid);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(surface->GetOutputPort());
  deform->Update();
  auto* output = vtkUnstructuredGrid::SafeDownCast(deform->GetOutput());
  auto* outputTag =
    output ? vtkIntArray::SafeDownCast(output->GetPointData()->GetArray("Tag")) : nullptr;
  return ffdtest::Check(output && output->GetNumberOfCells() == 2 &&
      output->GetCellType(1) == VTK_TETRA && outputTag && outputTag->GetValue(4) == 40 &&
      output->GetPointData()->GetArray("FFDVolumeRest"),
    "an unstructured grid stays one, with its cells and point arrays");
}
}

int TestFFDIdentity(int argc, char* argv[])
{
  // --small: levels 1 and 2 only (every code path, a quarter of the points), for valgrind.
  const bool small = std::find(argv + 1, argv + argc, std::string("--small")) != argv + argc;
  const int maximumLevel = small ? 2 : 4;
  auto cube = ffdtest::MakeCube();
  auto box = ffdtest::MakeBox(2);
  // An open control mesh: the cube without its top face (a boundary loop of 4 edges).
  auto openCube = ffdtest::MakeCube();
  openCube->GetPolys()->Initialize();
  const vtkIdType faces[5][4] = { { 0, 2, 3, 1 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  for (const auto& face : faces)
  {
    openCube->GetPolys()->InsertNextCell(4, face);
  }
  bool ok = CheckControlMesh("cube", cube, maximumLevel);
  ok &= CheckControlMesh("box 2x2", box, maximumLevel);
  ok &= CheckControlMesh("open cube", openCube, maximumLevel);
  ok &= CheckPassThrough(cube);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
