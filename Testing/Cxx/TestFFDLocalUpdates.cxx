// SPDX-License-Identifier: BSD-3-Clause
// Local updates (paper section 3.4) equal full evaluations bit for bit. A live pipeline
//   control -> vtkFFDControlSurface A -> vtkFFDBind(object)
//   moved control -> vtkFFDControlSurface B -> vtkFFDDeform(bound object)
// goes through random sequences of edits of the moved control mesh: one point, a few random
// points, a neighbourhood, every point, none (Modified() only), a collapse of a neighbourhood
// onto the origin (vanishing limit normals) and a return to rest. After each, surface B's points
// and normals and the deformed points must hold the same bits as a fresh, full evaluation of the
// same moved control mesh, for every scheme, Limit on and off, levels 0 and 2, a closed and an
// open control mesh, nearest and blended bindings (with Limit on, the blended binding's anchors
// are limit points: a point is re-placed when a patch point its anchors' patches or their faces'
// frame corners read moved). The counters say what was computed: nothing for an unchanged mesh,
// everything for a whole-mesh edit, and for single-point edits less than everything.
// Then the pipeline semantics: arrays a downstream holder keeps across a local edit keep their
// bits, and a drag whose every output is held reuses the array handed out before; an output
// array someone changed is not built upon; a new binding, a failed update and a
// multi-threaded local update on 500,000 points all still give the full evaluation's bits.

#include "FFDTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkIdList.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using ffdtest::Check;
using ffdtest::MessageObserver;
using ffdtest::Setting;

/// Whether two arrays hold the same doubles, bit for bit.
bool SameBits(vtkDataArray* a, vtkDataArray* b)
{
  auto* x = vtkDoubleArray::SafeDownCast(a);
  auto* y = vtkDoubleArray::SafeDownCast(b);
  return x && y && x->GetNumberOfValues() == y->GetNumberOfValues() &&
    std::memcmp(x->GetPointer(0), y->GetPointer(0), sizeof(double) * x->GetNumberOfValues()) == 0;
}

vtkDataArray* PointsOf(vtkDataObject* data)
{
  auto* points = vtkPointSet::SafeDownCast(data);
  return points && points->GetPoints() ? points->GetPoints()->GetData() : nullptr;
}

vtkDataArray* NormalsOf(vtkDataObject* data)
{
  auto* surface = vtkPolyData::SafeDownCast(data);
  return surface ? surface->GetPointData()->GetArray("Normals") : nullptr;
}

/// The box of MakeBox(n) without its faces on the top side (z = half): a boundary.
vtkSmartPointer<vtkPolyData> MakeOpenBox(int n)
{
  auto box = ffdtest::MakeBox(n);
  vtkNew<vtkCellArray> polys;
  for (vtkIdType f = 0; f < box->GetNumberOfPolys(); ++f)
  {
    vtkNew<vtkIdList> ids;
    box->GetCellPoints(f, ids);
    bool top = true;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      top &= box->GetPoint(ids->GetId(k))[2] > 0.999;
    }
    if (!top)
    {
      polys->InsertNextCell(ids);
    }
  }
  box->SetPolys(polys);
  return box;
}

/// The control points sharing a face with `point` (and `point`).
std::vector<vtkIdType> Neighbourhood(vtkPolyData* control, vtkIdType point)
{
  std::set<vtkIdType> ids{ point };
  for (vtkIdType f = 0; f < control->GetNumberOfPolys(); ++f)
  {
    vtkNew<vtkIdList> face;
    control->GetCellPoints(f, face);
    if (face->IsId(point) >= 0)
    {
      for (vtkIdType k = 0; k < face->GetNumberOfIds(); ++k)
      {
        ids.insert(face->GetId(k));
      }
    }
  }
  return { ids.begin(), ids.end() };
}

