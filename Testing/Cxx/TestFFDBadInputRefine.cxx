// SPDX-License-Identifier: BSD-3-Clause
// Bad input of vtkFFDAdaptiveRefine (SPEC section 3, issue 18): each case is an error that names
// the problem, the update fails and the output is empty, although the same filter had a good,
// refined output from the update before; then a good update works again. The cases: Tolerance
// 0, negative, NaN, infinite; MaximumLevel -1 and 11; no rest surface on port 2; a rest surface
// of another level (its signature differs from the object's); an object without the binding
// arrays; an object cell naming a point id out of range; an object point with a NaN coordinate.
// Accepted: an empty object (empty output, no error), MaximumLevel 0 (no refinement).

#include "FFDTestRefinement.h"
#include "FFDTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkFFDAdaptiveRefine.h"
#include "vtkFFDBind.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
using ffdtest::Check;

using ffdtest::IsEmpty;

struct Fixture
{
  vtkSmartPointer<vtkPolyData> Object = ffdrefine::MakeSphere(12, 12);
  vtkSmartPointer<vtkPolyData> Control = ffdrefine::MakeTwiceRefinedBox(this->Object);
  ffdrefine::Pipeline Pipe{ this->Object, this->Control, 2 };
  vtkSmartPointer<vtkFFDAdaptiveRefine> Refine = this->Pipe.MakeRefine();
  vtkNew<ffdtest::MessageObserver> Messages;
  vtkSmartPointer<vtkPolyData> Bound;

  Fixture()
  {
    const double x[3] = { 1.0, 0.0, 0.0 };
    this->Pipe.Moved->SetInputData(
      ffdrefine::Bumped(this->Control, ffdrefine::FarthestAlong(this->Control, x), x, 0.5));
    this->Pipe.Bind->Update();
    this->Bound = ffdrefine::Copy(this->Pipe.Bind->GetOutput());
    this->Messages->Watch(this->Refine);
  }

  /// A good, refined update first, then `spoil` and an update that must fail saying `words`.
  bool Fails(const std::string& what, const std::vector<std::string>& words,
    const std::function<void()>& spoil, const std::function<void()>& restore)
  {
    this->Messages->Clear();
    this->Refine->Update();
    bool ok = this->Messages->Errors.empty() &&
      this->Refine->GetOutput()->GetNumberOfPoints() > this->Object->GetNumberOfPoints();
    spoil();
    this->Refine->Update();
    ok &= IsEmpty(this->Refine->GetOutput());
    for (const auto& word : words)
    {
      ok &= this->Messages->ErrorSays(word);
    }
    const std::string said = this->Messages->Errors;
    restore();
    this->Messages->Clear();
    this->Refine->Update();
    ok &= this->Messages->Errors.empty() && !IsEmpty(this->Refine->GetOutput());
    if (!ok)
    {
      std::cout << "  said: " << said << std::endl;
    }
    return Check(ok, what);
  }
};
}

