// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDThreading.h"

#include "vtkAlgorithm.h"

#include <cstdlib>
#include <mutex>

void vtkFFDThreading::UseThreadsUnlessChosen()
{
  static std::once_flag chosen;
  std::call_once(chosen,
    []
    {
      if (!std::getenv("VTK_SMP_BACKEND_IN_USE") &&
        std::string(vtkSMPTools::GetBackend()) == "Sequential")
      {
        vtkSMPTools::SetBackend("STDThread");
      }
    });
}

void vtkFFDThreading::ReportProgress(vtkAlgorithm* algorithm, double fraction)
{
  if (algorithm)
  {
    algorithm->UpdateProgress(fraction);
  }
}
