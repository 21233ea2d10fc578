// SPDX-License-Identifier: BSD-3-Clause
// Locality: moving one control vertex leaves bit-identical (to the deformation with the unmoved
// control mesh) every object point whose anchor does not depend on the edit, and moves every
// point whose anchor does. The support of the edit is the set of surface triangles whose corners
// or corner normals changed (bitwise); a point bound to such a triangle depends on the edit when
// a corner position changed (the frame U, V uses all three) or when a corner whose normal changed
// has a nonzero barycentric weight in the point's anchor (the interpolated normal W). A point
// anchored on the edge opposite the only changed corner, whose normal alone changed, depends on
// nothing that changed and must stay put: Modified Butterfly, whose weights have exact zeros,
// has such points at the rim of its support. Anchors whose weight on a changed normal is nonzero
// but below 1e-9 (rounding of an edge anchor) are counted apart and not checked.
// The support must also be a real part of the surface, not all of it (under a quarter of its
// triangles). Every scheme (Loop, Catmull-Clark, Doo-Sabin, Modified Butterfly, and Loop and
// Catmull-Clark with Limit), on a 4x4-per-side box: Butterfly's support is the widest (paper fig.
// 12), 2838 of 12288 triangles at the time of writing, still under a quarter at this size.
// With Limit the binding is on the exact limit patches (no triangles): there the points that
// move must be a real part of the object (some, under a quarter) and all near the edited
// vertex (their rest position within 2 of it, where the box is 3.46 across its diagonal: a
// limit patch reads the control points of its face's 2-ring).

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkDataArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"

#include "vtkMath.h"

#include <cmath>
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

enum Dependence
{
  INDEPENDENT,
  MARGINAL,
  DEPENDENT
};

/// Whether a point anchored in triangle `t` with barycentric `b` (weights of the first two
/// corners; the third has 1 - b0 - b1, as vtkFFDDeform computes it) depends on the edit.
Dependence Depends(vtkPolyData* rest, vtkPolyData* moved, vtkIdType t, const double b[2])
{
  vtkDataArray* restNormals = rest->GetPointData()->GetArray("Normals");
  vtkDataArray* movedNormals = moved->GetPointData()->GetArray("Normals");
  const double weights[3] = { b[0], b[1], 1.0 - b[0] - b[1] };
  vtkIdType npts;
  const vtkIdType* ids;
  rest->GetCellPoints(t, npts, ids);
  Dependence result = INDEPENDENT;
  for (vtkIdType k = 0; k < npts; ++k)
  {
    if (!SameTuple(rest->GetPoints()->GetData(), moved->GetPoints()->GetData(), ids[k]))
    {
      return DEPENDENT;
    }
    if (!SameTuple(restNormals, movedNormals, ids[k]) && weights[k] != 0.0)
    {
      if (std::abs(weights[k]) > 1e-9)
      {
        return DEPENDENT;
      }
      result = MARGINAL;
    }
  }
  return result;
}

/// The limit binding's locality: which points moved, and where they were.
bool CheckLimitLocality(const std::string& name, vtkPointSet* object, vtkDataArray* before,
  vtkDataArray* after, const double edited[3])
{
  vtkIdType movedPoints = 0, farMoved = 0;
  for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    if (!SameTuple(before, after, i))
    {
      ++movedPoints;
      double p[3];
      object->GetPoint(i, p);
      farMoved += std::sqrt(vtkMath::Distance2BetweenPoints(p, edited)) > 2.0 ? 1 : 0;
    }
  }
  bool ok = ffdtest::Check(movedPoints > 0 && 4 * movedPoints < object->GetNumberOfPoints(),
    name + ": " + std::to_string(movedPoints) + " of " +
      std::to_string(object->GetNumberOfPoints()) + " points moved (some, under a quarter)");
  ok &= ffdtest::Check(farMoved == 0,
    name + ": " + std::to_string(farMoved) +
      " points farther than 2 from the edit moved (must be 0)");
  return ok;
}

