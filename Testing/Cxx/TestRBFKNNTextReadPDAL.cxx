// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNTextReader on text and PTS files that PDAL's tests use (Testing/Data/Text, see
// its README.md), against the values PDAL's own tests expect: utm17_1.txt holds the
// points of utm17.las (TextReaderTest compareTextLas), crlf_test.txt's Intensity counts
// 0..9, quoted.txt has 9 points, badheader.txt is refused, and the first points of the
// PTS files (PtsReaderTest). PDAL's PTS reader adds 2048 to the intensity; this reader
// keeps the file's value.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestText.h"

#include "vtkRBFKNNLASReader.h"

#include "vtkPoints.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
using rbfknn_test::HasArray;
using rbfknn_test::ReadText;
using rbfknn_test::TextPath;

/// EXPECT_DOUBLE_EQ's test: a and b within 4 units in the last place.
bool DoubleEq(double a, double b)
{
  return std::abs(a - b) <= 4 * std::abs(a) * 2.220446049250313e-16;
}

bool FirstPoint(vtkPolyData* data, double x, double y, double z)
{
  double p[3];
  data->GetPoint(0, p);
  return DoubleEq(p[0], x) && DoubleEq(p[1], y) && DoubleEq(p[2], z);
}

double Value(vtkPolyData* data, const char* name, vtkIdType i, int c = 0)
{
  vtkDataArray* array = data->GetPointData()->GetArray(name);
  return array ? array->GetComponent(i, c) : -1e300;
}

int CheckCSV(vtkTest::ErrorObserver* o)
{
  // utm17_1.txt against the LAS file of the same points.
  auto text = ReadText(TextPath("utm17_1.txt"), o);
  vtkNew<vtkRBFKNNLASReader> las;
  las->SetFileName((std::string(RBFKNN_LAS_DATA_DIR) + "/utm17.las").c_str());
  las->Update();
  vtkPolyData* reference = las->GetOutput();
  RBFKNN_CHECK(text->GetNumberOfPoints() == 10 && reference->GetNumberOfPoints() == 10);
  RBFKNN_CHECK(text->GetNumberOfVerts() == 10);
  RBFKNN_CHECK(text->GetPoints()->GetDataType() == VTK_DOUBLE); // UTM: float would round
  for (vtkIdType i = 0; i < 10; ++i)
  {
    double a[3], b[3];
    text->GetPoint(i, a);
    reference->GetPoint(i, b);
    RBFKNN_CHECK(DoubleEq(a[0], b[0]) && DoubleEq(a[1], b[1]) && DoubleEq(a[2], b[2]));
  }
  RBFKNN_CHECK(FirstPoint(text, 289814.15, 4320978.61, 170.76));

  auto crlf = ReadText(TextPath("crlf_test.txt"), o);
  RBFKNN_CHECK(crlf->GetNumberOfPoints() == 10);
  RBFKNN_CHECK(HasArray(crlf, "Intensity", 1, VTK_FLOAT));
  for (vtkIdType i = 0; i < 10; ++i)
  {
    RBFKNN_CHECK(Value(crlf, "Intensity", i) == i);
  }
  auto quoted = ReadText(TextPath("quoted.txt"), o);
  RBFKNN_CHECK(quoted->GetNumberOfPoints() == 9 && FirstPoint(quoted, 0, 1, 2));
  auto numeric = ReadText(TextPath("numeric_dim.txt"), o);
  RBFKNN_CHECK(numeric->GetNumberOfPoints() == 5 && HasArray(numeric, "Eigenvalue0", 1, VTK_FLOAT));
  RBFKNN_CHECK(Value(numeric, "Eigenvalue0", 4) == 45);
  // PDAL wants a header here; without one, 4 columns are x y z Intensity.
  auto missing = ReadText(TextPath("missingheader.txt"), o);
  RBFKNN_CHECK(missing->GetNumberOfPoints() == 5 && Value(missing, "Intensity", 0) == 25);
  RBFKNN_CHECK(!o->GetError() && !o->GetWarning());

  auto bad = ReadText(TextPath("badheader.txt"), o);
  RBFKNN_CHECK(o->GetError() && bad->GetNumberOfPoints() == 0);
  RBFKNN_CHECK(o->GetErrorMessage().find("'X' twice") != std::string::npos);
  o->Clear();
  return EXIT_SUCCESS;
}

int CheckPTS(vtkTest::ErrorObserver* o)
{
  auto test = ReadText(TextPath("test.pts"), o);
  RBFKNN_CHECK(test->GetNumberOfPoints() == 19);
  double p[3];
  test->GetPoint(0, p);
  RBFKNN_CHECK(static_cast<float>(p[0]) == 3.9809721f && static_cast<float>(p[1]) == -2.006119f &&
    static_cast<float>(p[2]) == -0.010086f);
  RBFKNN_CHECK(HasArray(test, "RGB", 3, VTK_UNSIGNED_CHAR));
  RBFKNN_CHECK(test->GetPointData()->GetScalars() == test->GetPointData()->GetArray("RGB"));
  RBFKNN_CHECK(Value(test, "RGB", 0, 0) == 97 && Value(test, "RGB", 0, 1) == 59 &&
    Value(test, "RGB", 0, 2) == 38);
  RBFKNN_CHECK(Value(test, "Intensity", 0) == -1035);

  auto site = ReadText(TextPath("site_56_8.pts"), o);
  RBFKNN_CHECK(
    site->GetNumberOfPoints() == 8 && FirstPoint(site, 6691.797611, 17.347517, 1203.033447));
  RBFKNN_CHECK(HasArray(site, "Intensity", 1, VTK_FLOAT) && Value(site, "Intensity", 0) == -255);
  RBFKNN_CHECK(site->GetPointData()->GetNumberOfArrays() == 1);

  auto autzen = ReadText(TextPath("autzen.pts"), o);
  RBFKNN_CHECK(autzen->GetNumberOfPoints() == 10 && autzen->GetNumberOfVerts() == 10);
  RBFKNN_CHECK(autzen->GetPoints()->GetDataType() == VTK_DOUBLE);
  RBFKNN_CHECK(FirstPoint(autzen, 636110.300003, 849345.050003, 512.139999));
  RBFKNN_CHECK(Value(autzen, "Intensity", 0) == -1613 && Value(autzen, "RGB", 0, 0) == 52 &&
    Value(autzen, "RGB", 0, 1) == 70 && Value(autzen, "RGB", 0, 2) == 64);
  // The count lines match: no warning.
  RBFKNN_CHECK(!o->GetError() && !o->GetWarning());
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNTextReadPDAL(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> o;
  if (CheckCSV(o) != EXIT_SUCCESS || CheckPTS(o) != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  std::printf("PDAL's text and PTS files read as PDAL's tests expect\n");
  return EXIT_SUCCESS;
}
