// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The automatic NumberOfIterations: the noise estimate within 20% of the
// true sigma on planes, spheres and cylinders from sparse to dense sampling; the same
// estimate, passes and points (to scale) when the cloud is scaled and translated; the
// same bits on 1 and 2 threads; a clean plane not moved at all; more passes for heavier
// noise; what is reported (getters,
// field data only in the automatic mode).
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <cstdio>
#include <random>

namespace
{
using rbfknn_test::Point;

/// n points on a plane z = 0 (or, with `curved`, a cylinder of radius 1 about the y
/// axis) of area about `area`, with isotropic Gaussian noise sigma.
std::vector<Point> NoisySurface(int n, double sigma, bool curved, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<Point> pts(n);
  for (auto& p : pts)
  {
    const double s = 4.0 * u(rng), t = 4.0 * u(rng);
    if (curved)
    {
      p = { { std::cos(s) + g(rng), t + g(rng), std::sin(s) + g(rng) } };
    }
    else
    {
      p = { { s + g(rng), t + g(rng), g(rng) } };
    }
  }
  return pts;
}

double Estimate(const std::vector<Point>& pts, vtkRBFKNNSmoothFilter* filter)
{
  auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  return filter->GetEstimatedNoise();
}
} // namespace

int TestRBFKNNSmoothNoise(int, char*[])
{
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetNumberOfIterationsToAutomatic();
  RBFKNN_CHECK(filter->GetNumberOfIterations() == vtkRBFKNNSmoothFilter::AUTOMATIC_ITERATIONS);

  // The estimate: 16 units of area, spacing h = 4 / sqrt(n); sigma from 0.3 h to 2.5 h.
  for (int shape = 0; shape < 3; ++shape)
  {
    for (int n : { 10000, 40000 })
    {
      const double h = 4.0 / std::sqrt(static_cast<double>(n));
      for (double ratio : { 0.3, 1.0, 2.5 })
      {
        const double sigma = ratio * h;
        std::vector<Point> pts = shape == 2 ? rbfknn_test::NoisySphere(n, 1.0, sigma, 7)
                                            : NoisySurface(n, sigma, shape == 1, 7);
        const double e = Estimate(pts, filter);
        std::printf("shape %d, %d points, sigma %.4f (%.1f h): estimate %.4f (%.3f), %.2f passes\n",
          shape, n, sigma, ratio, e, e / sigma, filter->GetIterationsDone());
        RBFKNN_CHECK(std::fabs(e / sigma - 1.0) < 0.2);
      }
    }
  }

  // Equivariance: scaled by 1000 and moved, the same estimate (to scale), passes, points.
  auto pts = rbfknn_test::NoisySphere(20000, 1.0, 0.02, 3);
  auto moved = pts;
  for (auto& p : moved)
  {
    p = { { 1000.0 * p[0] + 5e3, 1000.0 * p[1] - 2e3, 1000.0 * p[2] + 7e2 } };
  }
  auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  const double e = filter->GetEstimatedNoise(), passes = filter->GetIterationsDone();
  auto outMoved = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(moved));
  RBFKNN_CHECK(std::fabs(filter->GetEstimatedNoise() / (1000.0 * e) - 1.0) < 1e-6);
  RBFKNN_CHECK(std::fabs(filter->GetIterationsDone() - passes) < 1e-6);
  auto a = rbfknn_test::GetPoints(out), b = rbfknn_test::GetPoints(outMoved);
  RBFKNN_CHECK(a.size() == b.size());
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double shift[3] = { 5e3, -2e3, 7e2 };
      worst = std::max(worst, std::fabs((b[i][c] - shift[c]) / 1000.0 - a[i][c]));
    }
  }
  RBFKNN_CHECK(worst < 1e-9);

  // Reported in field data, and only in the automatic mode.
  vtkFieldData* fd = out->GetFieldData();
  RBFKNN_CHECK(fd->GetArray("RBFKNNEstimatedNoise") && fd->GetArray("RBFKNNIterations"));
  RBFKNN_CHECK(fd->GetArray("RBFKNNEstimatedNoise")->GetTuple1(0) == e);
  RBFKNN_CHECK(fd->GetArray("RBFKNNIterations")->GetTuple1(0) == passes);
  filter->SetNumberOfIterations(2);
  auto fixed = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  RBFKNN_CHECK(!fixed->GetFieldData()->GetArray("RBFKNNEstimatedNoise"));
  RBFKNN_CHECK(filter->GetEstimatedNoise() == 0.0 && filter->GetIterationsDone() == 2.0);
  filter->SetNumberOfIterationsToAutomatic();

  // Light noise (0.3 h) stops near 1 pass, heavy (2.5 h) takes at least twice as many.
  const double h = 4.0 / std::sqrt(40000.0);
  Estimate(NoisySurface(40000, 0.3 * h, true, 9), filter);
  const double light = filter->GetIterationsDone();
  Estimate(NoisySurface(40000, 2.5 * h, true, 9), filter);
  const double heavy = filter->GetIterationsDone();
  std::printf("passes: light noise %.2f, heavy noise %.2f\n", light, heavy);
  RBFKNN_CHECK(light > 0.0 && light < 2.0 && heavy > 2.0 * light);

  // A clean plane: nothing to remove, the points come back bit for bit.
  auto plane = NoisySurface(5000, 0.0, false, 11);
  auto planeCloud = rbfknn_test::MakeCloud(plane);
  auto flat = rbfknn_test::Run(filter, planeCloud);
  RBFKNN_CHECK(filter->GetIterationsDone() == 0.0);
  RBFKNN_CHECK(rbfknn_test::MaxDifference(rbfknn_test::GetPoints(flat), plane) == 0.0);

  // The same bits on 1 and 2 threads.
  const bool haveSTDThread = vtkSMPTools::SetBackend("STDThread");
  RBFKNN_CHECK(haveSTDThread);
  std::vector<double> reference;
  for (int threads : { 1, 2 })
  {
    vtkSMPTools::Initialize(threads);
    auto result = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
    auto bits = rbfknn_test::Bits(result);
    if (reference.empty())
    {
      reference = bits;
    }
    RBFKNN_CHECK(rbfknn_test::SameBits(bits, reference));
  }
  return EXIT_SUCCESS;
}
