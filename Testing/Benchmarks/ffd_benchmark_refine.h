// SPDX-License-Identifier: BSD-3-Clause
// The "refine" case of ffd_benchmark: vtkFFDAdaptiveRefine on coarse objects under a
// multiresolution bump, against the uniform split that reaches the same distance.

#ifndef ffd_benchmark_refine_h
#define ffd_benchmark_refine_h

#include <string>

/** Run the case and print its figures, with "ok" or "MISS" against the targets. */
void RunRefineCase(const std::string& dataDir, bool quick);

#endif
