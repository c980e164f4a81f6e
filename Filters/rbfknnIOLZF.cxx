// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnIOLZF.h"

#include <cstring>

namespace rbfknn
{
namespace detail
{

std::size_t LZFDecompress(const unsigned char* input, std::size_t inputSize, unsigned char* output,
  std::size_t outputSize, std::string& error)
{
  std::size_t in = 0;
  std::size_t out = 0;
  while (in < inputSize)
  {
    const std::size_t control = input[in++];
    if (control < 32)
    {
      const std::size_t length = control + 1;
      if (length > inputSize - in)
      {
        error = "LZF literal run past the end of the compressed data";
        return 0;
      }
      if (length > outputSize - out)
      {
        error = "LZF data decompress to more bytes than declared";
        return 0;
      }
      std::memcpy(output + out, input + in, length);
      in += length;
      out += length;
      continue;
    }
    std::size_t length = control >> 5;
    if (length == 7)
    {
      if (in >= inputSize)
      {
        error = "LZF back reference cut off by the end of the compressed data";
        return 0;
      }
      length += input[in++];
    }
    if (in >= inputSize)
    {
      error = "LZF back reference cut off by the end of the compressed data";
      return 0;
    }
    const std::size_t distance = ((control & 31) << 8) + input[in++] + 1;
    length += 2;
    if (distance > out)
    {
      error = "LZF back reference before the start of the data";
      return 0;
    }
    if (length > outputSize - out)
    {
      error = "LZF data decompress to more bytes than declared";
      return 0;
    }
    // Byte by byte: the source may overlap the bytes being written.
    for (std::size_t i = 0; i < length; ++i, ++out)
    {
      output[out] = output[out - distance];
    }
  }
  return out;
}

} // namespace detail
} // namespace rbfknn
