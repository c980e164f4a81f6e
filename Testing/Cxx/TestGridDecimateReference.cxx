// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// vtkGridDecimatePoints against a brute-force reference that visits every node of
// the grid and runs an exact NNSearch from it: same points in the same order, same
// support counts, on anisotropic grids, a 1 x 1 x 1 grid, fixed and density radii,
// MinimumSupport > 1, k = 1 and k larger than N, far more copies of a point than k,
// a lattice, a tiny cluster with one far point.
#include "vtkGridDecimatePoints.h"

#include "rbfknnTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkRBFKNNSmoothFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

namespace
{
using rbfknn_test::Point;

struct Params
{
  int Resolution[3] = { 50, 50, 50 };
  int K = 25;
  double Radius = 0.0;
  bool Density = false;
  int MinimumSupport = 1;
};

struct Result
{
  std::vector<Point> Points;
  std::vector<int> Support;
  double Radius = 0;
};

using rbfknn_test::Dist2;

Result Reference(const std::vector<Point>& pts, const Params& prm, double densityRadius)
{
  Result res;
  Point lo = pts[0], hi = pts[0];
  for (const auto& p : pts)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  double h[3];
  long count[3];
  for (int a = 0; a < 3; ++a)
  {
    const double range = hi[a] - lo[a];
    h[a] = range > 0 ? range / prm.Resolution[a] : 0.0;
    count[a] = range > 0 ? prm.Resolution[a] + 1 : 1;
  }
  double r = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / 3.0;
  if (prm.Radius > 0)
  {
    r = prm.Radius;
  }
  else if (prm.Density)
  {
    r = densityRadius;
  }
  res.Radius = r;
  // Every node, in node-id order: i fastest, then j, then l.
  for (long l = 0; l < count[2]; ++l)
  {
    for (long j = 0; j < count[1]; ++j)
    {
      for (long i = 0; i < count[0]; ++i)
      {
        const Point node{ h[0] * i, h[1] * j, h[2] * l }; // relative to p_min
        std::vector<std::pair<double, int>> near;
        for (size_t p = 0; p < pts.size(); ++p)
        {
          const Point rel{ pts[p][0] - lo[0], pts[p][1] - lo[1], pts[p][2] - lo[2] };
          const double d2 = Dist2(rel, node);
          if (d2 <= r * r)
          {
            near.emplace_back(d2, static_cast<int>(p));
          }
        }
        std::sort(near.begin(), near.end());
        near.resize(std::min<size_t>(near.size(), prm.K));
        if (static_cast<int>(near.size()) < prm.MinimumSupport || near.empty())
        {
          continue;
        }
        Point mean{ 0, 0, 0 };
        for (const auto& nb : near)
        {
          for (int a = 0; a < 3; ++a)
          {
            mean[a] += pts[nb.second][a] - lo[a];
          }
        }
        for (int a = 0; a < 3; ++a)
        {
          mean[a] = lo[a] + mean[a] / near.size();
        }
        res.Points.push_back(mean);
        res.Support.push_back(static_cast<int>(near.size()));
      }
    }
  }
  return res;
}

int Compare(const char* name, const std::vector<Point>& pts, const Params& prm)
{
  vtkNew<vtkGridDecimatePoints> filter;
  filter->SetGridResolution(prm.Resolution);
  filter->SetNumberOfNeighbors(prm.K);
  filter->SetRadius(prm.Radius);
  filter->SetMinimumSupport(prm.MinimumSupport);
  if (prm.Density)
  {
    filter->SetRadiusModeToDensityRadius();
  }
  auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  // The density radius is the smoothing filter's, on the same input.
  double densityRadius = 0;
  if (prm.Density)
  {
    vtkNew<vtkRBFKNNSmoothFilter> smooth;
    smooth->SetMappingModeToDistance(); // written for the paper's mapping
    smooth->SetNumberOfNeighbors(prm.K);
    smooth->SetKernelSize(3);
    rbfknn_test::Run(smooth, rbfknn_test::MakeCloud(pts));
    densityRadius = smooth->GetComputedRadius();
  }
  const Result ref = Reference(pts, prm, densityRadius);

  const auto got = rbfknn_test::GetPoints(out);
  auto* support = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("SupportCount"));
  bool supportOk = support && support->GetNumberOfValues() == static_cast<vtkIdType>(got.size()) &&
    got.size() == ref.Support.size();
  for (size_t i = 0; supportOk && i < ref.Support.size(); ++i)
  {
    supportOk = support->GetValue(static_cast<vtkIdType>(i)) == ref.Support[i];
  }
  const double diff = rbfknn_test::MaxDifference(got, ref.Points);
  auto* radius = out->GetFieldData()->GetArray("GridDecimateRadius");
  const bool radiusOk = radius && std::abs(radius->GetTuple1(0) - ref.Radius) <= 1e-12 * ref.Radius;
  std::printf("%-30s T=%dx%dx%d k=%d: %zu -> %zu points (ref %zu), max diff %.3g, r %.5g\n", name,
    prm.Resolution[0], prm.Resolution[1], prm.Resolution[2], prm.K, pts.size(), got.size(),
    ref.Points.size(), diff, ref.Radius);
  if (!(diff <= 1e-12) || !supportOk || !radiusOk)
  {
    std::fprintf(stderr, "  MISMATCH (support %s, radius %s)\n", supportOk ? "ok" : "differs",
      radiusOk ? "ok" : "differs");
    return 1;
  }
  return 0;
}
} // namespace

