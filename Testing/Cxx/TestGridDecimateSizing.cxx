// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// GridSizing: SPACING makes vtkVoxelGrid's divisions for the same LeafSize and the
// output of RESOLUTION with that resolution, bit for bit; TARGET_COUNT never exceeds
// N and lands within 5% below it on synthetic clouds and Data/scan.vtp; invalid values
// are errors with an empty output; translating the cloud keeps the chosen grid.
#include "vtkGridDecimatePoints.h"

#include "rbfknnTestHelpers.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTestErrorObserver.h"
#include "vtkVoxelGrid.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{
using rbfknn_test::Point;

/// A cloud stretched per axis (a box that is not a cube), optionally flat in z.
std::vector<Point> Stretched(const std::vector<Point>& pts, double sx, double sy, double sz)
{
  std::vector<Point> out(pts);
  for (auto& p : out)
  {
    p = { sx * p[0], sy * p[1], sz * p[2] };
  }
  return out;
}

bool SameResolution(const int* a, const int* b)
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/// SPACING against vtkVoxelGrid's LEAF_SIZE configuration: the same divisions; and
/// against RESOLUTION with the resolution it computed: the same output, bit for bit.
int CheckSpacing(vtkPolyData* cloud, const double leaf[3])
{
  vtkNew<vtkVoxelGrid> voxels;
  voxels->SetConfigurationStyleToLeafSize();
  voxels->SetLeafSize(leaf[0], leaf[1], leaf[2]);
  voxels->SetInputData(cloud);
  voxels->Update();
  vtkNew<vtkGridDecimatePoints> bySpacing;
  bySpacing->SetGridSizingToSpacing();
  bySpacing->SetSpacing(leaf[0], leaf[1], leaf[2]);
  auto spaced = rbfknn_test::Run(bySpacing, cloud);
  const int* ours = bySpacing->GetComputedGridResolution();
  const int* theirs = voxels->GetDivisions();
  std::printf("leaf %g %g %g: vtkVoxelGrid %d %d %d, ours %d %d %d\n", leaf[0], leaf[1], leaf[2],
    theirs[0], theirs[1], theirs[2], ours[0], ours[1], ours[2]);
  RBFKNN_CHECK(SameResolution(ours, theirs));
  vtkNew<vtkGridDecimatePoints> byResolution;
  byResolution->SetGridResolution(ours[0], ours[1], ours[2]);
  auto resolved = rbfknn_test::Run(byResolution, cloud);
  RBFKNN_CHECK(rbfknn_test::SameBits(rbfknn_test::Bits(spaced), rbfknn_test::Bits(resolved)));
  auto* field = vtkIntArray::SafeDownCast(spaced->GetFieldData()->GetArray("GridResolution"));
  RBFKNN_CHECK(field && field->GetNumberOfComponents() == 3 && field->GetValue(0) == ours[0] &&
    field->GetValue(1) == ours[1] && field->GetValue(2) == ours[2]);
  return EXIT_SUCCESS;
}

/// TARGET_COUNT: at most N, at least 95% of N, and the output of RESOLUTION with the
/// chosen grid (the search's count is the decimation's); `configure` sets the other
/// properties of both.
int CheckTarget(vtkPolyData* cloud, vtkIdType target, const char* name,
  const std::function<void(vtkGridDecimatePoints*)>& configure = nullptr)
{
  vtkNew<vtkGridDecimatePoints> filter;
  filter->SetGridSizingToTargetCount();
  filter->SetTargetNumberOfPoints(target);
  if (configure)
  {
    configure(filter);
  }
  auto out = rbfknn_test::Run(filter, cloud);
  const int* t = filter->GetComputedGridResolution();
  const vtkIdType n = out->GetNumberOfPoints();
  std::printf("%s: N %lld -> %lld points (%.2f%% below), grid %d %d %d\n", name,
    static_cast<long long>(target), static_cast<long long>(n),
    100.0 * static_cast<double>(target - n) / static_cast<double>(target), t[0], t[1], t[2]);
  RBFKNN_CHECK(n <= target);
  RBFKNN_CHECK(static_cast<double>(n) >= 0.95 * static_cast<double>(target));
  vtkNew<vtkGridDecimatePoints> byResolution;
  if (configure)
  {
    configure(byResolution);
  }
  byResolution->SetGridResolution(t[0], t[1], t[2]);
  RBFKNN_CHECK(rbfknn_test::SameBits(
    rbfknn_test::Bits(out), rbfknn_test::Bits(rbfknn_test::Run(byResolution, cloud))));
  return EXIT_SUCCESS;
}

