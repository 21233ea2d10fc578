// SPDX-License-Identifier: BSD-3-Clause
// Scale: a 5 000 000-point object binds and deforms (Loop, level 3, a 26-point box) on a
// 2-core machine. Prints the times and the peak memory (getrusage ru_maxrss), and checks the
// result: no edit means no motion, and moving the control mesh rigidly moves the object
// rigidly. Labelled `long` and `scale` (not in the default ctest run):
//   ctest --test-dir build -L scale --output-on-failure

#include "FFDTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"
#include "vtkFFDDeform.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>

#include <sys/resource.h>

namespace
{
using ffdtest::Check;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

double PeakMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0; // KiB on Linux
}

/// Largest |b - a - shift| over the points, sampled every `stride` points.
double MaxOffsetError(vtkPointSet* a, vtkPointSet* b, const double shift[3], vtkIdType stride)
{
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); i += stride)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      d2 += (q[c] - p[c] - shift[c]) * (q[c] - p[c] - shift[c]);
    }
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}
}

int TestFFDScale(int argc, char* argv[])
{
  vtkIdType count = 5000000;
  for (int a = 1; a + 1 < argc; ++a)
  {
    if (std::string(argv[a]) == "--points")
    {
      count = std::atoll(argv[a + 1]);
    }
  }
  const auto start = Clock::now();
  // The object: random points in a shell around the box surface, no cells (a point cloud of
  // 5M points: 120 MB of coordinates).
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(count);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(3);
  double* p = xyz->GetPointer(0);
  for (vtkIdType i = 0; i < count; ++i)
  {
    double d[3];
    for (double& c : d)
    {
      c = random->GetNextRangeValue(-1.0, 1.0);
    }
    const double r = random->GetNextRangeValue(0.5, 2.0) / std::max(1e-9, vtkMath::Norm(d));
    for (int c = 0; c < 3; ++c)
    {
      p[3 * i + c] = r * d[c];
    }
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  vtkNew<vtkPolyData> object;
  object->SetPoints(points);
  std::cout << "object of " << count << " points made in " << Seconds(start) << " s, peak "
            << PeakMiB() << " MiB" << std::endl;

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
  surface->SetInputData(control);
  movedSurface->SetInputData(control);
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  deform->SetInputConnection(bind->GetOutputPort());
  deform->SetSurfaceConnection(movedSurface->GetOutputPort());

  auto stage = Clock::now();
  bool ok = Check(bind->GetExecutive()->Update() == 1 && observer->Errors.empty(), "bind runs");
  const double bindSeconds = Seconds(stage);
  const double afterBind = PeakMiB();
  stage = Clock::now();
  ok &= Check(deform->GetExecutive()->Update() == 1 && observer->Errors.empty(), "deform runs");
  const double firstDeform = Seconds(stage);
  if (!ok)
  {
    std::cout << "errors: " << observer->Errors << std::endl;
    return EXIT_FAILURE;
  }
  auto* output = vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0));
  const double diagonal = ffdtest::Diagonal(object);
  const double zero[3] = { 0.0, 0.0, 0.0 };
  const double identity = MaxOffsetError(object, output, zero, 97);
  ok &= Check(identity <= 1e-9 * diagonal,
    "no edit, no motion: " + ffdtest::Format(identity) + " <= 1e-9 of the diagonal");

  // A rigid translation of the control mesh: one update of the moved surface and the object.
  auto shifted = ffdtest::MakeBox(2);
  const double shift[3] = { 0.3, -0.2, 0.5 };
  for (vtkIdType i = 0; i < shifted->GetNumberOfPoints(); ++i)
  {
    double q[3];
    shifted->GetPoint(i, q);
    shifted->GetPoints()->SetPoint(i, q[0] + shift[0], q[1] + shift[1], q[2] + shift[2]);
  }
  movedSurface->SetInputData(shifted);
  stage = Clock::now();
  ok &= Check(deform->GetExecutive()->Update() == 1 && observer->Errors.empty(),
    "deform by the translated control mesh runs");
  const double update = Seconds(stage);
  output = vtkPointSet::SafeDownCast(deform->GetOutputDataObject(0));
  const double rigid = MaxOffsetError(object, output, shift, 97);
  ok &= Check(rigid <= 1e-9 * diagonal,
    "a translated control mesh translates the object: " + ffdtest::Format(rigid));

  std::cout << "scale: " << count << " points, Loop level 3 of a " << control->GetNumberOfPoints()
            << "-point box (" << surface->GetOutput()->GetNumberOfPolys() << " triangles), "
            << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " thread(s) (VTK's SMP backend: " << vtkSMPTools::GetBackend() << ")" << std::endl;
  std::cout << "scale: bind " << bindSeconds << " s, first deform " << firstDeform
            << " s, update after a control edit " << update << " s" << std::endl;
  std::cout << "scale: peak memory " << afterBind << " MiB after binding, " << PeakMiB()
            << " MiB at the end (object coordinates alone: " << count * 24.0 / (1 << 20)
            << " MiB); total " << Seconds(start) << " s" << std::endl;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
