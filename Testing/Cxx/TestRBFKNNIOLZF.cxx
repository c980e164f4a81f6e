// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The LZF decompressor (rbfknnIOLZF.h) on hand-made streams whose output is written
// out here: literal runs, short and long back references, overlapping copies, and
// the malformed streams it must refuse.
#include "rbfknnIOLZF.h"

#include "rbfknnTestHelpers.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

// The streams are written with octal escapes (\340 is 0xe0), which end at a letter.
namespace
{
/// Decompress `stream` into at most `room` bytes: the output, or "!" and the error.
std::string Decode(const std::string& stream, std::size_t room)
{
  std::vector<unsigned char> out(room + 1);
  std::string error;
  const std::size_t n = rbfknn::detail::LZFDecompress(
    reinterpret_cast<const unsigned char*>(stream.data()), stream.size(), out.data(), room, error);
  return error.empty() ? std::string(reinterpret_cast<const char*>(out.data()), n) : "!" + error;
}
} // namespace

int TestRBFKNNIOLZF(int, char*[])
{
  // A literal run: control c < 32 copies the next c + 1 bytes.
  RBFKNN_CHECK(Decode(std::string("\2abc", 4), 16) == "abc");
  // A short back reference: length (c >> 5) + 2 = 6, distance ((c & 31) << 8) + 2 + 1 = 3.
  RBFKNN_CHECK(Decode(std::string("\2abc\200\2", 6), 16) == "abcabcabc");
  // Overlapping: distance 1 repeats the last byte; length 7 + 11 + 2 = 20 (c >> 5 == 7
  // takes the next byte as extra length).
  RBFKNN_CHECK(Decode(std::string("\0a\340\13\0", 5), 64) == std::string(21, 'a'));
  // A distance above 255: the high bits in c. 300 bytes of literal, then 4 bytes from
  // 300 back (distance - 1 = 299 = 0x12b: c = (2 << 5) | 1, low byte 0x2b).
  std::string literal;
  std::string stream;
  for (int run = 0; run < 10; ++run)
  {
    std::string bytes;
    for (int k = 0; k < 30; ++k)
    {
      bytes.push_back(static_cast<char>('A' + (run * 30 + k) % 26));
    }
    stream += static_cast<char>(29) + bytes;
    literal += bytes;
  }
  stream += std::string("\x41\x2b", 2);
  RBFKNN_CHECK(Decode(stream, 400) == literal + literal.substr(0, 4));
  // Empty input: no output, no error.
  RBFKNN_CHECK(Decode("", 8).empty());

  // Malformed streams: each an error, saying why.
  const struct
  {
    std::string Stream;
    std::size_t Room;
    const char* Error;
  } malformed[] = {
    { std::string("\5ab", 3), 16, "past the end" },
    { std::string("\x20\x00", 2), 16, "before the start" },
    { std::string("\0a\340", 3), 16, "cut off" },
    { std::string("\0a\40", 3), 16, "cut off" },
    { std::string("\2abc", 4), 2, "more bytes" },
    { std::string("\0a\340\377\0", 5), 64, "more bytes" },
  };
  for (const auto& m : malformed)
  {
    RBFKNN_CHECK(Decode(m.Stream, m.Room).find(m.Error) != std::string::npos);
  }
  std::printf("LZF: literal runs, back references and malformed streams as expected\n");
  return EXIT_SUCCESS;
}
