// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Smooth and decimate a noisy sphere with RBFKNN::Filters found by find_package.
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main()
{
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(1);
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 20000; ++i)
  {
    double p[3];
    for (double& c : p)
    {
      c = random->GetNextRangeValue(-1.0, 1.0);
    }
    const double r = vtkMath::Norm(p) / (1.0 + 0.01 * random->GetNextRangeValue(-1.0, 1.0));
    points->InsertNextPoint(p[0] / r, p[1] / r, p[2] / r);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);

  vtkNew<vtkRBFKNNSmoothFilter> smooth;
  smooth->SetInputData(cloud);
  smooth->SetNumberOfIterations(4);
  vtkNew<vtkGridDecimatePoints> decimate;
  decimate->SetInputConnection(smooth->GetOutputPort());
  decimate->SetGridResolution(40, 40, 40);
  decimate->Update();

  const vtkIdType smoothed = smooth->GetOutput()->GetNumberOfPoints();
  const vtkIdType decimated = decimate->GetOutput()->GetNumberOfPoints();
  std::printf("rbfknn_consumer: %lld points smoothed (radius %.4g), %lld after decimation\n",
    static_cast<long long>(smoothed), smooth->GetComputedRadius(),
    static_cast<long long>(decimated));
  return smoothed > 0 && decimated > 0 && decimated < smoothed ? EXIT_SUCCESS : EXIT_FAILURE;
}