/// A filter whose run must fail: an error, an empty output, no computed grid.
int CheckError(vtkGridDecimatePoints* filter, vtkPolyData* cloud, const char* what)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  auto out = rbfknn_test::Run(filter, cloud);
  const int* t = filter->GetComputedGridResolution();
  std::printf(
    "%s: error \"%s\"\n", what, rbfknn_test::MessageText(observer->GetErrorMessage()).c_str());
  RBFKNN_CHECK(observer->GetError() && out->GetNumberOfPoints() == 0);
  RBFKNN_CHECK(t[0] == 0 && t[1] == 0 && t[2] == 0);
  return EXIT_SUCCESS;
}

int CheckBadValues(vtkPolyData* cloud)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double spacings[][3] = { { 0.0, 0.1, 0.1 }, { 0.1, -0.1, 0.1 }, { 0.1, 0.1, nan },
    { inf, 0.1, 0.1 }, { 0.0, 0.0, 0.0 } };
  for (const auto& s : spacings)
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->SetGridSizingToSpacing();
    filter->SetSpacing(s[0], s[1], s[2]);
    RBFKNN_CHECK(CheckError(filter, cloud, "bad Spacing") == EXIT_SUCCESS);
  }
  for (vtkIdType n : { vtkIdType(0), vtkIdType(-5) })
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->SetGridSizingToTargetCount();
    filter->SetTargetNumberOfPoints(n);
    RBFKNN_CHECK(CheckError(filter, cloud, "bad TargetNumberOfPoints") == EXIT_SUCCESS);
  }
  for (int sizing : { -1, 3 })
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->SetGridSizing(sizing);
    RBFKNN_CHECK(filter->GetGridSizing() == sizing); // not clamped
    RBFKNN_CHECK(std::string(filter->GetGridSizingAsString()) == "Invalid");
    RBFKNN_CHECK(CheckError(filter, cloud, "bad GridSizing") == EXIT_SUCCESS);
  }
  // N below what the coarsest grid (1 x 1 x 1 intervals, 8 corners) gives.
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->SetGridSizingToTargetCount();
    filter->SetTargetNumberOfPoints(1);
    RBFKNN_CHECK(CheckError(filter, cloud, "N = 1 on a sphere") == EXIT_SUCCESS);
  }
  // A spacing too fine for an int resolution.
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->SetGridSizingToSpacing();
    filter->SetSpacing(1e-12, 1e-12, 1e-12);
    RBFKNN_CHECK(CheckError(filter, cloud, "Spacing 1e-12") == EXIT_SUCCESS);
  }
  return EXIT_SUCCESS;
}

/// N at or above the input count: no error, the finest useful grid, at most N; one
/// point when all points are equal.
int CheckLargeAndTrivialTargets(vtkPolyData* cloud)
{
  vtkNew<vtkGridDecimatePoints> filter;
  filter->SetGridSizingToTargetCount();
  filter->SetTargetNumberOfPoints(10 * cloud->GetNumberOfPoints());
  auto out = rbfknn_test::Run(filter, cloud);
  const int* t = filter->GetComputedGridResolution();
  std::printf("N = 10 x %lld: %lld points, grid %d %d %d\n",
    static_cast<long long>(cloud->GetNumberOfPoints()),
    static_cast<long long>(out->GetNumberOfPoints()), t[0], t[1], t[2]);
  RBFKNN_CHECK(out->GetNumberOfPoints() > cloud->GetNumberOfPoints() / 2);
  RBFKNN_CHECK(out->GetNumberOfPoints() <= 10 * cloud->GetNumberOfPoints());

  // A NaN point is skipped (with a warning) by the search as by the decimation.
  auto pts = rbfknn_test::GetPoints(cloud);
  pts[17][1] = std::numeric_limits<double>::quiet_NaN();
  vtkNew<vtkTest::ErrorObserver> warnings;
  filter->AddObserver(vtkCommand::WarningEvent, warnings);
  filter->SetTargetNumberOfPoints(1200);
  out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  std::printf("with a NaN point: %lld points\n", static_cast<long long>(out->GetNumberOfPoints()));
  RBFKNN_CHECK(
    warnings->GetWarning() && out->GetNumberOfPoints() <= 1200 && out->GetNumberOfPoints() >= 1140);

  const std::vector<Point> same(100, Point{ 1.5, -2.0, 3.0 });
  filter->SetTargetNumberOfPoints(1);
  out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(same));
  RBFKNN_CHECK(out->GetNumberOfPoints() == 1);
  return EXIT_SUCCESS;
}

