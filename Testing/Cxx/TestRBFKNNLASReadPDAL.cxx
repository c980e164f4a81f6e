// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// LAS files other programs wrote (PDAL's test/data), read with the values PDAL's own tests
// expect (test/unit/io/LasReaderTest.cpp, Support.cpp, AssignFilterTest.cpp,
// LasWriterTest.cpp): 1.2-with-color.las's points 0-2 and 100-102; simple.las's 1065 points,
// bounds and returns; epsg_4326.las's 5380 points and bounds; utm17.las's intensities;
// synthetic_test.las's class and synthetic flag; test1_4.las (LAS 1.4, format 6): 1000 points,
// all flagged overlap; autzen-bmx-2010.las (LAS 1.4, format 7, legacy count 0): 829 points;
// extrabytes.las (LAS 1.4, 27 extra bytes a point): 1065 points, a warning, simple.las's
// points and colours; bad_vlr_count.las (3 VLRs counted, 2 there): utm17.las's points;
// no-points.las: an empty cloud without error.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestLAS.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
bool Near(vtkPolyData* out, vtkIdType i, double x, double y, double z, double tolerance = 1e-6)
{
  double p[3];
  out->GetPoint(i, p);
  return std::abs(p[0] - x) <= tolerance && std::abs(p[1] - y) <= tolerance &&
    std::abs(p[2] - z) <= tolerance;
}

/// How many points have `value` in array `name`.
vtkIdType Count(vtkPolyData* out, const char* name, double value)
{
  vtkIdType n = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    n += rbfknn_test::Value(out, name, i) == value;
  }
  return n;
}
} // namespace

