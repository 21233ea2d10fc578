// SPDX-License-Identifier: BSD-3-Clause
// Limit binding (issue 20): with Limit on, Loop and Catmull-Clark bind to the exact limit
// surface, so the deformation is smooth where the facet binding kinks.
// - The segment of the issue: 4,000 points on a straight segment 0.55 below the top of the
//   98-point Catmull-Clark box, the top bent by z += 0.4 cos(1.3 x), level 3. The largest second
//   difference |p''| of the deformed segment is within 3 times vtkDeformPointSet's on the same
//   segment, grows at most 1.2 times with 4 times finer sampling, and the largest turn between
//   neighbouring samples is within 3 times the median turn; the facet binding (Limit off) on the
//   same segment must fail all three bounds, so the measure is shown to see kinks.
// - The binding is the limit one (arrays FFDLimitPatch, FFDLimitParameter, FFDLimitLocal; 48
//   bytes a point) and points on the limit surface stay on the moved limit surface: the rest
//   surface's vertices (exact limit points) move to the moved surface's vertices.
// - Identity (1e-9 of the diagonal) and rigid motion (1e-7) on control meshes with
//   extraordinary vertices of valence 3 and 5, closed and open.

#include "FFDTestSegment.h"
#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDeformPointSet.h"
#include "vtkPointData.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

namespace
{
using ffdsegment::Bent;
using ffdsegment::Measure;
using ffdsegment::Segment;
using ffdsegment::Smoothness;
using ffdsegment::Top;

vtkSmartPointer<vtkPointSet> DeformFFD(vtkPolyData* control, vtkPolyData* moved,
  vtkPointSet* object, bool limit, int level = 3, int scheme = vtkFFDControlSurface::CATMULL_CLARK)
{
  const ffdtest::Setting setting{ scheme, limit };
  auto rest = ffdtest::MakeSurface(control, setting, level);
  auto movedSurface = ffdtest::MakeSurface(moved, setting, level);
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: the limit placement is measured here
  bind->SetInputData(object);
  bind->SetSurfaceConnection(rest->GetOutputPort());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(movedSurface->GetOutputPort());
  deform->Update();
  return deform->GetOutput();
}

vtkSmartPointer<vtkPointSet> DeformCage(
  vtkPolyData* control, vtkPolyData* moved, vtkPointSet* object)
{
  // vtkDeformPointSet wants a closed triangle cage: the control mesh split by connectivity.
  auto cage = ffdtest::FanTriangulated(control);
  vtkNew<vtkDeformPointSet> deform;
  deform->SetInputData(object);
  deform->SetControlMeshData(cage);
  deform->Update(); // weights from the rest cage
  cage->GetPoints()->DeepCopy(ffdtest::FanTriangulated(moved)->GetPoints());
  cage->Modified();
  deform->Update();
  return deform->GetOutput();
}

bool TestSegment()
{
  auto box = ffdtest::MakeBox(4, Top);
  auto bent = Bent(box);
  bool ok = ffdtest::Check(box->GetNumberOfPoints() == 98, "the box has 98 control points");
  Smoothness limit[2], facet[2], cage;
  const int samples[2] = { 4000, 16000 };
  for (int r = 0; r < 2; ++r)
  {
    auto segment = Segment(samples[r]);
    const double spacing = ffdsegment::Spacing(samples[r]);
    limit[r] = Measure(DeformFFD(box, bent, segment, true), spacing);
    facet[r] = Measure(DeformFFD(box, bent, segment, false), spacing);
    if (r == 0)
    {
      cage = Measure(DeformCage(box, bent, segment), spacing);
    }
  }
  auto print = [](const char* name, const Smoothness& s, const Smoothness& fine)
  {
    std::cout << "  " << name << ": largest |p''| " << s.SecondDifference << " (x"
              << fine.SecondDifference / s.SecondDifference
              << " at 4x finer sampling), largest turn " << s.LargestTurn << " deg, median turn "
              << s.MedianTurn << " deg (ratio " << s.LargestTurn / s.MedianTurn << ")\n";
  };
  std::cout << "Segment of issue 20 (4,000 and 16,000 samples, Catmull-Clark level 3):\n";
  print("limit binding", limit[0], limit[1]);
  print("facet binding (Limit off)", facet[0], facet[1]);
  std::cout << "  vtkDeformPointSet: largest |p''| " << cage.SecondDifference << ", largest turn "
            << cage.LargestTurn << " deg, median turn " << cage.MedianTurn << " deg\n";
  ok &= ffdtest::Check(limit[0].SecondDifference <= 3.0 * cage.SecondDifference,
    "limit |p''| " + ffdtest::Format(limit[0].SecondDifference) +
      " within 3x vtkDeformPointSet's " + ffdtest::Format(cage.SecondDifference));
  ok &= ffdtest::Check(limit[1].SecondDifference <= 1.2 * limit[0].SecondDifference,
    "limit |p''| grows " + ffdtest::Format(limit[1].SecondDifference / limit[0].SecondDifference) +
      "x with 4x finer sampling (at most 1.2x)");
  ok &= ffdtest::Check(limit[0].LargestTurn <= 3.0 * limit[0].MedianTurn,
    "limit largest turn " + ffdtest::Format(limit[0].LargestTurn) + " within 3x the median " +
      ffdtest::Format(limit[0].MedianTurn));
  // The measure must tell the two apart: the facet binding kinks at the facets' edges, so it
  // fails each of the three bounds the limit binding meets (measured: 175 against 0.32, 5.3x,
  // 711x); a measure blind to kinks would pass it too.
  ok &= ffdtest::Check(facet[0].SecondDifference > 3.0 * cage.SecondDifference &&
      facet[1].SecondDifference > 1.2 * facet[0].SecondDifference &&
      facet[0].LargestTurn > 3.0 * facet[0].MedianTurn,
    "the measure sees the facet binding's kinks: |p''| " +
      ffdtest::Format(facet[0].SecondDifference) + ", growth " +
      ffdtest::Format(facet[1].SecondDifference / facet[0].SecondDifference) + "x, turn ratio " +
      ffdtest::Format(facet[0].LargestTurn / facet[0].MedianTurn) + " (each over its bound)");
  return ok;
}

/// The control mesh as `scheme` refines it: Loop is given triangles.
vtkSmartPointer<vtkPolyData> ForScheme(vtkPolyData* control, int scheme)
{
  return scheme == vtkFFDControlSurface::LOOP ? ffdtest::FanTriangulated(control)
                                              : vtkSmartPointer<vtkPolyData>(control);
}

/// The rest limit surface's vertices, bound, move onto the moved limit surface's vertices; the
/// binding is the limit one.
bool TestLimitPointsStay()
{
  bool ok = true;
  auto box = ffdtest::MakeBox(3, Top);
  for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK })
  {
    const ffdtest::Setting setting{ scheme, true };
    auto control = ForScheme(box, scheme);
    auto moved = ForScheme(Bent(box), scheme);
    auto rest = ffdtest::MakeSurface(control, setting, 3);
    auto movedSurface = ffdtest::MakeSurface(moved, setting, 3);
    auto object = vtkSmartPointer<vtkPolyData>::New();
    object->SetPoints(rest->GetOutput()->GetPoints());
    // The deformed object carries its binding's arrays.
    auto deformed = DeformFFD(control, moved, object, true, 3, scheme);
    vtkPointData* arrays = deformed->GetPointData();
    int bytes = 0;
    for (const char* name : { "FFDLimitPatch", "FFDLimitParameter", "FFDLimitLocal" })
    {
      vtkDataArray* array = arrays->GetArray(name);
      bytes += array ? array->GetNumberOfComponents() * array->GetDataTypeSize() : 0;
    }
    ok &= ffdtest::Check(bytes == 48 && !arrays->GetArray("FFDTriangle"),
      setting.Name() + ": a limit binding of " + std::to_string(bytes) + " bytes a point");
    const double error =
      ffdtest::MaxDistance(deformed, movedSurface->GetOutput()) / ffdtest::Diagonal(object);
    ok &= ffdtest::Check(error < 1e-6,
      setting.Name() + ": limit points move onto the moved limit surface, error / diagonal " +
        ffdtest::Format(error));
  }
  return ok;
}