int TestGridDecimateReference(int, char*[])
{
  const auto sphere = rbfknn_test::NoisySphere(1500, 1.0, 0.02, 81);
  auto box = rbfknn_test::UniformBox(800, -0.5, 2.0, 82);
  for (auto& p : box)
  {
    p[2] *= 0.2; // a flat slab: very anisotropic spacing
  }
  int failures = 0;
  int cases = 0;
  auto run = [&](const char* name, const std::vector<Point>& pts, const Params& p)
  {
    ++cases;
    failures += Compare(name, pts, p);
  };
  Params p;
  p.Resolution[0] = p.Resolution[1] = p.Resolution[2] = 8;
  run("sphere, 8^3", sphere, p);
  p.Resolution[0] = 12;
  p.Resolution[1] = 3;
  p.Resolution[2] = 7;
  run("sphere, anisotropic", sphere, p);
  run("slab, anisotropic", box, p);
  p.Resolution[0] = p.Resolution[1] = p.Resolution[2] = 1;
  run("sphere, 1 x 1 x 1", sphere, p);
  p.K = 1000000;
  run("sphere, 1x1x1, k > N", sphere, p);
  Params fixed;
  fixed.Resolution[0] = fixed.Resolution[1] = fixed.Resolution[2] = 10;
  fixed.Radius = 0.05;
  run("sphere, fixed radius", sphere, fixed);
  fixed.MinimumSupport = 4;
  fixed.Radius = 0.12;
  run("sphere, fixed r, MinimumSupport 4", sphere, fixed);
  fixed.MinimumSupport = 1;
  fixed.Radius = 0.3;
  fixed.K = 1;
  run("slab, fixed r, k = 1", box, fixed);
  Params dense;
  dense.Resolution[0] = dense.Resolution[1] = dense.Resolution[2] = 20;
  dense.MinimumSupport = 2;
  run("sphere, 20^3, MinimumSupport 2", sphere, dense);
  Params density;
  density.Resolution[0] = density.Resolution[1] = density.Resolution[2] = 6;
  density.Density = true;
  density.K = 10;
  run("sphere, density radius", sphere, density);
  // Far more copies than k; a lattice; a tiny cluster with one far point, whose
  // boxes span the grid across the cluster (candidate nodes from the occupied cells).
  std::vector<Point> copies;
  for (int i = 0; i < 600; ++i)
  {
    copies.push_back(i % 3 == 0 ? sphere[i] : sphere[i % 2 == 0 ? 10 : 20]);
  }
  auto lattice = sphere;
  for (auto& q : lattice)
  {
    for (double& c : q)
    {
      c = 0.1 * std::round(c / 0.1);
    }
  }
  auto cluster = rbfknn_test::UniformBox(400, -1e-3, 1e-3, 83);
  cluster.push_back({ 1000.0, 0.0, 0.0 });
  for (const auto* cloud : { &copies, &lattice, &cluster })
  {
    const char* label =
      cloud == &copies ? "200 copies" : (cloud == &lattice ? "lattice 0.1" : "cluster + far point");
    Params q;
    q.Resolution[0] = q.Resolution[1] = q.Resolution[2] = 12;
    run(label, *cloud, q);
    q.K = 5;
    q.MinimumSupport = 2;
    run(label, *cloud, q);
    Params fixedRadius;
    fixedRadius.Resolution[0] = fixedRadius.Resolution[1] = fixedRadius.Resolution[2] = 9;
    fixedRadius.Radius = cloud == &cluster ? 2e-4 : 0.2;
    run(label, *cloud, fixedRadius);
  }
  // A radius of several spacings: over 32 nodes in each point's box, so the candidate
  // nodes come from the occupied cells; r / h near an integer too.
  for (double radius : { 0.5, 0.4 })
  {
    Params wide;
    wide.Resolution[0] = wide.Resolution[1] = wide.Resolution[2] = 10;
    wide.Radius = radius;
    wide.K = 7;
    run("sphere, r of several spacings", sphere, wide);
  }
  std::printf("%d of %d cases agree with the brute-force reference\n", cases - failures, cases);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
