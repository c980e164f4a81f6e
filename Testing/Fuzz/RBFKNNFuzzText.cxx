// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * Fuzz target: bytes -> a file -> vtkRBFKNNTextReader.
 *
 * The input is written to a temporary file (one a process) and read; the output must
 * be empty after an error, else consistent: one vertex a point, every point-data
 * array one tuple a point. Then it is written back with vtkRBFKNNTextWriter (CSV)
 * and read again: the same number of points and arrays. A crash, a sanitizer report, an
 * allocation over libFuzzer's -rss_limit_mb or an inconsistent output is a finding.
 *
 * Built with libFuzzer (RBFKNN_FUZZ=ON, clang) as RBFKNNFuzzText; with
 * RBFKNN_FUZZ_REPLAY as RBFKNNFuzzTextReplay, which the ordinary test suite runs on
 * corpus-text/ (Scripts/run-fuzz.sh runs the libFuzzer binary).
 */
#include "vtkRBFKNNTextReader.h"
#include "vtkRBFKNNTextWriter.h"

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
  return std::string(folder && *folder ? folder : "/tmp") + "/RBFKNNFuzzText-" +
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
vtkIdType Read(const std::string& path, int* arrays = nullptr)
{
  vtkNew<vtkRBFKNNTextReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  const vtkIdType n = out->GetNumberOfPoints();
  Check(out->GetNumberOfVerts() == n, "a vertex a point");
  for (int a = 0; a < out->GetPointData()->GetNumberOfArrays(); ++a)
  {
    Check(out->GetPointData()->GetArray(a)->GetNumberOfTuples() == n, "a tuple a point");
  }
  Check(n > 0 || out->GetPointData()->GetNumberOfArrays() == 0, "an empty output after an error");
  if (arrays)
  {
    *arrays = out->GetPointData()->GetNumberOfArrays();
  }
  return n;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  vtkObject::GlobalWarningDisplayOff();
  static const std::string input = TemporaryFile(".xyz");
  static const std::string output = TemporaryFile("-out.csv");
  std::ofstream(input, std::ios::binary | std::ios::trunc)
    .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  int arrays = 0;
  const vtkIdType n = Read(input, &arrays);
  if (n > 0)
  {
    vtkNew<vtkRBFKNNTextReader> reader;
    reader->SetFileName(input.c_str());
    vtkNew<vtkRBFKNNTextWriter> writer;
    writer->SetInputConnection(reader->GetOutputPort());
    writer->SetFileName(output.c_str());
    writer->Write();
    int again = 0;
    Check(Read(output, &again) == n, "the same points after writing");
    Check(again == arrays, "the same arrays after writing");
  }
  std::remove(input.c_str());
  std::remove(output.c_str());
  return 0;
}

#ifdef RBFKNN_FUZZ_REPLAY
#include "rbfknnFuzzReplay.h" // main(): RBFKNNFuzzTextReplay FILE...
#endif
