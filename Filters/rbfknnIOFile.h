// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOFile.h
 * @brief What the readers and writers share about files: a whole file read into
 * memory (its size known before anything is parsed, so every header count can be
 * checked against it), the steps every reader and writer takes around its format's
 * own code, and the array helpers each format needs (a checked allocation, a VTK type
 * as a C++ type, the points as float or double, output a megabyte at a time).
 */
#ifndef rbfknnIOFile_h
#define rbfknnIOFile_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <charconv>
#include <cstdlib>
#include <functional>
#include <ostream>
#include <set>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkPointSet;
class vtkPolyData;

namespace rbfknn
{
namespace detail
{
/**
 * The whole file `fileName` into `bytes` (or `text`); false, with `error`, for a path
 * that is not a regular file or that cannot be opened or read.
 */
bool LoadFile(const std::string& fileName, std::vector<unsigned char>& bytes, std::string& error);
bool LoadFile(const std::string& fileName, std::string& text, std::string& error);

/// `f(T())` for T the C++ type of the VTK data type `type` (double for any other).
template <typename F>
auto WithVTKType(int type, F&& f)
{
  switch (type)
  {
    case VTK_SIGNED_CHAR:
      return f(static_cast<signed char>(0));
    case VTK_UNSIGNED_CHAR:
      return f(static_cast<unsigned char>(0));
    case VTK_SHORT:
      return f(static_cast<short>(0));
    case VTK_UNSIGNED_SHORT:
      return f(static_cast<unsigned short>(0));
    case VTK_INT:
      return f(0);
    case VTK_UNSIGNED_INT:
      return f(0U);
    case VTK_LONG_LONG:
      return f(0LL);
    case VTK_UNSIGNED_LONG_LONG:
      return f(0ULL);
    case VTK_FLOAT:
      return f(0.0f);
    default:
      return f(0.0);
  }
}

/**
 * One number of a text format from [begin, end) (a leading '+' allowed), all of it;
 * a floating-point value beyond the type's range becomes strtod's infinity or zero, as
 * a C reader gets. False when the text is not such a number.
 */
template <typename T>
bool ParseNumber(const char* begin, const char* end, T& value)
{
  if (begin < end && *begin == '+')
  {
    ++begin;
  }
  const auto result = std::from_chars(begin, end, value);
  if constexpr (std::is_floating_point<T>::value)
  {
    if (result.ec == std::errc::result_out_of_range && result.ptr == end)
    {
      value = static_cast<T>(std::strtod(std::string(begin, end).c_str(), nullptr));
      return true;
    }
  }
  return result.ec == std::errc() && result.ptr == end;
}

/// `wanted` (or "array" when empty) as a name a header can hold, each non-graphic
/// character as '_', made unique among `taken` by a suffix _2, _3 ...; added to `taken`.
std::string UniqueName(const std::string& wanted, std::set<std::string>& taken);

/// A new array of `n` tuples; std::bad_alloc when VTK could not allocate it (and said
/// so), which the readers turn into an error with an empty output.
vtkSmartPointer<vtkDataArray> NewArray(int type, int components, vtkIdType n, const char* name);

/// The points of `input` as they are when float or double, else as a double copy (no
/// points: an empty one), which is what the writers write.
vtkSmartPointer<vtkDataArray> FloatingPoints(vtkPointSet* input);

/**
 * Points 0 .. n-1 written to `out` as `append(i, chunk)` formats them, a megabyte at a
 * time; false, with `error`, when the stream fails (a full disk).
 */
template <typename Append>
bool WriteInChunks(std::ostream& out, vtkIdType n, Append&& append, std::string& error)
{
  std::string chunk;
  for (vtkIdType i = 0; i < n && out; ++i)
  {
    append(i, chunk);
    if (chunk.size() > (1 << 20) || i + 1 == n)
    {
      out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
      chunk.clear();
    }
  }
  out.flush();
  if (!out)
  {
    error = "cannot write the file (disk full?)";
    return false;
  }
  return true;
}

/// A format's reading: the file into `output`; false with `error`, and `warning` for
/// what it read with a loss.
using ReadFunction = std::function<bool(vtkPolyData* output, std::string& error, std::string& warning)>;

/**
 * A reader's RequestData(): refuses an empty file name, runs `read`, and reports its
 * error (with an empty output) and warning through `reader` as messages about the
 * `format` file. Returns RequestData's result.
 */
int ReadPointCloud(vtkAlgorithm* reader, const std::string& fileName, vtkPolyData* output,
  const char* format, const ReadFunction& read);

/// A format's writing: the input to the file; false with `error`, and `warning` for
/// what it wrote with a loss.
using WriteFunction = std::function<bool(vtkPointSet* input, std::string& error, std::string& warning)>;

/**
 * A writer's WriteData(): refuses an input that is not a point set and an empty file
 * name, runs `write`, and reports its error and warning through `writer` as messages
 * about the `format` file. Returns the vtkErrorCode the writer sets (NoError on
 * success).
 */
unsigned long WritePointSet(vtkAlgorithm* writer, vtkPointSet* input, const std::string& fileName,
  const char* format, const WriteFunction& write);
} // namespace detail
} // namespace rbfknn

#endif
