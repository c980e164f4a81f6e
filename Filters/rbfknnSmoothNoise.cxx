// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSmoothNoise.h"

#include "rbfknnSharedSearchCloud.h"
#include "rbfknnSmoothTangentFit.h"

#include "vtkAbstractPointLocator.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <vector>

namespace rbfknn
{
namespace detail
{
namespace
{
/// About this many points are fitted, whatever the cloud's size: the noise is one number
/// (the median of 1024 fits is within about 1% of the population's).
constexpr vtkIdType SampleSize = 1024;
/// The fit's radius in noise deviations, and the refinements of the fixed point.
constexpr double RadiusInSigmas = 2.5;
constexpr int Refinements = 8;
constexpr int MinimumFitPoints = 12;
/// A fit takes at most this many nearest points within its radius, a radius of at most
/// MaximumRadii search radii, so that no input (mass duplicates, a volume rather than a
/// surface) makes the estimate quadratic.
constexpr int MaximumFitPoints = 512;
constexpr double MaximumRadii = 8.0;

/**
 * The variance a quadric fit leaves, over the noise's, for a neighbourhood of radius
 * c sigma about a noisy point of a plane (Algorithm.md, "Automatic iterations"): the
 * ball cuts the tails of the noise off. Monte Carlo values, linear in between.
 */
double TruncationFactor(double c)
{
  static const double ratio[] = { 0.0, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 8.0, 12.0 };
  static const double factor[] = { 0.0, 0.02, 0.2, 0.416, 0.576, 0.703, 0.793, 0.853, 0.916, 0.951,
    0.986, 1.0 };
  const int n = static_cast<int>(sizeof(ratio) / sizeof(ratio[0]));
  if (c >= ratio[n - 1])
  {
    return 1.0;
  }
  for (int i = 1; i < n; ++i)
  {
    if (c < ratio[i])
    {
      const double w = (c - ratio[i - 1]) / (ratio[i] - ratio[i - 1]);
      return factor[i - 1] + w * (factor[i] - factor[i - 1]);
    }
  }
  return 1.0;
}

/// Solve the symmetric positive system m x = b (6 x 6) by Cholesky; false if singular.
bool SolveNormalEquations(double m[6][6], double b[6])
{
  for (int j = 0; j < 6; ++j)
  {
    double d = m[j][j];
    for (int k = 0; k < j; ++k)
    {
      d -= m[j][k] * m[j][k];
    }
    if (!(d > 1e-300))
    {
      return false;
    }
    m[j][j] = std::sqrt(d);
    for (int i = j + 1; i < 6; ++i)
    {
      double s = m[i][j];
      for (int k = 0; k < j; ++k)
      {
        s -= m[i][k] * m[j][k];
      }
      m[i][j] = s / m[j][j];
    }
  }
  for (int i = 0; i < 6; ++i) // L y = b
  {
    for (int k = 0; k < i; ++k)
    {
      b[i] -= m[i][k] * b[k];
    }
    b[i] /= m[i][i];
  }
  for (int i = 5; i >= 0; --i) // L^T x = y
  {
    for (int k = i + 1; k < 6; ++k)
    {
      b[i] -= m[k][i] * b[k];
    }
    b[i] /= m[i][i];
  }
  return true;
}

/**
 * The residual variance of the quadric z = f(u, v) fitted by least squares to `q` in
 * the frame of its principal axes, over the median of chi-square (Wilson-Hilferty), so
 * that the median over neighbourhoods estimates the variance; negative if undefined.
 */
double QuadricResidualVariance(const std::vector<std::array<double, 4>>& q)
{
  const int n = static_cast<int>(q.size());
  double mean[3] = { 0.0, 0.0, 0.0 };
  for (const auto& p : q)
  {
    for (int a = 0; a < 3; ++a)
    {
      mean[a] += p[a + 1] / n;
    }
  }
  double cov[3][3] = { { 0.0 } };
  // The covariance about the mean (each entry holds its squared distance first).
  for (const auto& p : q)
  {
    const double d[3] = { p[1] - mean[0], p[2] - mean[1], p[3] - mean[2] };
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        cov[r][c] += d[r] * d[c] / n;
      }
    }
  }
  double lambda[3], t1[3], t2[3], normal[3];
  if (!TangentBasis(cov, lambda, t1, t2, normal))
  {
    return -1.0;
  }
  double m[6][6] = { { 0.0 } }, b[6] = { 0.0 };
  std::vector<std::array<double, 4>> local(q.size());
  for (int j = 0; j < n; ++j)
  {
    const double d[3] = { q[j][1] - mean[0], q[j][2] - mean[1], q[j][3] - mean[2] };
    const double u = vtkMath::Dot(d, t1), v = vtkMath::Dot(d, t2), z = vtkMath::Dot(d, normal);
    const double row[6] = { 1.0, u, v, u * u, u * v, v * v };
    for (int r = 0; r < 6; ++r)
    {
      b[r] += row[r] * z;
      for (int c = 0; c <= r; ++c)
      {
        m[r][c] += row[r] * row[c];
      }
    }
    local[j] = { u, v, z, 0.0 };
  }
  for (int r = 0; r < 6; ++r)
  {
    for (int c = r + 1; c < 6; ++c)
    {
      m[r][c] = m[c][r];
    }
  }
  if (!SolveNormalEquations(m, b))
  {
    return -1.0;
  }
  double rss = 0.0;
  for (const auto& l : local)
  {
    const double u = l[0], v = l[1];
    const double e =
      l[2] - (b[0] + b[1] * u + b[2] * v + b[3] * u * u + b[4] * u * v + b[5] * v * v);
    rss += e * e;
  }
  const double dof = n - 6.0;
  const double wilson = 1.0 - 2.0 / (9.0 * dof);
  return rss / dof / (wilson * wilson * wilson);
}

/**
 * The lower median of the values of all ranks, by three rounds of a histogram summed
 * over them, each narrowing to the bin that holds it: the same on every rank and for
 * any split of the values. 0 for no value.
 */
double DistributedMedian(const Distributed& ranks, const std::vector<double>& values)
{
  constexpr int Bins = 1024;
  const vtkIdType total = ranks.Sum(static_cast<vtkIdType>(values.size()));
  if (total == 0)
  {
    return 0.0;
  }
  double lo = VTK_DOUBLE_MAX, hi = -VTK_DOUBLE_MAX;
  for (double v : values)
  {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  ranks.Min(&lo, 1);
  ranks.Max(&hi, 1);
  const double rank = static_cast<double>((total + 1) / 2); // 1-based
  double below = 0.0;                                       // values under lo
  for (int round = 0; round < 3 && hi > lo; ++round)
  {
    std::vector<double> counts(Bins + 1, 0.0); // the last: values under lo
    const double width = (hi - lo) / Bins;
    for (double v : values)
    {
      if (v < lo)
      {
        counts[Bins] += 1.0;
      }
      else if (v <= hi)
      {
        counts[std::min(Bins - 1, static_cast<int>((v - lo) / width))] += 1.0;
      }
    }
    ranks.Sum(counts.data(), Bins + 1);
    below = counts[Bins];
    int bin = 0;
    for (double seen = below; bin < Bins - 1 && seen + counts[bin] < rank; ++bin)
    {
      seen += counts[bin];
    }
    const double newLo = lo + bin * width;
    hi = bin == Bins - 1 ? hi : lo + (bin + 1) * width;
    lo = newLo;
  }
  return 0.5 * (lo + hi);
}

/// The fits' points: the sampled points (the queries) and a locator on the points of the
/// grid cells of side `reach` around them, all a fit within `reach` can read, so that
/// the locator is built on a small part of a large cloud.
struct FitCloud
{
  std::vector<std::array<double, 3>> Queries;
  Coordinates XYZ;
  vtkSmartPointer<vtkAbstractPointLocator> Locator;
  vtkSmartPointer<vtkPolyData> Data;
};

struct CellHash
{
  size_t operator()(const std::array<vtkTypeInt64, 3>& k) const
  {
    return static_cast<size_t>(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
  }
};

std::array<vtkTypeInt64, 3> CellOf(const double* x, double reach)
{
  std::array<vtkTypeInt64, 3> k;
  for (int a = 0; a < 3; ++a)
  {
    k[a] = static_cast<vtkTypeInt64>(std::max(-4e18, std::min(4e18, std::floor(x[a] / reach))));
  }
  return k;
}

FitCloud MakeFitCloud(const Distributed& ranks, const WorkingSet& set, vtkIdType own,
  const vtkIdType* globalIds, vtkIdType stride, double reach, vtkAbstractPointLocator* prototype)
{
  FitCloud fit;
  const Coordinates& points = set.Points();
  std::unordered_set<std::array<vtkTypeInt64, 3>, CellHash> wanted;
  for (vtkIdType i = 0; i < own; ++i)
  {
    if ((ranks.Active() ? globalIds[i] : i) % stride != 0)
    {
      continue;
    }
    const double* x = &points[3 * set.Slot(i)];
    fit.Queries.push_back({ x[0], x[1], x[2] });
    const std::array<vtkTypeInt64, 3> k = CellOf(x, reach);
    for (int dx = -1; dx <= 1; ++dx)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dz = -1; dz <= 1; ++dz)
        {
          wanted.insert({ k[0] + dx, k[1] + dy, k[2] + dz });
        }
      }
    }
  }
  for (vtkIdType s = 0; s < set.Size(); ++s)
  {
    const double* p = &points[3 * s];
    if (wanted.count(CellOf(p, reach)))
    {
      fit.XYZ.insert(fit.XYZ.end(), p, p + 3);
    }
  }
  fit.Locator = NewLocatorLike(prototype);
  fit.Data = BuildLocator(fit.Locator, fit.XYZ.data(), static_cast<vtkIdType>(fit.XYZ.size() / 3));
  return fit;
}

