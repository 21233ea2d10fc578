// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDThreading
 * @brief   Threads for the heavy loops, and progress between blocks of them (private helper).
 *
 * VTK's SMP backend defaults to Sequential in this build. UseThreadsUnlessChosen() selects
 * STDThread once, unless the user chose a backend (VTK_SMP_BACKEND_IN_USE). For() is
 * vtkSMPTools::For with a grain: this VTK's STDThread backend starts its threads anew for every
 * loop (about 60-105 microseconds, as much as a whole small update), so ranges of up to the
 * grain, and every loop when one thread is set, run in the calling thread, and larger ones in
 * chunks of at least the grain. ForInBlocks() runs For() in a few sequential blocks and reports
 * progress after each, so ParaView shows a progress bar and the work can be followed.
 */

#ifndef vtkFFDThreading_h
#define vtkFFDThreading_h

#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>

class vtkAlgorithm;

/**
 * Before a function that runs a heavy arithmetic loop: GCC 12+ on x86-64 builds it twice, for
 * the baseline and for x86-64-v3 (AVX2, FMA), and the loader picks the one the processor runs.
 * Fused multiply-adds take a sixth off the deformation loop. Results can then differ from a
 * baseline build's by rounding, never between runs on one machine. Functions the loop calls
 * must be FFD_ALWAYS_INLINE (vtkFFDLocalFrame.h) to inline into the clones.
 */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && __GNUC__ >= 12
#define FFD_HEAVY_LOOP __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define FFD_HEAVY_LOOP
#endif

namespace vtkFFDThreading
{
void UseThreadsUnlessChosen();

/** Smallest chunk of a threaded loop; shorter loops run in the calling thread. */
constexpr vtkIdType Grain = 16384;

/**
 * vtkSMPTools::For in chunks of at least `grain` items (pass a larger one for loops whose items
 * are cheap). With one thread to run on, the loop runs in the calling thread: the backend would
 * still start one.
 */
template <typename Functor>
void For(vtkIdType first, vtkIdType last, Functor&& functor, vtkIdType grain = Grain)
{
  if (last - first <= grain || vtkSMPTools::GetEstimatedNumberOfThreads() <= 1)
  {
    if (first < last)
    {
      functor(first, last);
    }
    return;
  }
  vtkSMPTools::For(first, last, grain, functor);
}

template <typename Functor>
void ForInBlocks(vtkAlgorithm* algorithm, vtkIdType count, Functor&& functor);

void ReportProgress(vtkAlgorithm* algorithm, double fraction);
}

template <typename Functor>
void vtkFFDThreading::ForInBlocks(vtkAlgorithm* algorithm, vtkIdType count, Functor&& functor)
{
  const vtkIdType blocks = count < 100000 ? 1 : 20;
  const vtkIdType blockSize = (count + blocks - 1) / blocks;
  for (vtkIdType begin = 0; begin < count; begin += blockSize)
  {
    const vtkIdType end = std::min(count, begin + blockSize);
    For(begin, end, functor);
    ReportProgress(algorithm, static_cast<double>(end) / static_cast<double>(count));
  }
}

#endif
// VTK-HeaderTest-Exclude: vtkFFDThreading.h