int TestFFDBadInputRefine(int, char*[])
{
  Fixture f;
  bool ok = true;
  vtkFFDAdaptiveRefine* refine = f.Refine;
  auto tolerance = [refine](double value)
  { return [refine, value] { refine->SetTolerance(value); }; };
  auto goodTolerance = tolerance(1e-3);
  for (double bad : { 0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(),
         std::numeric_limits<double>::infinity() })
  {
    ok &= f.Fails("Tolerance " + std::to_string(bad), { "Tolerance is", "positive, finite" },
      tolerance(bad), goodTolerance);
  }
  for (int bad : { -1, 11 })
  {
    ok &= f.Fails(
      "MaximumLevel " + std::to_string(bad), { "MaximumLevel is", "between 0" },
      [refine, bad] { refine->SetMaximumLevel(bad); }, [refine] { refine->SetMaximumLevel(4); });
  }
  ok &= f.Fails(
    "no rest surface", { "port 2" }, [refine] { refine->SetInputConnection(2, nullptr); },
    [&f] { f.Refine->SetRestSurfaceConnection(f.Pipe.Rest->GetOutputPort()); });
  vtkNew<vtkFFDControlSurface> otherLevel;
  otherLevel->SetInputData(f.Control);
  otherLevel->SetSchemeToCatmullClark();
  otherLevel->SetLevel(1);
  ok &= f.Fails(
    "rest surface of another level", { "rest surface on port 2", "bound to" },
    [&] { refine->SetRestSurfaceConnection(otherLevel->GetOutputPort()); },
    [&f] { f.Refine->SetRestSurfaceConnection(f.Pipe.Rest->GetOutputPort()); });
  ok &= f.Fails(
    "object without binding arrays", { "FFDTriangle" }, [&] { refine->SetInputData(f.Object); },
    [&f] { f.Refine->SetInputConnection(f.Pipe.Bind->GetOutputPort()); });
  // A blended binding whose weights lost their anchors' components.
  vtkNew<vtkFFDBind> blendedBind;
  blendedBind->SetInputData(f.Object);
  blendedBind->SetSurfaceConnection(f.Pipe.Rest->GetOutputPort());
  blendedBind->SetBindingModeToBlended();
  blendedBind->Update();
  auto badBlend = ffdrefine::Copy(vtkPolyData::SafeDownCast(blendedBind->GetOutput()));
  vtkNew<vtkDoubleArray> oneWeight;
  oneWeight->SetName("FFDBlendWeight");
  oneWeight->SetNumberOfTuples(badBlend->GetNumberOfPoints());
  oneWeight->Fill(1.0);
  badBlend->GetPointData()->AddArray(oneWeight);
  ok &= f.Fails(
    "blended binding with 1-component weights", { "FFDBlendWeight" },
    [&] { refine->SetInputData(badBlend); },
    [&f] { f.Refine->SetInputConnection(f.Pipe.Bind->GetOutputPort()); });
  // A blended binding whose stored BlendWidth is negative, or not one number.
  for (const vtkIdType values : { 1, 2 })
  {
    auto badWidth = ffdrefine::Copy(vtkPolyData::SafeDownCast(blendedBind->GetOutput()));
    vtkNew<vtkDoubleArray> width;
    width->SetName("FFDBlendWidth");
    width->SetNumberOfTuples(values);
    width->Fill(values == 1 ? -2.0 : 2.0);
    badWidth->GetFieldData()->AddArray(width);
    ok &= f.Fails(
      values == 1 ? "blended binding with BlendWidth -2" : "two BlendWidths",
      { "FFDBlendWidth", values == 1 ? "-2" : "holds 2 numbers" },
      [&] { refine->SetInputData(badWidth); },
      [&f] { f.Refine->SetInputConnection(f.Pipe.Bind->GetOutputPort()); });
  }
  auto badCell = ffdrefine::Copy(f.Bound);
  const vtkIdType outside[3] = { 0, 1, badCell->GetNumberOfPoints() + 5 };
  badCell->GetPolys()->InsertNextCell(3, outside);
  ok &= f.Fails(
    "cell with a point id out of range", { "refers to point id", "outside its" },
    [&] { refine->SetInputData(badCell); },
    [&f] { f.Refine->SetInputConnection(f.Pipe.Bind->GetOutputPort()); });
  auto badPoint = ffdrefine::Copy(f.Bound);
  badPoint->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  ok &= f.Fails(
    "NaN point", { "point 3", "NaN" }, [&] { refine->SetInputData(badPoint); },
    [&f] { f.Refine->SetInputConnection(f.Pipe.Bind->GetOutputPort()); });

  // Accepted: an empty object, and no refinement at all.
  f.Messages->Clear();
  auto empty = vtkSmartPointer<vtkPolyData>::New();
  empty->DeepCopy(f.Bound);
  empty->Initialize();
  refine->SetInputData(empty);
  refine->Update();
  ok &= Check(f.Messages->Errors.empty() && IsEmpty(refine->GetOutput()),
    "an empty object gives an empty output and no error");
  refine->SetInputConnection(f.Pipe.Bind->GetOutputPort());
  refine->SetMaximumLevel(0);
  refine->Update();
  ok &= Check(f.Messages->Errors.empty() &&
      refine->GetOutput()->GetNumberOfPoints() == f.Object->GetNumberOfPoints(),
    "MaximumLevel 0 deforms without refining");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
