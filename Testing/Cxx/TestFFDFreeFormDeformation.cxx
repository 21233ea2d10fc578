// SPDX-License-Identifier: BSD-3-Clause
// vtkFFDFreeFormDeformation, the one-step filter: for every scheme (and Limit), on a polygonal
// and an unstructured-grid object, its output equals bitwise the chain vtkFFDControlSurface ->
// vtkFFDBind -> vtkFFDDeform with the same settings, over several edits of the moved control
// mesh. It binds once while the object, the control mesh and the settings are unchanged
// (NumberOfBindings), and again when any of them changes. The output is the object with moved
// points: its cells and arrays, no binding arrays. No edit means no motion (the moved mesh is
// the control mesh: bitwise identity is not promised, a tolerance of 1e-12 of the size is).

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFFDFreeFormDeformation.h"
#include "vtkFFDMoveControlPoints.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"

#include <string>

namespace
{
using ffdtest::Check;

/// The volume default's grid here: what is compared does not depend on it, and a coarse one keeps
/// the test short under ASan.
constexpr int VolumeResolution = 16;

/// The chain of the three filters with `setting` at `level`, bound to `control`.
struct Chain
{
  vtkNew<vtkFFDControlSurface> Surface;
  vtkNew<vtkFFDBind> Bind;
  vtkNew<vtkFFDControlSurface> MovedSurface;
  vtkNew<vtkFFDDeform> Deform;

  Chain(vtkPointSet* object, vtkPolyData* control, vtkAlgorithm* moved,
    const ffdtest::Setting& setting, int level)
  {
    for (vtkFFDControlSurface* surface : { this->Surface.Get(), this->MovedSurface.Get() })
    {
      surface->SetScheme(setting.Scheme);
      surface->SetLimit(setting.Limit);
      surface->SetLevel(level);
    }
    this->Surface->SetInputData(control);
    this->Bind->SetVolumeResolution(VolumeResolution);
    this->Bind->SetInputData(object);
    this->Bind->SetSurfaceConnection(this->Surface->GetOutputPort());
    this->MovedSurface->SetInputConnection(moved->GetOutputPort());
    this->Deform->SetInputConnection(this->Bind->GetOutputPort());
    this->Deform->SetSurfaceConnection(this->MovedSurface->GetOutputPort());
  }
};

bool BitwiseSamePoints(vtkPointSet* a, vtkPointSet* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      return false;
    }
  }
  return true;
}

vtkSmartPointer<vtkPolyData> MakeSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.6);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  sphere->Update();
  auto object = vtkSmartPointer<vtkPolyData>::New();
  object->DeepCopy(sphere->GetOutput());
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    label->InsertNextValue(static_cast<int>(3 * i));
  }
  object->GetPointData()->AddArray(label);
  return object;
}

/// The sphere's points as an unstructured grid of vertices.
vtkSmartPointer<vtkUnstructuredGrid> MakePointCloud(vtkPolyData* sphere)
{
  auto cloud = vtkSmartPointer<vtkUnstructuredGrid>::New();
  cloud->SetPoints(sphere->GetPoints());
  cloud->Allocate(sphere->GetNumberOfPoints());
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    cloud->InsertNextCell(VTK_VERTEX, 1, &i);
  }
  return cloud;
}

/// Edits of the moved mesh: two corners lifted, then dragged further, then with a falloff.
void Edit(vtkFFDMoveControlPoints* move, int step)
{
  move->SetTranslation(0.1 * step, 0.35 * step, -0.05 * step);
  move->SetFalloffRadius(step == 3 ? 1.5 : 0.0);
}

bool TestEqualsChain(vtkPointSet* object, const ffdtest::Setting& setting, const std::string& what)
{
  bool ok = true;
  auto control = ffdtest::MakeBox(1);
  vtkNew<vtkFFDMoveControlPoints> move;
  move->SetInputData(control);
  move->AddPointId(2);
  move->AddPointId(6);
  const int level = 2;
  Chain chain(object, control, move, setting, level);
  vtkNew<vtkFFDFreeFormDeformation> ffd;
  ffd->SetVolumeResolution(VolumeResolution);
  ffd->SetInputData(object);
  ffd->SetControlMeshData(control);
  ffd->SetMovedControlMeshConnection(move->GetOutputPort());
  ffd->SetScheme(setting.Scheme);
  ffd->SetLimit(setting.Limit);
  ffd->SetLevel(level);
  bool same = true;
  for (int step = 1; step <= 3; ++step)
  {
    Edit(move, step);
    ffd->Update();
    chain.Deform->Update();
    same = same && BitwiseSamePoints(ffd->GetOutput(), chain.Deform->GetOutput());
  }
  const double moved = ffdtest::MaxDistance(ffd->GetOutput(), object);
  ok &= Check(same && moved > 0.05,
    what + ": three edits, each equal bitwise to the chain of the three filters (moved up to " +
      ffdtest::Format(moved) + ")");
  ok &= Check(ffd->GetNumberOfBindings() == 1,
    what + ": bound once for the three edits (" + std::to_string(ffd->GetNumberOfBindings()) +
      " bindings)");
  return ok;
}