/// The residual variances of the queries' neighbourhoods within `radius` (at most the
/// FitCloud's reach).
std::vector<double> SampleVariances(const FitCloud& fit, double radius)
{
  const Coordinates& points = fit.XYZ;
  std::vector<double> variances;
  vtkNew<vtkIdList> found;
  std::vector<std::array<double, 4>> q; // squared distance, then x y z
  for (const auto& query : fit.Queries)
  {
    const double* x = query.data();
    fit.Locator->FindPointsWithinRadius(radius, x, found);
    const vtkIdType n = found->GetNumberOfIds();
    if (n < MinimumFitPoints)
    {
      continue;
    }
    q.resize(n);
    for (vtkIdType j = 0; j < n; ++j)
    {
      const double* p = &points[3 * found->GetId(j)];
      q[j] = { vtkMath::Distance2BetweenPoints(p, x), p[0], p[1], p[2] };
    }
    if (n > MaximumFitPoints)
    {
      std::nth_element(q.begin(), q.begin() + MaximumFitPoints, q.end());
      q.resize(MaximumFitPoints);
    }
    // In (distance, coordinate) order, so the choice and the sums do not depend on the
    // tree (an MPI rank's differs).
    std::sort(q.begin(), q.end());
    const double v = QuadricResidualVariance(q);
    if (v >= 0.0)
    {
      variances.push_back(v);
    }
  }
  return variances;
}
} // namespace

