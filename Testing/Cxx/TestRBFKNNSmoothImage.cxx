// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Baseline image: the embedded noisy scan (left) and its smoothing, 4 iterations
// (right), seen from the side so that the depth noise shows as fuzz, coloured by
// height. Arguments: -D <Data dir> -T <temporary dir> -V <baseline PNG>.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestRendering.h"

#include "vtkRegressionTestImage.h"

int TestRBFKNNSmoothImage(int argc, char* argv[])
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

  vtkNew<vtkRenderWindow> window;
  window->SetSize(300, 300);
  window->SetMultiSamples(0);
  // A side view: across the scanner's rays, where the depth noise is visible.
  const double position[3] = { -5.6, 0.8, 1.9 };
  const double focal[3] = { 0.0, 0.5, 0.3 };
  vtkAlgorithm* stages[2] = { reader, smooth };
  for (int side = 0; side < 2; ++side)
  {
    rbfknn_test::AddPointsPanel(
      window, stages[side], side, reader->GetOutput()->GetBounds(), 1.0f, position, focal);
  }
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
