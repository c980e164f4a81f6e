// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Baseline image: the embedded scan smoothed (4 iterations, left) and decimated on
// the paper's 50^3 grid (right), seen from the scanner's side, coloured by height.
// Arguments: -D <Data dir> -T <temporary dir> -V <baseline PNG>.
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkElevationFilter.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTestUtilities.h"
#include "vtkXMLPolyDataReader.h"

#include <cstdio>
#include <cstdlib>

int TestGridDecimateImage(int argc, char* argv[])
{
  if (!std::getenv("DISPLAY"))
  {
    std::printf("no X display (run under xvfb-run -a): skipped\n");
    return 125;
  }
  char* fileName = vtkTestUtilities::ExpandDataFileName(argc, argv, "scan.vtp");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(fileName);
  delete[] fileName;
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::fprintf(stderr, "could not read the sample scan.vtp (pass its folder with -D)\n");
    return EXIT_FAILURE;
  }
  vtkNew<vtkRBFKNNSmoothFilter> smooth;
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
  double bounds[6];
  reader->GetOutput()->GetBounds(bounds);
  vtkAlgorithm* stages[2] = { smooth, decimate };
  for (int side = 0; side < 2; ++side)
  {
    vtkNew<vtkElevationFilter> height;
    height->SetInputConnection(stages[side]->GetOutputPort());
    height->SetLowPoint(0.0, bounds[2], 0.0);
    height->SetHighPoint(0.0, bounds[3], 0.0);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(height->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetPointSize(side == 0 ? 1.0f : 2.0f);
    actor->GetProperty()->SetRepresentationToPoints();
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(0.5 * side, 0.0, 0.5 * side + 0.5, 1.0);
    renderer->SetBackground(0.1, 0.1, 0.15);
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.5, 0.1);
    camera->SetPosition(1.6, 1.4, 5.6); // near the scanner
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(30.0);
    renderer->ResetCameraClippingRange();
    window->AddRenderer(renderer);
  }
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return result == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
