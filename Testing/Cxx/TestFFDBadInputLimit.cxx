// SPDX-License-Identifier: BSD-3-Clause
// Bad input for limit bindings (SPEC section 3): a limit-bound object whose arrays are malformed
// (a missing array, wrong components, a patch id out of range, NaN or far-off parameters, a
// floating-point patch array), a limit binding deformed with a surface of other patches (another
// level, an edited FFDLimitSignature) or with a surface that is not a limit surface, and a
// limit surface whose control arrays are damaged, and adaptive refinement of a limit binding
// (not supported yet): each is refused with an error that names the problem, and the output
// is empty. The same for a blended binding with limit anchors (FFDBlendLimitPatch, ...: bad
// patch ids, NaN or far-off parameters, wrong components, signature mismatches), and for a
// control mesh whose limit patches would not fit in memory. A good run comes first each time,
// so the error is not the leftover of a first execution.

#include "FFDTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkFFDAdaptiveRefine.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <sys/resource.h>

namespace
{
using ffdtest::Check;
using ffdtest::MessageObserver;
using Words = std::vector<std::string>;

using ffdtest::IsEmpty;

/// Update `deform` and check it fails, naming every one of `words`, with an empty output.
bool ExpectError(
  vtkFFDDeform* deform, MessageObserver* observer, const Words& words, const std::string& what)
{
  observer->Clear();
  const int status = deform->GetExecutive()->Update();
  bool ok = Check(status == 0, what + ": Update returns failure");
  for (const std::string& word : words)
  {
    ok &= Check(observer->ErrorSays(word), what + ": the error says '" + word + "'");
  }
  ok &= Check(IsEmpty(deform->GetOutputDataObject(0)), what + ": the output is empty");
  if (!ok)
  {
    std::cout << "  the errors were: " << observer->Errors << std::endl;
  }
  return ok;
}

vtkSmartPointer<vtkPolyData> LimitSurface(vtkPolyData* control, int level, bool limit = true)
{
  auto surface = ffdtest::MakeSurface(
    control, ffdtest::Setting{ vtkFFDControlSurface::CATMULL_CLARK, limit }, level);
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(surface->GetOutput());
  return copy;
}

struct Scene
{
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPointSet> Bound;
};

Scene MakeScene(bool blended = false)
{
  Scene scene;
  scene.Surface = LimitSurface(ffdtest::MakeBox(2), 2);
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: its arrays are the ones tampered with here
  if (blended)
  {
    bind->SetBindingModeToBlended();
    bind->SetMaximumAnchors(4);
  }
  bind->SetInputData(ffdtest::MakePointShells({ 0.5, 1.5 }, 50, 1.0));
  bind->SetSurfaceData(scene.Surface);
  bind->Update();
  scene.Bound = vtkSmartPointer<vtkPolyData>::New();
  scene.Bound->DeepCopy(bind->GetOutput());
  return scene;
}

template <typename Data>
vtkSmartPointer<Data> Edited(Data* data, const std::function<void(Data*)>& change)
{
  auto copy = vtkSmartPointer<Data>::New();
  copy->DeepCopy(data);
  change(copy);
  return copy;
}

/// Deform the good scene, then `bound` with `surface`: the second run must fail with `words`.
bool Rejected(const Scene& scene, vtkPointSet* bound, vtkPolyData* surface, const Words& words,
  const std::string& what)
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDDeform> deform;
  observer->Watch(deform);
  deform->SetInputData(scene.Bound);
  deform->SetSurfaceData(scene.Surface);
  observer->Clear();
  bool ok = Check(deform->GetExecutive()->Update() == 1 && observer->Errors.empty() &&
      !IsEmpty(deform->GetOutput()),
    what + " (good run first): the deformation succeeds");
  deform->SetInputData(bound);
  deform->SetSurfaceData(surface);
  return ExpectError(deform, observer, words, what) && ok;
}

vtkSmartPointer<vtkPointSet> WithPointArray(vtkPointSet* bound, vtkDataArray* array)
{
  return Edited<vtkPointSet>(
    bound, [array](vtkPointSet* copy) { copy->GetPointData()->AddArray(array); });
}

