// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * What the image tests share: the embedded sample read from the -D folder, and a
 * half-window panel of points coloured by height under a fixed camera.
 */
#ifndef rbfknnTestRendering_h
#define rbfknnTestRendering_h

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkElevationFilter.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTestUtilities.h"
#include "vtkXMLPolyDataReader.h"

#include <cstdio>
#include <cstdlib>

namespace rbfknn_test
{
/// False, with the message ctest shows for a skipped test (code 125), without X.
inline bool HaveDisplay()
{
  if (!std::getenv("DISPLAY"))
  {
    std::printf("no X display (run under xvfb-run -a): skipped\n");
    return false;
  }
  return true;
}

/// Data/scan.vtp from the folder given with -D, read; null (with a message) if empty.
inline vtkSmartPointer<vtkXMLPolyDataReader> ReadSample(int argc, char* argv[])
{
  char* fileName = vtkTestUtilities::ExpandDataFileName(argc, argv, "scan.vtp");
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(fileName);
  delete[] fileName;
  reader->Update();
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::fprintf(stderr, "could not read the sample scan.vtp (pass its folder with -D)\n");
    return nullptr;
  }
  return reader;
}

/// One of two side-by-side panels (`side` 0 or 1): the points of `source` coloured by
/// height over the y range of `bounds`, seen from `position` towards `focal`.
inline void AddPointsPanel(vtkRenderWindow* window, vtkAlgorithm* source, int side,
  const double bounds[6], float pointSize, const double position[3], const double focal[3])
{
  vtkNew<vtkElevationFilter> height;
  height->SetInputConnection(source->GetOutputPort());
  height->SetLowPoint(0.0, bounds[2], 0.0);
  height->SetHighPoint(0.0, bounds[3], 0.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(height->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(pointSize);
  actor->GetProperty()->SetRepresentationToPoints();
  vtkNew<vtkRenderer> renderer;
  renderer->SetViewport(0.5 * side, 0.0, 0.5 * side + 0.5, 1.0);
  renderer->SetBackground(0.1, 0.1, 0.15);
  renderer->AddActor(actor);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(focal[0], focal[1], focal[2]);
  camera->SetPosition(position[0], position[1], position[2]);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  renderer->ResetCameraClippingRange();
  window->AddRenderer(renderer);
}
} // namespace rbfknn_test

#endif
