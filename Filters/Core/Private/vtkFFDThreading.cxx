// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFFDThreading.h"

#include "vtkAlgorithm.h"

int vtkFFDThreading::GetNumberOfThreads()
{
  return std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
}

void vtkFFDThreading::ReportProgress(vtkAlgorithm* algorithm, double fraction)
{
  if (algorithm)
  {
    algorithm->UpdateProgress(fraction);
  }
}
