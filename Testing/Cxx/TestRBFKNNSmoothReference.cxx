// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The filter against a literal, test-only implementation of Documentation/Algorithm.md: brute-force
// NNSearch, the m x m x 3 mapping matrix filled by walking the spiral, and the
// normalized g x g Gaussian mask applied to it. Agreement to 1e-12 relative.
// The class header's options too: TANGENT_PLANE with the frame from vtkMath::Jacobi,
// the full m x m height matrix and the least-squares fit of A + Q (a^2 + b^2) over the
// mask (solved here from its normal equations, point by point); STATISTICAL from
// every pairwise distance. All to 1e-12 relative. Clouds with far more exact copies
// of a point than k, and lattice-quantized ones, included.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

namespace
{
using rbfknn_test::Point;

struct Params
{
  int K = 25;
  int KernelSize = 5;
  double SigmaScale = 1.0;
  double InitialRadius = 1e-6;
  double RadiusStep = 0.1;
  double Radius = 0.0;
  int OutlierThreshold = 3;
  bool RemoveOutliers = true;
  int Iterations = 1;
  bool TangentPlane = false;
  bool Statistical = false;
  double Deviations = 3.0;
};

struct Result
{
  std::vector<Point> Points;
  std::vector<int> Counts;
  double Radius = 0.0;
};

using rbfknn_test::Dist2;

/// NNSearch(x, k, r) by brute force: indices sorted by (distance, index), within r.
std::vector<int> BruteNNSearch(const std::vector<Point>& pts, const Point& x, int k, double r)
{
  std::vector<int> order(pts.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](int a, int b)
    {
      const double da = Dist2(pts[a], x), db = Dist2(pts[b], x);
      return da < db || (da == db && a < b);
    });
  std::vector<int> result;
  for (int id : order)
  {
    if (static_cast<int>(result.size()) == k || Dist2(pts[id], x) > r * r)
    {
      break;
    }
    result.push_back(id);
  }
  return result;
}

/// The cells of an m x m matrix in the spiral order of Documentation/Algorithm.md, found by
/// walking: from the centre, each ring starts straight above it and goes clockwise.
std::vector<std::pair<int, int>> WalkSpiral(int m)
{
  const int c = m / 2;
  std::vector<std::pair<int, int>> cells{ { c, c } };
  for (int r = 1; r <= c; ++r)
  {
    int row = c - r, col = c;
    cells.emplace_back(row, col);
    const int moves[5][3] = {
      { 0, 1, r },      // right along the top edge to the corner
      { 1, 0, 2 * r },  // down the right edge
      { 0, -1, 2 * r }, // left along the bottom
      { -1, 0, 2 * r }, // up the left edge
      { 0, 1, r - 1 },  // right along the top, back to (row -r, col -1)
    };
    for (const auto& mv : moves)
    {
      for (int s = 0; s < mv[2]; ++s)
      {
        row += mv[0];
        col += mv[1];
        cells.emplace_back(row, col);
      }
    }
  }
  return cells;
}