/// Translating a cloud on a dyadic lattice by an exact offset keeps the box's range
/// bit for bit, so the chosen grids must not move.
int CheckTranslation()
{
  std::vector<Point> pts = rbfknn_test::NoisySphere(8000, 1.0, 0.02, 7);
  for (auto& p : pts)
  {
    for (double& x : p)
    {
      x = std::ldexp(std::round(std::ldexp(x, 12)), -12);
    }
  }
  std::vector<Point> moved(pts);
  for (auto& p : moved)
  {
    p = { p[0] + 1000.0, p[1] - 250.0, p[2] + 37.0 };
  }
  for (int sizing : { vtkGridDecimatePoints::SPACING, vtkGridDecimatePoints::TARGET_COUNT })
  {
    int grids[2][3];
    vtkIdType counts[2];
    for (int m = 0; m < 2; ++m)
    {
      vtkNew<vtkGridDecimatePoints> filter;
      filter->SetGridSizing(sizing);
      filter->SetSpacing(0.07, 0.05, 0.09);
      filter->SetTargetNumberOfPoints(1500);
      auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(m ? moved : pts));
      filter->GetComputedGridResolution(grids[m]);
      counts[m] = out->GetNumberOfPoints();
    }
    std::printf("%s: grid %d %d %d, moved %d %d %d; %lld and %lld points\n",
      sizing == vtkGridDecimatePoints::SPACING ? "Spacing" : "TargetCount", grids[0][0],
      grids[0][1], grids[0][2], grids[1][0], grids[1][1], grids[1][2],
      static_cast<long long>(counts[0]), static_cast<long long>(counts[1]));
    RBFKNN_CHECK(SameResolution(grids[0], grids[1]) && counts[0] == counts[1]);
  }
  return EXIT_SUCCESS;
}
} // namespace

