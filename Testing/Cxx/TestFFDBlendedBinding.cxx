// SPDX-License-Identifier: BSD-3-Clause
// Blended binding (vtkFFDBind::SetBindingModeToBlended, issue 15):
// - no tears (Cxx.TestFFDBlendedBinding.SharedData, skipped without spot): on the tear
//   measurement of FFDTestTears.h (spot in a loose 98-point box, the study's edit), the nearest
//   rule's largest edge
//   stretch grows with the object's refinement L0 -> L2 (it tears: x3.8 on spot), the blended
//   one's stays within 1.2x its L0 value, under 3.2 (99.9th percentile under 2.7), the targets
//   of issue 15. The edit's 20 % of the points break ties by point id (the study's numpy
//   argsort breaks them otherwise);
// - exactness: identity within 1e-9 and a rigid motion within 1e-7 of the diagonal, for every
//   scheme (and Limit), on a closed and an open control mesh, for points on, inside, outside
//   and far from the surface;
// - the arrays: K components, weights positive and summing to 1, unused slots last (-1, 0), no
//   more used anchors than K; a point binds the same alone as in the whole object (MPI pieces),
//   bitwise; and changing a blend setting binds anew, changing nothing binds nothing.

#include "FFDTestTears.h"
#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkTesting.h"

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkTransform.h"
#include "vtkTransformFilter.h"

#include <cstdlib>
#include <cstring>
#include <iostream>

