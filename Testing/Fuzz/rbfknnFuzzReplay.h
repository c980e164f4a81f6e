// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * The main() of a replay build of a fuzz target (RBFKNN_FUZZ_REPLAY): each file named
 * on the command line goes through LLVMFuzzerTestOneInput() once, as libFuzzer would
 * give it. Included at the end of the target's source.
 */
#ifndef rbfknnFuzzReplay_h
#define rbfknnFuzzReplay_h

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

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
  std::printf("%d input(s) replayed\n", replayed);
  return EXIT_SUCCESS;
}

#endif
