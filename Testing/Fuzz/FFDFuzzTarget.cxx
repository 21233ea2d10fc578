// SPDX-License-Identifier: BSD-3-Clause
// The libFuzzer target (Scripts/fuzz.sh builds it with clang -fsanitize=fuzzer,address,undefined).
#include "FFDFuzzFilters.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return FFDFuzzOneInput(data, size);
}
