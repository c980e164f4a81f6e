// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// PDAL's permutation files (test/data/las/permutations: one file per LAS version 1.0-1.2 and
// point format 0-3, written by libLAS) read with the version, format, count and first point
// PDAL's own test expects (LasReaderTest.cpp, test_different_formats): X Y Z 470692.44
// 4602888.90 16.00, GPS time 1205902800 in formats 1 and 3, colour 255 12 234 in 2 and 3.
// Each format's arrays are there, and only those.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestLAS.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int TestRBFKNNLASReadPermutations(int, char*[])
{
  const char* standard[] = { "Intensity", "ReturnNumber", "NumberOfReturns", "ScanDirectionFlag",
    "EdgeOfFlightLine", "Classification", "ClassificationFlags", "ScanAngle", "UserData",
    "PointSourceId" };
  for (int minor = 0; minor <= 2; ++minor)
  {
    for (int format = 0; format <= (minor == 2 ? 3 : 1); ++format)
    {
      const std::string name =
        "permutations/1." + std::to_string(minor) + "_" + std::to_string(format) + ".las";
      auto read = rbfknn_test::ReadLAS(rbfknn_test::LASData(name));
      vtkPolyData* out = read.Output;
      RBFKNN_CHECK(!read.Error);
      RBFKNN_CHECK(read.Reader->GetVersionMajor() == 1 && read.Reader->GetVersionMinor() == minor);
      RBFKNN_CHECK(read.Reader->GetPointDataFormat() == format);
      RBFKNN_CHECK(out->GetNumberOfPoints() == 1 && out->GetNumberOfVerts() == 1);
      RBFKNN_CHECK(out->GetPoints()->GetDataType() == VTK_DOUBLE);
      double p[3];
      out->GetPoint(0, p);
      RBFKNN_CHECK(std::abs(p[0] - 470692.44) < 1e-6);
      RBFKNN_CHECK(std::abs(p[1] - 4602888.90) < 1e-6);
      RBFKNN_CHECK(std::abs(p[2] - 16.0) < 1e-9);
      for (const char* array : standard)
      {
        RBFKNN_CHECK(out->GetPointData()->GetArray(array) != nullptr);
      }
      RBFKNN_CHECK(out->GetPointData()->GetArray("ScannerChannel") == nullptr);
      // The record's bytes (PDAL does not check these): class 2 (ground), rank -13 degrees.
      RBFKNN_CHECK(rbfknn_test::Value(out, "Classification", 0) == 2);
      RBFKNN_CHECK(rbfknn_test::Value(out, "ScanAngle", 0) == -13);
      const bool hasTime = format == 1 || format == 3;
      const bool hasColor = format >= 2;
      RBFKNN_CHECK((out->GetPointData()->GetArray("GpsTime") != nullptr) == hasTime);
      RBFKNN_CHECK((out->GetPointData()->GetArray("RGB") != nullptr) == hasColor);
      RBFKNN_CHECK(out->GetPointData()->GetArray("NIR") == nullptr);
      if (hasTime)
      {
        RBFKNN_CHECK(rbfknn_test::Value(out, "GpsTime", 0) == 1205902800.0);
      }
      if (hasColor)
      {
        RBFKNN_CHECK(out->GetPointData()->GetArray("RGB")->GetDataType() == VTK_UNSIGNED_SHORT);
        RBFKNN_CHECK(rbfknn_test::Value(out, "RGB", 0, 0) == 255);
        RBFKNN_CHECK(rbfknn_test::Value(out, "RGB", 0, 1) == 12);
        RBFKNN_CHECK(rbfknn_test::Value(out, "RGB", 0, 2) == 234);
      }
      std::printf("%s: LAS 1.%d format %d, 1 point %.2f %.2f %.2f\n", name.c_str(), minor, format,
        p[0], p[1], p[2]);
    }
  }
  return EXIT_SUCCESS;
}
