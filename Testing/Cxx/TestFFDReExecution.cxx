// SPDX-License-Identifier: BSD-3-Clause
// Checks what re-executes when the moved control mesh of a live pipeline changes:
//   control -> vtkFFDControlSurface A -> vtkFFDBind(object)
//   moved control -> vtkFFDControlSurface B -> vtkFFDDeform(bound object)
// Moving control points in place (with Modified()) re-runs B and the deform only: the object is
// bound once, A and B build their stencil tables once, and every output equals that of a fresh
// pipeline built from scratch on the same moved control mesh (to 1e-12). A change of the moved
// mesh's connectivity, point count, level or scheme makes B rebuild and the deform fail with the
// signature error naming both signatures and an empty output; restoring it makes it work again.
// The surface and the deform fill their last output arrays in place when nothing else holds them
// (vtkFFDRecycledArray): an array someone kept (here a smart pointer, as a ParaView
// representation or a Python variable would) keeps its values through later edits, and an array
// nobody kept is reused.

#include "FFDTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace
{
using ffdtest::Check;
using ffdtest::MessageObserver;

constexpr int Level = 2;

std::string SignatureOf(vtkDataObject* data)
{
  auto* array =
    vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("FFDSignature"));
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : "";
}

std::string Count(const char* what, vtkIdType got, const std::string& expected)
{
  std::ostringstream text;
  text << what << " is " << got << " (expected " << expected << ")";
  return text.str();
}

/// The live pipeline of the test.
struct Pipeline
{
  vtkNew<MessageObserver> Observer;
  vtkSmartPointer<vtkPolyData> Control = ffdtest::MakeBox(2);
  vtkNew<vtkPolyData> MovedControl;
  vtkSmartPointer<vtkPolyData> Object = ffdtest::MakePointShells({ 0.4, 0.9, 1.1, 1.6 }, 150, 1.0);
  vtkNew<vtkFFDControlSurface> SurfaceA;
  vtkNew<vtkFFDControlSurface> SurfaceB;
  vtkNew<vtkFFDBind> Bind;
  vtkNew<vtkFFDDeform> Deform;

  Pipeline()
  {
    this->MovedControl->DeepCopy(this->Control);
    this->SurfaceA->SetInputData(this->Control);
    this->SurfaceA->SetLevel(Level);
    this->SurfaceB->SetInputData(this->MovedControl);
    this->SurfaceB->SetLevel(Level);
    this->Bind->SetVolumeResolution(16); // the volume default, on a coarse grid: cheap under ASan
    this->Bind->SetInputData(this->Object);
    this->Bind->SetSurfaceConnection(this->SurfaceA->GetOutputPort());
    this->Deform->SetInputConnection(this->Bind->GetOutputPort());
    this->Deform->SetSurfaceConnection(this->SurfaceB->GetOutputPort());
    for (vtkAlgorithm* algorithm : { static_cast<vtkAlgorithm*>(this->SurfaceA.Get()),
           static_cast<vtkAlgorithm*>(this->SurfaceB.Get()),
           static_cast<vtkAlgorithm*>(this->Bind.Get()),
           static_cast<vtkAlgorithm*>(this->Deform.Get()) })
    {
      this->Observer->Watch(algorithm);
    }
  }

  vtkPointSet* Output() { return vtkPointSet::SafeDownCast(this->Deform->GetOutputDataObject(0)); }

  vtkIdType BuildsOfB() { return this->SurfaceB->GetNumberOfTopologyBuilds(); }

  /// One binding, one topology build of A, and between `low` and `high` builds of B.
  bool Counts(vtkIdType low, vtkIdType high, const std::string& when)
  {
    bool ok = Check(this->Bind->GetNumberOfBindings() == 1,
      when + ": " + Count("bindings", this->Bind->GetNumberOfBindings(), "1"));
    const vtkIdType buildsOfA = this->SurfaceA->GetNumberOfTopologyBuilds();
    ok &= Check(buildsOfA == 1, when + ": " + Count("topology builds of A", buildsOfA, "1"));
    const std::string range =
      low == high ? std::to_string(low) : std::to_string(low) + " to " + std::to_string(high);
    ok &= Check(this->BuildsOfB() >= low && this->BuildsOfB() <= high,
      when + ": " + Count("topology builds of B", this->BuildsOfB(), range));
    return ok;
  }
};