/// The live pipeline, and a fresh full evaluation to compare it with.
struct Pipeline
{
  vtkNew<MessageObserver> Observer;
  vtkSmartPointer<vtkPolyData> Control;
  vtkNew<vtkPolyData> Moved;
  vtkSmartPointer<vtkPolyData> Object;
  vtkNew<vtkFFDControlSurface> SurfaceA;
  vtkNew<vtkFFDControlSurface> SurfaceB;
  vtkNew<vtkFFDBind> Bind;
  vtkNew<vtkFFDDeform> Deform;
  std::string Name;

  Pipeline(vtkPolyData* control, vtkPolyData* object, const Setting& setting, int level,
    const std::string& name, bool blended = false)
    : Control(control)
    , Object(object)
    , Name(
        name + (blended ? " blended " : " ") + setting.Name() + " level " + std::to_string(level))
  {
    // The facet bindings: the ones with local updates.
    this->Bind->SetBindingMode(blended ? vtkFFDBind::BLENDED : vtkFFDBind::NEAREST);
    this->Moved->DeepCopy(control);
    this->SurfaceA->SetInputData(control);
    this->SurfaceB->SetInputData(this->Moved);
    for (vtkFFDControlSurface* surface : { this->SurfaceA.Get(), this->SurfaceB.Get() })
    {
      surface->SetScheme(setting.Scheme);
      surface->SetLimit(setting.Limit);
      surface->SetLevel(level);
      this->Observer->Watch(surface);
    }
    this->Bind->SetInputData(object);
    this->Bind->SetSurfaceConnection(this->SurfaceA->GetOutputPort());
    this->Deform->SetInputConnection(this->Bind->GetOutputPort());
    this->Deform->SetSurfaceConnection(this->SurfaceB->GetOutputPort());
    this->Observer->Watch(this->Bind);
    this->Observer->Watch(this->Deform);
  }

  vtkPolyData* Surface() { return this->SurfaceB->GetOutput(); }
  vtkDataObject* Output() { return this->Deform->GetOutputDataObject(0); }

  bool Update(const std::string& when)
  {
    this->Observer->Clear();
    const bool ok = this->Deform->GetExecutive()->Update() == 1 && this->Observer->Errors.empty();
    return Check(ok, this->Name + ", " + when + ": the update succeeds " + this->Observer->Errors);
  }

  /// Surface B and the deformed points against a fresh full evaluation, bit for bit.
  bool MatchesFresh(const std::string& when)
  {
    vtkNew<vtkPolyData> moved;
    moved->DeepCopy(this->Moved);
    vtkNew<vtkFFDControlSurface> surface;
    surface->SetInputData(moved);
    surface->SetScheme(this->SurfaceB->GetScheme());
    surface->SetLimit(this->SurfaceB->GetLimit());
    surface->SetLevel(this->SurfaceB->GetLevel());
    // A copy of the bound object: SetInputData would make the live one another producer's.
    vtkSmartPointer<vtkDataObject> bound;
    bound.TakeReference(this->Bind->GetOutputDataObject(0)->NewInstance());
    bound->DeepCopy(this->Bind->GetOutputDataObject(0));
    vtkNew<vtkFFDDeform> deform;
    deform->SetInputData(bound);
    deform->SetSurfaceConnection(surface->GetOutputPort());
    deform->Update();
    const bool surfaceSame = SameBits(PointsOf(this->Surface()), PointsOf(surface->GetOutput())) &&
      SameBits(NormalsOf(this->Surface()), NormalsOf(surface->GetOutput()));
    const bool deformSame =
      SameBits(PointsOf(this->Output()), PointsOf(deform->GetOutputDataObject(0)));
    return Check(surfaceSame && deformSame,
      this->Name + ", " + when + ": surface and deformed points equal a full evaluation's bits" +
        (surfaceSame ? "" : " (the surface differs)") + (deformSame ? "" : " (the points differ)"));
  }

  vtkIdType SurfaceVertices() { return this->Surface()->GetNumberOfPoints(); }
  vtkIdType ObjectPoints() { return this->Object->GetNumberOfPoints(); }
};

