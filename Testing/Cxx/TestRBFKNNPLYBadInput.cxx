// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNPLYReader on bad files: each is an error naming the file and the problem,
// with an empty output, and nothing is allocated for what the file cannot hold.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestPLY.h"

#include "vtkPointData.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace
{
int Refused(const std::string& path, const char* problem, vtkTest::ErrorObserver* observer)
{
  return rbfknn_test::Refused<vtkRBFKNNPLYReader>(path, problem, observer);
}

std::string Write(const std::string& name, const std::string& bytes)
{
  return rbfknn_test::WriteTemporary("TestRBFKNNPLYBadInput", name, bytes);
}

const std::string XYZ = "property float x\nproperty float y\nproperty float z\n";
} // namespace

int TestRBFKNNPLYBadInput(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> o;
  const std::string le = "ply\nformat binary_little_endian 1.0\n";
  const std::string text = "ply\nformat ascii 1.0\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\n";
  const struct
  {
    const char* Name;
    std::string Bytes;
    const char* Problem;
  } cases[] = {
    { "empty.ply", "", "not a PLY file" },
    { "garbage.ply", "\x89PNG\r\n\x1a\n garbage", "not a PLY file" },
    { "no-end.ply", le + "element vertex 1\n" + XYZ, "no end_header" },
    { "no-format.ply", "ply\nelement vertex 0\n" + XYZ + "end_header\n", "no format line" },
    { "unknown-format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
      "unknown format 'binary_middle_endian'" },
    { "version.ply", "ply\nformat ascii 2.0\nend_header\n", "not 'format ENCODING 1.0'" },
    { "unknown-type.ply",
      le + "element vertex 1\nproperty float x\nproperty float16 y\nend_header\n",
      "unknown type 'float16' of property y" },
    { "unknown-list-type.ply",
      le + "element vertex 1\n" + XYZ + "property list int64 int idx\nend_header\n",
      "unknown type 'int64'" },
    { "float-count.ply",
      le + "element vertex 1\n" + XYZ + "property list float int idx\nend_header\n",
      "not of an integer type" },
    { "orphan-property.ply", le + "property float x\nend_header\n", "before any element" },
    { "twice.ply", le + "element vertex 1\n" + XYZ + "property float x\nend_header\n",
      "property x appears twice" },
    { "bad-count.ply", le + "element vertex -1\n" + XYZ + "end_header\n", "non-negative integer" },
    { "bad-line.ply", le + "elephant vertex 1\nend_header\n", "unknown header line" },
    { "no-vertex.ply", le + face + "end_header\n" + std::string(13, '\0'), "no vertex element" },
    { "no-xyz.ply",
      le + "element vertex 1\nproperty float x\nproperty float y\nend_header\n" + rbfknn_test::FloatBytes(2),
      "no x, y and z" },
    { "truncated-binary.ply", le + "element vertex 10\n" + XYZ + "end_header\n" + rbfknn_test::FloatBytes(29),
      "but the file has only 116 bytes" },
    { "huge-binary.ply", le + "element vertex 1000000000000\n" + XYZ + "end_header\n" + rbfknn_test::FloatBytes(30),
      "at least 12000000000000 bytes" },
    { "huge-overflow.ply", le + "element vertex 18446744073709551615\n" + XYZ + "end_header\n",
      "more than this reader can hold" },
    { "huge-faces.ply",
      le + "element vertex 1\n" + XYZ +
        "element face 4000000000\nproperty list uchar int vertex_indices\nend_header\n" + rbfknn_test::FloatBytes(3),
      "4000000000 face" },
    { "lying-list.ply",
      le + face + "element vertex 1\n" + XYZ + "end_header\n" + std::string("\xff", 1) + rbfknn_test::FloatBytes(3),
      "list vertex_indices of 255 values runs past the end" },
    { "negative-list.ply",
      "ply\nformat binary_big_endian 1.0\n" +
        std::string("element face 1\nproperty list char int vertex_indices\n") +
        "element vertex 1\n" + XYZ + "end_header\n" + std::string("\xfe", 1) + rbfknn_test::FloatBytes(3),
      "negative count" },
    { "huge-ascii.ply", text + "element vertex 4000000000\n" + XYZ + "end_header\n0 0 0\n",
      "bytes of ASCII data" },
    { "truncated-ascii.ply",
      text + "element vertex 3\n" + XYZ + "end_header\n1 2 3\n4 5 6\n7 8\n\n\n\n\n\n",
      "vertex 2: the data end in property z" },
    { "bad-value.ply", text + "element vertex 1\n" + XYZ + "end_header\n0 zero 0\n",
      "'zero' is not a value of property y (float)" },
    { "out-of-range.ply",
      text + "element vertex 1\n" + XYZ + "property uchar red\nend_header\n0 0 0 256\n",
      "'256' is not a value of property red (uchar)" },
    { "ascii-lying-list.ply",
      text + "element face 1\nproperty list int int vertex_indices\nelement vertex 1\n" + XYZ +
        "end_header\n" + "99999999 1 2\n0 0 0\n",
      "list vertex_indices of 99999999 values runs past the end" },
  };
  int failed = 0;
  failed += Refused(std::string(RBFKNN_TEST_TEMP_DIR) + "/no-such-file.ply", "cannot open", o);
  for (const auto& c : cases)
  {
    if (Refused(Write(c.Name, c.Bytes), c.Problem, o) != EXIT_SUCCESS)
    {
      std::fprintf(stderr, "case %s\n", c.Name);
      ++failed;
    }
  }
  // No vertices at all is a valid, empty cloud.
  o->Clear();
  auto none =
    rbfknn_test::ReadPLY(Write("none.ply", le + "element vertex 0\n" + XYZ + "end_header\n"), o);
  RBFKNN_CHECK(!o->GetError() && none->GetNumberOfPoints() == 0);
  // An element of no properties and a huge count costs nothing.
  o->Clear();
  auto hollow =
    rbfknn_test::ReadPLY(Write("hollow.ply",
                           text + "element nothing 18446744073709551615\nelement vertex 1\n" + XYZ +
                             "end_header\n1 2 3\n"),
      o);
  RBFKNN_CHECK(!o->GetError() && hollow->GetNumberOfPoints() == 1);
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