/// The deformed object of a pipeline built from scratch on copies of the inputs.
vtkSmartPointer<vtkPointSet> FreshResult(Pipeline& live)
{
  vtkNew<vtkPolyData> control, moved, object;
  control->DeepCopy(live.Control);
  moved->DeepCopy(live.MovedControl);
  object->DeepCopy(live.Object);
  vtkNew<vtkFFDControlSurface> surfaceA, surfaceB;
  surfaceA->SetInputData(control);
  surfaceB->SetInputData(moved);
  for (vtkFFDControlSurface* surface : { surfaceA.Get(), surfaceB.Get() })
  {
    surface->SetLevel(live.SurfaceB->GetLevel());
    surface->SetScheme(live.SurfaceB->GetScheme());
  }
  vtkNew<vtkFFDBind> bind;
  bind->SetVolumeResolution(live.Bind->GetVolumeResolution());
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surfaceA->GetOutputPort());
  vtkNew<vtkFFDDeform> deform;
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(surfaceB->GetOutputPort());
  vtkNew<MessageObserver> observer;
  for (vtkAlgorithm* algorithm :
    { static_cast<vtkAlgorithm*>(surfaceA.Get()), static_cast<vtkAlgorithm*>(surfaceB.Get()),
      static_cast<vtkAlgorithm*>(bind.Get()), static_cast<vtkAlgorithm*>(deform.Get()) })
  {
    observer->Watch(algorithm);
  }
  if (!deform->GetExecutive()->Update() || !observer->Errors.empty())
  {
    Check(false, "the fresh pipeline runs: " + observer->Errors);
    return nullptr;
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(deform->GetOutputDataObject(0));
  return result;
}

/// Update the live deform and check it succeeds and equals a fresh pipeline to 1e-12.
bool MatchesFresh(Pipeline& live, const std::string& when)
{
  live.Observer->Clear();
  const int status = live.Deform->GetExecutive()->Update();
  bool ok = Check(status == 1 && live.Observer->Errors.empty(), when + ": deform succeeds");
  if (!ok)
  {
    std::cout << "  the errors were: " << live.Observer->Errors << std::endl;
  }
  auto fresh = FreshResult(live);
  const double error = fresh ? ffdtest::MaxDistance(live.Output(), fresh) : VTK_DOUBLE_MAX;
  std::ostringstream text;
  text << when << ": equals a fresh pipeline (distance " << error << " <= 1e-12)";
  ok &= Check(error <= 1e-12, text.str());
  return ok;
}

/// Update the live deform and check it fails with the signature error naming the bound and the
/// moved surface's signatures, and leaves an empty output.
bool SignatureRefused(Pipeline& live, const std::string& when)
{
  live.Observer->Clear();
  const int status = live.Deform->GetExecutive()->Update();
  bool ok = Check(status == 0, when + ": deform fails");
  const std::string bound = SignatureOf(live.SurfaceA->GetOutput());
  const std::string moved = SignatureOf(live.SurfaceB->GetOutput());
  ok &= Check(!bound.empty() && !moved.empty() && bound != moved,
    when + ": the signatures differ ('" + bound + "', '" + moved + "')");
  ok &= Check(live.Observer->ErrorSays("does not match") && live.Observer->ErrorSays(bound) &&
      live.Observer->ErrorSays(moved),
    when + ": the error names both signatures");
  vtkPointSet* output = live.Output();
  ok &= Check(output && output->GetNumberOfPoints() == 0 && output->GetNumberOfCells() == 0,
    when + ": the output is empty");
  if (!ok)
  {
    std::cout << "  the errors were: " << live.Observer->Errors << std::endl;
  }
  return ok;
}

/// Move some control points in place, as an interactive edit does.
void MoveControlPoints(vtkPolyData* control, int step)
{
  vtkPoints* points = control->GetPoints();
  for (vtkIdType i = step % 3; i < points->GetNumberOfPoints(); i += 5)
  {
    double p[3];
    points->GetPoint(i, p);
    p[0] += 0.05 * (step + 1);
    p[1] -= 0.03 * step;
    p[2] += 0.02 * (i % 4);
    points->SetPoint(i, p);
  }
  points->Modified();
  control->Modified();
}

