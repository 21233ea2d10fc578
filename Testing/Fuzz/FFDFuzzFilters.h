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
#include <string>

/** Run one input; returns 0 (libFuzzer's convention). Aborts when a contract is broken. */
int FFDFuzzOneInput(const std::uint8_t* data, std::size_t size);

/** How many inputs reached each path, over the inputs run so far in this process: the
 * replay's summary and the fuzzer's last line, so a path that no input reaches shows. */
struct FFDFuzzCounts
{
  long Runs = 0;
  long SurfacesMade = 0;
  long Bound = 0;
  long BoundNearest = 0; // of them, by binding kind
  long BoundBlended = 0;
  long BoundLimit = 0;
  long BoundBlendedLimit = 0;
  long BoundVolume = 0;
  long Deformed = 0;
  long TamperedBindings = 0; // deformations of a damaged copy of the binding
  long LocalUpdates = 0;     // control points dragged after a deformation, checked bitwise
  long Refined = 0;
  long OneStepDeformed = 0;
  long SelectionMoves = 0;
};
const FFDFuzzCounts& FFDFuzzGetCounts();

/** The counts as one line, "FFD fuzz paths: N inputs, N surfaces, ...". */
std::string FFDFuzzDescribeCounts();

#endif
