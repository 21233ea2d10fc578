// SPDX-License-Identifier: BSD-3-Clause
// Determinism across threads: the surface, the binding (FFDTriangle, FFDBarycentric, FFDLocal;
// with Limit FFDLimitPatch, FFDLimitParameter, FFDLimitLocal)
// and the deformed points are bitwise identical on the filters' own TBB threads (1 and 2, the
// default while VTK's backend is Sequential) and through an application's vtkSMPTools choice
// (STDThread on 1 and 2 threads, TBB on 2 when this VTK has it), ten runs in a row each, for a
// Loop surface and a Catmull-Clark limit surface. The object has enough points (60 000) that
// the threaded loops really split. And the filters leave VTK's SMP backend as they found it.

#include "FFDTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <tbb/global_control.h>

#include <cstring>
#include <string>
#include <vector>

namespace
{
using ffdtest::Check;

/// The bytes of a data array.
std::vector<unsigned char> Bytes(vtkDataArray* array)
{
  if (!array)
  {
    return {};
  }
  const auto* begin = static_cast<const unsigned char*>(array->GetVoidPointer(0));
  return std::vector<unsigned char>(
    begin, begin + array->GetNumberOfValues() * array->GetDataTypeSize());
}

struct Result
{
  std::vector<std::vector<unsigned char>> Arrays;
  bool Ok = false;
};

Result Run(const ffdtest::Setting& setting, vtkPolyData* object, int level)
{
  vtkNew<ffdtest::MessageObserver> observer;
  vtkNew<vtkFFDControlSurface> surface, movedSurface;
  vtkNew<vtkFFDBind> bind;
  vtkNew<vtkFFDDeform> deform;
  for (vtkAlgorithm* filter :
    std::initializer_list<vtkAlgorithm*>{ surface, movedSurface, bind, deform })
  {
    observer->Watch(filter);
  }
  auto control = ffdtest::MakeBox(2);
  auto moved = ffdtest::MakeBox(2);
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    moved->GetPoints()->SetPoint(i, p[0] * (1.0 + 0.2 * p[2]), p[1] + 0.1 * p[0] * p[0], p[2]);
  }
  for (vtkFFDControlSurface* s : { surface.Get(), movedSurface.Get() })
  {
    s->SetScheme(setting.Scheme);
    s->SetLimit(setting.Limit);
    s->SetLevel(level);
  }
  surface->SetInputData(control);
  movedSurface->SetInputData(moved);
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(movedSurface->GetOutputPort());
  Result result;
  result.Ok = deform->GetExecutive()->Update() == 1 && observer->Errors.empty();
  if (!result.Ok)
  {
    std::cout << "  errors: " << observer->Errors << std::endl;
    return result;
  }
  vtkPointData* pd = vtkPointSet::SafeDownCast(bind->GetOutputDataObject(0))->GetPointData();
  // A limit binding (Limit on) in place of the facet binding's three arrays.
  const bool limit = pd->HasArray("FFDLimitPatch") == 1;
  result.Arrays = { Bytes(surface->GetOutput()->GetPoints()->GetData()),
    Bytes(surface->GetOutput()->GetPointData()->GetArray("Normals")),
    Bytes(movedSurface->GetOutput()->GetPoints()->GetData()),
    Bytes(pd->GetArray(limit ? "FFDLimitPatch" : "FFDTriangle")),
    Bytes(pd->GetArray(limit ? "FFDLimitParameter" : "FFDBarycentric")),
    Bytes(pd->GetArray(limit ? "FFDLimitLocal" : "FFDLocal")),
    Bytes(vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0))->GetPoints()->GetData()) };
  return result;
}
}

int TestFFDDeterminism(int, char*[])
{
  // Points in shells inside, on and outside the box, with many near the medial planes, where
  // the nearest triangle is a tie and the rule that breaks it matters.
  auto object = ffdtest::MakePointShells({ 0.2, 0.6, 1.0, 1.4, 2.5 }, 12000, 1.0, 11);
  const char* names[] = { "surface points", "surface normals", "moved surface points",
    "FFDTriangle (FFDLimitPatch)", "FFDBarycentric (FFDLimitParameter)",
    "FFDLocal (FFDLimitLocal)", "deformed points" };
  // Backend "" is the default: VTK's Sequential backend untouched, the filters on TBB.
  struct Backend
  {
    const char* Name;
    int Threads;
  };
  std::vector<Backend> backends = { { "", 1 }, { "", 2 }, { "STDThread", 1 }, { "STDThread", 2 } };
  const std::string initialBackend = vtkSMPTools::GetBackend();
  bool ok = Check(Run({ vtkFFDControlSurface::LOOP, false }, object, 2).Ok &&
      vtkSMPTools::GetBackend() == initialBackend,
    "a pipeline run leaves VTK's SMP backend at " + initialBackend);
  if (vtkSMPTools::SetBackend("TBB"))
  {
    backends.push_back({ "TBB", 2 });
  }
  else
  {
    std::cout << "note: this VTK has no TBB backend; Sequential and STDThread only" << std::endl;
  }
  vtkSMPTools::SetBackend(initialBackend.c_str());

  const ffdtest::Setting settings[] = { { vtkFFDControlSurface::LOOP, false },
    { vtkFFDControlSurface::CATMULL_CLARK, true } };
  for (const auto& setting : settings)
  {
    Result reference;
    for (const Backend& backend : backends)
    {
      const std::string name = *backend.Name ? backend.Name : "TBB of the filters";
      const char* selected = *backend.Name ? backend.Name : initialBackend.c_str();
      ok &= Check(vtkSMPTools::SetBackend(selected) && vtkSMPTools::GetBackend() == std::string(selected),
        "backend " + std::string(selected) + " selected");
      vtkSMPTools::Initialize(backend.Threads);
      const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, backend.Threads);
      for (int run = 0; run < 10; ++run)
      {
        Result result = Run(setting, object, 3);
        const std::string what = setting.Name() + ", " + name + " on " +
          std::to_string(backend.Threads) + " thread(s), run " + std::to_string(run + 1);
        if (!result.Ok)
        {
          ok &= Check(false, what + ": the pipeline runs");
          continue;
        }
        if (reference.Arrays.empty())
        {
          reference = result;
          continue;
        }
        bool same = true;
        for (std::size_t a = 0; a < result.Arrays.size(); ++a)
        {
          if (result.Arrays[a].empty() || result.Arrays[a] != reference.Arrays[a])
          {
            same = false;
            Check(false, what + ": " + names[a] + " bitwise as the first run");
          }
        }
        if (run == 9 || !same)
        {
          ok &= Check(same, what + ": all seven arrays bitwise as the first run on one thread");
        }
      }
    }
  }
  vtkSMPTools::SetBackend(initialBackend.c_str());
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
