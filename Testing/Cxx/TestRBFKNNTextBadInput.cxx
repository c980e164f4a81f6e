// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNTextReader on bad files: each is an error naming the file, the line where it
// applies and the problem, with an empty output.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestText.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
int Refused(const std::string& path, const char* problem, vtkTest::ErrorObserver* observer)
{
  return rbfknn_test::Refused<vtkRBFKNNTextReader>(path, problem, observer);
}

} // namespace

int TestRBFKNNTextBadInput(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> o;
  std::string garbage;
  for (int k = 0; k < 600; ++k)
  {
    garbage.push_back(static_cast<char>((k * 7919 + 13) % 256));
  }
  std::string high; // binary bytes without a NUL
  for (int k = 0; k < 300; ++k)
  {
    high.push_back(static_cast<char>(128 + (k * 31) % 128));
  }
  const struct
  {
    const char* Name;
    std::string Bytes;
    const char* Problem;
  } cases[] = {
    { "empty.xyz", "", "the file is empty" },
    { "blank.xyz", "\n \n\t\r\n", "no rows of numbers" },
    { "comments.xyz", "# nothing\n// here\n", "no rows of numbers" },
    { "header-only.csv", "x,y,z\n", "a header but no rows" },
    { "count-only.pts", "40256\n", "no rows of numbers" },
    { "garbage.xyz", garbage, "NUL byte" },
    { "high-bytes.xyz", high, "line 1: the header names no x, y and z" },
    { "ragged.xyz", "1 2 3\n4 5 6\n7 8\n", "line 3: 2 values but line 1 has 3" },
    { "ragged-long.csv", "x,y,z\n1,2,3\n4,5,6,7\n", "line 3: 4 values but line 2 has 3" },
    { "two-columns.xyz", "1 2\n3 4\n", "line 1: 2 value(s), not the 3 or more" },
    { "word.xyz", "1 2 3\n4 5 six\n", "line 2: 'six' is not a number" },
    { "header-width.csv", "x,y,z,i\n1,2,3\n", "line 2: 3 values but the header (line 1) names 4" },
    { "twice.csv", "x,y,z,x\n1,2,3,4\n", "line 1: the header names the column 'x' twice" },
    { "no-xyz.csv", "a,b,c\n1,2,3\n", "line 1: the header names no x, y and z" },
    { "empty-field.csv", "1,,3\n", "line 1: '' is not a number" },
    { "late-header.xyz", "1 2 3\nx y z\n", "line 2: 'x' is not a number" },
    { "count-then-word.pts", "2\n1 2 3\nend\n", "line 3: 1 values but line 2 has 3" },
  };
  for (const auto& c : cases)
  {
    const std::string path = rbfknn_test::WriteTemporary("TestRBFKNNTextBadInput", c.Name, c.Bytes);
    if (Refused(path, c.Problem, o) != EXIT_SUCCESS)
    {
      std::fprintf(stderr, "case %s: expected '%s'\n", c.Name, c.Problem);
      return EXIT_FAILURE;
    }
  }
  if (Refused(std::string(RBFKNN_TEST_TEMP_DIR) + "/no-such-file.xyz", "cannot open", o) ||
    Refused(std::string(RBFKNN_TEST_TEMP_DIR), "not a regular file", o))
  {
    return EXIT_FAILURE;
  }
  o->Clear();
  vtkNew<vtkRBFKNNTextReader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, o);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, o);
  reader->Update();
  RBFKNN_CHECK(o->GetError() && o->GetErrorMessage().find("No FileName") != std::string::npos);
  RBFKNN_CHECK(reader->CanReadFile(rbfknn_test::TextPath("autzen.pts").c_str()) == 1);
  RBFKNN_CHECK(
    reader->CanReadFile(
      (std::string(RBFKNN_TEST_TEMP_DIR) + "/TestRBFKNNTextBadInput-garbage.xyz").c_str()) == 0);
  RBFKNN_CHECK(reader->CanReadFile(nullptr) == 0);
  std::printf("%zu bad files refused\n", sizeof(cases) / sizeof(cases[0]));
  return EXIT_SUCCESS;
}