/// TANGENT_PLANE for q[i] with neighbourhood nb (indices into q): the new position, or
/// q[i] itself where the plane is undefined.
Point TangentPlaneMove(
  const std::vector<Point>& q, size_t i, const std::vector<int>& nb, int m, const Params& prm)
{
  const int kp = static_cast<int>(nb.size());
  if (kp < 3)
  {
    return q[i];
  }
  Point c{ 0, 0, 0 };
  for (int id : nb)
  {
    for (int a = 0; a < 3; ++a)
    {
      c[a] += q[id][a] / kp;
    }
  }
  double cov[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (int id : nb)
  {
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        cov[a][b] += (q[id][a] - c[a]) * (q[id][b] - c[b]);
      }
    }
  }
  double lambda[3], v[3][3];
  double* rows[3] = { cov[0], cov[1], cov[2] };
  double* vectors[3] = { v[0], v[1], v[2] };
  vtkMath::Jacobi(rows, lambda, vectors);
  if (!(lambda[0] > 0) || lambda[1] <= 1e-12 * lambda[0] || lambda[0] == lambda[2])
  {
    return q[i];
  }
  const Point t1{ v[0][0], v[1][0], v[2][0] }, t2{ v[0][1], v[1][1], v[2][1] },
    n{ v[0][2], v[1][2], v[2][2] };
  auto dot = [](const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  // The m x m matrix of mean heights, empty cells holding the mean height of N_i.
  const int half = m / 2;
  const double cell = 2.0 * std::sqrt(Dist2(q[nb.back()], q[i])) / m;
  std::vector<std::vector<double>> sum(m, std::vector<double>(m, 0.0));
  std::vector<std::vector<int>> count(m, std::vector<int>(m, 0));
  double meanHeight = 0;
  for (int id : nb)
  {
    const Point d{ q[id][0] - q[i][0], q[id][1] - q[i][1], q[id][2] - q[i][2] };
    const int row =
      std::max(-half, std::min(half, static_cast<int>(std::floor(dot(d, t2) / cell + 0.5))));
    const int col =
      std::max(-half, std::min(half, static_cast<int>(std::floor(dot(d, t1) / cell + 0.5))));
    sum[half + row][half + col] += dot(d, n);
    ++count[half + row][half + col];
    meanHeight += dot(d, n) / kp;
  }
  // Weighted least squares of H = A + Q R over the g x g window, weights G.
  const int g = prm.KernelSize, h = g / 2;
  double s0 = 0, s1 = 0, s2 = 0, b0 = 0, b1 = 0;
  for (int a = -h; a <= h; ++a)
  {
    for (int b = -h; b <= h; ++b)
    {
      const double weight = std::exp(-(a * a + b * b) / (2 * prm.SigmaScale * prm.SigmaScale));
      const double R = a * a + b * b;
      const int cnt = count[half + a][half + b];
      const double H = cnt > 0 ? sum[half + a][half + b] / cnt : meanHeight;
      s0 += weight;
      s1 += weight * R;
      s2 += weight * R * R;
      b0 += weight * H;
      b1 += weight * R * H;
    }
  }
  const double det = s0 * s2 - s1 * s1;
  const double A = det > 1e-12 * s0 * s2 ? (s2 * b0 - s1 * b1) / det : b0 / s0;
  return { q[i][0] + A * n[0], q[i][1] + A * n[1], q[i][2] + A * n[2] };
}

/// STATISTICAL: d_i > mean + deviations * sd, d_i the mean distance to the K - 1
/// nearest others, those beyond r counted at r.
std::vector<bool> StatisticalOutliers(
  const std::vector<Point>& q, int k, double r, double deviations)
{
  const size_t n = q.size();
  const int K = static_cast<int>(std::min<size_t>(k, n));
  std::vector<double> d(n, 0.0);
  for (size_t i = 0; i < n && K > 1; ++i)
  {
    std::vector<double> all;
    for (size_t j = 0; j < n; ++j)
    {
      if (j != i)
      {
        all.push_back(std::min(std::sqrt(Dist2(q[i], q[j])), r));
      }
    }
    std::sort(all.begin(), all.end());
    d[i] = std::accumulate(all.begin(), all.begin() + (K - 1), 0.0) / (K - 1);
  }
  double mean = std::accumulate(d.begin(), d.end(), 0.0) / n, var = 0;
  for (double x : d)
  {
    var += (x - mean) * (x - mean) / n;
  }
  std::vector<bool> flagged(n);
  for (size_t i = 0; i < n; ++i)
  {
    flagged[i] = d[i] > mean + deviations * std::sqrt(var);
  }
  return flagged;
}

