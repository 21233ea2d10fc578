// SPDX-License-Identifier: BSD-3-Clause
// Renders a rounded box bent by a box control mesh (Catmull-Clark, level 3, the top of the
// control mesh sheared sideways, quadratically in height) with the moved control mesh as a
// wireframe, and compares the picture with Testing/Data/Baseline/TestFFDRender.png. The object
// follows the control surface closely (the surface itself, shrunk by 5 %), the setting the
// paper's nearest-point rule is made for; an object deep inside a box tears at the box's medial
// axis under this rule. The geometry is checked numerically by the other tests; this one
// proves the chain renders.

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"
#include "vtkTrivialProducer.h"

#include <cstdlib>

namespace
{
vtkSmartPointer<vtkPolyData> BentControl(vtkPolyData* control)
{
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(control);
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    p[0] += 0.175 * (p[2] + 1.0) * (p[2] + 1.0);
    moved->GetPoints()->SetPoint(i, p);
  }
  return moved;
}

/// The control mesh's own surface, shrunk by 5 % about its centre.
vtkSmartPointer<vtkPolyData> RoundedBox(vtkPolyData* control)
{
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(control);
  surface->SetSchemeToCatmullClark();
  vtkNew<vtkTransform> shrink;
  shrink->Scale(0.95, 0.95, 0.95);
  vtkNew<vtkTransformFilter> transform;
  transform->SetInputConnection(surface->GetOutputPort());
  transform->SetTransform(shrink);
  transform->Update();
  return vtkPolyData::SafeDownCast(transform->GetOutput());
}

vtkNew<vtkActor> MakeActor(vtkAlgorithm* source, const double color[3], bool wireframe)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color[0], color[1], color[2]);
  if (wireframe)
  {
    actor->GetProperty()->SetRepresentationToWireframe();
    actor->GetProperty()->SetLineWidth(1.5);
    actor->GetProperty()->LightingOff();
  }
  return actor;
}
}

int TestFFDRender(int argc, char* argv[])
{
  auto control = ffdtest::MakeBox(2, 1.2);
  auto movedControl = BentControl(control);
  auto object = RoundedBox(control);

  vtkNew<vtkFFDControlSurface> rest, moved;
  rest->SetInputData(control);
  rest->SetSchemeToCatmullClark();
  moved->SetInputData(movedControl);
  moved->SetSchemeToCatmullClark();
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(rest->GetOutputPort());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(moved->GetOutputPort());

  // The object's Normals passed through unchanged; shade with normals of the moved geometry.
  vtkNew<vtkPolyDataNormals> shading;
  shading->SetInputConnection(deform->GetOutputPort());
  shading->SplittingOff();
  vtkNew<vtkTrivialProducer> cage;
  cage->SetOutput(movedControl);
  const double objectColor[3] = { 0.85, 0.55, 0.3 }, cageColor[3] = { 0.2, 0.3, 0.8 };
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(MakeActor(shading, objectColor, false));
  renderer->AddActor(MakeActor(cage, cageColor, true));
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  renderer->GetActiveCamera()->SetPosition(1.0, -6.0, 2.5);
  renderer->GetActiveCamera()->SetFocalPoint(0.4, 0.0, 0.0);
  renderer->GetActiveCamera()->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  window->Render();

  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