bool TestMovingPoints(Pipeline& live)
{
  bool ok = MatchesFresh(live, "first update (no edit)");
  const double still = ffdtest::MaxDistance(live.Output(), live.Object);
  ok &= Check(still <= 1e-9 * ffdtest::Diagonal(live.Object),
    "no edit means no motion (1e-9 of the diagonal)");
  ok &= live.Counts(1, 1, "first update");
  vtkNew<vtkPolyData> previous;
  previous->DeepCopy(live.Output());
  for (int step = 0; step < 4; ++step)
  {
    MoveControlPoints(live.MovedControl, step);
    const std::string when = "edit " + std::to_string(step + 1);
    ok &= MatchesFresh(live, when);
    const double change = ffdtest::MaxDistance(live.Output(), previous);
    ok &= Check(change > 1e-3 && change < VTK_DOUBLE_MAX, when + ": the output moved");
    ok &= live.Counts(1, 1, when);
    previous->DeepCopy(live.Output());
  }
  return ok;
}

/// The point and normal arrays of the surface and the deformed points, as handed out.
struct HeldArrays
{
  vtkSmartPointer<vtkDataArray> SurfacePoints, SurfaceNormals, DeformedPoints;
  explicit HeldArrays(Pipeline& live)
    : SurfacePoints(live.SurfaceB->GetOutput()->GetPoints()->GetData())
    , SurfaceNormals(live.SurfaceB->GetOutput()->GetPointData()->GetArray("Normals"))
    , DeformedPoints(live.Output()->GetPoints()->GetData())
  {
  }
};

/// The largest difference between two arrays of the same shape.
double MaxDifference(vtkDataArray* a, vtkDataArray* b)
{
  double largest = a->GetNumberOfValues() == b->GetNumberOfValues() ? 0.0 : VTK_DOUBLE_MAX;
  for (vtkIdType i = 0; largest < VTK_DOUBLE_MAX && i < a->GetNumberOfValues(); ++i)
  {
    const int components = a->GetNumberOfComponents();
    largest = std::max(largest,
      std::abs(a->GetComponent(i / components, i % components) -
        b->GetComponent(i / components, i % components)));
  }
  return largest;
}

/// Arrays kept across an edit keep their values; arrays let go of are filled in place.
bool TestRecycledArrays(Pipeline& live)
{
  HeldArrays held(live);
  vtkNew<vtkDoubleArray> surfaceCopy, normalsCopy, deformedCopy;
  surfaceCopy->DeepCopy(held.SurfacePoints);
  normalsCopy->DeepCopy(held.SurfaceNormals);
  deformedCopy->DeepCopy(held.DeformedPoints);
  MoveControlPoints(live.MovedControl, 5);
  bool ok = MatchesFresh(live, "edit with the outputs' arrays held");
  HeldArrays now(live);
  ok &= Check(now.SurfacePoints != held.SurfacePoints &&
      now.SurfaceNormals != held.SurfaceNormals && now.DeformedPoints != held.DeformedPoints,
    "held arrays: the edit handed out new surface points, normals and deformed points");
  ok &= Check(MaxDifference(held.SurfacePoints, surfaceCopy) == 0.0 &&
      MaxDifference(held.SurfaceNormals, normalsCopy) == 0.0 &&
      MaxDifference(held.DeformedPoints, deformedCopy) == 0.0,
    "held arrays: their values did not change (bitwise)");

  const void* lastSurface = now.SurfacePoints->GetVoidPointer(0);
  const void* lastDeformed = now.DeformedPoints->GetVoidPointer(0);
  now.SurfacePoints = now.SurfaceNormals = now.DeformedPoints = nullptr;
  MoveControlPoints(live.MovedControl, 6);
  ok &= MatchesFresh(live, "edit with the outputs' arrays let go of");
  HeldArrays reused(live);
  ok &= Check(reused.SurfacePoints->GetVoidPointer(0) == lastSurface &&
      reused.DeformedPoints->GetVoidPointer(0) == lastDeformed,
    "arrays let go of: the edit filled the same surface and deformed-point memory");
  return ok;
}

/// The polygons of `mesh` with quad 0 split into two triangles.
vtkSmartPointer<vtkCellArray> SplitFirstQuad(vtkPolyData* mesh)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType f = 0; f < mesh->GetNumberOfPolys(); ++f)
  {
    vtkNew<vtkIdList> ids;
    mesh->GetCellPoints(f, ids);
    if (f == 0)
    {
      const vtkIdType first[3] = { ids->GetId(0), ids->GetId(1), ids->GetId(2) };
      const vtkIdType second[3] = { ids->GetId(0), ids->GetId(2), ids->GetId(3) };
      polys->InsertNextCell(3, first);
      polys->InsertNextCell(3, second);
    }
    else
    {
      polys->InsertNextCell(ids);
    }
  }
  return polys;
}