Result ReferenceSmooth(const std::vector<Point>& input, const Params& prm)
{
  Result res;
  const size_t n = input.size();
  // Step 1: normalization with one isotropic scale, rounded as the filter rounds it
  // (sums in point order, one division each, q = (p - mu) * (1 / s)), so that exact
  // distance ties in the data (a lattice) fall the same way in both.
  Point mu{ 0, 0, 0 };
  for (const auto& p : input)
  {
    for (int c = 0; c < 3; ++c)
    {
      mu[c] += p[c];
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    mu[c] /= static_cast<double>(n);
  }
  double var[3] = { 0, 0, 0 };
  for (const auto& p : input)
  {
    for (int c = 0; c < 3; ++c)
    {
      var[c] += (p[c] - mu[c]) * (p[c] - mu[c]);
    }
  }
  const double s = std::sqrt((var[0] + var[1] + var[2]) / (3.0 * static_cast<double>(n)));
  const double inv = 1.0 / s;
  std::vector<Point> q(n);
  for (size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      q[i][c] = (input[i][c] - mu[c]) * inv;
    }
  }
  // Step 2: the radius search r0, r0 + step, ... from the point nearest to the mean
  // (the origin of q), until its ball holds min(k, N) points.
  double r;
  if (prm.Radius > 0)
  {
    r = prm.Radius / s;
  }
  else
  {
    int seed = 0;
    const Point origin{ 0, 0, 0 };
    for (size_t i = 1; i < n; ++i)
    {
      if (Dist2(q[i], origin) < Dist2(q[seed], origin))
      {
        seed = static_cast<int>(i);
      }
    }
    const size_t want = std::min<size_t>(prm.K, n);
    for (long j = 0;; ++j)
    {
      r = prm.InitialRadius + j * prm.RadiusStep;
      size_t inside = 0;
      for (const auto& p : q)
      {
        inside += std::sqrt(Dist2(p, q[seed])) <= r ? 1 : 0;
      }
      if (inside >= want)
      {
        break;
      }
    }
  }
  res.Radius = r * s;

  const int m = vtkRBFKNNSmoothFilter::GetMappingMatrixSide(prm.K);
  const auto spiral = WalkSpiral(m);
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  std::vector<int> counts(n, 0);
  std::vector<bool> firstOutliers; // STATISTICAL: kept outliers stay outliers in every pass
  for (int it = 0; it < prm.Iterations; ++it)
  {
    std::vector<Point> next(q.size());
    std::vector<bool> outlier(q.size(), false);
    if (prm.Statistical && it == 0)
    {
      outlier = StatisticalOutliers(q, prm.K, r, prm.Deviations);
      firstOutliers = outlier;
    }
    else if (prm.Statistical && !prm.RemoveOutliers)
    {
      outlier = firstOutliers;
    }
    for (size_t i = 0; i < q.size(); ++i)
    {
      const auto nb = BruteNNSearch(q, q[i], prm.K, r);
      const int kp = static_cast<int>(nb.size());
      counts[i] = kp;
      if (!prm.Statistical && kp < prm.OutlierThreshold)
      {
        outlier[i] = true;
      }
      if (outlier[i])
      {
        next[i] = q[i];
        continue;
      }
      if (prm.TangentPlane)
      {
        next[i] = TangentPlaneMove(q, i, nb, m, prm);
        continue;
      }
      // Step 4: the matrix, one plane per coordinate, padded with the mean.
      Point mean{ 0, 0, 0 };
      for (int id : nb)
      {
        for (int c = 0; c < 3; ++c)
        {
          mean[c] += q[id][c];
        }
      }
      for (int c = 0; c < 3; ++c)
      {
        mean[c] /= kp;
      }
      std::vector<std::vector<Point>> M(m, std::vector<Point>(m, mean));
      for (int j = 0; j < kp; ++j)
      {
        M[spiral[j].first][spiral[j].second] = q[nb[j]];
      }
      // Step 5: the normalized Gaussian mask, and the centre of M (*) G.
      const int g = prm.KernelSize, h = g / 2, c0 = m / 2;
      const double sigma = prm.SigmaScale * kp / prm.K;
      std::vector<std::vector<double>> G(g, std::vector<double>(g));
      double total = 0;
      for (int a = -h; a <= h; ++a)
      {
        for (int b = -h; b <= h; ++b)
        {
          G[a + h][b + h] = std::exp(-(a * a + b * b) / (2 * sigma * sigma));
          total += G[a + h][b + h];
        }
      }
      Point out{ 0, 0, 0 };
      for (int a = -h; a <= h; ++a)
      {
        for (int b = -h; b <= h; ++b)
        {
          for (int c = 0; c < 3; ++c)
          {
            out[c] += G[a + h][b + h] / total * M[c0 + a][c0 + b][c];
          }
        }
      }
      next[i] = out;
    }
    // Step 6: outliers leave the cloud before the next iteration.
    std::vector<Point> kept;
    std::vector<int> keptIds, keptCounts;
    for (size_t i = 0; i < q.size(); ++i)
    {
      if (outlier[i] && prm.RemoveOutliers)
      {
        continue;
      }
      kept.push_back(next[i]);
      keptIds.push_back(ids[i]);
      keptCounts.push_back(counts[i]);
    }
    q.swap(kept);
    ids.swap(keptIds);
    counts.swap(keptCounts);
  }
  for (auto& p : q)
  {
    for (int c = 0; c < 3; ++c)
    {
      p[c] = mu[c] + s * p[c];
    }
  }
  res.Points = q;
  res.Counts = counts;
  return res;
}

