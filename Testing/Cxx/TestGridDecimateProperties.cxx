// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Translation and uniform-scaling equivariance; 1, 2 and 4 threads bit-identical
// (points, support counts and reduced arrays); a 2000^3 grid runs sparse.
#include "vtkGridDecimatePoints.h"

#include "rbfknnTestHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace
{
using rbfknn_test::Point;

std::vector<Point> Decimate(const std::vector<Point>& pts, int resolution)
{
  vtkNew<vtkGridDecimatePoints> filter;
  filter->SetGridResolution(resolution, resolution, resolution);
  return rbfknn_test::GetPoints(rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts)));
}

} // namespace

int TestGridDecimateProperties(int, char*[])
{
  const auto pts = rbfknn_test::NoisySphere(20000, 1.0, 0.01, 101);
  const auto base = Decimate(pts, 40);
  std::printf("20000 points -> %zu on a 40^3 grid\n", base.size());

  // Translation and uniform scaling (rotation changes the bounding box, so not that).
  const double shift[3] = { 1e4, -3e3, 250.0 };
  for (double scale : { 1.0, 1e-3, 250.0 })
  {
    std::vector<Point> moved(pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        moved[i][a] = scale * pts[i][a] + shift[a];
      }
    }
    const auto got = Decimate(moved, 40);
    std::vector<Point> expected(base.size());
    for (size_t i = 0; i < base.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        expected[i][a] = scale * base[i][a] + shift[a];
      }
    }
    const double diff = rbfknn_test::MaxDifference(got, expected);
    std::printf("scale %g, shift: %zu points, max diff %.3g\n", scale, got.size(), diff);
    RBFKNN_CHECK(got.size() == base.size());
    RBFKNN_CHECK(diff <= 1e-11 * (1e4 + scale));
  }

  // Thread-count independence, with a reduced array.
  auto cloud = rbfknn_test::MakeCloud(pts);
  vtkNew<vtkFloatArray> value;
  value->SetName("Value");
  for (size_t i = 0; i < pts.size(); ++i)
  {
    value->InsertNextValue(static_cast<float>(pts[i][0] * pts[i][1]));
  }
  cloud->GetPointData()->AddArray(value);
  vtkNew<vtkGridDecimatePoints> filter;
  filter->SetGridResolution(60, 60, 60);
  RBFKNN_CHECK(vtkSMPTools::SetBackend("STDThread"));
  std::vector<double> reference;
  for (int threads : { 1, 2, 4 })
  {
    vtkSMPTools::Initialize(threads);
    filter->Modified();
    const auto bits = rbfknn_test::Bits(rbfknn_test::Run(filter, cloud));
    if (reference.empty())
    {
      reference = bits;
    }
    RBFKNN_CHECK(bits.size() == reference.size());
    RBFKNN_CHECK(std::memcmp(bits.data(), reference.data(), bits.size() * sizeof(double)) == 0);
  }
  vtkSMPTools::SetBackend("Sequential");
  filter->Modified();
  const auto bits = rbfknn_test::Bits(rbfknn_test::Run(filter, cloud));
  RBFKNN_CHECK(bits == reference);
  std::printf("1, 2, 4 threads and the automatic backend: identical (%zu values)\n", bits.size());

  // A 2000^3 grid (8e9 nodes) is enumerated from the points, not visited.
  vtkNew<vtkGridDecimatePoints> fine;
  fine->SetGridResolution(2000, 2000, 2000);
  auto out = rbfknn_test::Run(fine, cloud);
  std::printf("2000^3 grid: %lld points\n", static_cast<long long>(out->GetNumberOfPoints()));
  RBFKNN_CHECK(out->GetNumberOfPoints() >= 14000); // a ball of radius |h|/3 holds 0.8 h^3
  return EXIT_SUCCESS;
}