void MovePoint(vtkPolyData* control, vtkIdType id, const double offset[3])
{
  double p[3];
  control->GetPoints()->GetPoint(id, p);
  control->GetPoints()->SetPoint(id, p[0] + offset[0], p[1] + offset[1], p[2] + offset[2]);
}

enum class Edit
{
  One,
  Several,
  Neighbourhood,
  Whole,
  Unchanged,
  Collapse,
  Rest
};

const char* EditName(Edit edit)
{
  switch (edit)
  {
    case Edit::One:
      return "one point";
    case Edit::Several:
      return "a few random points";
    case Edit::Neighbourhood:
      return "a neighbourhood";
    case Edit::Whole:
      return "every point";
    case Edit::Unchanged:
      return "no point (Modified only)";
    case Edit::Collapse:
      return "a neighbourhood collapsed onto the origin";
    default:
      return "back to rest";
  }
}

/// Apply one edit of `kind` to the moved control mesh.
void ApplyEdit(Pipeline& live, Edit kind, vtkMinimalStandardRandomSequence* random)
{
  vtkPolyData* moved = live.Moved;
  const vtkIdType count = moved->GetNumberOfPoints();
  auto randomPoint = [&] { return std::min(count - 1, vtkIdType(random->GetNextValue() * count)); };
  auto randomOffset = [&](double offset[3])
  {
    for (int c = 0; c < 3; ++c)
    {
      offset[c] = random->GetNextRangeValue(-0.2, 0.2);
    }
  };
  double offset[3];
  switch (kind)
  {
    case Edit::One:
      randomOffset(offset);
      MovePoint(moved, randomPoint(), offset);
      break;
    case Edit::Several:
      for (int k = 2 + static_cast<int>(4 * random->GetNextValue()); k > 0; --k)
      {
        randomOffset(offset);
        MovePoint(moved, randomPoint(), offset);
      }
      break;
    case Edit::Neighbourhood:
      randomOffset(offset);
      for (vtkIdType id : Neighbourhood(moved, randomPoint()))
      {
        MovePoint(moved, id, offset);
      }
      break;
    case Edit::Whole:
      for (vtkIdType id = 0; id < count; ++id)
      {
        randomOffset(offset);
        MovePoint(moved, id, offset);
      }
      break;
    case Edit::Collapse:
      for (vtkIdType id : Neighbourhood(moved, randomPoint()))
      {
        moved->GetPoints()->SetPoint(id, 0.0, 0.0, 0.0);
      }
      break;
    case Edit::Rest:
      moved->GetPoints()->DeepCopy(live.Control->GetPoints());
      break;
    case Edit::Unchanged:
      break;
  }
  moved->GetPoints()->Modified();
  moved->Modified();
}