bool TestBindingArrays(const Scene& scene)
{
  const vtkIdType n = scene.Bound->GetNumberOfPoints();
  bool ok = Check(scene.Bound->GetPointData()->HasArray("FFDLimitPatch") == 1,
    "the object is bound to the limit surface");
  auto missing = Edited<vtkPointSet>(
    scene.Bound, [](vtkPointSet* copy) { copy->GetPointData()->RemoveArray("FFDLimitParameter"); });
  ok &= Rejected(scene, missing, scene.Surface, { "no point array 'FFDLimitParameter'" },
    "object without FFDLimitParameter");

  vtkNew<vtkDoubleArray> flat;
  flat->SetName("FFDLimitLocal");
  flat->SetNumberOfComponents(2);
  flat->SetNumberOfTuples(n);
  flat->Fill(0.0);
  ok &= Rejected(scene, WithPointArray(scene.Bound, flat), scene.Surface,
    { "'FFDLimitLocal' has 2 components, expected 3" }, "FFDLimitLocal with 2 components");

  vtkNew<vtkIdTypeArray> patches;
  patches->DeepCopy(scene.Bound->GetPointData()->GetArray("FFDLimitPatch"));
  patches->SetValue(3, 1 << 30);
  patches->SetValue(9, -2);
  ok &= Rejected(scene, WithPointArray(scene.Bound, patches), scene.Surface,
    { "2 points of 'FFDLimitPatch'", "patches" }, "FFDLimitPatch with 2 ids out of range");

  vtkNew<vtkFloatArray> floating;
  floating->DeepCopy(scene.Bound->GetPointData()->GetArray("FFDLimitPatch"));
  floating->SetName("FFDLimitPatch");
  ok &= Rejected(scene, WithPointArray(scene.Bound, floating), scene.Surface,
    { "'FFDLimitPatch' must hold integers" }, "FFDLimitPatch of floats");

  for (double bad : { std::numeric_limits<double>::quiet_NaN(), 1e300 })
  {
    vtkNew<vtkDoubleArray> parameters;
    parameters->DeepCopy(scene.Bound->GetPointData()->GetArray("FFDLimitParameter"));
    parameters->SetComponent(5, 1, bad);
    ok &= Rejected(scene, WithPointArray(scene.Bound, parameters), scene.Surface,
      { "1 points of 'FFDLimitParameter'", "not finite" },
      "FFDLimitParameter with t = " + std::to_string(bad));
  }
  return ok;
}

/// Weights of point 6 (its first two anchors) changed by `change`.
vtkSmartPointer<vtkPointSet> WithWeights(
  const Scene& scene, const std::function<void(double*)>& change)
{
  vtkNew<vtkDoubleArray> weights;
  weights->DeepCopy(scene.Bound->GetPointData()->GetArray("FFDBlendLimitWeight"));
  weights->SetName("FFDBlendLimitWeight");
  change(weights->GetPointer(6 * weights->GetNumberOfComponents()));
  return WithPointArray(scene.Bound, weights);
}

/// Blended weights that are not a partition of unity: all tripled, one negative (the sum kept
/// 1), a NaN; and all tripled in place after a good run, which the filter must check again.
bool TestBlendedWeights(const Scene& scene)
{
  const Words words = { "'FFDBlendLimitWeight' at point", "sum to 1" };
  auto tripled = Edited<vtkPointSet>(scene.Bound,
    [](vtkPointSet* copy)
    {
      auto* w = copy->GetPointData()->GetArray("FFDBlendLimitWeight");
      for (vtkIdType i = 0; i < w->GetNumberOfValues(); ++i)
      {
        w->SetVariantValue(i, 3.0 * w->GetVariantValue(i).ToDouble());
      }
    });
  bool ok = Rejected(scene, tripled, scene.Surface, words, "FFDBlendLimitWeight tripled");
  const bool twoAnchors =
    scene.Bound->GetPointData()->GetArray("FFDBlendLimitPatch")->GetComponent(6, 1) != -1;
  ok &= Check(twoAnchors, "point 6 has two anchors (the case below needs them)");
  const auto negative = [](double* w)
  {
    w[1] += w[0] + 0.5;
    w[0] = -0.5;
  };
  ok &= Rejected(scene, WithWeights(scene, negative), scene.Surface, words,
    "FFDBlendLimitWeight with a negative weight, the sum kept 1");
  ok &= Rejected(scene,
    WithWeights(scene, [](double* w) { w[0] = std::numeric_limits<double>::quiet_NaN(); }),
    scene.Surface, words, "FFDBlendLimitWeight with a NaN");

  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDDeform> deform;
  observer->Watch(deform);
  auto bound = Edited<vtkPointSet>(scene.Bound, [](vtkPointSet*) {});
  deform->SetInputData(bound);
  deform->SetSurfaceData(scene.Surface);
  ok &= Check(deform->GetExecutive()->Update() == 1 && observer->Errors.empty(),
    "blended limit weights (good run before tripling them in place): the deformation succeeds");
  auto* w = bound->GetPointData()->GetArray("FFDBlendLimitWeight");
  for (vtkIdType i = 0; i < w->GetNumberOfValues(); ++i)
  {
    w->SetVariantValue(i, 3.0 * w->GetVariantValue(i).ToDouble());
  }
  w->Modified();
  bound->Modified();
  return ExpectError(deform, observer, words, "FFDBlendLimitWeight tripled in place") && ok;
}

