// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// No input makes the neighbour search quadratic (Documentation/Robustness.md): on
// mass duplicates and on a tiny cluster next to one far point, both filters examine
// a bounded number of candidates per point (GetNumberOfCandidatesExamined), where
// the search used to examine every copy, or the whole cluster, from every query.
// A bound on work, not on time. The literal-reference tests check the results.
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkKdTreePointLocator.h"

#include <cstdio>
#include <cstdlib>
#include <random>

namespace
{
using rbfknn_test::Point;

/// `places` points of a sphere, `copies` times each, interleaved.
std::vector<Point> Copies(int places, int copies)
{
  const auto sphere = rbfknn_test::NoisySphere(places, 1.0, 0.0, 171);
  std::vector<Point> pts;
  for (int c = 0; c < copies; ++c)
  {
    pts.insert(pts.end(), sphere.begin(), sphere.end());
  }
  return pts;
}

/// n - 1 points uniform in a box of side 2e-3 at the origin, one 1e6 away.
std::vector<Point> ClusterAndFarPoint(int n)
{
  auto pts = rbfknn_test::UniformBox(n - 1, -1e-3, 1e-3, 172);
  pts.insert(pts.begin() + n / 2, Point{ 1e6, 0.0, 0.0 });
  return pts;
}

double PerPoint(vtkRBFKNNPointCloudAlgorithm* filter, size_t n)
{
  return static_cast<double>(filter->GetNumberOfCandidatesExamined()) / static_cast<double>(n);
}
} // namespace

int TestRBFKNNAdversarial(int, char*[])
{
  const int k = 25;
  // Before: 5,000 candidates per query (every copy); the bound is 4 k.
  const auto copies = Copies(20, 5000);
  const auto cluster = ClusterAndFarPoint(50000);
  for (const auto* pts : { &copies, &cluster })
  {
    const char* name = pts == &copies ? "20 places x 5000 copies" : "cluster + far point";
    // Before, in the cluster: the float margin of the far point's magnitude made
    // every query gather all 50,000 points; the bound is 20 k.
    const double bound = pts == &copies ? 4.0 * k : 20.0 * k;
    auto cloud = rbfknn_test::MakeCloud(*pts);
    for (int mode : { vtkRBFKNNSmoothFilter::DISTANCE, vtkRBFKNNSmoothFilter::TANGENT_PLANE })
    {
      vtkNew<vtkRBFKNNSmoothFilter> smooth;
      smooth->SetMappingMode(mode);
      smooth->SetNumberOfIterations(1); // the bound is per pass
      auto out = rbfknn_test::Run(smooth, cloud);
      const double perPoint = PerPoint(smooth, pts->size());
      std::printf("%s, smoothing (%s): %.1f candidates per point (bound %.0f), %lld points out\n",
        name, smooth->GetMappingModeAsString(), perPoint, bound,
        static_cast<long long>(out->GetNumberOfPoints()));
      RBFKNN_CHECK(perPoint <= bound);
      RBFKNN_CHECK(out->GetNumberOfPoints() >= static_cast<vtkIdType>(pts->size()) - 1);
      if (pts == &copies)
      {
        // Every copy of a place has the same neighbourhood, so the same output.
        const auto got = rbfknn_test::GetPoints(out);
        for (size_t i = 20; i < got.size(); ++i)
        {
          RBFKNN_CHECK(got[i] == got[i % 20]);
        }
      }
    }
    for (bool locator : { false, true })
    {
      vtkNew<vtkGridDecimatePoints> decimate;
      if (locator)
      {
        vtkNew<vtkKdTreePointLocator> kdTree;
        decimate->SetLocator(kdTree);
        decimate->SetSearchStrategyToLocator();
      }
      auto out = rbfknn_test::Run(decimate, cloud);
      const double perPoint = PerPoint(decimate, pts->size());
      std::printf("%s, decimation (%s): %.1f candidates per point, %lld points out\n", name,
        locator ? "kd-tree" : "binning", perPoint,
        static_cast<long long>(out->GetNumberOfPoints()));
      // The cluster spans every node across it (51 x 51): before, 2601 point-node
      // pairs per point and an error; now its occupied cells give the nodes.
      RBFKNN_CHECK(out->GetNumberOfPoints() > 0);
      RBFKNN_CHECK(perPoint <= 4.0 * k);
    }
  }
  return EXIT_SUCCESS;
}