namespace
{
using ffdtest::Check;
using ffdtest::Format;

using ffdtest::Transformed;

/// The object deformed from `control` to `moved`, blended, at `level`.
vtkSmartPointer<vtkPointSet> Blended(vtkPolyData* control, vtkPolyData* moved, vtkPointSet* object,
  const ffdtest::Setting& setting, int level)
{
  auto rest = ffdtest::MakeSurface(control, setting, level);
  auto after = ffdtest::MakeSurface(moved, setting, level);
  vtkNew<vtkFFDBind> bind;
  bind->SetInputData(object);
  bind->SetSurfaceConnection(rest->GetOutputPort());
  bind->SetBindingModeToBlended();
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(after->GetOutputPort());
  deform->Update();
  return deform->GetOutput();
}

bool CheckExactness(const char* name, vtkPolyData* control)
{
  auto object = ffdtest::MakePointShells({ 0.2, 0.5, 0.9, 1.3, 4.0, 100.0 }, 150, 1.0);
  vtkNew<vtkTransform> motion;
  motion->RotateWXYZ(37.0, 1.0, 2.0, 3.0);
  motion->Translate(3.0, -1.0, 2.0);
  auto moved = Transformed(control, motion);
  auto* movedControl = vtkPolyData::SafeDownCast(moved);
  auto expected = Transformed(object, motion);
  bool ok = true;
  for (const ffdtest::Setting& setting : ffdtest::AllSettings)
  {
    for (int level : { 1, 3 })
    {
      const double diagonal = ffdtest::Diagonal(object);
      auto same = Blended(control, control, object, setting, level);
      auto rigid = Blended(control, movedControl, object, setting, level);
      const double identity = ffdtest::MaxDistance(object, same) / diagonal;
      const double rigidError = ffdtest::MaxDistance(expected, rigid) / diagonal;
      ok &= Check(identity < 1e-9 && rigidError < 1e-7,
        std::string(name) + " " + setting.Name() + " level " + std::to_string(level) +
          ", blended: identity error / diagonal " + Format(identity) + ", rigid " +
          Format(rigidError));
    }
  }
  return ok;
}

/// The blended arrays of `bound` hold what vtkFFDBind promises.
bool CheckArrays(vtkPointSet* bound, int anchors)
{
  auto* triangle =
    vtkIdTypeArray::SafeDownCast(bound->GetPointData()->GetArray("FFDBlendTriangle"));
  auto* weight = vtkDoubleArray::SafeDownCast(bound->GetPointData()->GetArray("FFDBlendWeight"));
  auto* barycentric = bound->GetPointData()->GetArray("FFDBlendBarycentric");
  auto* local = bound->GetPointData()->GetArray("FFDBlendLocal");
  if (!Check(triangle && weight && barycentric && local &&
          triangle->GetNumberOfComponents() == anchors &&
          weight->GetNumberOfComponents() == anchors &&
          barycentric->GetNumberOfComponents() == 2 * anchors &&
          local->GetNumberOfComponents() == 3 * anchors &&
          !bound->GetPointData()->GetArray("FFDTriangle"),
        "blended arrays with " + std::to_string(anchors) + " slots, and no nearest arrays"))
  {
    return false;
  }
  vtkIdType bad = 0;
  for (vtkIdType i = 0; i < bound->GetNumberOfPoints(); ++i)
  {
    double sum = 0.0;
    bool ended = false;
    for (int j = 0; j < anchors; ++j)
    {
      const vtkIdType t = triangle->GetTypedComponent(i, j);
      const double w = weight->GetTypedComponent(i, j);
      ended |= t < 0;
      bad += ended ? (t != -1 || w != 0.0) : !(w > 0.0);
      sum += w;
    }
    bad += std::abs(sum - 1.0) > 1e-12 || triangle->GetTypedComponent(i, 0) < 0;
  }
  return Check(bad == 0,
    "weights positive and summing to 1, unused slots last: " + std::to_string(bad) + " faults");
}

bool SameValues(vtkDataArray* a, vtkDataArray* b, vtkIdType tuples)
{
  return a && b && a->GetDataType() == b->GetDataType() &&
    a->GetNumberOfComponents() == b->GetNumberOfComponents() &&
    std::memcmp(a->GetVoidPointer(0), b->GetVoidPointer(0),
      tuples * a->GetNumberOfComponents() * a->GetDataTypeSize()) == 0;
}

/// Half of the object binds exactly as in the whole (each rank of an MPI run binds its piece),
/// and the filter binds again only when a blend setting changes.
bool CheckPiecesAndReExecution(vtkPolyData* control)
{
  auto object = ffdtest::MakePointShells({ 0.3, 0.8, 1.2 }, 400, 1.0);
  vtkNew<vtkPolyData> half;
  vtkNew<vtkPoints> halfPoints;
  halfPoints->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < object->GetNumberOfPoints() / 2; ++i)
  {
    halfPoints->InsertNextPoint(object->GetPoint(i));
  }
  half->SetPoints(halfPoints);
  auto surface = ffdtest::MakeSurface(control, { vtkFFDControlSurface::LOOP, false }, 3);
  vtkNew<vtkFFDBind> whole, piece;
  for (vtkFFDBind* bind : { whole.Get(), piece.Get() })
  {
    bind->SetSurfaceConnection(surface->GetOutputPort());
    bind->SetBindingModeToBlended();
  }
  whole->SetInputData(object);
  piece->SetInputData(half);
  whole->Update();
  piece->Update();
  bool same = true;
  for (const char* name :
    { "FFDBlendTriangle", "FFDBlendBarycentric", "FFDBlendLocal", "FFDBlendWeight" })
  {
    same &= SameValues(whole->GetOutput()->GetPointData()->GetArray(name),
      piece->GetOutput()->GetPointData()->GetArray(name), half->GetNumberOfPoints());
  }
  bool ok = Check(same, "a piece of the object binds bitwise as in the whole object");
  ok &= CheckArrays(whole->GetOutput(), whole->GetMaximumAnchors());

  const vtkIdType before = whole->GetNumberOfBindings();
  whole->Modified();
  whole->Update();
  const vtkIdType unchanged = whole->GetNumberOfBindings() - before;
  whole->SetMaximumAnchors(5);
  whole->Update();
  const vtkIdType fewer = whole->GetNumberOfBindings() - before - unchanged;
  whole->SetBlendWidth(3.0);
  whole->Update();
  whole->SetBindingModeToNearest();
  whole->Update();
  const vtkIdType all = whole->GetNumberOfBindings() - before;
  ok &= Check(unchanged == 0 && fewer == 1 && all == 3,
    "re-execution binds anew only for a new mode, width or anchor count");
  ok &= CheckArrays(piece->GetOutput(), piece->GetMaximumAnchors());
  piece->SetMaximumAnchors(5);
  piece->Update();
  ok &= CheckArrays(piece->GetOutput(), 5);
  ok &= Check(whole->GetOutput()->GetPointData()->GetArray("FFDTriangle") &&
      !whole->GetOutput()->GetPointData()->GetArray("FFDBlendTriangle"),
    "back in nearest mode, the output holds the nearest arrays only");
  return ok;
}