int TestGridDecimateSizing(int, char*[])
{
  const auto sphere = rbfknn_test::NoisySphere(20000, 1.0, 0.01, 101);
  auto sphereCloud = rbfknn_test::MakeCloud(sphere);
  rbfknn_test::AddAttributeArrays(sphereCloud);
  auto boxCloud = rbfknn_test::MakeCloud(
    Stretched(rbfknn_test::UniformBox(20000, 0.0, 1.0, 5), 3.0, 1.0, 0.4), true);
  auto flatCloud =
    rbfknn_test::MakeCloud(Stretched(rbfknn_test::UniformBox(5000, -1.0, 1.0, 9), 1.0, 2.0, 0.0));

  // SPACING: vtkVoxelGrid's divisions, RESOLUTION's output.
  const double leaves[][3] = { { 0.1, 0.1, 0.1 }, { 0.037, 0.037, 0.037 }, { 0.2, 0.05, 0.3 },
    { 5.0, 0.5, 0.01 } };
  for (vtkPolyData* cloud :
    { sphereCloud.GetPointer(), boxCloud.GetPointer(), flatCloud.GetPointer() })
  {
    for (const auto& leaf : leaves)
    {
      RBFKNN_CHECK(CheckSpacing(cloud, leaf) == EXIT_SUCCESS);
    }
  }

  // TARGET_COUNT: at most N, within 5% below.
  for (vtkIdType target : { 1000, 3000, 10000 })
  {
    RBFKNN_CHECK(CheckTarget(sphereCloud, target, "sphere") == EXIT_SUCCESS);
    RBFKNN_CHECK(CheckTarget(boxCloud, target, "box") == EXIT_SUCCESS);
  }
  RBFKNN_CHECK(CheckTarget(flatCloud, 1000, "flat") == EXIT_SUCCESS);
  // The count follows the other properties: the locator strategy, a minimum support, a
  // fixed radius, the density radius.
  RBFKNN_CHECK(
    CheckTarget(sphereCloud, 2000, "sphere, locator",
      [](vtkGridDecimatePoints* f) { f->SetSearchStrategyToLocator(); }) == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckTarget(sphereCloud, 2000, "sphere, minimum support 3",
                 [](vtkGridDecimatePoints* f) { f->SetMinimumSupport(3); }) == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckTarget(sphereCloud, 2000, "sphere, radius 0.05",
                 [](vtkGridDecimatePoints* f) { f->SetRadius(0.05); }) == EXIT_SUCCESS);
  RBFKNN_CHECK(
    CheckTarget(sphereCloud, 2000, "sphere, density radius",
      [](vtkGridDecimatePoints* f) { f->SetRadiusModeToDensityRadius(); }) == EXIT_SUCCESS);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(RBFKNN_SAMPLE_DATA_DIR "/scan.vtp");
  reader->Update();
  vtkPolyData* scan = reader->GetOutput();
  RBFKNN_CHECK(scan->GetNumberOfPoints() > 10000);
  for (vtkIdType target : { 1000, 3000, 10000 })
  {
    RBFKNN_CHECK(CheckTarget(scan, target, "scan.vtp") == EXIT_SUCCESS);
  }

  // A dense clump and one far point: the count stays flat over the coarse steps, which
  // must not end the search.
  {
    auto clump = rbfknn_test::NoisySphere(20000, 1e-3, 1e-4, 3);
    clump.push_back(Point{ 1000.0, 3.0, 5.0 });
    RBFKNN_CHECK(CheckTarget(rbfknn_test::MakeCloud(clump), 1000, "clump") == EXIT_SUCCESS);
  }
  // The same grid on 1, 2 and 4 threads.
  {
    RBFKNN_CHECK(vtkSMPTools::SetBackend("STDThread"));
    int grids[3][3];
    for (int t = 0; t < 3; ++t)
    {
      vtkSMPTools::Initialize(1 << t);
      vtkNew<vtkGridDecimatePoints> filter;
      filter->SetThreadingPolicy(vtkRBFKNNPointCloudAlgorithm::AS_CONFIGURED);
      filter->SetGridSizingToTargetCount();
      filter->SetTargetNumberOfPoints(3000);
      rbfknn_test::Run(filter, scan);
      filter->GetComputedGridResolution(grids[t]);
    }
    vtkSMPTools::SetBackend("Sequential");
    std::printf("scan.vtp, N 3000 on 1, 2, 4 threads: grid %d %d %d, %d %d %d, %d %d %d\n",
      grids[0][0], grids[0][1], grids[0][2], grids[1][0], grids[1][1], grids[1][2], grids[2][0],
      grids[2][1], grids[2][2]);
    RBFKNN_CHECK(SameResolution(grids[0], grids[1]) && SameResolution(grids[0], grids[2]));
  }

  RBFKNN_CHECK(CheckBadValues(sphereCloud) == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckLargeAndTrivialTargets(sphereCloud) == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckTranslation() == EXIT_SUCCESS);

  // RESOLUTION reports its own resolution.
  vtkNew<vtkGridDecimatePoints> filter;
  filter->SetGridResolution(7, 8, 9);
  rbfknn_test::Run(filter, sphereCloud);
  const int expected[3] = { 7, 8, 9 };
  RBFKNN_CHECK(SameResolution(filter->GetComputedGridResolution(), expected));
  RBFKNN_CHECK(std::string(filter->GetGridSizingAsString()) == "Resolution");
  return EXIT_SUCCESS;
}
