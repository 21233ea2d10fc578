// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file    vtkFFDAvailableMemory.h
 * @brief   The memory a filter may plan to use, for refusals before allocating (private).
 *
 * SPEC section 3: a request whose output would not fit in memory is refused, with the sizes,
 * before anything is allocated. The control surface checks its level against this, and the
 * limit binding its patch table; both take 80 % of the host's available memory, so the rest of
 * the pipeline keeps some.
 */
#ifndef vtkFFDAvailableMemory_h
#define vtkFFDAvailableMemory_h

#include <vtksys/SystemInformation.hxx>

namespace vtkFFDAvailableMemory
{
/** Bytes a filter may plan to allocate. */
inline double Bytes()
{
  vtksys::SystemInformation system;
  return static_cast<double>(system.GetHostMemoryAvailable()) * 1024.0 * 0.8;
}
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDAvailableMemory.h