/// A sequence of edits, every update equal to a full one, the counters saying what ran. The
/// kinds come in random order, or (edits = 0) each of them in turn, once: the same code paths
/// in a third of the updates, for valgrind.
bool TestRandomEdits(Pipeline& live, int edits, unsigned seed)
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(static_cast<int>(seed));
  bool ok = live.Update("first update") && live.MatchesFresh("first update");
  ok &= Check(live.Deform->GetNumberOfPlacedPoints() == live.ObjectPoints(),
    live.Name + ": the first update places every point");
  vtkIdType localEdits = 0;
  const Edit kinds[] = { Edit::One, Edit::One, Edit::One, Edit::Several, Edit::Neighbourhood,
    Edit::Whole, Edit::Unchanged, Edit::Collapse, Edit::Rest };
  const bool eachKindOnce = edits == 0;
  edits = eachKindOnce ? 9 : edits;
  for (int step = 0; step < edits && ok; ++step)
  {
    const int draw = static_cast<int>(random->GetNextValue() * 9) % 9;
    const Edit kind = kinds[eachKindOnce ? step : draw];
    ApplyEdit(live, kind, random);
    const std::string when = "edit " + std::to_string(step + 1) + " (" + EditName(kind) + ")";
    ok &= live.Update(when) && live.MatchesFresh(when);
    const vtkIdType updated = live.SurfaceB->GetNumberOfUpdatedVertices();
    const vtkIdType placed = live.Deform->GetNumberOfPlacedPoints();
    std::ostringstream counts;
    counts << live.Name << ", " << when << ": " << updated << " of " << live.SurfaceVertices()
           << " surface vertices updated, " << placed << " of " << live.ObjectPoints()
           << " points placed";
    if (kind == Edit::Unchanged)
    {
      ok &= Check(updated == 0 && placed == 0, counts.str() + " (expected none)");
    }
    else if (kind == Edit::Whole)
    {
      ok &= Check(updated == live.SurfaceVertices() && placed == live.ObjectPoints(),
        counts.str() + " (expected all)");
    }
    else if (kind == Edit::One)
    {
      ok &= Check(updated < live.SurfaceVertices() && placed <= live.ObjectPoints(),
        counts.str() + " (expected fewer vertices than all)");
      localEdits += placed < live.ObjectPoints() ? 1 : 0;
    }
  }
  ok &= Check(localEdits > 0, live.Name + ": some single-point edits placed fewer points than all");
  return ok;
}

/// Arrays kept by a downstream holder across a local edit keep their bits; an output array
/// someone changed is not built upon.
bool TestHeldAndChangedOutputs(Pipeline& live)
{
  bool ok = live.Update("before the held arrays") && live.MatchesFresh("before the held arrays");
  vtkSmartPointer<vtkDataArray> heldSurface = PointsOf(live.Surface());
  vtkSmartPointer<vtkDataArray> heldNormals = NormalsOf(live.Surface());
  vtkSmartPointer<vtkDataArray> heldPoints = PointsOf(live.Output());
  vtkNew<vtkDoubleArray> surfaceCopy, normalsCopy, pointsCopy;
  surfaceCopy->DeepCopy(heldSurface);
  normalsCopy->DeepCopy(heldNormals);
  pointsCopy->DeepCopy(heldPoints);
  const double offset[3] = { 0.1, -0.05, 0.15 };
  MovePoint(live.Moved, 3, offset);
  live.Moved->Modified();
  ok &= live.Update("one point moved, outputs held") && live.MatchesFresh("outputs held");
  ok &= Check(live.Deform->GetNumberOfPlacedPoints() < live.ObjectPoints(),
    live.Name + ", outputs held: the update was local");
  ok &= Check(SameBits(heldSurface, surfaceCopy) && SameBits(heldNormals, normalsCopy) &&
      SameBits(heldPoints, pointsCopy),
    live.Name + ", outputs held: the held arrays kept their bits");
  ok &= Check(heldPoints != PointsOf(live.Output()) && heldSurface != PointsOf(live.Surface()),
    live.Name + ", outputs held: the update handed out other arrays");
  heldSurface = heldNormals = heldPoints = nullptr;

  // A downstream filter that writes into its input (it should not) and says so with Modified().
  auto* points = vtkDoubleArray::SafeDownCast(PointsOf(live.Output()));
  points->SetComponent(0, 0, points->GetComponent(0, 0) + 1.0);
  points->Modified();
  auto* normals = vtkDoubleArray::SafeDownCast(NormalsOf(live.Surface()));
  normals->SetComponent(0, 1, -normals->GetComponent(0, 1));
  normals->Modified();
  points = nullptr;
  normals = nullptr;
  MovePoint(live.Moved, 5, offset);
  live.Moved->Modified();
  ok &=
    live.Update("after outputs were changed") && live.MatchesFresh("after outputs were changed");
  return ok;
}

