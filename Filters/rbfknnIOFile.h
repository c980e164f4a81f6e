// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnIOFile.h
 * @brief What the readers and writers share about files: a whole file read into
 * memory (its size known before anything is parsed, so every header count can be
 * checked against it), and the steps every reader and writer takes around its
 * format's own code.
 */
#ifndef rbfknnIOFile_h
#define rbfknnIOFile_h

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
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