int TestRBFKNNLASReadPDAL(int, char*[])
{
  using rbfknn_test::LASData;
  using rbfknn_test::ReadLAS;
  using rbfknn_test::Value;

  // Support::check_p0_p1_p2 and check_p100_p101_p102 on 1.2-with-color.las.
  auto color = ReadLAS(LASData("1.2-with-color.las"));
  vtkPolyData* c = color.Output;
  RBFKNN_CHECK(!color.Error && c->GetNumberOfPoints() == 1065);
  RBFKNN_CHECK(color.Reader->GetPointDataFormat() == 3);
  RBFKNN_CHECK(Near(c, 0, 637012.24, 849028.31, 431.66));
  RBFKNN_CHECK(Near(c, 1, 636896.33, 849087.70, 446.39));
  RBFKNN_CHECK(Near(c, 2, 636784.74, 849106.66, 426.71));
  RBFKNN_CHECK(Near(c, 100, 636661.06, 849854.13, 424.90));
  RBFKNN_CHECK(Near(c, 101, 636568.18, 850179.49, 441.80));
  RBFKNN_CHECK(Near(c, 102, 636554.63, 850040.03, 499.11));
  RBFKNN_CHECK(Value(c, "Intensity", 0) == 143);

  // LasReaderTest.header on simple.las: 1065 points, scale 0.01, the bounds, the returns.
  auto simple = ReadLAS(LASData("simple.las"));
  vtkPolyData* s = simple.Output;
  RBFKNN_CHECK(!simple.Error && s->GetNumberOfPoints() == 1065);
  RBFKNN_CHECK(simple.Reader->GetScale()[0] == 0.01 && simple.Reader->GetScale()[2] == 0.01);
  double b[6];
  s->GetBounds(b);
  const double expected[6] = { 635619.85, 638982.55, 848899.70, 853535.43, 406.59, 586.38 };
  for (int k = 0; k < 6; ++k)
  {
    RBFKNN_CHECK(std::abs(b[k] - expected[k]) < 1e-6);
  }
  RBFKNN_CHECK(Count(s, "ReturnNumber", 1) == 925 && Count(s, "ReturnNumber", 2) == 114);
  RBFKNN_CHECK(Count(s, "ReturnNumber", 3) == 21 && Count(s, "ReturnNumber", 4) == 5);
  RBFKNN_CHECK(Count(s, "ReturnNumber", 5) == 0);

  // LasReaderTest.inspect on epsg_4326.las: 5380 points in these bounds (scale 1e-7).
  auto geographic = ReadLAS(LASData("epsg_4326.las"));
  RBFKNN_CHECK(!geographic.Error && geographic.Output->GetNumberOfPoints() == 5380);
  geographic.Output->GetBounds(b);
  const double box[6] = { -94.683465399999989, -94.660631099999989, 31.0367341, 31.047329099999999,
    39.081000199999998, 78.119000200000002 };
  for (int k = 0; k < 6; ++k)
  {
    RBFKNN_CHECK(std::abs(b[k] - box[k]) < 1e-12);
  }

  // AssignFilterTest: utm17.las has 5 points of intensity 280, 3 of 260 and 2 of 240.
  auto utm17 = ReadLAS(LASData("utm17.las"));
  vtkPolyData* u = utm17.Output;
  RBFKNN_CHECK(!utm17.Error && u->GetNumberOfPoints() == 10);
  RBFKNN_CHECK(Count(u, "Intensity", 280) == 5 && Count(u, "Intensity", 260) == 3);
  RBFKNN_CHECK(Count(u, "Intensity", 240) == 2);

  // LasReaderTest.IgnoreBadVLRs: bad_vlr_count.las counts a VLR it does not have; the points
  // (found by the offset to the point data) are utm17.las's.
  auto badVLR = ReadLAS(LASData("bad_vlr_count.las"));
  RBFKNN_CHECK(!badVLR.Error && badVLR.Output->GetNumberOfPoints() == 10);
  RBFKNN_CHECK(rbfknn_test::MaxDifference(
                 rbfknn_test::GetPoints(u), rbfknn_test::GetPoints(badVLR.Output)) == 0.0);

  // LasReaderTest.SyntheticPoints: class 0 (created, never classified), synthetic.
  auto synthetic = ReadLAS(LASData("synthetic_test.las"));
  RBFKNN_CHECK(!synthetic.Error && synthetic.Output->GetNumberOfPoints() == 1);
  RBFKNN_CHECK(Value(synthetic.Output, "Classification", 0) == 0);
  RBFKNN_CHECK(Value(synthetic.Output, "ClassificationFlags", 0) == 1);

  // LasWriterTest.fix1063_1064_1065 on test1_4.las: LAS 1.4, 1000 points, every one overlap.
  auto v14 = ReadLAS(LASData("test1_4.las"));
  RBFKNN_CHECK(!v14.Error && v14.Output->GetNumberOfPoints() == 1000);
  RBFKNN_CHECK(v14.Reader->GetVersionMinor() == 4 && v14.Reader->GetPointDataFormat() == 6);
  RBFKNN_CHECK(v14.Output->GetPointData()->GetArray("ScannerChannel") != nullptr);
  RBFKNN_CHECK(v14.Output->GetPointData()->GetArray("GpsTime") != nullptr);
  for (vtkIdType i = 0; i < 1000; ++i)
  {
    RBFKNN_CHECK(static_cast<int>(Value(v14.Output, "ClassificationFlags", i)) & 8);
  }

  // M3C2FilterTest's autzen-bmx-2010.las: LAS 1.4 format 7, the legacy count 0, 829 points.
  auto bmx = ReadLAS(LASData("autzen-bmx-2010.las"));
  RBFKNN_CHECK(!bmx.Error && !bmx.Warning && bmx.Output->GetNumberOfPoints() == 829);
  RBFKNN_CHECK(bmx.Reader->GetPointDataFormat() == 7);
  RBFKNN_CHECK(bmx.Output->GetPointData()->GetArray("RGB") != nullptr);

  // LasReaderTest.extraBytes: extrabytes.las is simple.las with 27 extra bytes a point
  // (Colors0-2 equal to Red, Green, Blue there); here they are skipped with a warning.
  auto extra = ReadLAS(LASData("extrabytes.las"));
  RBFKNN_CHECK(!extra.Error && extra.Warning);
  std::printf("extrabytes.las: warning \"%s\"\n", rbfknn_test::MessageText(extra.Message).c_str());
  RBFKNN_CHECK(extra.Output->GetNumberOfPoints() == 1065);
  RBFKNN_CHECK(rbfknn_test::MaxDifference(
                 rbfknn_test::GetPoints(s), rbfknn_test::GetPoints(extra.Output)) == 0.0);
  for (vtkIdType i = 0; i < 1065; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      RBFKNN_CHECK(Value(extra.Output, "RGB", i, k) == Value(c, "RGB", i, k));
    }
  }

  // GDALWriterTest.no_points: no-points.las is a valid file with no point.
  auto none = ReadLAS(LASData("no-points.las"));
  RBFKNN_CHECK(!none.Error && none.Output->GetNumberOfPoints() == 0);

  std::printf("1.2-with-color, simple, epsg_4326, utm17, bad_vlr_count, synthetic_test, test1_4, "
              "autzen-bmx-2010, extrabytes, no-points: as PDAL's tests expect\n");
  return EXIT_SUCCESS;
}
