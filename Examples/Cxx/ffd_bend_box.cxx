// SPDX-License-Identifier: BSD-3-Clause
// Bends a sphere with a box control mesh through SubdivisionFFD's three filters and prints how
// far the points moved. Built against an installed SubdivisionFFD (see CMakeLists.txt).

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <cstdlib>
#include <iostream>

int main()
{
  // A cube whose faces share their corners: the control mesh.
  vtkNew<vtkPolyData> control;
  vtkNew<vtkPoints> corners;
  for (int i = 0; i < 8; ++i)
  {
    corners->InsertNextPoint((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
  }
  const vtkIdType faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  vtkNew<vtkCellArray> quads;
  for (const auto& face : faces)
  {
    quads->InsertNextCell(4, face);
  }
  control->SetPoints(corners);
  control->SetPolys(quads);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.8);
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(control);
  surface->SetSchemeToCatmullClark();
  vtkNew<vtkFFDBind> bind;
  bind->SetInputConnection(sphere->GetOutputPort());
  bind->SetSurfaceConnection(surface->GetOutputPort());

  // Move the top four corners sideways: the moved control mesh.
  vtkNew<vtkPolyData> moved;
  moved->DeepCopy(control);
  for (vtkIdType i = 4; i < 8; ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    moved->GetPoints()->SetPoint(i, p[0] + 0.5, p[1], p[2]);
  }
  vtkNew<vtkFFDControlSurface> movedSurface;
  movedSurface->SetInputData(moved);
  movedSurface->SetSchemeToCatmullClark();
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(movedSurface->GetOutputPort());
  deform->Update();

  vtkPolyData* before = sphere->GetOutput();
  vtkPointSet* after = deform->GetOutput();
  double largest = 0.0;
  for (vtkIdType i = 0; i < before->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    before->GetPoint(i, p);
    after->GetPoint(i, q);
    largest = std::max(largest, std::sqrt(vtkMath::Distance2BetweenPoints(p, q)));
  }
  std::cout << "deformed " << after->GetNumberOfPoints() << " points; the largest move is "
            << largest << std::endl;
  return after->GetNumberOfPoints() == before->GetNumberOfPoints() && largest > 0.1 ? EXIT_SUCCESS
                                                                                    : EXIT_FAILURE;
}
