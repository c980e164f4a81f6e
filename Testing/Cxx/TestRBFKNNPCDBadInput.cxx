// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNPCDReader on bad files: each is an error naming the file and the problem,
// with an empty output, and nothing is allocated for what the file cannot hold.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestPCD.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace
{
int Refused(const std::string& path, const char* problem, vtkTest::ErrorObserver* observer)
{
  return rbfknn_test::Refused<vtkRBFKNNPCDReader>(path, problem, observer);
}

std::string Write(const std::string& name, const std::string& bytes)
{
  return rbfknn_test::WriteTemporary("TestRBFKNNPCDBadInput", name, bytes);
}

const char* const Header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";

} // namespace

int TestRBFKNNPCDBadInput(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> o;
  const std::string h = Header;
  const struct
  {
    const char* Name;
    std::string Bytes;
    const char* Problem;
  } cases[] = {
    { "empty.pcd", "", "the file is empty" },
    { "garbage.pcd", "\x89PNG\r\n\x1a\n garbage", "unknown header line" },
    { "no-data.pcd", h + "WIDTH 1\nPOINTS 1\n", "no DATA line" },
    { "unknown-data.pcd", h + "POINTS 1\nDATA zip\n", "unknown DATA" },
    { "unknown-type.pcd",
      "FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nCOUNT 1 1 1\nPOINTS 1\nDATA ascii\n0 0 0\n",
      "unknown type" },
    { "size-mismatch.pcd", "FIELDS x y z\nSIZE 4 4\nPOINTS 1\nDATA ascii\n0 0 0\n",
      "SIZE has 2 entries for 3 fields" },
    { "no-xyz.pcd", "FIELDS rgba\nSIZE 4\nTYPE U\nCOUNT 1\nPOINTS 1\nDATA ascii\n0\n",
      "no x, y and z" },
    { "width-height.pcd", h + "WIDTH 3\nHEIGHT 2\nPOINTS 5\nDATA ascii\n", "is not POINTS 5" },
    { "overflow.pcd", h + "WIDTH 4294967296\nHEIGHT 4294967296\nDATA binary\n", "overflows" },
    { "huge-binary.pcd", h + "POINTS 1000000000000\nDATA binary\n" + rbfknn_test::FloatBytes(30), "bytes of data" },
    { "truncated-binary.pcd", h + "POINTS 10\nDATA binary\n" + rbfknn_test::FloatBytes(29), "bytes of data" },
    { "huge-ascii.pcd", h + "POINTS 4000000000\nDATA ascii\n0 0 0\n", "bytes of ASCII data" },
    { "truncated-ascii.pcd", h + "POINTS 3\nDATA ascii\n10 10 10\n11 11 11\n12 12",
      "fewer values than the header's 3" },
    { "short-ascii.pcd", h + "POINTS 3\nDATA ascii\n0 0 0\n1 1 1\n\n\n\n\n\n\n\n",
      "the data end after 2 of 3 points" },
    { "bad-value.pcd", h + "POINTS 1\nDATA ascii\n0 zero 0\n", "'zero' is not a value of field y" },
    { "compressed-no-sizes.pcd", h + "POINTS 2\nDATA binary_compressed\n\x01", "no sizes" },
    { "compressed-huge.pcd",
      h + "POINTS 100000000\nDATA binary_compressed\n" +
        std::string("\x10\0\0\0\0\x8c\x86\x47", 8) + std::string(16, '\0'),
      "cannot come from 16 bytes of LZF" },
    { "compressed-past-end.pcd",
      h + "POINTS 1\nDATA binary_compressed\n" + std::string("\x40\0\0\0\x0c\0\0\0", 8) + "\x0b",
      "is more than the 1 bytes in the file" },
    { "compressed-corrupt.pcd",
      h + "POINTS 1\nDATA binary_compressed\n" + std::string("\x04\0\0\0\x0c\0\0\0", 8) +
        std::string("\x20\x05\x00\x00", 4),
      "LZF back reference before the start" },
    { "compressed-short.pcd",
      h + "POINTS 1\nDATA binary_compressed\n" + std::string("\x05\0\0\0\x0c\0\0\0", 8) + "\x03" +
        rbfknn_test::FloatBytes(1),
      "fewer bytes than declared" },
    { "viewpoint.pcd", h + "VIEWPOINT 0 0 0 1\nPOINTS 0\nDATA ascii\n", "VIEWPOINT is not 7" },
  };
  int failed = 0;
  failed += Refused(std::string(RBFKNN_TEST_TEMP_DIR) + "/no-such-file.pcd", "cannot open", o);
  for (const auto& c : cases)
  {
    if (Refused(Write(c.Name, c.Bytes), c.Problem, o) != EXIT_SUCCESS)
    {
      std::fprintf(stderr, "case %s\n", c.Name);
      ++failed;
    }
  }
  // What can be read despite an oddity is read: lines after the last point.
  o->Clear();
  auto extra =
    rbfknn_test::ReadPCD(Write("extra.pcd", h + "POINTS 1\nDATA ascii\n1 2 3\n4 5 6\n"), o);
  RBFKNN_CHECK(!o->GetError() && o->GetWarning() && extra->GetNumberOfPoints() == 1);
  // No points at all is a valid, empty cloud.
  o->Clear();
  auto none = rbfknn_test::ReadPCD(Write("none.pcd", h + "WIDTH 0\nPOINTS 0\nDATA binary\n"), o);
  RBFKNN_CHECK(!o->GetError() && none->GetNumberOfPoints() == 0);
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
