// SPDX-License-Identifier: BSD-3-Clause
// Replays fuzz inputs through the same entry point as the libFuzzer target, with any compiler:
// `ffd_fuzz_replay <file or directory>...`. ctest runs it on Testing/Fuzz/regressions (every
// crash the fuzzer found, kept after the fix) and Testing/Fuzz/seeds. A broken contract aborts.
// Each input's time is printed: an input that costs much of the fuzzer's minute shows.
#include "FFDFuzzFilters.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

int main(int argc, char* argv[])
{
  std::vector<std::filesystem::path> files;
  for (int a = 1; a < argc; ++a)
  {
    const std::filesystem::path path(argv[a]);
    if (std::filesystem::is_directory(path))
    {
      for (const auto& entry : std::filesystem::directory_iterator(path))
      {
        if (entry.is_regular_file() && entry.path().filename().string()[0] != '.')
        {
          files.push_back(entry.path());
        }
      }
    }
    else
    {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
  {
    std::cerr << "ffd_fuzz_replay: no input files" << std::endl;
    return 1;
  }
  for (const auto& file : files)
  {
    std::ifstream stream(file, std::ios::binary);
    const std::vector<unsigned char> bytes(
      (std::istreambuf_iterator<char>(stream)), std::istreambuf_iterator<char>());
    std::cout << "replaying " << file.filename().string() << " (" << bytes.size() << " bytes)"
              << std::flush;
    const auto start = std::chrono::steady_clock::now();
    FFDFuzzOneInput(bytes.data(), bytes.size());
    const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
    std::cout << ": " << took.count() << " ms" << std::endl;
  }
  std::cout << FFDFuzzDescribeCounts() << "; every contract held" << std::endl;
  return 0;
}
