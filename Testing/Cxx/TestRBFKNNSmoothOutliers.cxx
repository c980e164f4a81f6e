// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Outlier removal on a cloud with isolated points: the exact removed count, and the
// outliers passed through unmoved when RemoveOutliers is off.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkIntArray.h"
#include "vtkPointData.h"

#include <cstdio>
#include <cstdlib>

int TestRBFKNNSmoothOutliers(int, char*[])
{
  using rbfknn_test::Point;
  auto pts = rbfknn_test::NoisySphere(2000, 1.0, 0.01, 21);
  // Seven isolated points far from the sphere and from each other, and a pair (k' = 2).
  const std::vector<Point> lonely{ { 5, 0, 0 }, { -5, 0, 0 }, { 0, 5, 0 }, { 0, -5, 0 },
    { 0, 0, 5 }, { 0, 0, -5 }, { 4, 4, 4 }, { -4, -4, 4 }, { -4, -4, 4.001 } };
  const size_t firstLonely = 1000;
  pts.insert(pts.begin() + firstLonely, lonely.begin(), lonely.end());

  vtkNew<vtkRBFKNNSmoothFilter> filter;

  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfIterations(2);
  auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  std::printf("removed %lld of %zu points (radius %g)\n",
    static_cast<long long>(pts.size() - out->GetNumberOfPoints()), pts.size(),
    filter->GetComputedRadius());
  RBFKNN_CHECK(out->GetNumberOfPoints() == static_cast<vtkIdType>(pts.size() - lonely.size()));

  // A higher threshold flags the pair as well; lower than 2 keeps the pair.
  filter->SetOutlierThreshold(2);
  out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  RBFKNN_CHECK(out->GetNumberOfPoints() == static_cast<vtkIdType>(pts.size() - 7));
  filter->SetOutlierThreshold(0);
  out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  RBFKNN_CHECK(out->GetNumberOfPoints() == static_cast<vtkIdType>(pts.size()));

  // Kept but unmoved, with their neighbour count.
  filter->SetOutlierThreshold(3);
  filter->RemoveOutliersOff();
  out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  RBFKNN_CHECK(out->GetNumberOfPoints() == static_cast<vtkIdType>(pts.size()));
  const auto got = rbfknn_test::GetPoints(out);
  auto* counts = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("RBFKNNNeighborCount"));
  RBFKNN_CHECK(counts != nullptr);
  for (size_t j = 0; j < lonely.size(); ++j)
  {
    RBFKNN_CHECK(got[firstLonely + j] == lonely[j]);
    RBFKNN_CHECK(counts->GetValue(static_cast<vtkIdType>(firstLonely + j)) == (j < 7 ? 1 : 2));
  }
  RBFKNN_CHECK(got[0] != pts[0]); // the others move
  return EXIT_SUCCESS;
}