bool CheckScheme(const ffdtest::Setting& setting, int boxSize)
{
  auto control = ffdtest::MakeBox(boxSize);
  auto movedControl = vtkSmartPointer<vtkPolyData>::New();
  movedControl->DeepCopy(control);
  double p[3];
  movedControl->GetPoint(0, p);
  movedControl->GetPoints()->SetPoint(0, p[0] + 0.3, p[1] - 0.2, p[2] + 0.4);

  auto object = ffdtest::MakePointShells({ 0.3, 0.7, 0.95, 1.2 }, 2000, 1.0);
  vtkNew<vtkFFDControlSurface> rest, moved;
  rest->SetInputData(control);
  rest->SetScheme(setting.Scheme);
  rest->SetLimit(setting.Limit);
  moved->SetInputData(movedControl);
  moved->SetScheme(setting.Scheme);
  moved->SetLimit(setting.Limit);
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: the one whose locality is measured here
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

  const std::string name =
    setting.Name() + " on a " + std::to_string(boxSize) + "x" + std::to_string(boxSize) + " box";
  if (setting.Limit)
  {
    return CheckLimitLocality(name, object, identity->GetOutput()->GetPoints()->GetData(),
      deform->GetOutput()->GetPoints()->GetData(), p);
  }
  const auto untouched = UntouchedTriangles(rest->GetOutput(), moved->GetOutput());
  const auto* triangle =
    vtkIdTypeArray::SafeDownCast(bind->GetOutput()->GetPointData()->GetArray("FFDTriangle"));
  vtkDataArray* barycentric = bind->GetOutput()->GetPointData()->GetArray("FFDBarycentric");
  vtkDataArray* before = identity->GetOutput()->GetPoints()->GetData();
  vtkDataArray* after = deform->GetOutput()->GetPoints()->GetData();
  vtkIdType outside = 0, outsideMoved = 0, inside = 0, insideMoved = 0, rim = 0, marginal = 0;
  for (vtkIdType i = 0; i < object->GetNumberOfPoints(); ++i)
  {
    const bool still = SameTuple(before, after, i);
    const vtkIdType t = triangle->GetValue(i);
    double b[2];
    barycentric->GetTuple(i, b);
    const Dependence dependence =
      untouched[t] ? INDEPENDENT : Depends(rest->GetOutput(), moved->GetOutput(), t, b);
    if (dependence == INDEPENDENT)
    {
      ++outside;
      rim += untouched[t] ? 0 : 1;
      outsideMoved += still ? 0 : 1;
    }
    else if (dependence == DEPENDENT)
    {
      ++inside;
      insideMoved += still ? 0 : 1;
    }
    else
    {
      ++marginal;
    }
  }
  vtkIdType supportTriangles = 0;
  for (bool u : untouched)
  {
    supportTriangles += u ? 0 : 1;
  }
  bool ok = ffdtest::Check(outsideMoved == 0 && outside > 0,
    name + ": " + std::to_string(outside) + " points independent of the edit (" +
      std::to_string(rim) + " of them bound in the support through unchanged data), " +
      std::to_string(outsideMoved) + " of them moved (must be 0)");
  ok &= ffdtest::Check(inside > 0 && insideMoved == inside,
    name + ": " + std::to_string(inside) + " points depending on the edit, " +
      std::to_string(insideMoved) + " of them moved (must be all); " + std::to_string(marginal) +
      " with a weight below 1e-9 on a changed normal, not checked");
  ok &= ffdtest::Check(4 * supportTriangles < static_cast<vtkIdType>(untouched.size()),
    name + ": the support is " + std::to_string(supportTriangles) + " of " +
      std::to_string(untouched.size()) + " triangles (must be under a quarter)");
  return ok;
}
}

int TestFFDLocality(int, char*[])
{
  bool ok = true;
  ok &= CheckScheme({ vtkFFDControlSurface::LOOP, false }, 4);
  ok &= CheckScheme({ vtkFFDControlSurface::CATMULL_CLARK, false }, 4);
  ok &= CheckScheme({ vtkFFDControlSurface::DOO_SABIN, false }, 4);
  ok &= CheckScheme({ vtkFFDControlSurface::MODIFIED_BUTTERFLY, false }, 4);
  ok &= CheckScheme({ vtkFFDControlSurface::LOOP, true }, 4);
  ok &= CheckScheme({ vtkFFDControlSurface::CATMULL_CLARK, true }, 4);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