bool TestConnectivityChanges(Pipeline& live)
{
  vtkSmartPointer<vtkCellArray> original = live.MovedControl->GetPolys();
  live.MovedControl->SetPolys(SplitFirstQuad(live.MovedControl));
  bool ok = SignatureRefused(live, "first quad split");
  ok &= live.Counts(2, 2, "first quad split");

  // Back to a connectivity B has met: rebuilt, or taken from a cache.
  live.MovedControl->SetPolys(original);
  ok &= MatchesFresh(live, "quad restored");
  ok &= live.Counts(2, 3, "quad restored");

  // One more (unused) point: another point count, another signature.
  const vtkIdType extra = live.MovedControl->GetPoints()->InsertNextPoint(9.0, 9.0, 9.0);
  live.MovedControl->GetPoints()->Modified();
  live.MovedControl->Modified();
  vtkIdType before = live.BuildsOfB();
  ok &= SignatureRefused(live, "one more control point");
  ok &= live.Counts(before + 1, before + 1, "one more control point");

  vtkNew<vtkPoints> points; // all but the extra point
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < extra; ++i)
  {
    points->InsertNextPoint(live.MovedControl->GetPoint(i));
  }
  live.MovedControl->SetPoints(points);
  before = live.BuildsOfB();
  ok &= MatchesFresh(live, "extra point removed");
  ok &= live.Counts(before, before + 1, "extra point removed");
  return ok;
}

bool TestSettingChanges(Pipeline& live)
{
  vtkIdType before = live.BuildsOfB();
  live.SurfaceB->SetLevel(Level + 1);
  bool ok = SignatureRefused(live, "level of B changed");
  ok &= live.Counts(before + 1, before + 1, "level of B changed");
  before = live.BuildsOfB();
  live.SurfaceB->SetLevel(Level);
  ok &= MatchesFresh(live, "level of B restored");
  ok &= live.Counts(before, before + 1, "level of B restored");

  before = live.BuildsOfB();
  live.SurfaceB->SetSchemeToCatmullClark();
  ok &= SignatureRefused(live, "scheme of B changed");
  ok &= live.Counts(before + 1, before + 1, "scheme of B changed");
  before = live.BuildsOfB();
  live.SurfaceB->SetSchemeToLoop();
  ok &= MatchesFresh(live, "scheme of B restored");
  ok &= live.Counts(before, before + 1, "scheme of B restored");

  // Points only again: nothing is rebuilt.
  before = live.BuildsOfB();
  MoveControlPoints(live.MovedControl, 7);
  ok &= MatchesFresh(live, "an edit after all that");
  ok &= live.Counts(before, before, "an edit after all that");
  return ok;
}

/// A modified object binds anew on the kept closest-point structure, exactly as a fresh bind; a
/// new rest surface builds the structure again.
bool TestObjectChanges()
{
  Pipeline live;
  bool ok = MatchesFresh(live, "first run");
  vtkPoints* points = live.Object->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); i += 3)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, 0.9 * p[0], 1.1 * p[1], p[2] + 0.05);
  }
  points->Modified();
  ok &= MatchesFresh(live, "object points moved");
  ok &= Check(live.Bind->GetNumberOfBindings() == 2,
    "object points moved: " + Count("bindings", live.Bind->GetNumberOfBindings(), "2"));
  ok &= Check(live.Bind->GetNumberOfLocatorBuilds() == 1,
    "object points moved: " +
      Count("closest-point structures built", live.Bind->GetNumberOfLocatorBuilds(), "1"));

  MoveControlPoints(live.Control, 3);
  MoveControlPoints(live.MovedControl, 3);
  ok &= MatchesFresh(live, "rest control mesh moved");
  ok &= Check(live.Bind->GetNumberOfLocatorBuilds() == 2,
    "rest control mesh moved: " +
      Count("closest-point structures built", live.Bind->GetNumberOfLocatorBuilds(), "2"));
  return ok;
}
}

int TestFFDReExecution(int, char*[])
{
  Pipeline live;
  bool ok = TestMovingPoints(live);
  ok &= TestRecycledArrays(live);
  ok &= TestConnectivityChanges(live);
  ok &= TestSettingChanges(live);
  ok &= TestObjectChanges();
  std::cout << (ok ? "TestFFDReExecution passed" : "TestFFDReExecution FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
