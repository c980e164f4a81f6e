// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Properties of the TANGENT_PLANE mapping and the STATISTICAL outlier test (their
// literal reference is in TestRBFKNNSmoothReference): exact planes do not move, lines
// and tiny neighbourhoods are left alone, points move along the normal only (no
// clumping), translation, rotation and scaling commute with the filter, the statistical
// test catches far points and leaves outliers unmoved when asked, and on a noisy sphere
// the mode beats the Distance mode's coverage while denoising.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkKdTreePointLocator.h"
#include "vtkTransform.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
using rbfknn_test::Point;

vtkSmartPointer<vtkPolyData> Tangent(const std::vector<Point>& pts, int iterations,
  bool statistical = false, bool remove = true, double deviations = 3.0)
{
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToTangentPlane();
  if (statistical)
  {
    filter->SetOutlierModeToStatistical();
  }
  filter->SetOutlierDeviations(deviations);
  filter->SetRemoveOutliers(remove);
  filter->SetNumberOfIterations(iterations);
  return rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
}

/// Points of the unit square, in the plane through `origin` spanned by u and v.
std::vector<Point> PlanePatch(
  int n, const Point& origin, const Point& u, const Point& v, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Point> pts(n);
  for (auto& p : pts)
  {
    const double a = unit(rng), b = unit(rng);
    for (int c = 0; c < 3; ++c)
    {
      p[c] = origin[c] + a * u[c] + b * v[c];
    }
  }
  return pts;
}

/// Mean distance from each point to its nearest other point, in the plane z = 0.
double MeanSpacing(vtkPolyData* input)
{
  auto flat = rbfknn_test::GetPoints(input);
  for (auto& p : flat)
  {
    p[2] = 0.0;
  }
  auto cloud = rbfknn_test::MakeCloud(flat);
  vtkNew<vtkKdTreePointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  vtkNew<vtkIdList> ids;
  double sum = 0.0;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    cloud->GetPoint(i, x);
    locator->FindClosestNPoints(2, x, ids);
    cloud->GetPoint(ids->GetId(1), y);
    sum += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
  }
  return sum / cloud->GetNumberOfPoints();
}

/// Mean distance from each of `truth` to the nearest point of `cloud`.
double Coverage(vtkPolyData* cloud, const std::vector<Point>& truth)
{
  vtkNew<vtkKdTreePointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  double sum = 0.0;
  for (const auto& t : truth)
  {
    double y[3];
    cloud->GetPoint(locator->FindClosestPoint(t.data()), y);
    sum += std::sqrt(vtkMath::Distance2BetweenPoints(t.data(), y));
  }
  return sum / truth.size();
}

std::vector<Point> Transformed(const std::vector<Point>& pts, vtkTransform* transform)
{
  std::vector<Point> out(pts.size());
  for (size_t i = 0; i < pts.size(); ++i)
  {
    transform->TransformPoint(pts[i].data(), out[i].data());
  }
  return out;
}
} // namespace

