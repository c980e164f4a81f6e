// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Inputs a real scan can hold, for both filters: a float32 cloud 1e6 from the origin
// (normalization keeps the precision), k = 10^6, 500 iterations, collinear and
// coplanar clouds, 20 copies of every point, a null input, an unstructured grid, and
// an abort requested during decimation. None may crash, hang or emit NaN.
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkCallbackCommand.h"
#include "vtkExecutive.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
using rbfknn_test::Point;

bool Finite(const std::vector<Point>& pts)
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

void AbortAtFirstProgress(vtkObject* caller, unsigned long, void*, void* callData)
{
  if (*static_cast<double*>(callData) > 0.0)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}
} // namespace

int TestRBFKNNRobustness(int, char*[])
{
  // float32, 1e6 from the origin, spacing about 10: the float result must lie within
  // 1% of the spacing of the double result (the float input holds the same values).
  {
    auto base = rbfknn_test::NoisySphere(4000, 300.0, 3.0, 141);
    for (auto& p : base)
    {
      p[0] += 1e6;
      p[1] -= 1e6;
      p[2] += 5e5;
      for (auto& c : p)
      {
        c = static_cast<float>(c); // the values a float cloud can hold
      }
    }
    vtkNew<vtkRBFKNNSmoothFilter> smooth;
    smooth->SetMappingModeToDistance(); // written for the paper's mapping
    smooth->SetNumberOfIterations(2);
    const auto asFloat =
      rbfknn_test::GetPoints(rbfknn_test::Run(smooth, rbfknn_test::MakeCloud(base, true)));
    const auto asDouble =
      rbfknn_test::GetPoints(rbfknn_test::Run(smooth, rbfknn_test::MakeCloud(base, false)));
    const double spacing = std::sqrt(4.0 * M_PI * 300.0 * 300.0 / 4000.0);
    const double diff = rbfknn_test::MaxDifference(asFloat, asDouble);
    std::printf("float32 at 1e6: float vs double result %.3g (spacing %.3g)\n", diff, spacing);
    RBFKNN_CHECK(diff <= 0.01 * spacing);
    vtkNew<vtkGridDecimatePoints> decimate;
    const auto decFloat =
      rbfknn_test::GetPoints(rbfknn_test::Run(decimate, rbfknn_test::MakeCloud(base, true)));
    const auto decDouble =
      rbfknn_test::GetPoints(rbfknn_test::Run(decimate, rbfknn_test::MakeCloud(base, false)));
    RBFKNN_CHECK(rbfknn_test::MaxDifference(decFloat, decDouble) <= 0.01 * spacing);
  }

  // k = 10^6 on 300 points: every point sees the whole cloud.
  {
    const auto pts = rbfknn_test::NoisySphere(300, 1.0, 0.02, 142);
    vtkNew<vtkTest::ErrorObserver> observer;
    vtkNew<vtkRBFKNNSmoothFilter> smooth;
    smooth->SetMappingModeToDistance();                      // written for the paper's mapping
    smooth->AddObserver(vtkCommand::WarningEvent, observer); // KernelSize vs m is fine here
    smooth->SetNumberOfNeighbors(1000000);
    smooth->SetRadius(10.0);
    const auto out = rbfknn_test::GetPoints(rbfknn_test::Run(smooth, rbfknn_test::MakeCloud(pts)));
    RBFKNN_CHECK(out.size() == 300 && Finite(out));
    vtkNew<vtkGridDecimatePoints> decimate;
    decimate->SetNumberOfNeighbors(1000000);
    decimate->SetGridResolution(3, 3, 3);
    RBFKNN_CHECK(
      Finite(rbfknn_test::GetPoints(rbfknn_test::Run(decimate, rbfknn_test::MakeCloud(pts)))));
  }

  // 500 iterations: the cloud contracts but stays finite.
  {
    const auto pts = rbfknn_test::NoisySphere(400, 1.0, 0.02, 143);
    vtkNew<vtkRBFKNNSmoothFilter> smooth;
    smooth->SetMappingModeToDistance(); // written for the paper's mapping
    smooth->SetNumberOfIterations(500);
    const auto out = rbfknn_test::GetPoints(rbfknn_test::Run(smooth, rbfknn_test::MakeCloud(pts)));
    std::printf("500 iterations: %zu of 400 points left\n", out.size());
    RBFKNN_CHECK(Finite(out));
  }

  // Collinear and coplanar clouds: they stay on their line and plane.
  {
    std::vector<Point> line, plane;
    auto u = rbfknn_test::UniformBox(1000, -1.0, 1.0, 144);
    for (const auto& p : u)
    {
      line.push_back({ 2.0 * p[0] + 1.0, -p[0] + 3.0, 0.5 * p[0] });
      plane.push_back({ p[0], p[1], 0.25 });
    }
    vtkNew<vtkRBFKNNSmoothFilter> smooth;
    smooth->SetMappingModeToDistance(); // written for the paper's mapping
    smooth->SetNumberOfIterations(3);
    for (const auto& p :
      rbfknn_test::GetPoints(rbfknn_test::Run(smooth, rbfknn_test::MakeCloud(line))))
    {
      const double t = (p[0] - 1.0) / 2.0;
      RBFKNN_CHECK(std::abs(p[1] - (-t + 3.0)) < 1e-12 && std::abs(p[2] - 0.5 * t) < 1e-12);
    }
    for (const auto& p :
      rbfknn_test::GetPoints(rbfknn_test::Run(smooth, rbfknn_test::MakeCloud(plane))))
    {
      RBFKNN_CHECK(std::abs(p[2] - 0.25) < 1e-13);
    }
    vtkNew<vtkGridDecimatePoints> decimate;
    RBFKNN_CHECK(
      !rbfknn_test::GetPoints(rbfknn_test::Run(decimate, rbfknn_test::MakeCloud(line))).empty());
  }

  // 20 copies of every point, for both filters.
  {
    const auto base = rbfknn_test::UniformBox(150, 0.0, 1.0, 145);
    std::vector<Point> copies;
    for (int c = 0; c < 20; ++c)
    {
      copies.insert(copies.end(), base.begin(), base.end());
    }
    vtkNew<vtkRBFKNNSmoothFilter> smooth;
    smooth->SetMappingModeToDistance(); // written for the paper's mapping
    RBFKNN_CHECK(
      Finite(rbfknn_test::GetPoints(rbfknn_test::Run(smooth, rbfknn_test::MakeCloud(copies)))));
    vtkNew<vtkGridDecimatePoints> decimate;
    decimate->SetGridResolution(5, 5, 5);
    RBFKNN_CHECK(
      Finite(rbfknn_test::GetPoints(rbfknn_test::Run(decimate, rbfknn_test::MakeCloud(copies)))));
  }

  // A null input: the pipeline reports it, nothing crashes.
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    vtkNew<vtkRBFKNNSmoothFilter> smooth;
    smooth->SetMappingModeToDistance(); // written for the paper's mapping
    smooth->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    smooth->AddObserver(vtkCommand::ErrorEvent, observer);
    smooth->SetInputData(nullptr);
    smooth->Update();
    vtkNew<vtkGridDecimatePoints> decimate;
    decimate->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    decimate->AddObserver(vtkCommand::ErrorEvent, observer);
    decimate->SetInputData(nullptr);
    decimate->Update();
    std::printf("null input: %s\n", observer->GetError() ? "error reported" : "no error");
  }

  // An unstructured grid is a point set for the decimation too.
  {
    vtkNew<vtkUnstructuredGrid> ugrid;
    vtkNew<vtkPoints> points;
    for (const auto& p : rbfknn_test::NoisySphere(2000, 1.0, 0.01, 146))
    {
      points->InsertNextPoint(p.data());
    }
    ugrid->SetPoints(points);
    vtkNew<vtkGridDecimatePoints> decimate;
    decimate->SetGridResolution(10, 10, 10);
    RBFKNN_CHECK(rbfknn_test::Run(decimate, ugrid)->GetNumberOfPoints() > 0);
  }

  // Abort during decimation: a prompt, empty output, and the next run works.
  {
    auto cloud = rbfknn_test::MakeCloud(rbfknn_test::NoisySphere(200000, 1.0, 0.01, 147));
    vtkNew<vtkCallbackCommand> callback;
    callback->SetCallback(AbortAtFirstProgress);
    vtkNew<vtkGridDecimatePoints> decimate;
    decimate->SetGridResolution(200, 200, 200);
    const unsigned long tag = decimate->AddObserver(vtkCommand::ProgressEvent, callback);
    RBFKNN_CHECK(rbfknn_test::Run(decimate, cloud)->GetNumberOfPoints() == 0);
    decimate->RemoveObserver(tag);
    decimate->SetAbortExecute(0);
    decimate->Modified();
    RBFKNN_CHECK(rbfknn_test::Run(decimate, cloud)->GetNumberOfPoints() > 0);
  }
  return EXIT_SUCCESS;
}
