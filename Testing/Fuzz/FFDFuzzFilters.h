// SPDX-License-Identifier: BSD-3-Clause
// The fuzzing entry point shared by the libFuzzer target (FFDFuzzTarget.cxx, clang) and the
// replay driver of the normal build (FFDFuzzReplay.cxx, any compiler): one input of bytes
// becomes a control mesh, settings, an object and a moved control mesh, run through
// vtkFFDControlSurface, vtkFFDBind, vtkFFDDeform and vtkFFDAdaptiveRefine, then
// vtkFFDFreeFormDeformation against the same chain and vtkFFDMoveControlPoints with a selection.
// A broken contract (a failure without an error message, a non-empty output after a failure,
// non-finite or out-of-range output after a success, a one-step result other than the chain's)
// aborts, so the fuzzer records the input as a crash.

#ifndef FFDFuzzFilters_h
#define FFDFuzzFilters_h

#include <cstddef>
#include <cstdint>

/** Run one input; returns 0 (libFuzzer's convention). Aborts when a contract is broken. */
int FFDFuzzOneInput(const std::uint8_t* data, std::size_t size);

/** Counts over the inputs run so far in this process, for the replay driver's summary. */
struct FFDFuzzCounts
{
  long Runs = 0;
  long SurfacesMade = 0;
  long Bound = 0;
  long BoundBlendedLimit = 0; // of them, blended with limit anchors
  long Deformed = 0;
  long Refined = 0;
  long OneStepDeformed = 0;
  long SelectionMoves = 0;
};
const FFDFuzzCounts& FFDFuzzGetCounts();

#endif
