// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Equivariance under translation, rotation and uniform scaling, and plane preservation.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkFieldData.h"
#include "vtkMath.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
using rbfknn_test::Point;

struct Similarity
{
  double R[3][3];
  double Scale;
  double T[3];
  Point Apply(const Point& p) const
  {
    Point q;
    for (int i = 0; i < 3; ++i)
    {
      q[i] = this->Scale * (this->R[i][0] * p[0] + this->R[i][1] * p[1] + this->R[i][2] * p[2]) +
        this->T[i];
    }
    return q;
  }
};

std::vector<Point> Smooth(const std::vector<Point>& pts, double* radius = nullptr)
{
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfIterations(3);
  auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  if (radius)
  {
    *radius = filter->GetComputedRadius();
  }
  return rbfknn_test::GetPoints(out);
}

int CheckEquivariance(const char* name, const std::vector<Point>& pts, const Similarity& xf)
{
  double r0, r1;
  const auto base = Smooth(pts, &r0);
  std::vector<Point> moved(pts.size());
  for (size_t i = 0; i < pts.size(); ++i)
  {
    moved[i] = xf.Apply(pts[i]);
  }
  const auto got = Smooth(moved, &r1);
  std::vector<Point> expected(base.size());
  for (size_t i = 0; i < base.size(); ++i)
  {
    expected[i] = xf.Apply(base[i]);
  }
  double extent = std::abs(xf.Scale) * 4.0 + vtkMath::Norm(xf.T);
  const double diff = rbfknn_test::MaxDifference(got, expected);
  const double radiusError = std::abs(r1 - std::abs(xf.Scale) * r0);
  std::printf("%-24s max diff %.3g (extent %.3g), radius %.6g vs %.6g\n", name, diff, extent, r1,
    std::abs(xf.Scale) * r0);
  RBFKNN_CHECK(got.size() == pts.size());
  RBFKNN_CHECK(diff <= 1e-10 * extent);
  RBFKNN_CHECK(radiusError <= 1e-12 * std::abs(xf.Scale) * r0 * 10);
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNSmoothProperties(int, char*[])
{
  const auto pts = rbfknn_test::NoisySphere(1500, 1.0, 0.02, 3);

  Similarity translate{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, 1.0, { 1e3, -2.5e3, 7e2 } };
  Similarity scale{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, 37.5, { 0, 0, 0 } };
  Similarity shrink{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, 1e-4, { 0, 0, 0 } };
  // A rotation about the axis (1, 2, 3) by 0.7 rad, from its quaternion.
  Similarity rotate{ {}, 1.0, { 0, 0, 0 } };
  {
    double axis[3] = { 1, 2, 3 };
    vtkMath::Normalize(axis);
    const double a = 0.7, s = std::sin(a / 2);
    double quat[4] = { std::cos(a / 2), s * axis[0], s * axis[1], s * axis[2] };
    vtkMath::QuaternionToMatrix3x3(quat, rotate.R);
  }
  Similarity all = rotate;
  all.Scale = 0.02;
  all.T[0] = -40;
  all.T[1] = 12;
  all.T[2] = 3;

  RBFKNN_CHECK(CheckEquivariance("translation", pts, translate) == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckEquivariance("uniform scaling x37.5", pts, scale) == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckEquivariance("uniform scaling x1e-4", pts, shrink) == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckEquivariance("rotation", pts, rotate) == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckEquivariance("rotation+scale+shift", pts, all) == EXIT_SUCCESS);

  // Points on a tilted plane stay on it: each new point is an affine combination of
  // points of the plane (the weights sum to 1).
  std::vector<Point> plane = rbfknn_test::UniformBox(2000, -3.0, 3.0, 4);
  double normal[3] = { 0.3, -0.2, 1.0 };
  vtkMath::Normalize(normal);
  const double offset = 2.5;
  for (auto& p : plane)
  {
    // Project onto n.x = offset.
    const double d = normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2] - offset;
    for (int c = 0; c < 3; ++c)
    {
      p[c] -= d * normal[c];
    }
  }
  // (Uniform sampling leaves a few points isolated: RemoveOutliers may drop them.)
  const auto flat = Smooth(plane);
  double worst = 0;
  for (const auto& p : flat)
  {
    worst =
      std::max(worst, std::abs(normal[0] * p[0] + normal[1] * p[1] + normal[2] * p[2] - offset));
  }
  std::printf("plane: %zu points, largest distance to the plane %.3g\n", flat.size(), worst);
  RBFKNN_CHECK(flat.size() >= plane.size() * 99 / 100);
  RBFKNN_CHECK(worst <= 1e-12 * 10);
  return EXIT_SUCCESS;
}
