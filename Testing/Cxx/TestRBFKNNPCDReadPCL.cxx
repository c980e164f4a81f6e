// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkRBFKNNPCDReader on files that PCL wrote (Testing/Data/PCD, see its README.md):
// ascii (v0.7 and v.5), binary and binary_compressed, the counts, the arrays, the
// viewpoint, and the values PCL's own tests expect of these files. The
// binary_compressed values were decoded independently with liblzf (Debian's
// liblzf-dev) and are written here as bits.
#include "rbfknnTestHelpers.h"
#include "rbfknnTestPCD.h"

#include "vtkFieldData.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
using rbfknn_test::FloatBits;
using rbfknn_test::Value;

/// The field-data array `name` holds `n` values equal to `expected`.
bool FieldIs(vtkPolyData* data, const char* name, const double* expected, int n)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfValues() != n)
  {
    return false;
  }
  for (int k = 0; k < n; ++k)
  {
    if (array->GetComponent(0, k) != expected[k])
    {
      return false;
    }
  }
  return true;
}

bool PointBits(vtkPolyData* data, vtkIdType i, std::uint32_t x, std::uint32_t y, std::uint32_t z)
{
  double p[3];
  data->GetPoint(i, p);
  return FloatBits(static_cast<float>(p[0])) == x && FloatBits(static_cast<float>(p[1])) == y &&
    FloatBits(static_cast<float>(p[2])) == z;
}

bool ColorIs(vtkPolyData* data, const char* name, vtkIdType i, const int* rgba, int components)
{
  for (int c = 0; c < components; ++c)
  {
    if (Value(data, name, i, c) != rgba[c])
    {
      return false;
    }
  }
  return true;
}

/// The sum of coordinate c in point order, in double (as the liblzf check summed).
double Sum(vtkPolyData* data, int c)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    sum += data->GetPoint(i)[c];
  }
  return sum;
}

/// PCL's CPPF colour features (features/src/cppf.cpp): hue / 360, saturation, value.
void HSV(const int rgb[3], double hsv[3])
{
  const int max = std::max(rgb[0], std::max(rgb[1], rgb[2]));
  const int min = std::min(rgb[0], std::min(rgb[1], rgb[2]));
  const double diff = max - min;
  hsv[2] = max / 255.0;
  hsv[1] = max ? diff / max : 0.0;
  double h = 0.0;
  if (diff > 0)
  {
    h = max == rgb[0] ? 60.0 * ((rgb[1] - rgb[2]) / diff)
      : max == rgb[1] ? 60.0 * (2.0 + (rgb[2] - rgb[0]) / diff)
                      : 60.0 * (4.0 + (rgb[0] - rgb[1]) / diff);
  }
  hsv[0] = (h < 0 ? h + 360.0 : h) / 360.0;
}

int CheckBun0(vtkTest::ErrorObserver* observer)
{
  auto bun0 = rbfknn_test::ReadPCD(rbfknn_test::PCDPath("bun0.pcd"), observer);
  RBFKNN_CHECK(!observer->GetError() && !observer->GetWarning());
  RBFKNN_CHECK(bun0->GetNumberOfPoints() == 397 && bun0->GetNumberOfVerts() == 397);
  RBFKNN_CHECK(bun0->GetPoints()->GetDataType() == VTK_FLOAT);
  RBFKNN_CHECK(bun0->GetPointData()->GetNormals() == bun0->GetPointData()->GetArray("Normals"));
  RBFKNN_CHECK(bun0->GetPointData()->GetNumberOfArrays() == 2);
  RBFKNN_CHECK(
    PointBits(bun0, 0, FloatBits(0.0054215998f), FloatBits(0.11349f), FloatBits(0.040748999f)));
  RBFKNN_CHECK(static_cast<float>(Value(bun0, "Normals", 0, 2)) == -0.87609947f);
  RBFKNN_CHECK(static_cast<float>(Value(bun0, "Curvature", 0)) == 0.0030943851f);
  const double viewpoint[7] = { 0, 0, 0, 1, 0, 0, 0 };
  RBFKNN_CHECK(FieldIs(bun0, "Viewpoint", viewpoint, 7));
  RBFKNN_CHECK(FieldIs(bun0, "ScannerPosition", viewpoint, 3));
  // PCL's test_base_feature.cpp: compute3DCentroid and computeCovarianceMatrixNormalized.
  const double n = 397.0;
  const double centroid[3] = { Sum(bun0, 0) / n, Sum(bun0, 1) / n, Sum(bun0, 2) / n };
  RBFKNN_CHECK(std::abs(centroid[0] - -0.0290809) < 1e-4);
  RBFKNN_CHECK(std::abs(centroid[1] - 0.102653) < 1e-4);
  RBFKNN_CHECK(std::abs(centroid[2] - 0.027302) < 1e-4);
  double covariance[3][3] = {};
  for (vtkIdType i = 0; i < bun0->GetNumberOfPoints(); ++i)
  {
    const double* p = bun0->GetPoint(i);
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        covariance[a][b] += (p[a] - centroid[a]) * (p[b] - centroid[b]) / n;
      }
    }
  }
  const double expected[3][3] = { { 1.7930e-03, -5.9304e-04, 1.7801e-04 },
    { -5.9304e-04, 1.7347e-03, -5.5683e-04 }, { 1.7801e-04, -5.5683e-04, 4.9356e-04 } };
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 3; ++b)
    {
      RBFKNN_CHECK(std::abs(covariance[a][b] - expected[a][b]) < 1e-5);
    }
  }
  // bunny.pcd (v.5, no VIEWPOINT) is the same cloud with fewer digits: the same floats.
  auto bunny = rbfknn_test::ReadPCD(rbfknn_test::PCDPath("bunny.pcd"), observer);
  RBFKNN_CHECK(!observer->GetError() && bunny->GetNumberOfPoints() == 397);
  RBFKNN_CHECK(!bunny->GetFieldData()->GetArray("Viewpoint"));
  for (vtkIdType i = 0; i < 397; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      RBFKNN_CHECK(bunny->GetPoint(i)[c] == bun0->GetPoint(i)[c]);
    }
  }
  return EXIT_SUCCESS;
}

