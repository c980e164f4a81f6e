// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
//
// The VIEWPOINT orientation faces the scanner position the data carries
// (UseScannerPosition, on by default): a point array ScannerPosition per point, else a
// field array, else Viewpoint; a PCD file's VIEWPOINT through the PCD reader; and what
// GetUsedViewpoint() reports in each case.

#include "rbfknnTestHelpers.h"
#include "vtkRBFKNNPCDReader.h"
#include "vtkRBFKNNPCDWriter.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace
{
using rbfknn_test::Point;

/// A noisy square of the plane z = 0: every normal is +-z.
vtkSmartPointer<vtkPolyData> Plane()
{
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 1e-3);
  std::vector<Point> pts;
  for (int i = 0; i < 30; ++i)
  {
    for (int j = 0; j < 30; ++j)
    {
      pts.push_back({ i / 29.0, j / 29.0, noise(random) });
    }
  }
  return rbfknn_test::MakeCloud(pts);
}

void AddFieldPosition(vtkPolyData* cloud, double x, double y, double z)
{
  vtkNew<vtkDoubleArray> position;
  position->SetName("ScannerPosition");
  position->SetNumberOfComponents(3);
  position->InsertNextTuple3(x, y, z);
  cloud->GetFieldData()->AddArray(position);
}

/// Points with x < 0.5 were scanned from above, the others from below.
void AddPointPositions(vtkPolyData* cloud)
{
  vtkNew<vtkDoubleArray> positions;
  positions->SetName("ScannerPosition");
  positions->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    const double x = cloud->GetPoint(i)[0];
    positions->InsertNextTuple3(0.5, 0.5, x < 0.5 ? 5.0 : -5.0);
  }
  cloud->GetPointData()->AddArray(positions);
}

/// The normals' z signs: +1 where every normal faces up, -1 down, 0 mixed; `split`
/// asks instead for up where x < 0.5 and down elsewhere (1 when so, 0 otherwise).
int Signs(vtkPolyData* out, bool split = false)
{
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  int up = 0, down = 0, asSplit = 0;
  for (vtkIdType i = 0; normals && i < out->GetNumberOfPoints(); ++i)
  {
    const bool faceUp = normals->GetComponent(i, 2) > 0.0;
    (faceUp ? up : down)++;
    asSplit += faceUp == (out->GetPoint(i)[0] < 0.5);
  }
  const vtkIdType n = out->GetNumberOfPoints();
  if (split)
  {
    return n > 0 && asSplit == n;
  }
  return n > 0 && up == n ? 1 : (n > 0 && down == n ? -1 : 0);
}

vtkSmartPointer<vtkPolyData> Oriented(vtkRBFKNNSmoothFilter* smooth, vtkPolyData* cloud)
{
  smooth->SetInputData(cloud);
  smooth->Update();
  return smooth->GetOutput();
}
} // namespace

int TestRBFKNNSmoothScannerPosition(int, char*[])
{
  vtkNew<vtkRBFKNNSmoothFilter> smooth;
  smooth->SetComputeNormals(true);
  smooth->SetNormalOrientationModeToViewpoint();
  smooth->SetViewpoint(0.5, 0.5, -5.0);
  RBFKNN_CHECK(smooth->GetUseScannerPosition());

  // No scanner position in the data: the Viewpoint (below the plane).
  auto plain = Plane();
  RBFKNN_CHECK(Signs(Oriented(smooth, plain)) == -1);
  RBFKNN_CHECK(std::string(smooth->GetUsedViewpoint()) == "Viewpoint");

  // A field-data position above the plane wins; off, the Viewpoint again.
  auto fielded = Plane();
  AddFieldPosition(fielded, 0.5, 0.5, 5.0);
  RBFKNN_CHECK(Signs(Oriented(smooth, fielded)) == 1);
  RBFKNN_CHECK(std::string(smooth->GetUsedViewpoint()) == "field data ScannerPosition");
  smooth->UseScannerPositionOff();
  RBFKNN_CHECK(Signs(Oriented(smooth, fielded)) == -1);
  RBFKNN_CHECK(std::string(smooth->GetUsedViewpoint()) == "Viewpoint");
  smooth->UseScannerPositionOn();

  // A non-finite field position is no viewpoint: the Viewpoint.
  auto broken = Plane();
  AddFieldPosition(broken, 0.5, std::numeric_limits<double>::quiet_NaN(), 5.0);
  RBFKNN_CHECK(Signs(Oriented(smooth, broken)) == -1);

  // Per-point positions (two scans merged) beat the field data: each faces its own.
  auto merged = Plane();
  AddFieldPosition(merged, 0.5, 0.5, 5.0);
  AddPointPositions(merged);
  RBFKNN_CHECK(Signs(Oriented(smooth, merged), true) == 1);
  RBFKNN_CHECK(std::string(smooth->GetUsedViewpoint()) == "point data ScannerPosition");

  // A PCD file's VIEWPOINT (7 values) comes as ScannerPosition through the reader.
  const std::string path = std::string(RBFKNN_TEST_TEMP_DIR) + "/TestRBFKNNScannerPosition.pcd";
  auto scanned = Plane();
  vtkNew<vtkDoubleArray> viewpoint;
  viewpoint->SetName("Viewpoint");
  viewpoint->SetNumberOfComponents(7);
  const double pose[7] = { 0.5, 0.5, 5.0, 1.0, 0.0, 0.0, 0.0 };
  viewpoint->InsertNextTuple(pose);
  scanned->GetFieldData()->AddArray(viewpoint);
  vtkNew<vtkRBFKNNPCDWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(scanned);
  RBFKNN_CHECK(writer->Write() == 1);
  vtkNew<vtkRBFKNNPCDReader> reader;
  reader->SetFileName(path.c_str());
  smooth->SetInputConnection(reader->GetOutputPort());
  smooth->Update();
  RBFKNN_CHECK(Signs(smooth->GetOutput()) == 1);
  RBFKNN_CHECK(std::string(smooth->GetUsedViewpoint()) == "field data ScannerPosition");
  std::remove(path.c_str());

  // Another orientation mode faces nothing.
  smooth->SetNormalOrientationModeToNone();
  Oriented(smooth, fielded);
  RBFKNN_CHECK(std::string(smooth->GetUsedViewpoint()).empty());
  return EXIT_SUCCESS;
}
