// SPDX-License-Identifier: BSD-3-Clause
// Determinism across threads: the surface, the binding (FFDTriangle, FFDBarycentric, FFDLocal;
// with Limit FFDLimitPatch, FFDLimitParameter, FFDLimitLocal)
// and the deformed points are bitwise identical under every SMP backend the application can
// choose (Sequential; STDThread on 1 and 2 threads; TBB on 2 when this VTK has it), ten runs in
// a row each, for a Loop surface and a Catmull-Clark limit surface, and three in a row for a
// volume binding on the latter (FFDVolumeRest and the deformed points). The object has enough
// points (60 000) that the threaded loops really split. Sequential means one thread: no TBB worker
// enters the loops or Embree's build, where two STDThread threads let one in. And the filters
// leave VTK's SMP backend as they found it.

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

#include <tbb/task_scheduler_observer.h>

#include <atomic>
#include <thread>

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

Result Run(
  const ffdtest::Setting& setting, vtkPolyData* object, int level, int mode = vtkFFDBind::NEAREST)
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
  bind->SetBindingMode(mode);
  // A 24-node grid: about 9,000 deep nodes, enough for two multigrid levels whose loops split
  // into several blocks, at a fifth of the default grid's cost (the test also runs under ASan).
  bind->SetVolumeResolution(24);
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
  // A limit binding (Limit on) in place of the facet binding's three arrays; a volume binding
  // has its rest positions only (three times, to keep the count of arrays).
  const bool limit = pd->HasArray("FFDLimitPatch") == 1;
  if (mode == vtkFFDBind::VOLUME)
  {
    const auto rest = Bytes(pd->GetArray("FFDVolumeRest"));
    result.Arrays = { Bytes(surface->GetOutput()->GetPoints()->GetData()),
      Bytes(surface->GetOutput()->GetPointData()->GetArray("Normals")),
      Bytes(movedSurface->GetOutput()->GetPoints()->GetData()), rest, rest, rest,
      Bytes(vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0))->GetPoints()->GetData()) };
    return result;
  }
  result.Arrays = { Bytes(surface->GetOutput()->GetPoints()->GetData()),
    Bytes(surface->GetOutput()->GetPointData()->GetArray("Normals")),
    Bytes(movedSurface->GetOutput()->GetPoints()->GetData()),
    Bytes(pd->GetArray(limit ? "FFDLimitPatch" : "FFDTriangle")),
    Bytes(pd->GetArray(limit ? "FFDLimitParameter" : "FFDBarycentric")),
    Bytes(pd->GetArray(limit ? "FFDLimitLocal" : "FFDLocal")),
    Bytes(vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0))->GetPoints()->GetData()) };
  return result;
}

/// Counts the entries of TBB worker threads into the default arena (a worker may enter twice).
class WorkerCounter : public tbb::task_scheduler_observer
{
public:
  WorkerCounter() { this->observe(true); }
  void on_scheduler_entry(bool isWorker) override
  {
    if (isWorker)
    {
      ++this->Entries;
    }
  }
  std::atomic<int> Entries{ 0 };
};

/// The one counter of the process, never destroyed: oneTBB frees the record of an observer
/// that stops observing only when the workers that saw it pass by again, which at exit they
/// do not (LeakSanitizer reports it).
WorkerCounter& Workers()
{
  static WorkerCounter* counter = new WorkerCounter;
  return *counter;
}

/// Entries of TBB workers into one pipeline run (Limit on: the patch loops too) under `backend`.
int WorkersInRun(const char* backend, int threads, vtkPolyData* object)
{
  int entries = -1;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, backend, false },
    [&]
    {
      WorkerCounter& counter = Workers();
      counter.Entries = 0;
      if (Run({ vtkFFDControlSurface::CATMULL_CLARK, true }, object, 3).Ok)
      {
        entries = counter.Entries;
      }
    });
  return entries;
}

/// An application's Sequential means one thread; a threaded backend's threads are used.
bool TestSequentialMeansOneThread(vtkPolyData* object)
{
  const int sequential = WorkersInRun("Sequential", 1, object);
  bool ok = Check(sequential == 0,
    "Sequential chosen by the application: entries of TBB workers into the run: " +
      std::to_string(sequential));
  if (std::thread::hardware_concurrency() < 2)
  {
    std::cout << "note: one hardware thread; the threaded half of the check is left out"
              << std::endl;
    return ok;
  }
  const int threaded = WorkersInRun("STDThread", 2, object);
  ok &= Check(threaded > 0,
    "STDThread on 2 threads: entries of TBB workers into the run: " + std::to_string(threaded) +
      " (the count sees threads)");
  return ok;
}
}

int TestFFDDeterminism(int, char*[])
{
  // Points in shells inside, on and outside the box, with many near the medial planes, where
  // the nearest triangle is a tie and the rule that breaks it matters.
  auto object = ffdtest::MakePointShells({ 0.2, 0.6, 1.0, 1.4, 2.5 }, 12000, 1.0, 11);
  const char* names[] = { "surface points", "surface normals", "moved surface points",
    "FFDTriangle (FFDLimitPatch)", "FFDBarycentric (FFDLimitParameter)", "FFDLocal (FFDLimitLocal)",
    "deformed points" };
  const std::string initialBackend = vtkSMPTools::GetBackend();
  bool ok = Check(Run({ vtkFFDControlSurface::LOOP, false }, object, 2).Ok &&
      vtkSMPTools::GetBackend() == initialBackend,
    "a pipeline run leaves VTK's SMP backend at " + initialBackend);
  ok &= TestSequentialMeansOneThread(object);
  struct Backend
  {
    const char* Name;
    int Threads;
  };
  std::vector<Backend> backends = { { "Sequential", 1 }, { "STDThread", 1 }, { "STDThread", 2 } };
  if (vtkSMPTools::SetBackend("TBB"))
  {
    backends.push_back({ "TBB", 2 });
  }
  else
  {
    std::cout << "note: this VTK has no TBB backend; Sequential and STDThread only" << std::endl;
  }
  vtkSMPTools::SetBackend(initialBackend.c_str());

  struct Case
  {
    ffdtest::Setting Surface;
    int Mode;
    int Runs;
  };
  // The volume binding's solve and B-spline read are threaded too: fewer runs, it costs more.
  const Case cases[] = { { { vtkFFDControlSurface::LOOP, false }, vtkFFDBind::NEAREST, 10 },
    { { vtkFFDControlSurface::CATMULL_CLARK, true }, vtkFFDBind::NEAREST, 10 },
    { { vtkFFDControlSurface::CATMULL_CLARK, true }, vtkFFDBind::VOLUME, 3 } };
  for (const Case& c : cases)
  {
    const ffdtest::Setting& setting = c.Surface;
    Result reference;
    for (const Backend& backend : backends)
    {
      const std::string name = backend.Name;
      ok &= Check(vtkSMPTools::SetBackend(backend.Name) && vtkSMPTools::GetBackend() == name,
        "backend " + name + " selected");
      vtkSMPTools::Initialize(backend.Threads);
      for (int run = 0; run < c.Runs; ++run)
      {
        Result result = Run(setting, object, 3, c.Mode);
        const std::string what = setting.Name() + (c.Mode == vtkFFDBind::VOLUME ? " volume" : "") +
          ", " + name + " on " + std::to_string(backend.Threads) + " thread(s), run " +
          std::to_string(run + 1);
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
        if (run == c.Runs - 1 || !same)
        {
          ok &= Check(same, what + ": all seven arrays bitwise as the first run on one thread");
        }
      }
    }
  }
  vtkSMPTools::SetBackend(initialBackend.c_str());
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