/// A blended binding with limit anchors (K = 4): the same damage, named by its arrays.
bool TestBlendedBindingArrays(const Scene& scene)
{
  const vtkIdType n = scene.Bound->GetNumberOfPoints();
  bool ok = Check(scene.Bound->GetPointData()->HasArray("FFDBlendLimitPatch") == 1 &&
      scene.Bound->GetPointData()->HasArray("FFDBlendTriangle") == 0,
    "the object is bound blended with limit anchors");
  auto missing = Edited<vtkPointSet>(scene.Bound,
    [](vtkPointSet* copy) { copy->GetPointData()->RemoveArray("FFDBlendLimitParameter"); });
  ok &= Rejected(scene, missing, scene.Surface, { "no point array 'FFDBlendLimitParameter'" },
    "object without FFDBlendLimitParameter");

  vtkNew<vtkDoubleArray> flat;
  flat->SetName("FFDBlendLimitLocal");
  flat->SetNumberOfComponents(2);
  flat->SetNumberOfTuples(n);
  flat->Fill(0.0);
  ok &= Rejected(scene, WithPointArray(scene.Bound, flat), scene.Surface,
    { "'FFDBlendLimitLocal' has 2 components, expected 12" },
    "FFDBlendLimitLocal with 2 components");

  vtkNew<vtkIdTypeArray> patches;
  patches->DeepCopy(scene.Bound->GetPointData()->GetArray("FFDBlendLimitPatch"));
  patches->SetComponent(3, 0, 1 << 30);
  patches->SetComponent(9, 0, -2);
  ok &= Rejected(scene, WithPointArray(scene.Bound, patches), scene.Surface,
    { "2 points of 'FFDBlendLimitPatch'", "patches" },
    "FFDBlendLimitPatch with 2 ids out of range");

  vtkNew<vtkFloatArray> floating;
  floating->DeepCopy(scene.Bound->GetPointData()->GetArray("FFDBlendLimitPatch"));
  floating->SetName("FFDBlendLimitPatch");
  ok &= Rejected(scene, WithPointArray(scene.Bound, floating), scene.Surface,
    { "'FFDBlendLimitPatch' must hold integers" }, "FFDBlendLimitPatch of floats");

  for (double bad : { std::numeric_limits<double>::quiet_NaN(), 1e300, -3.0 })
  {
    vtkNew<vtkDoubleArray> parameters;
    parameters->DeepCopy(scene.Bound->GetPointData()->GetArray("FFDBlendLimitParameter"));
    parameters->SetComponent(5, 1, bad);
    ok &= Rejected(scene, WithPointArray(scene.Bound, parameters), scene.Surface,
      { "1 points of 'FFDBlendLimitParameter'", "not finite or outside" },
      "FFDBlendLimitParameter with t = " + ffdtest::Format(bad));
  }

  vtkNew<vtkDoubleArray> local;
  local->DeepCopy(scene.Bound->GetPointData()->GetArray("FFDBlendLimitLocal"));
  local->SetComponent(7, 2, std::numeric_limits<double>::infinity());
  ok &= Rejected(scene, WithPointArray(scene.Bound, local), scene.Surface,
    { "1 points would move to NaN or infinite", "FFDBlendLimitLocal" },
    "FFDBlendLimitLocal with an infinite value");
  return TestBlendedWeights(scene) && ok;
}

bool TestSignatures(const Scene& scene)
{
  auto box = ffdtest::MakeBox(2);
  bool ok =
    Rejected(scene, scene.Bound, LimitSurface(box, 3), { "does not match", "level 2", "level 3" },
      "a limit surface of level 3 for a binding of level 2");
  auto edited = Edited<vtkPointSet>(scene.Bound,
    [](vtkPointSet* copy)
    {
      vtkNew<vtkStringArray> signature;
      signature->SetName("FFDLimitSignature");
      signature->InsertNextValue("CatmullClark limit patches: 1 ptex faces");
      copy->GetFieldData()->AddArray(signature);
    });
  ok &= Rejected(scene, edited, scene.Surface, { "does not match", "1 ptex faces" },
    "an edited FFDLimitSignature");
  ok &= Rejected(scene, scene.Bound, LimitSurface(box, 2, false),
    { "not a limit surface", "FFDLimitControlPoints" }, "a surface with Limit off");
  return ok;
}

