// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the file-format fuzz targets share: the bytes written to a temporary file (one
 * a process) and read; the output must be empty after an error, else consistent: one
 * vertex a point, every point-data array one tuple a point. Then it is written back and
 * read again: the same number of points (and, for a text cloud, whose writer keeps every
 * array and whose empty files have no arrays, the same arrays). An inconsistency
 * aborts, which libFuzzer reports as a finding.
 */
#ifndef rbfknnFuzzFormat_h
#define rbfknnFuzzFormat_h

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace rbfknn_fuzz
{
inline std::string TemporaryFile(const char* target, const char* suffix)
{
  const char* folder = std::getenv("TMPDIR");
  return std::string(folder && *folder ? folder : "/tmp") + "/" + target + "-" +
    std::to_string(static_cast<long>(getpid())) + suffix;
}

inline void Check(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "inconsistent output: %s\n", what);
    std::abort();
  }
}

/// The points of `path` as Reader reads it, after checking its output; its arrays.
/// `strict`: no point means no array.
template <typename Reader>
vtkIdType Read(const std::string& path, int& arrays, bool strict)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  const vtkIdType n = out->GetNumberOfPoints();
  arrays = out->GetPointData()->GetNumberOfArrays();
  Check(!strict || n > 0 || arrays == 0, "an empty output after an error");
  Check(out->GetNumberOfVerts() == n, "a vertex a point");
  for (int a = 0; a < arrays; ++a)
  {
    Check(out->GetPointData()->GetArray(a)->GetNumberOfTuples() == n, "a tuple a point");
  }
  return n;
}

/// One fuzz input through Reader, Writer and Reader again (`strict`: no point means no
/// array, and the writer keeps every array the reader makes).
template <typename Reader, typename Writer>
int ReadWriteRead(const uint8_t* data, size_t size, const std::string& input,
  const std::string& output, bool strict)
{
  vtkObject::GlobalWarningDisplayOff();
  std::ofstream(input, std::ios::binary | std::ios::trunc)
    .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  int arrays = 0;
  const vtkIdType n = Read<Reader>(input, arrays, strict);
  if (n > 0)
  {
    vtkNew<Reader> reader;
    reader->SetFileName(input.c_str());
    vtkNew<Writer> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(output.c_str());
    writer->Write();
    int again = 0;
    Check(Read<Reader>(output, again, strict) == n, "the same points after writing");
    Check(!strict || again == arrays, "the same arrays after writing");
  }
  std::remove(input.c_str());
  std::remove(output.c_str());
  return 0;
}
} // namespace rbfknn_fuzz

#endif
