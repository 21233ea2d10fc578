// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFFDThreading
 * @brief   Threads for the heavy loops, and progress between blocks of them (private helper).
 *
 * The filters thread their loops as many ways as VTK's SMP backend says, without changing it:
 * vtkSMPTools::GetEstimatedNumberOfThreads() of whatever backend the application runs
 * (vtkSMPTools::SetBackend, vtkSMPTools::LocalScope, vtkSMPTools::Initialize, or
 * VTK_SMP_BACKEND_IN_USE and VTK_SMP_MAX_THREADS in the environment). Sequential, this VTK's
 * default, means one thread: the loops run in the calling thread, as every VTK filter's do.
 * A threaded backend's count runs the loops on TBB's thread pool (the one Embree uses too),
 * in an arena of that many threads: its workers stay alive between loops, where this VTK's
 * STDThread backend starts threads anew for every loop (60-105 microseconds, as much as a
 * whole small update). Run() gives the same count to work that threads itself on TBB, such as
 * Embree's build of a search structure.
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
#include <tbb/task_arena.h>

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

/** Threads a loop can use now: the estimate of VTK's SMP backend (1 for Sequential). */
int GetNumberOfThreads();

/**
 * `work()` with TBB limited to `threads` threads: in the calling thread's arena when that has
 * no more, else in an arena of its own. Parallel TBB code inside it (ours, Embree's) uses no more.
 */
template <typename Work>
void RunOnThreads(int threads, Work&& work)
{
  if (threads >= tbb::this_task_arena::max_concurrency())
  {
    work();
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute(work);
}

/** `work()` with TBB limited to the threads of VTK's SMP backend (GetNumberOfThreads()). */
template <typename Work>
void Run(Work&& work)
{
  RunOnThreads(GetNumberOfThreads(), work);
}

/**
 * `functor(begin, end)` over [first, last) in chunks of at least `grain` items (pass a larger
 * one for loops whose items are cheap), in the calling thread when one thread is available.
 */
template <typename Functor>
void For(vtkIdType first, vtkIdType last, Functor&& functor, vtkIdType grain = Grain)
{
  const int threads = GetNumberOfThreads();
  if (last - first <= grain || threads <= 1)
  {
    if (first < last)
    {
      functor(first, last);
    }
    return;
  }
  RunOnThreads(threads,
    [&]
    {
      tbb::parallel_for(tbb::blocked_range<vtkIdType>(first, last, grain),
        [&functor](const tbb::blocked_range<vtkIdType>& range)
        { functor(range.begin(), range.end()); });
    });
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