int CheckColoredCloud(vtkTest::ErrorObserver* observer)
{
  auto cloud = rbfknn_test::ReadPCD(rbfknn_test::PCDPath("colored_cloud.pcd"), observer);
  RBFKNN_CHECK(!observer->GetError() && !observer->GetWarning());
  RBFKNN_CHECK(cloud->GetNumberOfPoints() == 1000 && cloud->GetNumberOfVerts() == 1000);
  vtkDataArray* rgb = cloud->GetPointData()->GetArray("RGB");
  RBFKNN_CHECK(rgb && rgb->GetDataType() == VTK_UNSIGNED_CHAR && rgb->GetNumberOfComponents() == 3);
  RBFKNN_CHECK(cloud->GetPointData()->GetScalars() == rgb);
  RBFKNN_CHECK(cloud->GetPointData()->GetArray("Curvature"));
  const int first[3] = { 0x6c, 0x6d, 0x69 }; // 0xff6c6d69
  RBFKNN_CHECK(ColorIs(cloud, "RGB", 0, first, 3));
  RBFKNN_CHECK(PointBits(cloud, 999, 0x3e8ae6b5, 0xbec5aac9, 0x3f69ba5e));
  // PCL's test_cppf_estimation.cpp: the features of the pair (2, 572), feature 2572.
  const vtkIdType i = 2;
  const vtkIdType j = 572;
  double d[3];
  double n1[3];
  double n2[3];
  for (int c = 0; c < 3; ++c)
  {
    d[c] = cloud->GetPoint(j)[c] - cloud->GetPoint(i)[c];
    n1[c] = Value(cloud, "Normals", i, c);
    n2[c] = Value(cloud, "Normals", j, c);
  }
  const double f4 = vtkMath::Norm(d);
  vtkMath::MultiplyScalar(d, 1.0 / f4);
  RBFKNN_CHECK(std::abs(vtkMath::Dot(n1, d) - 0.0568356) < 1e-4);
  RBFKNN_CHECK(std::abs(vtkMath::Dot(n2, d) - -0.1988939) < 1e-4);
  RBFKNN_CHECK(std::abs(vtkMath::Dot(n1, n2) - 0.7854938) < 1e-4);
  RBFKNN_CHECK(std::abs(f4 - 0.0533117) < 1e-4);
  int c1[3];
  int c2[3];
  for (int c = 0; c < 3; ++c)
  {
    c1[c] = static_cast<int>(Value(cloud, "RGB", i, c));
    c2[c] = static_cast<int>(Value(cloud, "RGB", j, c));
  }
  double hsv1[3];
  double hsv2[3];
  HSV(c1, hsv1);
  HSV(c2, hsv2);
  const double expected[6] = { 0.1875000, 0.0733944, 0.4274509, 0.2380952, 0.0619469, 0.4431372 };
  for (int k = 0; k < 3; ++k)
  {
    RBFKNN_CHECK(std::abs(hsv1[k] - expected[k]) < 1e-4);
    RBFKNN_CHECK(std::abs(hsv2[k] - expected[k + 3]) < 1e-4);
  }
  return EXIT_SUCCESS;
}