bool TestOutputIsTheObject(vtkPolyData* object)
{
  bool ok = true;
  auto control = ffdtest::MakeBox(1);
  vtkNew<vtkFFDFreeFormDeformation> ffd;
  ffd->SetVolumeResolution(VolumeResolution);
  ffd->SetInputData(object);
  ffd->SetControlMeshData(control);
  ffd->SetMovedControlMeshData(control);
  ffd->Update();
  vtkPolyData* output = vtkPolyData::SafeDownCast(ffd->GetOutput());
  ok &= Check(output && output->GetNumberOfPolys() == object->GetNumberOfPolys() &&
      output->GetPolys()->GetData() == object->GetPolys()->GetData(),
    "the output is polygonal data with the object's cells (shared)");
  ok &= Check(output &&
      output->GetPointData()->GetNumberOfArrays() == object->GetPointData()->GetNumberOfArrays() &&
      output->GetPointData()->GetArray("Label") == object->GetPointData()->GetArray("Label") &&
      !output->GetPointData()->GetArray("FFDTriangle") &&
      !output->GetFieldData()->GetAbstractArray("FFDSignature"),
    "the output has the object's arrays and no binding arrays");
  const double still = ffdtest::MaxDistance(ffd->GetOutput(), object);
  ok &= Check(still <= 1e-12 * ffdtest::Diagonal(object),
    "the control mesh as the moved mesh: no motion (max " + ffdtest::Format(still) + ")");
  return ok;
}

bool TestRebindsOnChange(vtkPolyData* object)
{
  bool ok = true;
  auto control = ffdtest::MakeBox(1);
  vtkNew<vtkFFDMoveControlPoints> move;
  move->SetInputData(control);
  move->AddPointId(0);
  vtkNew<vtkFFDFreeFormDeformation> ffd;
  ffd->SetVolumeResolution(VolumeResolution);
  ffd->SetInputData(object);
  ffd->SetControlMeshData(control);
  ffd->SetMovedControlMeshConnection(move->GetOutputPort());
  ffd->Update();
  ffd->Update();
  ok &= Check(ffd->GetNumberOfBindings() == 1, "a repeated update binds nothing anew");
  ffd->SetLevel(2);
  ffd->Update();
  ok &= Check(ffd->GetNumberOfBindings() == 2, "a new level binds again");
  ffd->SetSchemeToCatmullClark();
  ffd->Update();
  ok &= Check(ffd->GetNumberOfBindings() == 3, "a new scheme binds again");
  object->GetPoints()->SetPoint(0, 0.0, 0.0, 0.7);
  object->Modified();
  ffd->Update();
  ok &= Check(ffd->GetNumberOfBindings() == 4, "a modified object binds again");
  control->GetPoints()->SetPoint(0, -1.1, -1.0, -1.0);
  control->Modified();
  ffd->Update();
  ok &= Check(ffd->GetNumberOfBindings() == 5, "a modified control mesh binds again");
  move->SetTranslation(0.0, 0.2, 0.0);
  ffd->Update();
  ok &= Check(ffd->GetNumberOfBindings() == 5, "a moved control point binds nothing anew");
  return ok;
}

bool TestEmptyObject()
{
  auto control = ffdtest::MakeBox(1);
  vtkNew<vtkPolyData> empty;
  vtkNew<ffdtest::MessageObserver> observer;
  vtkNew<vtkFFDFreeFormDeformation> ffd;
  ffd->SetVolumeResolution(VolumeResolution);
  observer->Watch(ffd);
  ffd->SetInputData(empty);
  ffd->SetControlMeshData(control);
  ffd->SetMovedControlMeshData(control);
  const int status = ffd->GetExecutive()->Update();
  return Check(
    status == 1 && observer->Errors.empty() && ffd->GetOutput()->GetNumberOfPoints() == 0,
    "an empty object: empty output, no error");
}
}

int TestFFDFreeFormDeformation(int, char*[])
{
  bool ok = true;
  auto sphere = MakeSphere();
  auto cloud = MakePointCloud(sphere);
  for (const ffdtest::Setting& setting : ffdtest::AllSettings)
  {
    ok &= TestEqualsChain(sphere, setting, setting.Name() + ", polygonal object");
  }
  ok &= TestEqualsChain(cloud, ffdtest::AllSettings[0], "Loop, unstructured-grid object");
  ok &= TestOutputIsTheObject(sphere);
  auto modifiable = MakeSphere();
  ok &= TestRebindsOnChange(modifiable);
  ok &= TestEmptyObject();
  return ok ? 0 : 1;
}
