// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Denoising: a unit sphere with Gaussian noise of 0.5% of its bounding-box diagonal;
// 4 iterations must cut the RMS distance to the true surface by at least 40%, and
// the estimated radius must lie within a factor 2 of the mean 25th-neighbour distance.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkIdList.h"
#include "vtkKdTreePointLocator.h"
#include "vtkMath.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int TestRBFKNNSmoothDenoise(int, char*[])
{
  const double sigma = 0.005 * 2.0 * std::sqrt(3.0);
  const auto noisy = rbfknn_test::NoisySphere(30000, 1.0, sigma, 51);
  auto cloud = rbfknn_test::MakeCloud(noisy);

  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetNumberOfIterations(4);
  const auto smoothed = rbfknn_test::GetPoints(rbfknn_test::Run(filter, cloud));
  const double before = rbfknn_test::RmsToUnitSphere(noisy);
  const double after = rbfknn_test::RmsToUnitSphere(smoothed);

  // Mean distance to the 25th neighbour (the point itself first), by a kd-tree.
  vtkNew<vtkKdTreePointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  double mean25 = 0;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    locator->FindClosestNPoints(25, noisy[i].data(), ids);
    double far = 0;
    for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j)
    {
      far = std::max(far,
        std::sqrt(vtkMath::Distance2BetweenPoints(noisy[i].data(), noisy[ids->GetId(j)].data())));
    }
    mean25 += far / cloud->GetNumberOfPoints();
  }
  const double radius = filter->GetComputedRadius();
  std::printf("RMS distance to the sphere: %.5f -> %.5f (x%.3f) after 4 iterations; "
              "%zu of %zu points kept\n",
    before, after, after / before, smoothed.size(), noisy.size());
  std::printf("RBFKNNRadius %.5f, mean 25th-neighbour distance %.5f (ratio %.2f)\n", radius, mean25,
    radius / mean25);
  RBFKNN_CHECK(after <= 0.6 * before);
  RBFKNN_CHECK(radius >= 0.5 * mean25 && radius <= 2.0 * mean25);
  return EXIT_SUCCESS;
}
