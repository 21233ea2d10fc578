// SPDX-License-Identifier: BSD-3-Clause
// The libFuzzer target (Scripts/fuzz.sh runs it from the instrumented tree of
// Scripts/sanitizer-build.sh). When libFuzzer ends the run it exits, and the counts of the paths
// the inputs reached are printed last (Scripts/fuzz.sh shows them).
#include "FFDFuzzFilters.h"

#include <cstdio>
#include <cstdlib>

namespace
{
void PrintCounts()
{
  std::fprintf(stderr, "%s\n", FFDFuzzDescribeCounts().c_str());
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  std::atexit(PrintCounts);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return FFDFuzzOneInput(data, size);
}
