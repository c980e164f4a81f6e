// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOLZF.h
 * @brief The LZF decompressor that PCD's DATA binary_compressed needs.
 *
 * LZF (Marc Lehmann's liblzf format, which PCL writes) is a byte stream of runs, each
 * starting with a control byte c:
 * - c < 32: a literal run, the next c + 1 bytes are copied to the output;
 * - c >= 32: a back reference, length L = c >> 5 (if L == 7, the next byte is added
 *   to it), then the low byte of the distance; it copies L + 2 bytes starting
 *   ((c & 31) << 8) + low + 1 bytes back in the output, which may overlap the bytes
 *   being written (a repeated pattern).
 * Written from that description; every run is checked against both buffers.
 */
#ifndef rbfknnIOLZF_h
#define rbfknnIOLZF_h

#include <cstddef>
#include <string>

namespace rbfknn
{
namespace detail
{
/**
 * Decompress `inputSize` bytes of LZF into `output` (room for `outputSize` bytes).
 * Returns the number of bytes written; on a malformed stream (a run past the end of
 * the input, a reference before the start of the output, more output than
 * `outputSize`) returns 0 and says why in `error`.
 */
std::size_t LZFDecompress(const unsigned char* input, std::size_t inputSize, unsigned char* output,
  std::size_t outputSize, std::string& error);
} // namespace detail
} // namespace rbfknn

#endif