/// A dense blob, a sparse halo where k' < k, a few isolated points, and duplicates.
std::vector<Point> MixedCloud(unsigned seed)
{
  auto pts = rbfknn_test::NoisySphere(300, 1.0, 0.02, seed);
  auto halo = rbfknn_test::UniformBox(40, -4.0, 4.0, seed + 1);
  pts.insert(pts.end(), halo.begin(), halo.end());
  pts.push_back({ 9.0, 9.0, 9.0 });
  pts.push_back({ -9.0, 8.0, 0.0 });
  pts.push_back({ -9.0, 8.01, 0.0 });
  for (int d = 0; d < 20; ++d)
  {
    pts.push_back(pts[7]); // one point 21 times: ties broken by id
  }
  return pts;
}

/// Far more copies than k (Documentation/Robustness.md): a sphere, two places with
/// 150 copies each (one on the sphere, one off it), one sphere point 60 times, and
/// the copies interleaved with the rest, so ties by id span the whole cloud.
std::vector<Point> ManyCopiesCloud(unsigned seed)
{
  auto pts = rbfknn_test::NoisySphere(200, 1.0, 0.02, seed);
  const Point places[3] = { pts[3], { 0.2, -0.1, 0.3 }, pts[50] };
  const int copies[3] = { 150, 150, 60 };
  std::vector<Point> out;
  for (int c = 0, i = 0; c < 360; ++c)
  {
    const int which = c % 3;
    if (c / 3 < copies[which])
    {
      out.push_back(places[which]);
    }
    if (c % 2 == 0 && i < static_cast<int>(pts.size()))
    {
      out.push_back(pts[i++]);
    }
  }
  return out;
}

/// A noisy sphere with its coordinates rounded to a lattice of spacing h: exact
/// duplicates and exact distance ties between distinct positions.
std::vector<Point> LatticeCloud(int n, double h, unsigned seed)
{
  auto pts = rbfknn_test::NoisySphere(n, 1.0, 0.02, seed);
  for (auto& p : pts)
  {
    for (double& c : p)
    {
      c = h * std::round(c / h);
    }
  }
  return pts;
}