using ffdtest::Transformed;

/// Identity and rigid motion of limit bindings on meshes with extraordinary vertices of valence
/// 3 (box corners) and 5 (icosahedron), closed and open (the box without its top face).
bool TestIdentityAndRigid()
{
  auto openBox = ffdtest::MakeBox(3, Top);
  vtkNew<vtkCellArray> kept;
  for (vtkIdType c = 0; c < openBox->GetNumberOfCells(); ++c)
  {
    double center[3] = { 0.0, 0.0, 0.0 }, p[3];
    vtkIdType npts;
    const vtkIdType* ids;
    openBox->GetCellPoints(c, npts, ids);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      openBox->GetPoint(ids[k], p);
      center[2] += p[2] / npts;
    }
    if (center[2] < Top - 1e-9)
    {
      kept->InsertNextCell(npts, ids);
    }
  }
  openBox->SetPolys(kept);
  struct Mesh
  {
    const char* Name;
    vtkSmartPointer<vtkPolyData> Control;
  };
  const Mesh meshes[] = { { "icosahedron", ffdtest::MakeIcosahedron() }, { "open box", openBox } };
  vtkNew<vtkTransform> motion;
  motion->Translate(3.0, -1.0, 2.0);
  motion->RotateWXYZ(37.0, 1.0, 2.0, 3.0);
  bool ok = true;
  for (const Mesh& mesh : meshes)
  {
    auto object = ffdtest::MakePointShells({ 0.2, 0.5, 0.9, 1.3, 4.0 }, 300, 1.0);
    for (int scheme : { vtkFFDControlSurface::LOOP, vtkFFDControlSurface::CATMULL_CLARK })
    {
      const ffdtest::Setting setting{ scheme, true };
      auto control = ForScheme(mesh.Control, scheme);
      const double diagonal = ffdtest::Diagonal(object);
      const double identity =
        ffdtest::MaxDistance(object, DeformFFD(control, control, object, true, 2, scheme)) /
        diagonal;
      const vtkSmartPointer<vtkPointSet> moved = Transformed(control, motion);
      const double rigid =
        ffdtest::MaxDistance(Transformed(object, motion),
          DeformFFD(control, vtkPolyData::SafeDownCast(moved), object, true, 2, scheme)) /
        diagonal;
      const std::string name = std::string(mesh.Name) + " " + setting.Name();
      ok &= ffdtest::Check(
        identity < 1e-9, name + ": identity error / diagonal " + ffdtest::Format(identity));
      ok &= ffdtest::Check(
        rigid < 1e-7, name + ": rigid-motion error / diagonal " + ffdtest::Format(rigid));
    }
  }
  return ok;
}
}

int TestFFDLimitBinding(int, char*[])
{
  bool ok = TestSegment();
  ok &= TestLimitPointsStay();
  ok &= TestIdentityAndRigid();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