/// A drag while each output is held until the next one replaces it (ParaView's representation
/// does this): single-point, multi-point and whole-mesh edits all give the full evaluation's
/// bits, and from the second edit on the filters hand out their two arrays in turn (the one
/// handed out before is brought up to date, not a new copy).
bool TestHeldDrag(Pipeline& live)
{
  bool ok = live.Update("before the held drag") && live.MatchesFresh("before the held drag");
  // Weak: what the filters handed out, without holding it (an array freed is null here).
  std::vector<vtkWeakPointer<vtkDataArray>> points{ PointsOf(live.Output()) };
  std::vector<vtkWeakPointer<vtkDataArray>> surface{ PointsOf(live.Surface()) };
  vtkSmartPointer<vtkDataArray> held = PointsOf(live.Output());
  vtkSmartPointer<vtkDataArray> heldSurface = PointsOf(live.Surface());
  const std::vector<std::vector<vtkIdType>> edits{ { 3 }, { 3 }, { 5, 9 }, { 3 }, {}, { 11 },
    { 12 }, { 3 } };
  for (std::size_t k = 0; k < edits.size(); ++k)
  {
    const double offset[3] = { 0.02 * (k + 1), -0.01, 0.03 };
    const bool whole = edits[k].empty();
    for (vtkIdType i = 0; i < live.Moved->GetNumberOfPoints(); ++i)
    {
      if (whole || std::find(edits[k].begin(), edits[k].end(), i) != edits[k].end())
      {
        MovePoint(live.Moved, i, offset);
      }
    }
    live.Moved->Modified();
    const std::string when = "held drag, edit " + std::to_string(k);
    ok &= live.Update(when) && live.MatchesFresh(when);
    points.emplace_back(PointsOf(live.Output()));
    surface.emplace_back(PointsOf(live.Surface()));
    ok &= Check(points.back().Get() != held && surface.back().Get() != heldSurface,
      live.Name + ", " + when + ": the held arrays were not written");
    if (points.size() > 2)
    {
      ok &= Check(points.back().Get() == points[points.size() - 3].Get() &&
          surface.back().Get() == surface[surface.size() - 3].Get(),
        live.Name + ", " + when + ": the arrays handed out before were reused");
    }
    held = PointsOf(live.Output()); // the holder lets go of the last output, keeps this one
    heldSurface = PointsOf(live.Surface());
  }
  return ok;
}

/// A new binding (the object moved), then local edits on it.
bool TestNewBinding(Pipeline& live)
{
  vtkPoints* points = live.Object->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); i += 4)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, 0.95 * p[0], p[1], 1.05 * p[2]);
  }
  points->Modified();
  bool ok = live.Update("object moved") && live.MatchesFresh("object moved (a new binding)");
  ok &= Check(live.Deform->GetNumberOfPlacedPoints() == live.ObjectPoints(),
    live.Name + ", object moved: a new binding places every point");
  const double offset[3] = { -0.1, 0.1, 0.05 };
  MovePoint(live.Moved, 7, offset);
  live.Moved->Modified();
  ok &=
    live.Update("an edit on the new binding") && live.MatchesFresh("an edit on the new binding");
  return ok;
}