int Compare(const std::string& name, const std::vector<Point>& pts, const Params& prm)
{
  const Result ref = ReferenceSmooth(pts, prm);
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfNeighbors(prm.K);
  filter->SetKernelSize(prm.KernelSize);
  filter->SetSigmaScale(prm.SigmaScale);
  filter->SetInitialRadius(prm.InitialRadius);
  filter->SetRadiusStep(prm.RadiusStep);
  filter->SetRadius(prm.Radius);
  filter->SetOutlierThreshold(prm.OutlierThreshold);
  filter->SetRemoveOutliers(prm.RemoveOutliers);
  filter->SetNumberOfIterations(prm.Iterations);
  filter->SetMappingMode(
    prm.TangentPlane ? vtkRBFKNNSmoothFilter::TANGENT_PLANE : vtkRBFKNNSmoothFilter::DISTANCE);
  filter->SetOutlierMode(
    prm.Statistical ? vtkRBFKNNSmoothFilter::STATISTICAL : vtkRBFKNNSmoothFilter::NEIGHBOR_COUNT);
  filter->SetOutlierDeviations(prm.Deviations);
  auto out = rbfknn_test::Run(filter, rbfknn_test::MakeCloud(pts));
  const auto got = rbfknn_test::GetPoints(out);
  double scale = 0;
  for (const auto& p : ref.Points)
  {
    scale = std::max({ scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2]) });
  }
  const double diff = rbfknn_test::MaxDifference(got, ref.Points);
  auto* counts = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("RBFKNNNeighborCount"));
  auto* radius = out->GetFieldData()->GetArray("RBFKNNRadius");
  bool countsOk =
    counts && counts->GetNumberOfValues() == static_cast<vtkIdType>(ref.Counts.size());
  for (size_t i = 0; countsOk && i < ref.Counts.size(); ++i)
  {
    countsOk = counts->GetValue(static_cast<vtkIdType>(i)) == ref.Counts[i];
  }
  const bool radiusOk =
    radius && std::abs(radius->GetTuple1(0) - ref.Radius) <= 1e-12 * std::max(1.0, ref.Radius);
  std::printf("%-34s k=%2d g=%d it=%d: %4zu -> %4zu points (ref %4zu), max diff %.3g, "
              "radius %.6g (ref %.6g)\n",
    name.c_str(), prm.K, prm.KernelSize, prm.Iterations, pts.size(), got.size(), ref.Points.size(),
    diff, radius ? radius->GetTuple1(0) : -1.0, ref.Radius);
  const double tolerance = 1e-12 * std::max(1.0, scale);
  if (!(diff <= tolerance) || !countsOk || !radiusOk)
  {
    std::fprintf(stderr, "  MISMATCH (points %s, counts %s, radius %s)\n",
      diff <= tolerance ? "ok" : "differ", countsOk ? "ok" : "differ", radiusOk ? "ok" : "differs");
    return 1;
  }
  return 0;
}
} // namespace

