// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The main() of the replay executables (RBFKNNFuzzReplay, RBFKNNFuzzLASReplay): each file
 * named on the command line goes through the fuzz target it is linked with, as libFuzzer
 * would pass it. The ordinary test suite runs them on the committed corpora and regressions.
 */
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

/// Replays files through the fuzz target: RBFKNNFuzz[LAS]Replay FILE...
int main(int argc, char* argv[])
{
  int replayed = 0;
  for (int a = 1; a < argc; ++a)
  {
    std::ifstream file(argv[a], std::ios::binary);
    if (!file)
    {
      std::fprintf(stderr, "cannot read %s\n", argv[a]);
      return EXIT_FAILURE;
    }
    const std::vector<uint8_t> bytes(
      (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    ++replayed;
  }
  std::printf("%d input(s) replayed through %s\n", replayed, argv[0]);
  return EXIT_SUCCESS;
}