/// The tear measurement on spot: nearest tears (its largest stretch grows with refinement),
/// blended does not. VTK_SKIP_RETURN_CODE when spot is absent.
int TearCases()
{
  auto object = ffdtears::LoadSpot(SUBDIVFFD_DATA_DIR);
  if (!object)
  {
    return VTK_SKIP_RETURN_CODE;
  }
  const std::string name = "spot";
  auto control = ffdtears::MakeBox(object);
  auto moved = ffdtears::IssueEdit(control, ffdtears::Diagonal(object));
  auto rest = ffdtears::Surface(control);
  auto after = ffdtears::Surface(moved);
  std::cout << name << " in a box of " << control->GetNumberOfPoints()
            << " control points, Loop level 3, the study's edit" << std::endl;
  ffdtears::Figures figures[2][3];
  vtkNew<vtkFFDBind> defaults;
  for (int level = 0; level < 3; ++level)
  {
    auto refined = ffdtears::Refined(object, level);
    for (int mode : { vtkFFDBind::NEAREST, vtkFFDBind::BLENDED })
    {
      const ffdtears::Figures f = ffdtears::Measure(
        refined, rest, after, mode, defaults->GetBlendWidth(), defaults->GetMaximumAnchors());
      figures[mode][level] = f;
      std::cout << "  L" << level << " (" << refined->GetNumberOfPoints() << " points) "
                << (mode == vtkFFDBind::NEAREST ? "nearest" : "blended") << ": max stretch "
                << f.MaxStretch << ", 99.9th percentile " << f.P999Stretch << ", anchors per point "
                << f.AnchorsPerPoint << ", " << f.BytesPerPoint << " bytes per point" << std::endl;
    }
  }
  const ffdtears::Figures* nearest = figures[vtkFFDBind::NEAREST];
  const ffdtears::Figures* blended = figures[vtkFFDBind::BLENDED];
  bool ok = Check(nearest[2].MaxStretch > 1.5 * nearest[0].MaxStretch,
    "nearest tears: largest stretch " + Format(nearest[0].MaxStretch) + " at L0, " +
      Format(nearest[2].MaxStretch) + " at L2");
  ok &= Check(blended[2].MaxStretch <= 1.2 * blended[0].MaxStretch,
    "blended does not: largest stretch " + Format(blended[0].MaxStretch) + " at L0, " +
      Format(blended[2].MaxStretch) + " at L2 (at most 1.2x)");
  for (int level = 0; level < 3; ++level)
  {
    ok &= Check(blended[level].MaxStretch <= 3.2 && blended[level].P999Stretch <= 2.7,
      "blended L" + std::to_string(level) + ": largest stretch " +
        Format(blended[level].MaxStretch) + " (at most 3.2), 99.9th percentile " +
        Format(blended[level].P999Stretch) + " (at most 2.7)");
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

int TestFFDBlendedBinding(int argc, char* argv[])
{
  if (ffdtest::SharedDataCases(argc, argv))
  {
    return TearCases();
  }
  auto box = ffdtest::MakeBox(2);
  // An open control mesh: the cube without its top face (a boundary loop of 4 edges).
  std::vector<double> corners;
  for (int i = 0; i < 8; ++i)
  {
    corners.insert(
      corners.end(), { (i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0 });
  }
  auto openCube = ffdtest::MakePolyData(
    corners, { { 0, 2, 3, 1 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } });
  bool ok = CheckExactness("box 2x2", box);
  ok &= CheckExactness("open cube", openCube);
  ok &= CheckPiecesAndReExecution(box);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
