// SPDX-License-Identifier: BSD-3-Clause
// Progress: binding a large object, nearest and volume, reports progress through VTK
// (vtkCommand::ProgressEvent), the way ParaView's progress bar reads it. An observer on vtkFFDBind
// sees values that never decrease, start at 0, end at exactly 1 and include values strictly between
// (the filter's own reports between blocks of points, not only the executive's 0 and 1).

#include "FFDTestUtilities.h"

#include "vtkFFDBind.h"
#include "vtkFFDControlSurface.h"

#include <cstdlib>
#include <vector>

namespace
{
class ProgressRecorder : public vtkCommand
{
public:
  static ProgressRecorder* New() { return new ProgressRecorder; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Values.push_back(*static_cast<double*>(data));
  }
  std::vector<double> Values;
};

/// Bind `object` in `mode` and check its progress reports, with at least `needed` values
/// strictly between 0 and 1.
bool CheckProgress(vtkPointSet* object, int mode, const std::string& name, int needed)
{
  using ffdtest::Check;
  vtkNew<vtkFFDControlSurface> surface;
  surface->SetInputData(ffdtest::MakeCube());
  vtkNew<vtkFFDBind> bind;
  bind->SetBindingMode(mode);
  bind->SetInputData(object);
  bind->SetSurfaceConnection(surface->GetOutputPort());
  vtkNew<ProgressRecorder> recorder;
  bind->AddObserver(vtkCommand::ProgressEvent, recorder);
  bind->Update();

  const std::vector<double>& v = recorder->Values;
  bool ok = Check(bind->GetOutput()->GetNumberOfPoints() == object->GetNumberOfPoints(),
    name + ": the object is bound (" + std::to_string(object->GetNumberOfPoints()) + " points)");
  bool increasing = true;
  int between = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    increasing = increasing && (i == 0 || v[i] >= v[i - 1]);
    between += (v[i] > 0.0 && v[i] < 1.0) ? 1 : 0;
  }
  std::string values;
  for (double x : v)
  {
    values += " " + std::to_string(x);
  }
  std::cout << name << ": progress values:" << values << std::endl;
  ok &= Check(!v.empty() && v.front() == 0.0 && v.back() == 1.0,
    name + ": progress starts at 0 and ends at 1");
  ok &= Check(increasing, name + ": progress never decreases");
  ok &= Check(between >= needed,
    name + ": progress reports " + std::to_string(between) +
      " values strictly between 0 and 1 (need " + std::to_string(needed) + ")");
  return ok;
}
}

int TestFFDBindProgress(int, char*[])
{
  // 200 000 points: enough for the nearest binding to bind in several blocks; the volume
  // binding reports its classification and its nodes' binding.
  auto object = ffdtest::MakePointShells({ 0.3, 0.5, 0.7, 0.9 }, 50000, 1.0);
  bool ok = CheckProgress(object, vtkFFDBind::NEAREST, "nearest", 5);
  ok &= CheckProgress(object, vtkFFDBind::VOLUME, "volume", 2);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
