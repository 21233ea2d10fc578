// SPDX-License-Identifier: BSD-3-Clause
// Replays fuzz inputs through the same entry point as the libFuzzer target, with any compiler:
// `ffd_fuzz_replay <file or directory>...`. ctest runs it on Testing/Fuzz/regressions (every
// crash the fuzzer found, kept after the fix) and Testing/Fuzz/seeds. A broken contract aborts.
#include "FFDFuzzFilters.h"

#include <algorithm>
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
              << std::endl;
    FFDFuzzOneInput(bytes.data(), bytes.size());
  }
  const FFDFuzzCounts& counts = FFDFuzzGetCounts();
  std::cout << "replayed " << counts.Runs << " inputs: " << counts.SurfacesMade
            << " control surfaces made, " << counts.Bound << " objects bound ("
            << counts.BoundBlendedLimit << " blended with limit anchors), " << counts.Deformed
            << " deformed, " << counts.Refined << " refined, " << counts.OneStepDeformed
            << " one-step deformations, " << counts.SelectionMoves
            << " selections moved; every contract held" << std::endl;
  return 0;
}
