// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDThreading
 * @brief   Threads for the heavy loops, and progress between blocks of them (private helper).
 *
 * The filters thread their loops without touching any process-wide setting: VTK's SMP backend
 * (Sequential by default in this build) stays whatever the application made it, so its other
 * filters behave as if ours were not loaded.
 * - While the application keeps VTK's default backend, the loops run on TBB directly (TBB's own
 *   thread pool, the one Embree uses too). Its workers stay alive between loops, where this
 *   VTK's STDThread backend starts threads anew for every loop (60-105 microseconds, as much as
 *   a whole small update). `tbb::global_control` limits them, as for any TBB program.
 * - When the application chose a backend (vtkSMPTools::SetBackend, or VTK_SMP_BACKEND_IN_USE in
 *   the environment, Sequential included), the loops follow that choice through vtkSMPTools.
 * For() runs ranges of up to a grain, and every loop when one thread is available, in the
 * calling thread. ForInBlocks() runs For() in a few sequential blocks and reports progress after
 * each, so ParaView shows a progress bar.
 */

#ifndef vtkFFDThreading_h
#define vtkFFDThreading_h

#include "vtkSMPTools.h"
#include "vtkType.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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
/** Smallest chunk of a threaded loop; shorter loops run in the calling thread. */
constexpr vtkIdType Grain = 16384;

/** True when the application chose VTK's SMP backend: our loops then go through vtkSMPTools. */
bool ApplicationChoseBackend();

/** Threads a loop can use now: TBB's limit, or the chosen VTK backend's estimate. */
int GetNumberOfThreads();

/**
 * `functor(begin, end)` over [first, last) in chunks of at least `grain` items (pass a larger
 * one for loops whose items are cheap), in the calling thread when one thread is available.
 */
template <typename Functor>
void For(vtkIdType first, vtkIdType last, Functor&& functor, vtkIdType grain = Grain)
{
  if (last - first <= grain || GetNumberOfThreads() <= 1)
  {
    if (first < last)
    {
      functor(first, last);
    }
    return;
  }
  if (ApplicationChoseBackend())
  {
    vtkSMPTools::For(first, last, grain, functor);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<vtkIdType>(first, last, grain),
    [&functor](const tbb::blocked_range<vtkIdType>& range)
    { functor(range.begin(), range.end()); });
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
