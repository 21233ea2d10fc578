// SPDX-License-Identifier: BSD-3-Clause
// Rigid motion: rotating and translating the control mesh moves the object by the same motion,
// within 1e-7 of the object's diagonal, near the origin and 1e6 away from it, for every scheme
// (Loop, Catmull-Clark, Doo-Sabin, Modified Butterfly, and Loop and Catmull-Clark with Limit).
// Points inside, outside and far from the control surface are all checked.

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <cstdlib>

namespace
{
using ffdtest::Transformed;

double RigidError(
  vtkPolyData* control, vtkPointSet* object, vtkTransform* motion, const ffdtest::Setting& setting)
{
  vtkNew<vtkFFDControlSurface> rest, moved;
  rest->SetInputData(control);
  rest->SetScheme(setting.Scheme);
  rest->SetLimit(setting.Limit);
  auto movedControl = Transformed(control, motion);
  moved->SetInputData(movedControl);
  moved->SetScheme(setting.Scheme);
  moved->SetLimit(setting.Limit);
  vtkNew<vtkFFDBind> bind;
  // The volume default on a coarse grid: rigid motions are exact at any resolution, and the
  // test also runs under ASan.
  bind->SetVolumeResolution(16);
  bind->SetInputData(object);
  bind->SetSurfaceConnection(rest->GetOutputPort());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(moved->GetOutputPort());
  deform->Update();
  auto expected = Transformed(object, motion);
  return ffdtest::MaxDistance(expected, deform->GetOutput()) / ffdtest::Diagonal(object);
}
}

int TestFFDRigidMotion(int, char*[])
{
  bool ok = true;
  for (double offset : { 0.0, 1e6 })
  {
    // The scene sits at `offset`: control mesh and object alike, in double precision.
    vtkNew<vtkTransform> place;
    place->Translate(offset, -0.5 * offset, 0.25 * offset);
    vtkSmartPointer<vtkPolyData> control =
      vtkPolyData::SafeDownCast(Transformed(ffdtest::MakeBox(2), place));
    auto object =
      Transformed(ffdtest::MakePointShells({ 0.2, 0.5, 0.9, 1.3, 4.0 }, 300, 1.0), place);

    vtkNew<vtkTransform> motion;
    motion->PostMultiply();
    motion->Translate(-offset, 0.5 * offset, -0.25 * offset);
    motion->RotateWXYZ(37.0, 1.0, 2.0, 3.0);
    motion->Translate(offset + 3.0, -0.5 * offset - 1.0, 0.25 * offset + 2.0);
    for (const ffdtest::Setting& setting : ffdtest::AllSettings)
    {
      const double error = RigidError(control, object, motion, setting);
      ok &= ffdtest::Check(error < 1e-7,
        setting.Name() + " at offset " + ffdtest::Format(offset) +
          ": rigid-motion error / diagonal " + ffdtest::Format(error));
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
