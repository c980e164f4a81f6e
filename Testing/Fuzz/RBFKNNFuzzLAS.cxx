// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Fuzz target: bytes -> a temporary .las file -> vtkRBFKNNLASReader, and what it reads
 * -> vtkRBFKNNLASWriter (LAS 1.2 or 1.4 by the first byte) -> the reader again.
 *
 * The reader must refuse what it cannot read with an error and an empty output; what it
 * reads must have finite points, one vertex a point and arrays of the point count; a cloud
 * the writer accepts must read back with the same point count. A
 * crash, a sanitizer report, a leak, a non-finite point or a broken invariant is a finding.
 * Seeds: Testing/Fuzz/corpus-las: pdal-*.las, small files of PDAL's (Testing/Data/LAS), and
 * made-*.las, files of LAS 1.3 and 1.4 made byte by byte for the formats PDAL has no small
 * file of (1, 6, 7 with 5 extra bytes, 8, 10), 2 or 3 points each.
 *
 * Built with libFuzzer (RBFKNN_FUZZ=ON, clang) as RBFKNNFuzzLAS; with RBFKNN_FUZZ_REPLAY as
 * RBFKNNFuzzLASReplay, which the ordinary test suite runs on corpus-las/.
 */
#include "vtkRBFKNNLASReader.h"
#include "vtkRBFKNNLASWriter.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace
{
[[noreturn]] void Finding(const char* what)
{
  std::fprintf(stderr, "RBFKNNFuzzLAS: %s\n", what);
  std::abort();
}

/// A temporary file name that is this process's own, removed at the end of the scope.
struct TempFile
{
  std::string Name;
  explicit TempFile(const char* tag)
  {
    const char* dir = std::getenv("TMPDIR");
    this->Name = std::string(dir && *dir ? dir : "/tmp") + "/rbfknn-fuzz-" +
      std::to_string(static_cast<long>(getpid())) + "-" + tag + ".las";
  }
  ~TempFile() { std::remove(this->Name.c_str()); }
};

/// Read `name`; check what a read must give.
vtkIdType ReadAndCheck(const std::string& name, vtkPolyData* into)
{
  vtkNew<vtkRBFKNNLASReader> reader;
  reader->SetFileName(name.c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  const vtkIdType n = out->GetNumberOfPoints();
  if (reader->GetErrorCode() != 0 && n != 0)
  {
    Finding("an error with a non-empty output");
  }
  if (out->GetNumberOfVerts() != n)
  {
    Finding("not one vertex a point");
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      Finding("a non-finite point");
    }
  }
  for (int a = 0; a < out->GetPointData()->GetNumberOfArrays(); ++a)
  {
    if (out->GetPointData()->GetArray(a)->GetNumberOfTuples() != n)
    {
      Finding("an array whose length is not the point count");
    }
  }
  into->ShallowCopy(out);
  return n;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  TempFile input("in");
  {
    FILE* file = std::fopen(input.Name.c_str(), "wb");
    if (!file)
    {
      return 0;
    }
    std::fwrite(data, 1, size, file);
    std::fclose(file);
  }
  vtkNew<vtkPolyData> cloud;
  const vtkIdType n = ReadAndCheck(input.Name, cloud);
  if (n == 0)
  {
    return 0;
  }
  TempFile output("out");
  vtkNew<vtkRBFKNNLASWriter> writer;
  writer->SetInputData(cloud);
  writer->SetFileName(output.Name.c_str());
  writer->SetFileVersion(
    size > 0 && (data[0] & 1) ? vtkRBFKNNLASWriter::LAS_1_2 : vtkRBFKNNLASWriter::LAS_1_4);
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    return 0; // coordinates near the limits of a double: the writer refuses, with an error
  }
  vtkNew<vtkPolyData> again;
  if (ReadAndCheck(output.Name, again) != n)
  {
    Finding("the written cloud reads back with another point count");
  }
  return 0;
}

#ifdef RBFKNN_FUZZ_REPLAY
#include "rbfknnFuzzReplay.h" // main(): RBFKNNFuzzLASReplay FILE...
#endif