bool TestLimitSurfaceArrays(const Scene& scene)
{
  auto outside = Edited<vtkPolyData>(scene.Surface,
    [](vtkPolyData* copy)
    {
      auto* points =
        vtkIdTypeArray::SafeDownCast(copy->GetFieldData()->GetAbstractArray("FFDLimitFacePoints"));
      points->SetValue(4, 1000);
    });
  bool ok = Rejected(scene, scene.Bound, outside, { "limit face point 4", "1000" },
    "a limit surface naming control point 1000");
  auto nan = Edited<vtkPolyData>(scene.Surface,
    [](vtkPolyData* copy)
    {
      auto* points = vtkDoubleArray::SafeDownCast(
        copy->GetFieldData()->GetAbstractArray("FFDLimitControlPoints"));
      points->SetComponent(7, 0, std::numeric_limits<double>::quiet_NaN());
    });
  ok &= Rejected(scene, scene.Bound, nan, { "limit control point 7", "NaN" },
    "a limit surface with a NaN control point");
  return ok;
}

/// vtkFFDAdaptiveRefine does not refine limit bindings yet: it must say so by name.
bool TestAdaptiveRefine(
  const Scene& scene, const std::string& named = "limit binding ('FFDLimitPatch')")
{
  vtkNew<MessageObserver> observer;
  vtkNew<vtkTrivialProducer> surface;
  surface->SetOutput(scene.Surface);
  vtkNew<vtkFFDAdaptiveRefine> refine;
  observer->Watch(refine);
  refine->SetInputData(scene.Bound);
  refine->SetSurfaceConnection(surface->GetOutputPort());
  refine->SetRestSurfaceConnection(surface->GetOutputPort());
  observer->Clear();
  bool ok = Check(refine->GetExecutive()->Update() == 0, "refine a limit binding: Update fails");
  ok &= Check(observer->ErrorSays(named) && observer->ErrorSays("Limit off"),
    "refine a limit binding: the error names the " + named + " and the way out");
  ok &=
    Check(IsEmpty(refine->GetOutputDataObject(0)), "refine a limit binding: the output is empty");
  if (!ok)
  {
    std::cout << "  the errors were: " << observer->Errors << std::endl;
  }
  return ok;
}

/// The process's peak resident memory so far, in MiB.
double PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // KiB on Linux
}

/// A control mesh whose exact limit surface would not fit in memory is refused by name before
/// anything is refined: Catmull-Clark on 360,000 triangles makes a ptex face and two irregular
/// corners for each of their corners, about 3.6e7 patches, over 100 GB. "Before" is checked on
/// the process's peak memory, which a refinement would raise by gigabytes (a clock would not
/// do: under valgrind the refusal itself takes seconds).
bool TestLimitTooLarge()
{
  auto surface = ffdtest::MakeSurface(ffdtest::MakeRegularTorus(600, 300),
    ffdtest::Setting{ vtkFFDControlSurface::CATMULL_CLARK, true }, 0);
  vtkNew<MessageObserver> observer;
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingModeToNearest(); // the paper's rule: its arrays are the ones tampered with here
  observer->Watch(bind);
  bind->SetInputData(ffdtest::MakePointShells({ 0.5 }, 20, 1.0));
  bind->SetSurfaceConnection(surface->GetOutputPort());
  observer->Clear();
  const double peakBefore = PeakMemoryMiB();
  bool ok = Check(bind->GetExecutive()->Update() == 0, "a limit surface too large: Update fails");
  const double growth = PeakMemoryMiB() - peakBefore;
  for (const char* word : { "exact limit surface", "patches", "MiB available", "Limit off" })
  {
    ok &= Check(observer->ErrorSays(word),
      std::string("a limit surface too large: the error says '") + word + "'");
  }
  ok &= Check(IsEmpty(bind->GetOutputDataObject(0)), "a limit surface too large: empty output");
  ok &= Check(growth < 1024.0,
    "a limit surface too large: the peak memory grew " + ffdtest::Format(growth) +
      " MiB (< 1 GiB: not refined)");
  if (!ok)
  {
    std::cout << "  the errors were: " << observer->Errors << std::endl;
  }
  return ok;
}
}

int TestFFDBadInputLimit(int, char*[])
{
  const Scene scene = MakeScene();
  bool ok = TestBindingArrays(scene);
  ok &= TestSignatures(scene);
  ok &= TestLimitSurfaceArrays(scene);
  ok &= TestAdaptiveRefine(scene);
  const Scene blended = MakeScene(true);
  ok &= TestBlendedBindingArrays(blended);
  ok &= TestSignatures(blended);
  ok &= TestLimitSurfaceArrays(blended);
  ok &= TestAdaptiveRefine(blended, "blended binding with limit anchors ('FFDBlendLimitPatch')");
  ok &= TestLimitTooLarge();
  std::cout << (ok ? "TestFFDBadInputLimit passed" : "TestFFDBadInputLimit FAILED") << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