double EstimateNoise(const Distributed& ranks, Coordinates& xyz, const vtkIdType* globalIds,
  vtkIdType globalCount, double radius, vtkAbstractPointLocator* prototype)
{
  const vtkIdType stride = std::max<vtkIdType>(1, globalCount / SampleSize);
  // One working set and locator for every refinement: no fit reaches beyond MaximumRadii.
  const double reach = MaximumRadii * radius;
  const WorkingSet set(ranks, xyz, globalIds, reach);
  const FitCloud fit = MakeFitCloud(
    ranks, set, static_cast<vtkIdType>(xyz.size() / 3), globalIds, stride, reach, prototype);
  // Start from sigma = radius / RadiusInSigmas: the first fit's radius is `radius` itself.
  double sigma = radius / RadiusInSigmas;
  for (int round = 0; round < Refinements && sigma > 0.0; ++round)
  {
    const double fitRadius =
      std::min(MaximumRadii * radius, std::max(radius, RadiusInSigmas * sigma));
    const double variance = DistributedMedian(ranks, SampleVariances(fit, fitRadius));
    const double next = std::sqrt(std::max(0.0, variance) / TruncationFactor(fitRadius / sigma));
    const bool settled = std::fabs(next - sigma) <= 1e-3 * sigma; // the same on every rank
    sigma = next;
    if (settled)
    {
      break;
    }
  }
  return sigma;
}

