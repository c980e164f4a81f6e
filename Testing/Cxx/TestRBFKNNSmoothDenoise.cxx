// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Denoising: a unit sphere with Gaussian noise of 0.5% of its bounding-box diagonal.
// The RMS distance to the true surface, as a fraction of the input's, must stay
// within about 15% of what each mode reaches (so that a regression losing a third of
// the denoising fails): Distance mode 1 iteration 0.459 (bound 0.53), 4 iterations
// 0.215 (0.25); Tangent Plane mode 1 iteration 0.398 (0.46), 4 iterations 0.225
// (0.26). The estimated radius must lie within a factor 2 of the mean
// 25th-neighbour distance.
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

  const double before = rbfknn_test::RmsToUnitSphere(noisy);
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  struct Case
  {
    bool TangentPlane;
    int Iterations;
    double Bound;
  };
  for (const Case c : { Case{ false, 1, 0.53 }, Case{ true, 1, 0.46 }, Case{ true, 4, 0.26 },
         Case{ false, 4, 0.25 } })
  {
    filter->SetMappingMode(
      c.TangentPlane ? vtkRBFKNNSmoothFilter::TANGENT_PLANE : vtkRBFKNNSmoothFilter::DISTANCE);
    filter->SetNumberOfIterations(c.Iterations);
    const auto smoothed = rbfknn_test::GetPoints(rbfknn_test::Run(filter, cloud));
    const double after = rbfknn_test::RmsToUnitSphere(smoothed);
    std::printf("%s, %d iteration(s): RMS distance to the sphere %.5f -> %.5f (x%.3f, bound "
                "x%.2f); %zu of %zu points kept\n",
      filter->GetMappingModeAsString(), c.Iterations, before, after, after / before, c.Bound,
      smoothed.size(), noisy.size());
    RBFKNN_CHECK(after <= c.Bound * before);
    RBFKNN_CHECK(smoothed.size() == noisy.size());
  }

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
  std::printf("RBFKNNRadius %.5f, mean 25th-neighbour distance %.5f (ratio %.2f)\n", radius, mean25,
    radius / mean25);
  RBFKNN_CHECK(radius >= 0.5 * mean25 && radius <= 2.0 * mean25);
  return EXIT_SUCCESS;
}
