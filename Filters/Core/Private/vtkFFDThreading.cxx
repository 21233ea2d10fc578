// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDThreading.h"

#include "vtkAlgorithm.h"

#include <tbb/global_control.h>

#include <cstdlib>
#include <cstring>

bool vtkFFDThreading::ApplicationChoseBackend()
{
  return std::getenv("VTK_SMP_BACKEND_IN_USE") ||
    std::strcmp(vtkSMPTools::GetBackend(), "Sequential") != 0;
}

int vtkFFDThreading::GetNumberOfThreads()
{
  if (ApplicationChoseBackend())
  {
    return vtkSMPTools::GetEstimatedNumberOfThreads();
  }
  return static_cast<int>(
    tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

void vtkFFDThreading::ReportProgress(vtkAlgorithm* algorithm, double fraction)
{
  if (algorithm)
  {
    algorithm->UpdateProgress(fraction);
  }
}
