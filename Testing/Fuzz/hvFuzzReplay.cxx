// SPDX-FileCopyrightText: 2026 HybridVolume developers
// SPDX-License-Identifier: BSD-3-Clause
// A main() for the fuzz targets in builds without libFuzzer (gcc, sanitizer builds):
// runs LLVMFuzzerTestOneInput once on every file named, or in the folders named, as
// libFuzzer does when given files. The ctests replay the seed and regression corpora
// (Testing/Fuzz/corpus/TARGET) this way: a crash, sanitizer report or failed check
// aborts, and an empty corpus is an error so that a wrong path cannot pass.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

int main(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i)
  {
    std::error_code ec;
    if (fs::is_directory(argv[i], ec))
    {
      for (const auto& entry : fs::directory_iterator(argv[i]))
      {
        if (entry.is_regular_file())
        {
          files.push_back(entry.path());
        }
      }
    }
    else if (fs::is_regular_file(argv[i], ec))
    {
      files.emplace_back(argv[i]);
    }
    else
    {
      std::fprintf(stderr, "%s: no such file or folder\n", argv[i]);
      return 2;
    }
  }
  if (files.empty())
  {
    std::fprintf(stderr, "no inputs to replay\n");
    return 2;
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files)
  {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes(
      (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // A copy of exactly the file's size, so that reads past it are reported.
    std::vector<uint8_t> data(bytes.begin(), bytes.end());
    LLVMFuzzerTestOneInput(data.data(), data.size());
  }
  std::printf("replayed %zu inputs\n", files.size());
  return 0;
}
