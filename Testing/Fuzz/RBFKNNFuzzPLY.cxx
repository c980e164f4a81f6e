// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Fuzz target: bytes -> a file -> vtkRBFKNNPLYReader.
 *
 * The input is written to a temporary file (one a process) and read; the output must
 * be empty after an error, else consistent: one vertex a point, every point-data
 * array one tuple a point. Then it is written back with vtkRBFKNNPLYWriter (binary)
 * and read again: the same number of points. A crash, a sanitizer report, an
 * allocation over libFuzzer's -rss_limit_mb or an inconsistent output is a finding.
 *
 * Built with libFuzzer (RBFKNN_FUZZ=ON, clang) as RBFKNNFuzzPLY; with
 * RBFKNN_FUZZ_REPLAY as RBFKNNFuzzPLYReplay, which the ordinary test suite runs on
 * corpus-ply/ (Scripts/run-fuzz.sh runs the libFuzzer binary).
 */
#include "vtkRBFKNNPLYReader.h"
#include "vtkRBFKNNPLYWriter.h"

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

namespace
{
std::string TemporaryFile(const char* suffix)
{
  const char* folder = std::getenv("TMPDIR");
  return std::string(folder && *folder ? folder : "/tmp") + "/RBFKNNFuzzPLY-" +
    std::to_string(static_cast<long>(getpid())) + suffix;
}

void Check(bool condition, const char* what)
{
  if (!condition)
  {
    std::fprintf(stderr, "inconsistent output: %s\n", what);
    std::abort();
  }
}

/// The points of `path` as the reader reads them, after checking its output.
vtkIdType Read(const std::string& path)
{
  vtkNew<vtkRBFKNNPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  const vtkIdType n = out->GetNumberOfPoints();
  Check(out->GetNumberOfVerts() == n, "a vertex a point");
  for (int a = 0; a < out->GetPointData()->GetNumberOfArrays(); ++a)
  {
    Check(out->GetPointData()->GetArray(a)->GetNumberOfTuples() == n, "a tuple a point");
  }
  return n;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  static const std::string input = TemporaryFile(".ply");
  static const std::string output = TemporaryFile("-out.ply");
  std::ofstream(input, std::ios::binary | std::ios::trunc)
    .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  const vtkIdType n = Read(input);
  if (n > 0)
  {
    vtkNew<vtkRBFKNNPLYReader> reader;
    reader->SetFileName(input.c_str());
    vtkNew<vtkRBFKNNPLYWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(output.c_str());
    writer->Write();
    Check(Read(output) == n, "the same points after writing");
  }
  std::remove(input.c_str());
  std::remove(output.c_str());
  return 0;
}

#ifdef RBFKNN_FUZZ_REPLAY
#include "rbfknnFuzzReplay.h" // main(): RBFKNNFuzzPLYReplay FILE...
#endif
