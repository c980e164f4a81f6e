// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
//
// CONSISTENT's global sign on closed shapes that are not star-shaped from their
// centroid (a torus, whose centroid lies in its hole; a bent tube; a thin plank), with
// noise and several seeds: outward on nearly every point and never a whole shape
// flipped; the warning on open parts (a single-sided patch, a hemisphere) and none on
// the closed ones.

#include "rbfknnTestHelpers.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <vector>

namespace
{
using rbfknn_test::Point;

/// A sample of a surface: the points and each one's true outward normal.
struct Sample
{
  std::vector<Point> Points, Outward;
};

/// n points of the torus of radii R, r about the z axis, uniform by area (rejection on
/// the area element), moved along the normal by Gaussian noise of `sigma`.
Sample Torus(int n, double R, double r, double sigma, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * vtkMath::Pi()), unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma);
  Sample s;
  while (static_cast<int>(s.Points.size()) < n)
  {
    const double u = angle(random), v = angle(random);
    if (unit(random) * (R + r) > R + r * std::cos(v))
    {
      continue;
    }
    const Point normal = { std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v) };
    const double w = r + noise(random);
    s.Points.push_back({ (R + w * std::cos(v)) * std::cos(u), (R + w * std::cos(v)) * std::sin(u),
      w * std::sin(v) });
    s.Outward.push_back(normal);
  }
  return s;
}

/// A closed box of sides a x b x c centred at 0, uniform by area, with normal noise.
Sample Box(int n, const double side[3], double sigma, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-0.5, 0.5), pick(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma);
  const double areas[3] = { side[1] * side[2], side[0] * side[2], side[0] * side[1] };
  const double total = areas[0] + areas[1] + areas[2];
  Sample s;
  for (int i = 0; i < n; ++i)
  {
    const double t = pick(random) * total;
    const int axis = t < areas[0] ? 0 : (t < areas[0] + areas[1] ? 1 : 2);
    const double sign = pick(random) < 0.5 ? -1.0 : 1.0;
    Point p, normal = { 0.0, 0.0, 0.0 };
    for (int a = 0; a < 3; ++a)
    {
      p[a] = unit(random) * side[a];
    }
    p[axis] = sign * (0.5 * side[axis] + noise(random));
    normal[axis] = sign;
    s.Points.push_back(p);
    s.Outward.push_back(normal);
  }
  return s;
}

/// The share of points whose normal points to the same side as the true one.
double OutwardShare(vtkPolyData* out, const Sample& truth)
{
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  if (!normals || out->GetNumberOfPoints() != static_cast<vtkIdType>(truth.Points.size()))
  {
    return 0.0;
  }
  vtkIdType good = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double n[3];
    normals->GetTuple(i, n);
    good += vtkMath::Dot(n, truth.Outward[i].data()) > 0.0 ? 1 : 0;
  }
  return static_cast<double>(good) / static_cast<double>(out->GetNumberOfPoints());
}

/// CONSISTENT normals after one Tangent Plane pass, every point kept; whether the
/// open-part warning came.
vtkSmartPointer<vtkPolyData> Oriented(const std::vector<Point>& pts, bool& warned)
{
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->ComputeNormalsOn();
  filter->SetNormalOrientationModeToConsistent();
  filter->RemoveOutliersOff();
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::WarningEvent, observer);
  auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  warned = observer->GetWarning();
  if (warned)
  {
    std::printf("  warning: %s\n", rbfknn_test::MessageText(observer->GetWarningMessage()).c_str());
  }
  return out;
}
} // namespace

int TestRBFKNNSmoothOrientation(int, char*[])
{
  const double plank[3] = { 2.0, 0.5, 0.12 };
  const std::vector<std::pair<const char*, std::function<Sample(unsigned)>>> closed = {
    { "torus R 1 r 0.3", [](unsigned seed) { return Torus(12000, 1.0, 0.3, 0.004, seed); } },
    { "thin torus R 1 r 0.12", [](unsigned seed) { return Torus(12000, 1.0, 0.12, 0.002, seed); } },
    { "plank 2 x 0.5 x 0.12", [&](unsigned seed) { return Box(12000, plank, 0.002, seed); } },
  };
  for (const auto& shape : closed)
  {
    for (unsigned seed = 1; seed <= 3; ++seed)
    {
      const Sample s = shape.second(seed);
      bool warned = false;
      auto out = Oriented(s.Points, warned);
      const double share = OutwardShare(out, s);
      std::printf("%s, seed %u: %.2f%% outward\n", shape.first, seed, 100.0 * share);
      RBFKNN_CHECK(share > 0.97);
      RBFKNN_CHECK(!warned);
    }
  }

  // Open parts: the top face of the plank alone, and a hemisphere, warn.
  Sample box = Box(12000, plank, 0.002, 4);
  std::vector<Point> top;
  for (size_t i = 0; i < box.Points.size(); ++i)
  {
    if (box.Outward[i][2] > 0.5)
    {
      top.push_back(box.Points[i]);
    }
  }
  bool warned = false;
  Oriented(top, warned);
  RBFKNN_CHECK(warned);
  std::vector<Point> dome;
  for (const Point& p : rbfknn_test::NoisySphere(6000, 1.0, 0.002, 5))
  {
    if (p[2] > 0.0)
    {
      dome.push_back(p);
    }
  }
  Oriented(dome, warned);
  RBFKNN_CHECK(warned);
  return EXIT_SUCCESS;
}
