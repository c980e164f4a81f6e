// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Files the LAS reader must refuse, each with an error naming the file and the problem, an
// empty output and the ErrorCode set, never a crash or an allocation the file cannot back: a
// missing file, an empty one, a text file, PDAL's truncated files (1.2-with-color-clipped.las
// counts 1065 points and holds 1064; permutations/1.2-no-points.las counts 1065 and holds
// none), a header cut short, point counts far beyond the file (legacy 2^32 - 1, LAS 1.4
// 2^62), a record length below its format's, a header size below its version's, an offset
// beyond the file, format 11, version 2.0, a zero scale, no FileName; LAZ, by name
// (PDAL's simple.laz) and by the compressed format bit; and the writer's refusals (no
// FileName, a NaN point, a folder that does not exist), which leave no file behind.
#include "vtkRBFKNNLASWriter.h"

#include "rbfknnTestHelpers.h"
#include "rbfknnTestLAS.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>

namespace
{
using Bytes = std::vector<unsigned char>;

/// Read `path`: an error whose text holds `expected`, an empty output, the ErrorCode set.
bool Refused(const std::string& path, const char* expected)
{
  auto read = rbfknn_test::ReadLAS(path);
  const std::string text = rbfknn_test::MessageText(read.Message);
  std::printf("%s: \"%s\"\n", path.substr(path.find_last_of('/') + 1).c_str(), text.c_str());
  const bool ok = read.Error && text.find(expected) != std::string::npos &&
    text.find(path) != std::string::npos && read.Output->GetNumberOfPoints() == 0 &&
    read.Output->GetNumberOfCells() == 0 && read.Reader->GetErrorCode() != 0 &&
    read.Reader->GetNumberOfPointRecords() == 0;
  if (!ok)
  {
    std::fprintf(stderr, "expected an error with \"%s\"\n", expected);
  }
  return ok;
}

/// `source`'s bytes changed by `change`, written to a temporary file of that name.
std::string Patched(
  const std::string& source, const std::string& name, const std::function<void(Bytes&)>& change)
{
  Bytes bytes = rbfknn_test::FileBytes(rbfknn_test::LASData(source));
  change(bytes);
  const std::string path = rbfknn_test::TempFile(name);
  rbfknn_test::WriteBytes(path, bytes);
  return path;
}

bool Exists(const std::string& path)
{
  std::ifstream file(path);
  return static_cast<bool>(file);
}
} // namespace

int TestRBFKNNLASBadInput(int, char*[])
{
  using rbfknn_test::LASData;
  using rbfknn_test::Poke;
  using rbfknn_test::TempFile;

  RBFKNN_CHECK(Refused(TempFile("no-such-file.las"), "cannot be opened"));
  rbfknn_test::WriteBytes(TempFile("empty.las"), Bytes());
  RBFKNN_CHECK(Refused(TempFile("empty.las"), "fewer than the 227"));
  const std::string text = "x y z\n0 0 0\n1 1 1\n";
  rbfknn_test::WriteBytes(TempFile("text.las"), Bytes(text.begin(), text.end()));
  RBFKNN_CHECK(Refused(TempFile("text.las"), "fewer than the 227"));
  RBFKNN_CHECK(
    Refused(Patched("simple.las", "not-las.las", [](Bytes& b) { b[0] = 'X'; }), "not a LAS file"));

  // Truncated: PDAL's two files, and a header cut short.
  RBFKNN_CHECK(Refused(LASData("1.2-with-color-clipped.las"), "counts 1065 points"));
  RBFKNN_CHECK(Refused(LASData("permutations/1.2-no-points.las"), "truncated"));
  RBFKNN_CHECK(Refused(
    Patched("simple.las", "cut.las", [](Bytes& b) { b.resize(200); }), "fewer than the 227"));

  // Counts beyond the file: refused before any allocation.
  RBFKNN_CHECK(Refused(
    Patched("simple.las", "huge-count.las", [](Bytes& b) { Poke(b, 107, 0xFFFFFFFFull, 4); }),
    "counts 4294967295 points"));
  RBFKNN_CHECK(Refused(
    Patched("test1_4.las", "huge-count-1.4.las", [](Bytes& b) { Poke(b, 247, 1ull << 62, 8); }),
    "truncated"));

  // Header fields out of range.
  RBFKNN_CHECK(
    Refused(Patched("simple.las", "short-record.las", [](Bytes& b) { Poke(b, 105, 20, 2); }),
      "record length 20 is below the 34 bytes of point format 3"));
  RBFKNN_CHECK(
    Refused(Patched("simple.las", "short-header.las", [](Bytes& b) { Poke(b, 94, 100, 2); }),
      "header size 100"));
  RBFKNN_CHECK(
    Refused(Patched("test1_4.las", "short-header-1.4.las", [](Bytes& b) { Poke(b, 94, 227, 2); }),
      "header size 227"));
  RBFKNN_CHECK(
    Refused(Patched("simple.las", "far-offset.las", [](Bytes& b) { Poke(b, 96, 1u << 30, 4); }),
      "offset to the point data"));
  RBFKNN_CHECK(
    Refused(Patched("simple.las", "format-11.las", [](Bytes& b) { b[104] = 11; }), "format 11"));
  RBFKNN_CHECK(
    Refused(Patched("simple.las", "version-2.las", [](Bytes& b) { b[24] = 2; }), "version 2.2"));
  RBFKNN_CHECK(Refused(
    Patched("simple.las", "zero-scale.las", [](Bytes& b) { Poke(b, 131, 0, 8); }), "X scale is 0"));

  // LAZ: by name, and by the compressed format bit whatever the name.
  RBFKNN_CHECK(Refused(LASData("simple.laz"), "pdal translate"));
  RBFKNN_CHECK(Refused(Patched("simple.laz", "laz-named-las.las", [](Bytes&) {}), "laszip"));

  // No FileName.
  {
    auto read = rbfknn_test::ReadLAS("");
    RBFKNN_CHECK(read.Error && read.Output->GetNumberOfPoints() == 0);
  }

  // The writer: no FileName, a NaN point, a folder that does not exist; no file is left.
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto cloud = rbfknn_test::MakeCloud({ { 0, 0, 0 }, { std::nan(""), 1, 1 } });
    vtkNew<vtkRBFKNNLASWriter> writer;
    writer->AddObserver(vtkCommand::ErrorEvent, observer);
    writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    writer->SetInputData(cloud);
    writer->Write();
    RBFKNN_CHECK(observer->GetError() && writer->GetErrorCode() != 0);
    observer->Clear();
    const std::string nan = TempFile("nan.las");
    std::remove(nan.c_str());
    writer->SetFileName(nan.c_str());
    writer->Write();
    RBFKNN_CHECK(observer->GetError() && !Exists(nan));
    std::printf("writer: \"%s\"\n", rbfknn_test::MessageText(observer->GetErrorMessage()).c_str());
    RBFKNN_CHECK(observer->GetErrorMessage().find("point 1") != std::string::npos);
    observer->Clear();
    writer->SetInputData(rbfknn_test::MakeCloud({ { 0, 0, 0 } }));
    writer->SetFileName("/nonexistent-folder/x.las");
    writer->Write();
    RBFKNN_CHECK(observer->GetError() && writer->GetErrorCode() != 0);
  }
  return EXIT_SUCCESS;
}