int CheckCompressed(vtkTest::ErrorObserver* observer)
{
  // milk_color.pcd: rgba (U 4) packed, as liblzf decodes it.
  auto milk = rbfknn_test::ReadPCD(rbfknn_test::PCDPath("milk_color.pcd"), observer);
  RBFKNN_CHECK(!observer->GetError() && milk->GetNumberOfPoints() == 13704);
  vtkDataArray* rgba = milk->GetPointData()->GetArray("RGBA");
  RBFKNN_CHECK(
    rgba && rgba->GetNumberOfComponents() == 4 && !milk->GetPointData()->GetArray("RGB"));
  RBFKNN_CHECK(PointBits(milk, 0, 0xbe06c425, 0xbe56926a, 0x3f45a1cb));
  RBFKNN_CHECK(PointBits(milk, 13703, 0x3c62355f, 0xbe40b942, 0x3f4353f8));
  const int first[4] = { 0x67, 0x5a, 0x55, 0xff }; // 0xff675a55
  const int last[4] = { 0x59, 0x53, 0x4e, 0xff };  // 0xff59534e
  RBFKNN_CHECK(ColorIs(milk, "RGBA", 0, first, 4) && ColorIs(milk, "RGBA", 13703, last, 4));
  RBFKNN_CHECK(Sum(milk, 0) == -770.30411062663188 && Sum(milk, 2) == 10610.029351890087);

  // pcl_logo.pcd: rgb (F 4) packed, and a VIEWPOINT off the origin.
  auto logo = rbfknn_test::ReadPCD(rbfknn_test::PCDPath("pcl_logo.pcd"), observer);
  RBFKNN_CHECK(!observer->GetError() && logo->GetNumberOfPoints() == 12909);
  RBFKNN_CHECK(PointBits(logo, 6454, 0x3ca71de7, 0x3ea4b5dd, 0));
  const int grey[3] = { 0x80, 0x80, 0x80 };  // 0x4a808080
  const int color[3] = { 0x92, 0xba, 0x64 }; // 0x4a92ba64
  RBFKNN_CHECK(ColorIs(logo, "RGB", 0, grey, 3) && ColorIs(logo, "RGB", 6454, color, 3));
  RBFKNN_CHECK(Sum(logo, 0) == 200.17899521940853 && Sum(logo, 1) == 1943.2658042293042);
  const double viewpoint[7] = { 0, 0, -2, 0, 1, 0, 0 };
  RBFKNN_CHECK(FieldIs(logo, "Viewpoint", viewpoint, 7));
  RBFKNN_CHECK(FieldIs(logo, "ScannerPosition", viewpoint, 3));

  // lena.pcd: organized 256 x 256, all points, row by row.
  auto lena = rbfknn_test::ReadPCD(rbfknn_test::PCDPath("lena.pcd"), observer);
  RBFKNN_CHECK(!observer->GetError() && lena->GetNumberOfPoints() == 65536);
  RBFKNN_CHECK(lena->GetNumberOfVerts() == 65536);
  RBFKNN_CHECK(lena->GetPoint(32768)[0] == 1 && lena->GetPoint(32768)[1] == 129);
  RBFKNN_CHECK(Value(lena, "intensity", 0) == 161 && Value(lena, "intensity", 65535) == 108);
  double intensity = 0;
  for (vtkIdType i = 0; i < 65536; ++i)
  {
    intensity += Value(lena, "intensity", i);
  }
  RBFKNN_CHECK(intensity == 8130425);
  return EXIT_SUCCESS;
}

int CheckOthers(vtkTest::ErrorObserver* observer)
{
  // office1_keypoints.pcd: binary, x y z intensity.
  auto office = rbfknn_test::ReadPCD(rbfknn_test::PCDPath("office1_keypoints.pcd"), observer);
  RBFKNN_CHECK(!observer->GetError() && office->GetNumberOfPoints() == 1318);
  RBFKNN_CHECK(PointBits(office, 0, 0x4069832a, 0x4087dc64, 0x3eeb4c2d));
  RBFKNN_CHECK(static_cast<float>(Value(office, "intensity", 1317)) == 0.567083359f);
  RBFKNN_CHECK(Sum(office, 0) == 408.12119235098362);
  // nhood_test.pcd: v.5 ascii with intensity.
  auto nhood = rbfknn_test::ReadPCD(rbfknn_test::PCDPath("nhood_test.pcd"), observer);
  RBFKNN_CHECK(!observer->GetError() && nhood->GetNumberOfPoints() == 36);
  RBFKNN_CHECK(
    PointBits(nhood, 0, FloatBits(-1.050570f), FloatBits(-0.750850f), FloatBits(1.527237f)));
  RBFKNN_CHECK(static_cast<float>(Value(nhood, "intensity", 1)) == 0.000183f);
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNPCDReadPCL(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> observer;
  if (CheckBun0(observer) || CheckColoredCloud(observer) || CheckCompressed(observer) ||
    CheckOthers(observer))
  {
    std::fprintf(
      stderr, "error: %s\n", rbfknn_test::MessageText(observer->GetErrorMessage()).c_str());
    return EXIT_FAILURE;
  }
  std::printf("PCL's files: bun0, bunny, colored_cloud, milk_color, pcl_logo, lena, "
              "office1_keypoints, nhood_test read as PCL's tests expect\n");
  return EXIT_SUCCESS;
}
