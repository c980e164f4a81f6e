// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOPCDHeader.h
 * @brief The header of a PCD file (PCL's Point Cloud Data format, v0.5 to v0.7): its
 * fields and counts, parsed and checked, or written.
 *
 * A header is lines of `KEYWORD values` up to and including the DATA line: VERSION,
 * FIELDS (COLUMNS in old files), SIZE (bytes: 1, 2, 4, 8), TYPE (I signed, U
 * unsigned, F floating point), COUNT (values a point), WIDTH, HEIGHT (> 1: an
 * organized cloud), VIEWPOINT (tx ty tz qw qx qy qz), POINTS, and DATA ascii, binary
 * or binary_compressed. `#` lines are comments. Missing SIZE, TYPE and COUNT mean F 4
 * x 1, as PCL reads old files; missing WIDTH and HEIGHT mean POINTS x 1.
 */
#ifndef rbfknnIOPCDHeader_h
#define rbfknnIOPCDHeader_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rbfknn
{
namespace detail
{
/// One field of a PCD header.
struct PCDField
{
  std::string Name;
  int Size = 4;    ///< bytes of one value: 1, 2, 4 or 8
  char Type = 'F'; ///< 'I' signed, 'U' unsigned or 'F' floating-point (4 or 8 bytes)
  int Count = 1;   ///< values a point
  /// PCL's padding field `_`: its bytes are skipped, it gives no array.
  bool IsPadding() const { return this->Name == "_"; }
  std::size_t Bytes() const { return static_cast<std::size_t>(this->Size) * this->Count; }
};

enum class PCDEncoding
{
  Ascii,
  Binary,
  BinaryCompressed
};

/// A parsed and checked header.
struct PCDHeader
{
  std::string Version;
  std::vector<PCDField> Fields;
  std::uint64_t Width = 0;
  std::uint64_t Height = 1;
  std::uint64_t Points = 0;
  bool HasViewpoint = false;
  double Viewpoint[7] = { 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0 };
  PCDEncoding Encoding = PCDEncoding::Ascii;
  std::size_t DataOffset = 0; ///< the first byte after the DATA line

  /// Bytes of one point in DATA binary (padding included).
  std::size_t RecordBytes() const;
  /// Bytes of one point in DATA binary_compressed (padding left out, as PCL writes it).
  std::size_t PackedRecordBytes() const;
  /// Values of one point in DATA ascii (padding included).
  std::size_t AsciiValues() const;
  /// The index of field `name`, or -1.
  int Find(const char* name) const;
};

/// The largest COUNT accepted (a field's values a point).
constexpr int PCDMaximumCount = 1 << 20;

/**
 * Parse the header at the start of `bytes` (`size` bytes, the whole file) and check
 * it: every field a known SIZE and TYPE and a COUNT in 1..PCDMaximumCount, the SIZE,
 * TYPE and COUNT lines as long as FIELDS, WIDTH x HEIGHT = POINTS without overflow,
 * a known DATA. False, with the problem in `error`, otherwise.
 */
bool ParsePCDHeader(const char* bytes, std::size_t size, PCDHeader& header, std::string& error);

/// The header text of `header` (VERSION 0.7, every line, DATA ascii or binary).
std::string FormatPCDHeader(const PCDHeader& header);
} // namespace detail
} // namespace rbfknn

#endif
