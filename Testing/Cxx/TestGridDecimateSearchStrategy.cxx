// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// SearchStrategy: the property (default Binning, the two setters, the string, the
// clamp), the locator it uses (GetLocator() is the default vtkKdTreePointLocator until
// one is set), and the output: Binning and Locator give the same bits, point data
// included, over grids from 1^3 to 400^3, fixed radii, minimum supports, thread
// counts, buckets of pairs sorted in parts, and a dense cluster that sends the binning
// to its locator fallback. Setting a locator does not change the strategy; choosing
// Locator does change the search.
#include "vtkGridDecimatePoints.h"

#include "rbfknnTestHelpers.h"

#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkKdTreePointLocator.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{

/// A noisy sphere with a float, an integer and an RGB array, some duplicates.
vtkSmartPointer<vtkPolyData> Cloud()
{
  auto pts = rbfknn_test::NoisySphere(8000, 1.0, 0.02, 301);
  for (int d = 0; d < 40; ++d)
  {
    pts.push_back(pts[3 * d]);
  }
  auto cloud = rbfknn_test::MakeCloud(pts);
  rbfknn_test::AddAttributeArrays(cloud);
  return cloud;
}

int CheckProperty()
{
  vtkNew<vtkGridDecimatePoints> decimate;
  RBFKNN_CHECK(decimate->GetSearchStrategy() == vtkGridDecimatePoints::BINNING);
  RBFKNN_CHECK(std::string(decimate->GetSearchStrategyAsString()) == "Binning");
  RBFKNN_CHECK(vtkKdTreePointLocator::SafeDownCast(decimate->GetLocator()) != nullptr);
  decimate->SetSearchStrategyToLocator();
  RBFKNN_CHECK(decimate->GetSearchStrategy() == vtkGridDecimatePoints::LOCATOR);
  RBFKNN_CHECK(std::string(decimate->GetSearchStrategyAsString()) == "Locator");
  decimate->SetSearchStrategyToBinning();
  RBFKNN_CHECK(decimate->GetSearchStrategy() == vtkGridDecimatePoints::BINNING);
  decimate->SetSearchStrategy(7);
  RBFKNN_CHECK(decimate->GetSearchStrategy() == vtkGridDecimatePoints::LOCATOR);
  decimate->SetSearchStrategy(-3);
  RBFKNN_CHECK(decimate->GetSearchStrategy() == vtkGridDecimatePoints::BINNING);
  // Setting a locator changes what GetLocator() returns, not the strategy.
  vtkNew<vtkStaticPointLocator> locator;
  decimate->SetLocator(locator);
  RBFKNN_CHECK(decimate->GetLocator() == locator.GetPointer());
  RBFKNN_CHECK(decimate->GetSearchStrategy() == vtkGridDecimatePoints::BINNING);
  return EXIT_SUCCESS;
}

/// Binning = Locator (default kd-tree, a static locator set) for one setting.
int CheckSame(vtkPolyData* cloud, int resolution, double radius, int minimumSupport)
{
  vtkNew<vtkGridDecimatePoints> decimate;
  decimate->SetGridResolution(resolution, resolution + 1, resolution);
  decimate->SetRadius(radius);
  decimate->SetMinimumSupport(minimumSupport);
  const auto binning = rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud));
  const vtkTypeInt64 binned = decimate->GetNumberOfCandidatesExamined();
  vtkNew<vtkStaticPointLocator> locator;
  decimate->SetLocator(locator); // still Binning
  RBFKNN_CHECK(
    rbfknn_test::SameBits(rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud)), binning));
  decimate->SetSearchStrategyToLocator();
  RBFKNN_CHECK(
    rbfknn_test::SameBits(rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud)), binning));
  const vtkTypeInt64 queried = decimate->GetNumberOfCandidatesExamined();
  decimate->SetLocator(nullptr); // Locator with none set: the default kd-tree's class
  RBFKNN_CHECK(
    rbfknn_test::SameBits(rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud)), binning));
  std::printf("%4d^3, radius %-5g, minimum %d: %zu values identical; candidates binning %lld, "
              "locator %lld\n",
    resolution, radius, minimumSupport, binning.size(), static_cast<long long>(binned),
    static_cast<long long>(queried));
  return binned != queried || binning.empty() ? EXIT_SUCCESS : EXIT_FAILURE;
}
} // namespace

int TestGridDecimateSearchStrategy(int, char*[])
{
  if (CheckProperty() != EXIT_SUCCESS)
  {
    return EXIT_FAILURE;
  }
  auto cloud = Cloud();
  for (int resolution : { 1, 7, 50, 400 })
  {
    for (double radius : { 0.0, 0.05 })
    {
      if (resolution == 400 && radius > 0.0)
      {
        continue; // 10 spacings: the dense case below, and slow on a locator
      }
      RBFKNN_CHECK(CheckSame(cloud, resolution, radius, radius > 0 ? 4 : 1) == EXIT_SUCCESS);
    }
  }
  // A bucket of more pairs than 2^14 is ordered by node in parts: at 50^3 and radius
  // 0.05 (above), 59,809 pairs in 4 parts of sub-buckets of 4 nodes; here 53,654 in 2
  // parts of sub-buckets of one node.
  RBFKNN_CHECK(CheckSame(cloud, 30, 0.08, 4) == EXIT_SUCCESS);
  // The same bits on 1 and 2 threads, on both strategies.
  vtkNew<vtkGridDecimatePoints> decimate;
  decimate->SetGridResolution(40, 40, 40);
  const auto reference = rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud));
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    for (int strategy : { 0, 1 })
    {
      decimate->SetSearchStrategy(strategy);
      RBFKNN_CHECK(
        rbfknn_test::SameBits(rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud)), reference));
    }
  }
  vtkSMPTools::Initialize(0);
  // A dense cluster on an anisotropic grid: the binning's boxes overlap massively, so it
  // takes its candidate nodes from the occupied cells (through the locator): the same
  // output as the Locator strategy.
  auto pts = rbfknn_test::UniformBox(3000, -1e-3, 1e-3, 302);
  pts.push_back({ 1.0, 1.0, 1.0 });
  auto dense = rbfknn_test::MakeCloud(pts);
  decimate->SetGridResolution(300, 300, 1);
  decimate->SetSearchStrategyToBinning();
  const auto binning = rbfknn_test::Bits(rbfknn_test::Run(decimate, dense));
  decimate->SetSearchStrategyToLocator();
  RBFKNN_CHECK(
    rbfknn_test::SameBits(rbfknn_test::Bits(rbfknn_test::Run(decimate, dense)), binning));
  RBFKNN_CHECK(!binning.empty());
  std::printf("dense cluster, 300 x 300 x 1: %zu values identical\n", binning.size());
  return EXIT_SUCCESS;
}
