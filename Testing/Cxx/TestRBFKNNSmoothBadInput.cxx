// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// NaN/Inf coordinates (skipped with a warning), a non-point-set input (an error),
// coordinates too large to normalize (an error), absurd parameters (clamped), and a
// KernelSize that is even or larger than the mapping matrix (lowered, with a warning).
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

int TestRBFKNNSmoothBadInput(int, char*[])
{
  using rbfknn_test::Point;
  vtkNew<vtkTest::ErrorObserver> observer;

  // NaN and Inf coordinates: those points are skipped, the rest is smoothed, the
  // point data of the rest follows them.
  {
    auto pts = rbfknn_test::NoisySphere(1000, 1.0, 0.02, 61);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    pts[3] = { nan, 0, 0 };
    pts[500] = { 0, inf, 0 };
    pts[999] = { -inf, nan, 1 };
    auto cloud = rbfknn_test::MakeCloud(pts);
    vtkNew<vtkIntArray> ids;
    ids->SetName("OriginalId");
    for (int i = 0; i < 1000; ++i)
    {
      ids->InsertNextValue(i);
    }
    cloud->GetPointData()->AddArray(ids);
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // written for the paper's mapping
    filter->AddObserver(vtkCommand::WarningEvent, observer);
    auto out = rbfknn_test::Run(filter, cloud);
    RBFKNN_CHECK(observer->GetWarning());
    std::printf(
      "NaN/Inf: warning \"%s\"\n", rbfknn_test::MessageText(observer->GetWarningMessage()).c_str());
    observer->Clear();
    RBFKNN_CHECK(out->GetNumberOfPoints() == 997);
    for (const auto& p : rbfknn_test::GetPoints(out))
    {
      RBFKNN_CHECK(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
    }
    auto* kept = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("OriginalId"));
    RBFKNN_CHECK(kept && kept->GetValue(3) == 4 && kept->GetValue(996) == 998);
  }

  // Not a point set: the pipeline refuses it with an error, the output stays empty.
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(4, 4, 4);
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // written for the paper's mapping
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->SetInputData(image);
    filter->Update();
    RBFKNN_CHECK(observer->GetError());
    std::printf(
      "image data: error \"%s\"\n", rbfknn_test::MessageText(observer->GetErrorMessage()).c_str());
    observer->Clear();
    RBFKNN_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  }

  // Coordinates whose variance overflows a double: an error, an empty output.
  {
    auto pts = rbfknn_test::UniformBox(100, -1e300, 1e300, 62);
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // written for the paper's mapping
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
    RBFKNN_CHECK(observer->GetError());
    observer->Clear();
    RBFKNN_CHECK(out->GetNumberOfPoints() == 0);
  }
  // ... while 1e30 is fine and stays finite.
  {
    auto pts = rbfknn_test::NoisySphere(500, 1e30, 1e28, 63);
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // written for the paper's mapping
    auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
    RBFKNN_CHECK(out->GetNumberOfPoints() == 500);
    for (const auto& p : rbfknn_test::GetPoints(out))
    {
      RBFKNN_CHECK(std::isfinite(p[0]) && std::abs(std::hypot(p[0], p[1], p[2]) - 1e30) < 1e29);
    }
  }

  // Absurd parameters are clamped to their documented ranges.
  {
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // written for the paper's mapping
    filter->SetNumberOfNeighbors(-4);
    filter->SetKernelSize(0);
    filter->SetSigmaScale(-1.0);
    filter->SetInitialRadius(-1.0);
    filter->SetRadiusStep(0.0);
    filter->SetRadius(-3.0);
    filter->SetOutlierThreshold(-2);
    filter->SetNumberOfIterations(-5);
    filter->SetOutputPointsPrecision(7);
    RBFKNN_CHECK(filter->GetNumberOfNeighbors() == 1);
    RBFKNN_CHECK(filter->GetKernelSize() == 1);
    RBFKNN_CHECK(filter->GetSigmaScale() == 1e-6);
    RBFKNN_CHECK(filter->GetInitialRadius() == 0.0);
    RBFKNN_CHECK(filter->GetRadiusStep() == 1e-9);
    RBFKNN_CHECK(filter->GetRadius() == 0.0);
    RBFKNN_CHECK(filter->GetOutlierThreshold() == 0);
    RBFKNN_CHECK(filter->GetNumberOfIterations() == vtkRBFKNNSmoothFilter::AUTOMATIC_ITERATIONS);
    RBFKNN_CHECK(filter->GetOutputPointsPrecision() == vtkAlgorithm::DEFAULT_PRECISION);
    filter->SetKernelSize(1000);
    filter->SetNumberOfIterations(1 << 20);
    RBFKNN_CHECK(filter->GetKernelSize() == 99);
    RBFKNN_CHECK(filter->GetNumberOfIterations() == 1000);
  }

  // An even KernelSize is lowered to the odd size below it, one larger than the
  // matrix (m = 5 for k = 25) to m; both with a warning.
  {
    auto cloud = rbfknn_test::MakeCloud(rbfknn_test::NoisySphere(800, 1.0, 0.02, 64));
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToDistance(); // written for the paper's mapping
    filter->SetKernelSize(3);
    const auto three = rbfknn_test::GetPoints(rbfknn_test::Run(filter, cloud));
    filter->SetKernelSize(5);
    const auto five = rbfknn_test::GetPoints(rbfknn_test::Run(filter, cloud));
    filter->AddObserver(vtkCommand::WarningEvent, observer);
    filter->SetKernelSize(4);
    RBFKNN_CHECK(rbfknn_test::GetPoints(rbfknn_test::Run(filter, cloud)) == three);
    RBFKNN_CHECK(observer->GetWarning());
    observer->Clear();
    filter->SetKernelSize(9);
    RBFKNN_CHECK(rbfknn_test::GetPoints(rbfknn_test::Run(filter, cloud)) == five);
    RBFKNN_CHECK(observer->GetWarning());
    std::printf("KernelSize 9 with k = 25: warning \"%s\"\n",
      rbfknn_test::MessageText(observer->GetWarningMessage()).c_str());
  }
  return EXIT_SUCCESS;
}
