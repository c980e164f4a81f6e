// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Coordinates far from the origin keep the file's precision: the points of UTM files
// (utm15.las, 4.6e6 m north at scale 0.01; wontcompress3.las, 2.0e6 m at scale 0.001) and of
// a geographic one (epsg_4326.las, scale 1e-7 degrees) are the file's integers times the
// scale plus the offset, in double, bit for bit; in float the same points would be off by
// more than the file's step.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestLAS.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
/// The largest difference between the points read and the file's X Y Z times the scale plus
/// the offset, computed here from the bytes, and the same with the points rounded to float.
bool Compare(const std::string& name, double& inDouble, double& inFloat, double& step)
{
  auto read = rbfknn_test::ReadLAS(rbfknn_test::LASData(name));
  const auto bytes = rbfknn_test::FileBytes(rbfknn_test::LASData(name));
  if (read.Error || bytes.size() < 227 || read.Output->GetNumberOfPoints() == 0)
  {
    return false;
  }
  uint32_t offset;
  uint16_t length;
  double scale[3], shift[3];
  std::memcpy(&offset, &bytes[96], 4);
  std::memcpy(&length, &bytes[105], 2);
  std::memcpy(scale, &bytes[131], 24);
  std::memcpy(shift, &bytes[155], 24);
  step = scale[0];
  inDouble = inFloat = 0.0;
  for (vtkIdType i = 0; i < read.Output->GetNumberOfPoints(); ++i)
  {
    double p[3];
    read.Output->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      int32_t v;
      std::memcpy(&v, &bytes[offset + i * length + 4 * c], 4);
      const double exact = v * scale[c] + shift[c];
      inDouble = std::max(inDouble, std::abs(p[c] - exact));
      inFloat = std::max(inFloat, std::abs(static_cast<float>(p[c]) - exact));
    }
  }
  return true;
}
} // namespace

int TestRBFKNNLASPrecision(int, char*[])
{
  for (const char* name : { "utm15.las", "wontcompress3.las", "epsg_4326.las" })
  {
    double inDouble, inFloat, step;
    RBFKNN_CHECK(Compare(name, inDouble, inFloat, step));
    std::printf(
      "%s: scale %g, error %g in double, %g if stored as float\n", name, step, inDouble, inFloat);
    RBFKNN_CHECK(inDouble == 0.0);
    RBFKNN_CHECK(inFloat > step);
  }
  // utm15.las's point, as PDAL's tests give it (4602888.90 is 4602889 in float).
  auto utm = rbfknn_test::ReadLAS(rbfknn_test::LASData("utm15.las"));
  double p[3];
  utm.Output->GetPoint(0, p);
  RBFKNN_CHECK(std::abs(p[0] - 470692.44) < 1e-9 && std::abs(p[1] - 4602888.90) < 1e-9);
  return EXIT_SUCCESS;
}
