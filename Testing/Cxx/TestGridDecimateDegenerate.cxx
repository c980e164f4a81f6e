// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Degenerate input: a planar cloud (one axis of range 0), a line, all points equal,
// one point, empty input, resolution 0 or negative (clamped to 1), a resolution whose
// node count overflows 64 bits (an error and an empty output), NaN coordinates, a
// radius covering too many nodes, and an image-data input.
#include "vtkGridDecimatePoints.h"

#include "rbfknnTestHelpers.h"

#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace
{
using rbfknn_test::Point;

vtkSmartPointer<vtkPolyData> Decimate(const std::vector<Point>& pts, int u, int v, int w)
{
  vtkNew<vtkGridDecimatePoints> filter;
  filter->SetGridResolution(u, v, w);
  return rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
}
} // namespace

int TestGridDecimateDegenerate(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> observer;

  // A planar cloud: z has range 0, so only node index 0 exists along z.
  {
    auto pts = rbfknn_test::UniformBox(3000, 0.0, 1.0, 91);
    for (auto& p : pts)
    {
      p[2] = 0.25;
    }
    auto out = Decimate(pts, 10, 10, 10);
    const auto got = rbfknn_test::GetPoints(out);
    RBFKNN_CHECK(!got.empty() && got.size() <= 121);
    for (const auto& p : got)
    {
      RBFKNN_CHECK(p[2] == 0.25);
    }
    std::printf("plane: %zu points on a 10 x 10 x (1) grid\n", got.size());
  }
  // A line along x: nodes 0..u on x only.
  {
    std::vector<Point> line;
    for (int i = 0; i <= 1000; ++i)
    {
      line.push_back({ i / 1000.0, 2.0, -1.0 });
    }
    const auto got = rbfknn_test::GetPoints(Decimate(line, 20, 20, 20));
    RBFKNN_CHECK(got.size() == 21);
    for (size_t i = 0; i < got.size(); ++i)
    {
      RBFKNN_CHECK(got[i][1] == 2.0 && got[i][2] == -1.0);
      RBFKNN_CHECK(i == 0 || got[i][0] > got[i - 1][0]); // node order
    }
  }
  // All points equal: one node, one point, the support capped at k.
  {
    const std::vector<Point> same(40, Point{ 3.0, -1.0, 7.5 });
    auto out = Decimate(same, 50, 50, 50);
    RBFKNN_CHECK(rbfknn_test::GetPoints(out) == std::vector<Point>(1, same[0]));
    auto* support = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("SupportCount"));
    RBFKNN_CHECK(support && support->GetValue(0) == 25);
    // One point.
    RBFKNN_CHECK(rbfknn_test::GetPoints(Decimate({ same[0] }, 50, 50, 50)).size() == 1);
  }
  // Empty input: an empty output with its arrays, no error.
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud({}));
    RBFKNN_CHECK(out->GetNumberOfPoints() == 0 && !observer->GetError());
    RBFKNN_CHECK(out->GetFieldData()->GetArray("GridSpacing") != nullptr);
    auto none = vtkSmartPointer<vtkPolyData>::New();
    RBFKNN_CHECK(rbfknn_test::Run(filter, none)->GetNumberOfPoints() == 0);
  }
  // Resolution 0 or negative is clamped to 1.
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->SetGridResolution(0, -5, 3);
    RBFKNN_CHECK(filter->GetGridResolution()[0] == 1 && filter->GetGridResolution()[1] == 1 &&
      filter->GetGridResolution()[2] == 3);
    filter->SetNumberOfNeighbors(0);
    filter->SetMinimumSupport(-1);
    filter->SetRadius(-1);
    RBFKNN_CHECK(filter->GetNumberOfNeighbors() == 1 && filter->GetMinimumSupport() == 1 &&
      filter->GetRadius() == 0.0);
  }
  // A node count beyond 64 bits: an error and an empty output, no crash.
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    const int big = std::numeric_limits<int>::max();
    filter->SetGridResolution(big, big, big);
    auto out =
      rbfknn_test::Run(filter, rbfknn_test::MakeCloud(rbfknn_test::UniformBox(50, 0, 1, 92)));
    RBFKNN_CHECK(observer->GetError() && out->GetNumberOfPoints() == 0);
    std::printf(
      "overflow: error \"%s\"\n", rbfknn_test::MessageText(observer->GetErrorMessage()).c_str());
    observer->Clear();
    // (2^20 + 1)^3 nodes fit: no error.
    filter->SetGridResolution(1 << 20, 1 << 20, 1 << 20);
    out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(rbfknn_test::UniformBox(50, 0, 1, 92)));
    std::printf("(2^20 + 1)^3 nodes: %lld points, %s\n",
      static_cast<long long>(out->GetNumberOfPoints()),
      rbfknn_test::MessageText(observer->GetErrorMessage()).c_str());
    RBFKNN_CHECK(!observer->GetError() && out->GetNumberOfPoints() > 0);
  }
  // A fixed radius covering far too many nodes: an error, not an exhausted machine.
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->SetGridResolution(2000, 2000, 2000);
    filter->SetRadius(10.0);
    auto out =
      rbfknn_test::Run(filter, rbfknn_test::MakeCloud(rbfknn_test::UniformBox(50, 0, 1, 93)));
    RBFKNN_CHECK(observer->GetError() && out->GetNumberOfPoints() == 0);
    observer->Clear();
  }
  // A box whose squared extent overflows a double: an error, not nodes at infinity.
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    auto out = rbfknn_test::Run(
      filter, rbfknn_test::MakeCloud(rbfknn_test::UniformBox(50, -1e200, 1e200, 95)));
    RBFKNN_CHECK(observer->GetError() && out->GetNumberOfPoints() == 0);
    observer->Clear();
  }
  // NaN coordinates are skipped with a warning.
  {
    auto pts = rbfknn_test::UniformBox(200, 0.0, 1.0, 94);
    pts[17][1] = std::numeric_limits<double>::quiet_NaN();
    vtkNew<vtkGridDecimatePoints> filter;
    filter->AddObserver(vtkCommand::WarningEvent, observer);
    filter->SetGridResolution(4, 4, 4);
    auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
    RBFKNN_CHECK(observer->GetWarning() && out->GetNumberOfPoints() > 0);
    for (const auto& p : rbfknn_test::GetPoints(out))
    {
      RBFKNN_CHECK(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
    }
    observer->Clear();
  }
  // Not a point set: refused by the pipeline.
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(3, 3, 3);
    vtkNew<vtkGridDecimatePoints> filter;
    filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->SetInputData(image);
    filter->Update();
    RBFKNN_CHECK(observer->GetError() && filter->GetOutput()->GetNumberOfPoints() == 0);
  }
  return EXIT_SUCCESS;
}