int TestRBFKNNSmoothReference(int, char*[])
{
  int failures = 0;
  const auto sphere = rbfknn_test::NoisySphere(400, 2.0, 0.03, 11);
  const auto box = rbfknn_test::UniformBox(300, -1.0, 3.0, 12);
  const auto mixed = MixedCloud(13);
  const auto few = rbfknn_test::UniformBox(10, 0.0, 1.0, 14); // N < k

  struct Case
  {
    const char* Name;
    const std::vector<Point>* Cloud;
    Params P;
  };
  std::vector<Case> cases;
  for (int k : { 9, 10, 25, 49 })
  {
    for (int g : { 3, 5, 7 })
    {
      if (g > vtkRBFKNNSmoothFilter::GetMappingMatrixSide(k))
      {
        continue;
      }
      for (int it : { 1, 4 })
      {
        Params p;
        p.K = k;
        p.KernelSize = g;
        p.Iterations = it;
        cases.push_back({ "sphere", &sphere, p });
        cases.push_back({ "mixed density + duplicates", &mixed, p });
      }
    }
  }
  Params p;
  cases.push_back({ "box", &box, p });
  p.SigmaScale = 0.4;
  cases.push_back({ "box, SigmaScale 0.4", &box, p });
  p.SigmaScale = 3.0;
  p.Iterations = 2;
  cases.push_back({ "box, SigmaScale 3", &box, p });
  Params fixed;
  fixed.Radius = 0.35;
  fixed.Iterations = 3;
  cases.push_back({ "mixed, fixed radius", &mixed, fixed });
  Params keep;
  keep.RemoveOutliers = false;
  keep.Iterations = 4;
  keep.OutlierThreshold = 6;
  cases.push_back({ "mixed, outliers kept", &mixed, keep });
  Params coarse;
  coarse.RadiusStep = 0.5;
  coarse.InitialRadius = 0.2;
  cases.push_back({ "mixed, coarse radius step", &mixed, coarse });
  Params small;
  small.OutlierThreshold = 2;
  cases.push_back({ "N < k", &few, small });
  small.K = 3;
  small.KernelSize = 1;
  cases.push_back({ "N < k, g = 1", &few, small });

  // The options: TANGENT_PLANE and STATISTICAL, alone and together.
  const auto outlying = [&]
  {
    auto pts = rbfknn_test::NoisySphere(500, 1.0, 0.03, 15);
    auto far = rbfknn_test::UniformBox(12, -1.6, 1.6, 16);
    pts.insert(pts.end(), far.begin(), far.end());
    return pts;
  }();
  for (int k : { 9, 10, 25, 49 })
  {
    for (int g : { 1, 3, 5 })
    {
      if (g > vtkRBFKNNSmoothFilter::GetMappingMatrixSide(k))
      {
        continue;
      }
      for (int it : { 1, 3 })
      {
        Params t;
        t.K = k;
        t.KernelSize = g;
        t.Iterations = it;
        t.TangentPlane = true;
        cases.push_back({ "tangent plane, sphere", &sphere, t });
        cases.push_back({ "tangent plane, mixed", &mixed, t });
      }
    }
  }
  Params t;
  t.TangentPlane = true;
  t.SigmaScale = 0.6;
  cases.push_back({ "tangent plane, box, SigmaScale 0.6", &box, t });
  t.SigmaScale = 2.5;
  t.Iterations = 2;
  cases.push_back({ "tangent plane, box, SigmaScale 2.5", &box, t });
  t.SigmaScale = 1.0;
  t.RemoveOutliers = false;
  cases.push_back({ "tangent plane, N < k", &few, t });
  for (bool tangent : { false, true })
  {
    for (double deviations : { 3.0, 1.0 })
    {
      Params st;
      st.Statistical = true;
      st.TangentPlane = tangent;
      st.Deviations = deviations;
      st.Iterations = 3;
      cases.push_back(
        { tangent ? "statistical + tangent, outlying" : "statistical, outlying", &outlying, st });
      st.RemoveOutliers = false;
      cases.push_back({ "statistical, mixed, kept", &mixed, st });
    }
  }

  // Many more copies than k, and a lattice: every option, every copy.
  const auto copies = ManyCopiesCloud(17);
  const auto lattice = LatticeCloud(500, 0.1, 18);
  for (const auto* cloud : { &copies, &lattice })
  {
    const char* label = cloud == &copies ? "150 copies" : "lattice 0.1";
    for (int k : { 9, 25 })
    {
      Params d;
      d.K = k;
      d.KernelSize = 3;
      d.Iterations = 2;
      cases.push_back({ label, cloud, d });
      d.TangentPlane = true;
      cases.push_back({ label, cloud, d });
      d.Statistical = true;
      d.RemoveOutliers = false;
      cases.push_back({ label, cloud, d });
      Params fixedRadius;
      fixedRadius.K = k;
      fixedRadius.KernelSize = 3;
      fixedRadius.Radius = 0.3;
      cases.push_back({ label, cloud, fixedRadius });
    }
  }

  for (const auto& c : cases)
  {
    failures += Compare(c.Name, *c.Cloud, c.P);
  }
  std::printf("%d of %zu cases agree with the literal reference\n",
    static_cast<int>(cases.size()) - failures, cases.size());
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