int TestRBFKNNSmoothTangentPlane(int, char*[])
{
  // An exact, tilted plane: every height is 0 up to rounding, so nothing moves.
  {
    const auto plane = PlanePatch(3000, { 3, -2, 5 }, { 0.8, 0.6, 0.0 }, { -0.36, 0.48, 0.8 }, 41);
    const auto out = rbfknn_test::GetPoints(Tangent(plane, 3));
    const double moved = rbfknn_test::MaxDifference(out, plane);
    std::printf("tilted plane, 3 iterations: points moved at most %.3g\n", moved);
    RBFKNN_CHECK(moved <= 1e-14);
  }
  // Collinear points (the plane is undefined) and N = 2 (k' < 3): unmoved, bit for bit.
  {
    std::vector<Point> line;
    for (int i = 0; i < 200; ++i)
    {
      const double t = 0.01 * i + 0.003 * std::sin(7.0 * i);
      line.push_back({ 1 + 2 * t, -1 + 3 * t, 0.5 - t });
    }
    const auto out = rbfknn_test::GetPoints(Tangent(line, 2));
    RBFKNN_CHECK(out.size() == line.size());
    RBFKNN_CHECK(std::memcmp(out.data(), line.data(), line.size() * sizeof(Point)) == 0);
    const std::vector<Point> two{ { 0, 0, 0 }, { 1, 2, 3 } };
    vtkNew<vtkRBFKNNSmoothFilter> filter;
    filter->SetMappingModeToTangentPlane();
    filter->SetOutlierThreshold(0);
    const auto kept = rbfknn_test::GetPoints(rbfknn_test::Run(filter, rbfknn_test::MakeCloud(two)));
    RBFKNN_CHECK(kept.size() == 2 && std::memcmp(kept.data(), two.data(), sizeof(Point) * 2) == 0);
    std::printf("collinear points and N = 2: unmoved\n");
  }
  // A noisy plane z = noise: the points move along the normal, so their spacing in the
  // plane stays that of the input; the Distance mode's average slides them together.
  {
    auto noisy = PlanePatch(6000, { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, 42);
    std::mt19937_64 rng(43);
    std::normal_distribution<double> gauss(0.0, 0.004);
    for (auto& p : noisy)
    {
      p[2] = gauss(rng);
    }
    auto tangentOut = Tangent(noisy, 4);
    const auto out = rbfknn_test::GetPoints(tangentOut);
    RBFKNN_CHECK(out.size() == noisy.size());
    double along = 0.0, across = 0.0, height = 0.0, before = 0.0;
    for (size_t i = 0; i < out.size(); ++i)
    {
      along += (out[i][0] - noisy[i][0]) * (out[i][0] - noisy[i][0]) +
        (out[i][1] - noisy[i][1]) * (out[i][1] - noisy[i][1]);
      across += (out[i][2] - noisy[i][2]) * (out[i][2] - noisy[i][2]);
      height += out[i][2] * out[i][2];
      before += noisy[i][2] * noisy[i][2];
    }
    vtkNew<vtkRBFKNNSmoothFilter> distance;
    distance->SetMappingModeToDistance(); // written for the paper's mapping
    distance->SetNumberOfIterations(4);
    const auto distanceOut = rbfknn_test::Run(distance, rbfknn_test::MakeCloud(noisy));
    const auto input = rbfknn_test::MakeCloud(noisy);
    const double spacing0 = MeanSpacing(input), spacingT = MeanSpacing(tangentOut),
                 spacingD = MeanSpacing(distanceOut);
    std::printf("noisy plane: in-plane motion %.3g of the normal motion; height RMS x%.3f; "
                "mean spacing in the plane x%.3f (Distance mode x%.3f)\n",
      std::sqrt(along / across), std::sqrt(height / before), spacingT / spacing0,
      spacingD / spacing0);
    // Bounds about 15% beyond what the filter reaches (0.069, x0.206, x1.000, x0.265).
    RBFKNN_CHECK(std::sqrt(along / across) < 0.08);
    RBFKNN_CHECK(std::sqrt(height / before) < 0.24);
    RBFKNN_CHECK(spacingT > 0.97 * spacing0);
    RBFKNN_CHECK(spacingD < 0.31 * spacing0);
  }
  // Translation, rotation and uniform scaling commute with the filter.
  {
    auto pts = rbfknn_test::NoisySphere(3000, 1.0, 0.02, 44);
    auto far = rbfknn_test::UniformBox(30, -2.0, 2.0, 45);
    pts.insert(pts.end(), far.begin(), far.end());
    const auto base = rbfknn_test::GetPoints(Tangent(pts, 2, true));
    struct Motion
    {
      const char* Name;
      double Translate[3], Angle, Axis[3], Scale;
    };
    const Motion motions[] = { { "translation", { 1000, -2000, 500 }, 0, { 0, 0, 1 }, 1 },
      { "rotation", { 0, 0, 0 }, 37, { 1, 2, 3 }, 1 },
      { "scaling x37.5", { 0, 0, 0 }, 0, { 0, 0, 1 }, 37.5 },
      { "scaling x1e-4", { 0, 0, 0 }, 0, { 0, 0, 1 }, 1e-4 } };
    for (const auto& m : motions)
    {
      vtkNew<vtkTransform> transform;
      transform->Translate(m.Translate);
      transform->RotateWXYZ(m.Angle, m.Axis);
      transform->Scale(m.Scale, m.Scale, m.Scale);
      const auto moved = rbfknn_test::GetPoints(Tangent(Transformed(pts, transform), 2, true));
      const auto expected = Transformed(base, transform);
      const double diff = rbfknn_test::MaxDifference(moved, expected);
      const double extent = 2.0 * m.Scale;
      std::printf("%-14s: %zu points, max difference %.3g (extent %.3g)\n", m.Name, moved.size(),
        diff, extent);
      RBFKNN_CHECK(moved.size() == base.size());
      RBFKNN_CHECK(diff <= 1e-9 * (extent + std::abs(m.Translate[0]) + std::abs(m.Translate[1])));
    }
  }
  // STATISTICAL: the far points go, or stay exactly where they were when kept.
  {
    auto pts = rbfknn_test::NoisySphere(2000, 1.0, 0.01, 46);
    const size_t sphere = pts.size();
    for (int i = 0; i < 10; ++i)
    {
      pts.push_back({ 3.0 + 0.5 * i, -2.0 - 0.3 * i, 1.5 * (i % 3) });
    }
    const auto removed = rbfknn_test::GetPoints(Tangent(pts, 2, true, true));
    double farthest = 0.0;
    for (const auto& p : removed)
    {
      farthest = std::max(farthest, std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
    }
    const auto kept = rbfknn_test::GetPoints(Tangent(pts, 2, true, false));
    const auto lenient = rbfknn_test::GetPoints(Tangent(pts, 2, true, true, 1e6));
    std::printf("statistical: %zu of %zu kept (farthest %.3f), %zu kept with RemoveOutliers off, "
                "%zu with OutlierDeviations 1e6\n",
      removed.size(), pts.size(), farthest, kept.size(), lenient.size());
    RBFKNN_CHECK(removed.size() <= sphere && removed.size() > sphere - 20 && farthest < 1.2);
    RBFKNN_CHECK(kept.size() == pts.size() && lenient.size() == pts.size());
    RBFKNN_CHECK(std::memcmp(&kept[sphere], &pts[sphere], 10 * sizeof(Point)) == 0);
    const auto one = rbfknn_test::GetPoints(Tangent({ { 1, 2, 3 } }, 1, true));
    RBFKNN_CHECK(one.size() == 1);
  }
  // Denoising a sphere: the tangent plane keeps the coverage the Distance mode loses.
  {
    const auto noisy = rbfknn_test::NoisySphere(20000, 1.0, 0.015, 47);
    const auto truth = rbfknn_test::NoisySphere(50000, 1.0, 0.0, 48);
    const auto tangentOut = Tangent(noisy, 4);
    vtkNew<vtkRBFKNNSmoothFilter> distance;
    distance->SetMappingModeToDistance(); // written for the paper's mapping
    distance->SetNumberOfIterations(4);
    const auto distanceOut = rbfknn_test::Run(distance, rbfknn_test::MakeCloud(noisy));
    const auto input = rbfknn_test::MakeCloud(noisy);
    const double rms0 = rbfknn_test::RmsToUnitSphere(noisy);
    const double rmsT = rbfknn_test::RmsToUnitSphere(rbfknn_test::GetPoints(tangentOut));
    const double rmsD = rbfknn_test::RmsToUnitSphere(rbfknn_test::GetPoints(distanceOut));
    const double cov0 = Coverage(input, truth), covT = Coverage(tangentOut, truth),
                 covD = Coverage(distanceOut, truth);
    std::printf("noisy sphere, 4 iterations: RMS x%.3f (Distance x%.3f), coverage x%.3f "
                "(Distance x%.3f)\n",
      rmsT / rms0, rmsD / rms0, covT / cov0, covD / cov0);
    // Bounds about 15% beyond what the filter reaches (x0.227, x0.784, x1.774).
    RBFKNN_CHECK(rmsT < 0.26 * rms0);
    RBFKNN_CHECK(covT < 0.86 * cov0 && covD > 1.5 * cov0);
  }
  return EXIT_SUCCESS;
}
