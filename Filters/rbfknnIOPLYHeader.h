// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOPLYHeader.h
 * @brief The header of a PLY file (format 1.0): its elements, their properties and
 * counts, parsed and checked, or written.
 *
 * A header is the line `ply`, a `format ascii|binary_little_endian|binary_big_endian
 * 1.0` line, then `element NAME COUNT` lines, each followed by its `property TYPE NAME`
 * and `property list COUNTTYPE TYPE NAME` lines, `comment` and `obj_info` lines
 * anywhere, and `end_header`. TYPE is char, uchar, short, ushort, int, uint, float,
 * double or their spellings int8, uint8, int16, uint16, int32, uint32, float32, float64.
 */
#ifndef rbfknnIOPLYHeader_h
#define rbfknnIOPLYHeader_h

#include "rbfknnIOFile.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "vtkType.h"

namespace rbfknn
{
namespace detail
{
/// One property of an element: a scalar, or a list (a count, then that many values).
struct PLYProperty
{
  std::string Name;
  int Type = 0; ///< the VTK type of a value (VTK_SIGNED_CHAR .. VTK_DOUBLE)
  bool IsList = false;
  int CountType = 0; ///< a list's count: a VTK integer type
};

struct PLYElement
{
  std::string Name;
  std::uint64_t Count = 0;
  std::vector<PLYProperty> Properties;

  bool HasList() const;
  /// Bytes of one record in binary: exact without lists, the least (empty lists) with.
  std::size_t MinimumRecordBytes() const;
  /// Values of one record in ASCII, the least (empty lists count their count only).
  std::size_t MinimumValues() const;
  /// The index of scalar property `name`, or -1.
  int Find(const std::string& name) const;
};

enum class PLYEncoding
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

struct PLYHeader
{
  PLYEncoding Encoding = PLYEncoding::BinaryLittleEndian;
  std::vector<PLYElement> Elements;
  std::vector<std::string> Comments;
  std::vector<std::string> ObjInfo;
  std::size_t DataOffset = 0; ///< the first byte after the end_header line

  /// The index of element `name`, or -1.
  int Find(const std::string& name) const;
};

inline bool HostIsLittleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

/// `f(T())` for T the C++ type of a PLY type (rbfknnIOFile.h's WithVTKType()).
template <typename F>
auto WithValueType(int type, F&& f)
{
  return WithVTKType(type, std::forward<F>(f));
}

/// `size` bytes from `in` to `out`, reversed when `swap`.
inline void CopyValue(const unsigned char* in, unsigned char* out, int size, bool swap)
{
  if (!swap)
  {
    std::memcpy(out, in, size);
    return;
  }
  for (int k = 0; k < size; ++k)
  {
    out[k] = in[size - 1 - k];
  }
}

/// Bytes of a value of a PLY type (its VTK type), 0 for a type PLY has not.
int PLYTypeSize(int vtkType);

/// The PLY name of a VTK type (char, uchar, ..., double), or nullptr.
const char* PLYTypeName(int vtkType);

/**
 * Parse the header at the start of `bytes` (`size` bytes, the whole file) and check
 * it: the magic line, a known format of version 1.0, known types, every property
 * after an element, property names unique within an element, counts that are
 * integers, an end_header line. False, with the problem in `error`, otherwise.
 */
bool ParsePLYHeader(const char* bytes, std::size_t size, PLYHeader& header, std::string& error);

/// The header text of `header`, end_header and its newline included.
std::string FormatPLYHeader(const PLYHeader& header);
} // namespace detail
} // namespace rbfknn

#endif
