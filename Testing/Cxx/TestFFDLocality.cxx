// Locality: moving one control vertex leaves bit-identical (to the deformation with the unmoved
// control mesh) every object point bound to a triangle outside that vertex's support (triangles
// whose corners and corner normals did not change), and moves the points bound inside it. The
// support must also be a real part of the surface, not all of it. Loop and Catmull-Clark, on a
// 4x4-per-side box.

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"

#include <cstdlib>

namespace
{
bool SameTuple(vtkDataArray* a, vtkDataArray* b, vtkIdType i)
{
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    if (a->GetComponent(i, c) != b->GetComponent(i, c))
    {
      return false;
    }
  }
  return true;
}

/// Triangles of `rest` whose corners and corner normals are bitwise the same in `moved`.
std::vector<bool> UntouchedTriangles(vtkPolyData* rest, vtkPolyData* moved)
{
  vtkDataArray* restNormals = rest->GetPointData()->GetArray("Normals");
  vtkDataArray* movedNormals = moved->GetPointData()->GetArray("Normals");
  std::vector<bool> untouched(rest->GetNumberOfCells(), true);
  for (vtkIdType t = 0; t < rest->GetNumberOfCells(); ++t)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    rest->GetCellPoints(t, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      untouched[t] = untouched[t] &&
        SameTuple(rest->GetPoints()->GetData(), moved->GetPoints()->GetData(), ids[k]) &&
        SameTuple(restNormals, movedNormals, ids[k]);
    }
  }
  return untouched;
}

bool CheckScheme(int scheme)
{
  auto control = ffdtest::MakeBox(4);
  auto movedControl = vtkSmartPointer<vtkPolyData>::New();
  movedControl->DeepCopy(control);
  double p[3];
  movedControl->GetPoint(0, p);
  movedControl->GetPoints()->SetPoint(0, p[0] + 0.3, p[1] - 0.2, p[2] + 0.4);

  auto object = ffdtest::MakePointShells({ 0.3, 0.7, 0.95, 1.2 }, 2000, 1.0);
  vtkNew<vtkFFDControlSurface> rest, moved;
  rest->SetInputData(control);
  rest->SetScheme(scheme);
  moved->SetInputData(movedControl);
  moved->SetScheme(scheme);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(rest->GetOutputPort());
  vtkNew<vtkFFDDeform> deform, identity;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(moved->GetOutputPort());
  deform->Update();
  identity->SetInputConnection(bind->GetOutputPort());
  identity->SetSurfaceConnection(rest->GetOutputPort());
  identity->Update();
  rest->Update();
  moved->Update();

  const auto untouched = UntouchedTriangles(rest->GetOutput(), moved->GetOutput());
  const auto* triangle =
    vtkIdTypeArray::SafeDownCast(bind->GetOutput()->GetPointData()->GetArray("FFDTriangle"));
  vtkDataArray* before = identity->GetOutput()->GetPoints()->GetData();
  vtkDataArray* after = deform->GetOutput()->GetPoints()->GetData();
  vtkIdType outside = 0, outsideMoved = 0, inside = 0, insideMoved = 0;
  for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    const bool still = SameTuple(before, after, i);
    if (untouched[triangle->GetValue(i)])
    {
      ++outside;
      outsideMoved += still ? 0 : 1;
    }
    else
    {
      ++inside;
      insideMoved += still ? 0 : 1;
    }
  }
  vtkIdType supportTriangles = 0;
  for (bool u : untouched)
  {
    supportTriangles += u ? 0 : 1;
  }
  const std::string name = vtkFFDControlSurface::GetSchemeName(scheme);
  bool ok = ffdtest::Check(outsideMoved == 0 && outside > 0,
    name + ": " + std::to_string(outside) + " points outside the support, " +
      std::to_string(outsideMoved) + " of them moved (must be 0)");
  ok &= ffdtest::Check(inside > 0 && insideMoved == inside,
    name + ": " + std::to_string(inside) + " points inside the support, " +
      std::to_string(insideMoved) + " of them moved (must be all)");
  ok &= ffdtest::Check(4 * supportTriangles < static_cast<vtkIdType>(untouched.size()),
    name + ": the support is " + std::to_string(supportTriangles) + " of " +
      std::to_string(untouched.size()) + " triangles (must be under a quarter)");
  return ok;
}
}

int TestFFDLocality(int, char*[])
{
  const bool loop = CheckScheme(vtkFFDControlSurface::LOOP);
  const bool catmullClark = CheckScheme(vtkFFDControlSurface::CATMULL_CLARK);
  return loop && catmullClark ? EXIT_SUCCESS : EXIT_FAILURE;
}