/// A failed update (a NaN control point; finite ones so large that the surface overflows, which
/// the surface's check of the vertices a local update recomputed must see), then edits again.
bool TestAfterFailure(Pipeline& live)
{
  double p[3];
  live.Moved->GetPoints()->GetPoint(2, p);
  live.Moved->GetPoints()->SetPoint(2, std::nan(""), p[1], p[2]);
  live.Moved->Modified();
  live.Observer->Clear();
  const int status = live.Deform->GetExecutive()->Update();
  bool ok = Check(status == 0 && live.Observer->ErrorSays("non-finite"),
    live.Name + ", a NaN control point: the update fails with an error");
  live.Moved->GetPoints()->SetPoint(2, p);
  live.Moved->Modified();
  ok &= live.Update("NaN removed") && live.MatchesFresh("NaN removed");
  // Two neighbouring control points pulled 1e200 away along different axes: the surface's
  // cross products there overflow, and the normals of a local update become NaN.
  vtkIdType neighbour = -1;
  for (vtkIdType id : Neighbourhood(live.Moved, 2))
  {
    neighbour = id != 2 ? id : neighbour;
  }
  double q[3];
  live.Moved->GetPoints()->GetPoint(neighbour, q);
  live.Moved->GetPoints()->SetPoint(2, 1e200, p[1], p[2]);
  live.Moved->GetPoints()->SetPoint(neighbour, q[0], 1e200, q[2]);
  live.Moved->Modified();
  live.Observer->Clear();
  const int overflow = live.Deform->GetExecutive()->Update();
  ok &= Check(overflow == 0 && live.Observer->ErrorSays("overflows"),
    live.Name + ", two control points at 1e200: the update fails with an error");
  live.Moved->GetPoints()->SetPoint(2, p);
  live.Moved->GetPoints()->SetPoint(neighbour, q);
  live.Moved->Modified();
  ok &= live.Update("1e200 removed") && live.MatchesFresh("1e200 removed");
  const double offset[3] = { 0.05, 0.05, -0.1 };
  MovePoint(live.Moved, 4, offset);
  live.Moved->Modified();
  ok &= live.Update("an edit after the failure") && live.MatchesFresh("an edit after the failure");
  return ok;
}
}

int TestFFDLocalUpdates(int argc, char* argv[])
{
  // --small: each edit kind once instead of 25 random edits, and without the large threaded
  // cases (Scripts/sanitize.sh, under valgrind).
  const bool small = std::find(argv + 1, argv + argc, std::string("--small")) != argv + argc;
  const int edits = small ? 0 : 25;
  bool ok = true;
  unsigned seed = 11;
  for (const Setting& setting : ffdtest::AllSettings)
  {
    for (bool blended : { false, true })
    {
      for (int level : { 0, 2 })
      {
        Pipeline closed(ffdtest::MakeBox(4), ffdtest::MakePointShells({ 0.5, 0.95, 1.3 }, 200, 1.0),
          setting, level, "closed box", blended);
        ok &= TestRandomEdits(closed, edits, seed++);
      }
      Pipeline open(MakeOpenBox(4), ffdtest::MakePointShells({ 0.5, 0.95, 1.3 }, 200, 1.0), setting,
        2, "open box", blended);
      ok &= TestRandomEdits(open, edits, seed++);
      ok &= TestHeldAndChangedOutputs(open);
      ok &= TestHeldDrag(open);
      ok &= TestNewBinding(open);
      ok &= TestAfterFailure(open);
    }
  }
  if (small)
  {
    std::cout << (ok ? "TestFFDLocalUpdates passed" : "TestFFDLocalUpdates FAILED")
              << " (--small: each edit kind once, without the threaded cases)" << std::endl;
    return ok ? EXIT_SUCCESS : EXIT_FAILURE;
  }
  // Enough points for the threaded placement (vtkFFDThreading, from 65,536 points), on two
  // threads (VTK's default backend, Sequential, gives the filters one).
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2, "STDThread", false },
    [&]
    {
      Pipeline large(ffdtest::MakeBox(4), ffdtest::MakePointShells({ 0.6, 0.9 }, 250000, 1.0),
        ffdtest::AllSettings[1], 3, "500,000 points");
      ok &= TestRandomEdits(large, 8, seed++);
      Pipeline largeBlended(ffdtest::MakeBox(4), ffdtest::MakePointShells({ 0.6, 0.9 }, 50000, 1.0),
        ffdtest::AllSettings[1], 3, "100,000 points", true);
      ok &= TestRandomEdits(largeBlended, 8, seed++);
      Pipeline largeBlendedLimit(ffdtest::MakeBox(4),
        ffdtest::MakePointShells({ 0.6, 0.9 }, 50000, 1.0), ffdtest::AllSettings[5], 3,
        "100,000 points, limit anchors", true);
      ok &= TestRandomEdits(largeBlendedLimit, 8, seed++);
    });
  std::cout << (ok ? "TestFFDLocalUpdates passed" : "TestFFDLocalUpdates FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
