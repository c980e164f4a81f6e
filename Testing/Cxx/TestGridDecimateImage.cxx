// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Baseline image: the embedded scan smoothed (4 iterations, left) and decimated on
// the paper's 50^3 grid (right), seen from the scanner's side, coloured by height.
// Arguments: -D <Data dir> -T <temporary dir> -V <baseline PNG>.
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestRendering.h"

#include "vtkRegressionTestImage.h"

int TestGridDecimateImage(int argc, char* argv[])
{
  if (!rbfknn_test::HaveDisplay())
  {
    return 125;
  }
  auto reader = rbfknn_test::ReadSample(argc, argv);
  if (!reader)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkRBFKNNSmoothFilter> smooth;
  smooth->SetMappingModeToDistance(); // written for the paper's mapping
  smooth->SetInputConnection(reader->GetOutputPort());
  smooth->SetNumberOfIterations(4);
  vtkNew<vtkGridDecimatePoints> decimate;
  decimate->SetInputConnection(smooth->GetOutputPort());
  decimate->Update();
  std::printf("decimated to %lld points\n",
    static_cast<long long>(decimate->GetOutput()->GetNumberOfPoints()));

  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  const double position[3] = { 1.6, 1.4, 5.6 }; // near the scanner
  const double focal[3] = { 0.0, 0.5, 0.1 };
  vtkAlgorithm* stages[2] = { smooth, decimate };
  for (int side = 0; side < 2; ++side)
  {
    rbfknn_test::AddPointsPanel(window, stages[side], side, reader->GetOutput()->GetBounds(),
      side == 0 ? 1.0f : 2.0f, position, focal);
  }
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
