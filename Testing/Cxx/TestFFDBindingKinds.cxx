// SPDX-License-Identifier: BSD-3-Clause
// vtkFFDBindingKind is the table the filters and the Python package read the binding arrays
// from; this test holds it against what vtkFFDBind writes. For each kind (nearest, blended and
// volume, each on a facet surface and on a limit surface) the bound object carries exactly the
// kind's arrays with the table's components, Find() names that kind, and vtkFFDDeform of the rest
// surface gives back the object's points. Binding the output again in every other mode leaves
// the new kind's arrays only (an object bound before carries no stale binding that Deform could
// read instead), and out-of-range kinds answer nothing.

#include "FFDTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFFDBind.h"
#include "vtkFFDBindingKind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <string>

namespace
{
using ffdtest::Check;

struct Case
{
  int Kind;
  int Mode;
  bool Limit;
};

const Case Cases[] = { { vtkFFDBindingKind::NEAREST, vtkFFDBind::NEAREST, false },
  { vtkFFDBindingKind::NEAREST_LIMIT, vtkFFDBind::NEAREST, true },
  { vtkFFDBindingKind::BLENDED, vtkFFDBind::BLENDED, false },
  { vtkFFDBindingKind::BLENDED_LIMIT, vtkFFDBind::BLENDED, true },
  { vtkFFDBindingKind::VOLUME, vtkFFDBind::VOLUME, false },
  { vtkFFDBindingKind::VOLUME, vtkFFDBind::VOLUME, true } };

const int Anchors = 5;

/// How many of `object`'s point arrays belong to some binding kind.
int BindingArrayCount(vtkPointSet* object)
{
  int count = 0;
  for (int kind = 0; kind < vtkFFDBindingKind::NUMBER_OF_KINDS; ++kind)
  {
    for (int a = 0; a < vtkFFDBindingKind::GetNumberOfArrays(kind); ++a)
    {
      count += object->GetPointData()->HasArray(vtkFFDBindingKind::GetArrayName(kind, a));
    }
  }
  return count;
}

/// `object` bound by `bind` as `c` says: its arrays are the table's for that kind.
bool CheckBound(vtkPointSet* bound, const Case& c, const std::string& what)
{
  const int k = vtkFFDBindingKind::IsBlended(c.Kind) ? Anchors : 1;
  bool ok = Check(vtkFFDBindingKind::Find(bound) == c.Kind,
    what + ": Find() says " + std::to_string(vtkFFDBindingKind::Find(bound)));
  ok &= Check(BindingArrayCount(bound) == vtkFFDBindingKind::GetNumberOfArrays(c.Kind),
    what + ": " + std::to_string(BindingArrayCount(bound)) + " binding arrays, the kind's " +
      std::to_string(vtkFFDBindingKind::GetNumberOfArrays(c.Kind)));
  for (int a = 0; a < vtkFFDBindingKind::GetNumberOfArrays(c.Kind); ++a)
  {
    const char* name = vtkFFDBindingKind::GetArrayName(c.Kind, a);
    vtkDataArray* array = bound->GetPointData()->GetArray(name);
    const int expected = vtkFFDBindingKind::GetComponentsPerAnchor(c.Kind, a) * k;
    ok &= Check(array && array->GetNumberOfComponents() == expected &&
        array->GetNumberOfTuples() == bound->GetNumberOfPoints(),
      what + ": '" + name + "' with " + std::to_string(expected) + " components a point");
  }
  return ok;
}

bool TestTable()
{
  bool ok = Check(vtkFFDBindingKind::GetName(-1) == nullptr &&
      vtkFFDBindingKind::GetName(vtkFFDBindingKind::NUMBER_OF_KINDS) == nullptr &&
      vtkFFDBindingKind::GetNumberOfArrays(-1) == 0 &&
      vtkFFDBindingKind::GetArrayName(vtkFFDBindingKind::NEAREST, 3) == nullptr &&
      vtkFFDBindingKind::GetComponentsPerAnchor(vtkFFDBindingKind::BLENDED, 4) == 0 &&
      !vtkFFDBindingKind::IsLimit(7) && vtkFFDBindingKind::Find(nullptr) == -1,
    "kinds and arrays out of range answer nullptr, 0, false, -1");
  vtkNew<vtkPolyData> unbound;
  unbound->DeepCopy(ffdtest::MakePointShells({ 0.5 }, 20, 1.0));
  ok &= Check(vtkFFDBindingKind::Find(unbound) == -1, "an unbound object has no kind");
  return ok;
}
}

int TestFFDBindingKinds(int, char*[])
{
  bool ok = TestTable();
  auto control = ffdtest::MakeBox(3);
  auto object = ffdtest::MakePointShells({ 0.5, 1.2 }, 60, 1.0);
  for (const Case& c : Cases)
  {
    const ffdtest::Setting setting{ vtkFFDControlSurface::CATMULL_CLARK, c.Limit };
    auto surface = ffdtest::MakeSurface(control, setting, 2);
    const std::string what = std::string(vtkFFDBindingKind::GetName(c.Kind));
    vtkNew<vtkFFDBind> bind;
    bind->SetInputData(object);
    bind->SetSurfaceConnection(surface->GetOutputPort());
    bind->SetBindingMode(c.Mode);
    bind->SetMaximumAnchors(Anchors);
    bind->Update();
    ok &= CheckBound(bind->GetOutput(), c, what);
    vtkNew<vtkFFDDeform> deform;
    deform->SetInputConnection(bind->GetOutputPort());
    deform->SetSurfaceConnection(surface->GetOutputPort());
    deform->Update();
    const double error = ffdtest::MaxDistance(deform->GetOutput(), object);
    ok &= Check(error < 1e-9,
      what + ": the rest surface gives the points back (" + ffdtest::Format(error) + ")");
    for (const Case& next : Cases)
    {
      if (next.Limit != c.Limit || next.Kind == c.Kind)
      {
        continue;
      }
      vtkNew<vtkFFDBind> again;
      again->SetInputConnection(bind->GetOutputPort());
      again->SetSurfaceConnection(surface->GetOutputPort());
      again->SetBindingMode(next.Mode);
      again->SetMaximumAnchors(Anchors);
      again->Update();
      ok &= CheckBound(again->GetOutput(), next,
        what + " bound again as " + vtkFFDBindingKind::GetName(next.Kind));
    }
  }
  std::cout << (ok ? "TestFFDBindingKinds passed" : "TestFFDBindingKinds FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