namespace
{
/// Fixed-point units of a squared displacement over sigma^2 (2^-24): integer sums
/// are the same in any order.
constexpr double FixedPoint = 16777216.0;
constexpr double FixedPointLimit = 1000.0; // a term's bound, in sigma^2: no sum overflows
/// The RMS displacement the passes stop at, in noise deviations (Algorithm.md): below 1,
/// since the estimate runs high on curved surfaces and a smoothed point keeps part of
/// its own noise.
constexpr double Tau = 0.85;

vtkIdType ToFixed(double squaredOverSigma2)
{
  return static_cast<vtkIdType>(std::llround(
    std::max(-FixedPointLimit, std::min(FixedPointLimit, squaredOverSigma2)) * FixedPoint));
}
} // namespace

namespace
{
/// work(i, j) for each point i of `cloud` and its slot j before the pass: the pass
/// dropped points (the outliers removed) but kept the order, so one forward walk pairs them.
template <typename Work>
void ForEachKept(const Buffer<vtkIdType>& beforeIds, const PointBuffer& cloud, Work&& work)
{
  size_t j = 0;
  for (vtkIdType i = 0; i < cloud.Size(); ++i)
  {
    const vtkIdType id = cloud.InputId(i);
    while (beforeIds[j] != id)
    {
      ++j;
    }
    work(i, j);
  }
}
} // namespace

double Discrepancy::Share(const Coordinates& before, const Buffer<vtkIdType>& beforeIds,
  const PointBuffer& cloud, vtkPoints* input, const Normalization& frame) const
{
  // |a + t b|^2 summed over the points, a = before - input, b = after - before.
  vtkIdType aa = 0, ab = 0, bb = 0;
  const double s2 = this->Sigma * this->Sigma;
  ForEachKept(beforeIds, cloud,
    [&](vtkIdType i, size_t j)
    {
      double x[3], a[3], b[3];
      input->GetPoint(cloud.InputId(i), x);
      for (int c = 0; c < 3; ++c)
      {
        a[c] = before[3 * j + c] - (x[c] - frame.Center[c]) / frame.Scale;
        b[c] = cloud.XYZ[3 * i + c] - before[3 * j + c];
      }
      aa += ToFixed(vtkMath::Dot(a, a) / s2);
      ab += ToFixed(vtkMath::Dot(a, b) / s2);
      bb += ToFixed(vtkMath::Dot(b, b) / s2);
    });
  const vtkIdType count = this->Ranks.Sum(cloud.Size());
  double sums[3] = { static_cast<double>(this->Ranks.Sum(aa)),
    static_cast<double>(this->Ranks.Sum(ab)), static_cast<double>(this->Ranks.Sum(bb)) };
  if (count == 0)
  {
    return 1.0;
  }
  // The mean of |a + t b|^2 / sigma^2 reaches tau^2 at the root of c t^2 + 2 b t + a - tau^2.
  const double target = Tau * Tau * FixedPoint * static_cast<double>(count);
  const double qa = sums[0] - target, qb = sums[1], qc = sums[2];
  if (qa + 2.0 * qb + qc < 0.0)
  {
    return 1.0; // still short of the noise after the whole pass
  }
  if (qa >= 0.0 || qc <= 0.0)
  {
    return 0.0;
  }
  const double t = (-qb + std::sqrt(std::max(0.0, qb * qb - qc * qa))) / qc;
  return std::max(0.0, std::min(1.0, t));
}

void Discrepancy::Blend(
  const Coordinates& before, const Buffer<vtkIdType>& beforeIds, PointBuffer& cloud, double t)
{
  ForEachKept(beforeIds, cloud,
    [&](vtkIdType i, size_t j)
    {
      for (int c = 0; c < 3; ++c)
      {
        double& y = cloud.XYZ[3 * i + c];
        y = before[3 * j + c] + t * (y - before[3 * j + c]);
      }
    });
}

} // namespace detail
} // namespace rbfknn
