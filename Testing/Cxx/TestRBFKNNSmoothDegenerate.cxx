// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// All points equal, N < k, N = 1, N = 2, N = 0, duplicates.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
using rbfknn_test::Point;

vtkSmartPointer<vtkPolyData> Smooth(const std::vector<Point>& pts, int k = 25, int iterations = 2)
{
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfNeighbors(k);
  filter->SetNumberOfIterations(iterations);
  return rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
}

bool AllFinite(const std::vector<Point>& pts)
{
  for (const auto& p : pts)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return false;
    }
  }
  return true;
}
} // namespace

int TestRBFKNNSmoothDegenerate(int, char*[])
{
  // All points equal: passed through unchanged, bit for bit.
  {
    const std::vector<Point> same(50, Point{ 0.1, -7.3, 1e5 });
    auto out = Smooth(same);
    const auto got = rbfknn_test::GetPoints(out);
    RBFKNN_CHECK(got == same);
    auto* counts = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("RBFKNNNeighborCount"));
    RBFKNN_CHECK(counts && counts->GetValue(0) == 25);
    RBFKNN_CHECK(out->GetVerts()->GetNumberOfCells() == 50);
    std::printf("all equal: %zu points passed through\n", got.size());
  }
  // One point: passed through (its scale is 0).
  {
    const std::vector<Point> one{ { 1, 2, 3 } };
    const auto got = rbfknn_test::GetPoints(Smooth(one));
    RBFKNN_CHECK(got == one);
  }
  // Two points: each has k' <= 2 < OutlierThreshold 3, so both are outliers.
  {
    const std::vector<Point> two{ { 0, 0, 0 }, { 1, 0, 0 } };
    auto out = Smooth(two);
    RBFKNN_CHECK(out->GetNumberOfPoints() == 0);
    RBFKNN_CHECK(out->GetPointData()->GetArray("RBFKNNNeighborCount") != nullptr);
  }
  // N < k: every point sees the whole cloud at most.
  {
    const auto few = rbfknn_test::UniformBox(12, 0.0, 1.0, 5);
    auto out = Smooth(few);
    const auto got = rbfknn_test::GetPoints(out);
    auto* counts = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("RBFKNNNeighborCount"));
    RBFKNN_CHECK(counts && counts->GetNumberOfValues() == out->GetNumberOfPoints());
    for (vtkIdType i = 0; i < counts->GetNumberOfValues(); ++i)
    {
      RBFKNN_CHECK(counts->GetValue(i) >= 3 && counts->GetValue(i) <= 12);
    }
    RBFKNN_CHECK(AllFinite(got));
    std::printf("N < k: %zu -> %zu points\n", few.size(), got.size());
  }
  // k = 1: every neighbourhood is the point itself, which would be an outlier for
  // OutlierThreshold 3: an error and an empty output, not a silently empty cloud; with a
  // threshold of 1 the cloud passes through unmoved.
  {
    const auto pts = rbfknn_test::UniformBox(100, 0.0, 1.0, 6);
    vtkNew<vtkRBFKNNSmoothFilter> refused;
    refused->SetNumberOfNeighbors(1);
    vtkNew<vtkTest::ErrorObserver> observer;
    refused->AddObserver(vtkCommand::ErrorEvent, observer);
    refused->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    RBFKNN_CHECK(rbfknn_test::Run(refused, rbfknn_test::MakeCloud(pts))->GetNumberOfPoints() == 0);
    const std::string message = rbfknn_test::MessageText(observer->GetErrorMessage());
    std::printf("k = 1 below OutlierThreshold 3: \"%s\"\n", message.c_str());
    RBFKNN_CHECK(
      message.find("NumberOfNeighbors (1) is below OutlierThreshold (3)") != std::string::npos);
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // written for the paper's mapping
    filter->SetNumberOfNeighbors(1);
    filter->SetOutlierThreshold(1);
    const auto got = rbfknn_test::GetPoints(rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts)));
    RBFKNN_CHECK(rbfknn_test::MaxDifference(got, pts) <= 1e-15);
  }
  // Zero iterations: nothing moves or goes, the neighbourhoods are still counted.
  {
    auto pts = rbfknn_test::NoisySphere(300, 1.0, 0.05, 8);
    pts.push_back({ 9, 9, 9 });
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // written for the paper's mapping
    filter->SetNumberOfIterations(0);
    auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
    RBFKNN_CHECK(rbfknn_test::GetPoints(out) == pts);
    auto* counts = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("RBFKNNNeighborCount"));
    RBFKNN_CHECK(counts && counts->GetValue(300) == 1 && counts->GetValue(0) > 3);
  }
  // N = 0: an empty output, no error.
  {
    auto out = Smooth({});
    RBFKNN_CHECK(out->GetNumberOfPoints() == 0);
    auto empty = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance();          // written for the paper's mapping
    auto out2 = rbfknn_test::Run(filter, empty); // no vtkPoints at all
    RBFKNN_CHECK(out2->GetNumberOfPoints() == 0);
  }
  // Duplicates: 20 copies of each of 60 points. Each copy sees its own 20 copies
  // first (distance 0), so all copies of a point move to the same place.
  {
    const auto base = rbfknn_test::NoisySphere(60, 1.0, 0.0, 7);
    std::vector<Point> dup;
    for (int c = 0; c < 20; ++c)
    {
      dup.insert(dup.end(), base.begin(), base.end());
    }
    auto out = Smooth(dup);
    const auto got = rbfknn_test::GetPoints(out);
    RBFKNN_CHECK(got.size() == dup.size());
    RBFKNN_CHECK(AllFinite(got));
    double spread = 0;
    for (size_t i = 0; i < base.size(); ++i)
    {
      for (int c = 1; c < 20; ++c)
      {
        for (int a = 0; a < 3; ++a)
        {
          spread = std::max(spread, std::abs(got[i][a] - got[c * base.size() + i][a]));
        }
      }
    }
    std::printf("duplicates: copies of one point differ by at most %.3g\n", spread);
    RBFKNN_CHECK(spread <= 1e-14);
  }
  return EXIT_SUCCESS;
}
