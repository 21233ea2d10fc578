// SPDX-License-Identifier: BSD-3-Clause
// Renders a sphere bent through a Catmull-Clark control mesh (issue 20), shaded with a strong
// specular highlight: on the left bound to the facets of level 2 (Limit off), on the right to the
// exact limit surface (Limit on). The facet binding kinks the sphere along the level's facet
// edges, which the highlight shows as a grid of creases; the limit binding keeps it smooth. The
// control mesh is the 98-point box of 4 x 4 quads a side pushed out onto a sphere of radius 1.3
// around the object (extraordinary vertices of valence 3 at the cube's corners), bent by
// z += 0.3 cos(1.6 x). Compared with Testing/Data/Baseline/TestFFDLimitRender.png; the same
// picture is Documentation/limit-binding.png. The smoothness itself is measured by
// TestFFDLimitBinding.

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <cstdlib>

namespace
{
/// The box's points pushed out onto a sphere of `radius`.
vtkSmartPointer<vtkPolyData> SphericalBox(double radius)
{
  auto control = ffdtest::MakeBox(4);
  for (vtkIdType i = 0; i < control->GetNumberOfPoints(); ++i)
  {
    double p[3];
    control->GetPoint(i, p);
    const double scale = radius / vtkMath::Norm(p);
    control->GetPoints()->SetPoint(i, scale * p[0], scale * p[1], scale * p[2]);
  }
  return control;
}

vtkSmartPointer<vtkPolyData> Bent(vtkPolyData* control)
{
  auto bent = vtkSmartPointer<vtkPolyData>::New();
  bent->DeepCopy(control);
  for (vtkIdType i = 0; i < bent->GetNumberOfPoints(); ++i)
  {
    double p[3];
    bent->GetPoint(i, p);
    bent->GetPoints()->SetPoint(i, p[0], p[1], p[2] + 0.3 * std::cos(1.6 * p[0]));
  }
  return bent;
}

/// The renderer of the sphere deformed with Limit `limit`, in `viewport` of the window.
vtkSmartPointer<vtkRenderer> Deformed(vtkPolyData* control, vtkPolyData* moved, vtkPolyData* sphere,
  bool limit, const double viewport[4])
{
  vtkNew<vtkFFDControlSurface> rest, movedSurface;
  for (vtkFFDControlSurface* surface : { rest.Get(), movedSurface.Get() })
  {
    surface->SetSchemeToCatmullClark();
    surface->SetLevel(2);
    surface->SetLimit(limit);
  }
  rest->SetInputData(control);
  movedSurface->SetInputData(moved);
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: the limit placement is rendered here
  bind->SetInputData(sphere);
  bind->SetSurfaceConnection(rest->GetOutputPort());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(movedSurface->GetOutputPort());
  // Shade with the normals of the deformed geometry, not the sphere's own.
  vtkNew<vtkPolyDataNormals> shading;
  shading->SetInputConnection(deform->GetOutputPort());
  shading->SplittingOff();
  shading->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(shading->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(0.85, 0.35, 0.25);
  property->SetAmbient(0.15);
  property->SetDiffuse(0.7);
  property->SetSpecular(1.0);
  property->SetSpecularPower(40.0);
  property->SetInterpolationToPhong();
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  // Several lights: their highlights sweep across the facets' edges, where a kink shows.
  const double directions[4][3] = { { 2.0, -6.0, 3.0 }, { -3.0, -5.0, 1.0 }, { 4.0, -3.0, -1.0 },
    { 0.5, -4.0, 6.0 } };
  for (const auto& direction : directions)
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(direction[0], direction[1], direction[2]);
    light->SetFocalPoint(0.0, 0.0, 0.0);
    light->SetIntensity(0.45);
    renderer->AddLight(light);
  }
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(2.0, -6.0, 3.0);
  camera->SetFocalPoint(0.0, 0.0, 0.3);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Zoom(1.3);
  return renderer;
}
}

int TestFFDLimitRender(int argc, char* argv[])
{
  auto control = SphericalBox(1.3);
  auto moved = Bent(control);
  vtkNew<vtkSphereSource> source;
  source->SetRadius(0.75);
  source->SetThetaResolution(240);
  source->SetPhiResolution(120);
  source->Update();
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(source->GetOutput());
  sphere->GetPointData()->SetNormals(nullptr);

  const double left[4] = { 0.0, 0.0, 0.5, 1.0 }, right[4] = { 0.5, 0.0, 1.0, 1.0 };
  vtkNew<vtkRenderWindow> window;
  window->SetSize(900, 450);
  window->AddRenderer(Deformed(control, moved, sphere, false, left));
  window->AddRenderer(Deformed(control, moved, sphere, true, right));
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();

  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
