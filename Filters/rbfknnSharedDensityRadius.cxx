// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSharedDensityRadius.h"

#include "rbfknnSysProgress.h"
#include "rbfknnSysThreads.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace rbfknn
{
namespace detail
{

double EstimateDensityRadius(
  const Coordinates& xyz, const double center[3], int k, double r0, double step)
{
  const size_t n = xyz.size() / 3;
  if (n == 0)
  {
    return r0;
  }
  auto dist2 = [&](size_t i, const double x[3])
  {
    const double dx = xyz[3 * i] - x[0];
    const double dy = xyz[3 * i + 1] - x[1];
    const double dz = xyz[3 * i + 2] - x[2];
    return dx * dx + dy * dy + dz * dz;
  };
  // The seed: the smallest index among the nearest, by chunks combined in order.
  constexpr size_t chunk = 8192;
  const size_t chunks = (n + chunk - 1) / chunk;
  std::vector<std::pair<double, size_t>> nearest(chunks);
  rbfknn::detail::For(0, static_cast<vtkIdType>(chunks),
    Grain(static_cast<vtkIdType>(chunks), 2.0 * chunk),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        std::pair<double, size_t> best{ HUGE_VAL, 0 };
        for (size_t i = c * chunk; i < std::min<size_t>(n, (c + 1) * chunk); ++i)
        {
          const double d2 = dist2(i, center);
          if (d2 < best.first)
          {
            best = { d2, i };
          }
        }
        nearest[c] = best;
      }
    });
  size_t seed = nearest[0].second;
  double best = nearest[0].first;
  for (size_t c = 1; c < chunks; ++c)
  {
    if (nearest[c].first < best)
    {
      best = nearest[c].first;
      seed = nearest[c].second;
    }
  }
  std::vector<double> d2s(n);
  rbfknn::detail::For(0, static_cast<vtkIdType>(n), Grain(static_cast<vtkIdType>(n), 2),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        d2s[i] = dist2(i, &xyz[3 * seed]);
      }
    });
  // The seed is its own first neighbour, so the k-th nearest is index k-1.
  const size_t kth = std::min(static_cast<size_t>(std::max(k, 1)), n) - 1;
  std::nth_element(d2s.begin(), d2s.begin() + kth, d2s.end());
  return RadiusReaching(std::sqrt(d2s[kth]), r0, step);
}

double RadiusReaching(double dk, double r0, double step)
{
  return dk <= r0 ? r0 : r0 + step * std::ceil((dk - r0) / step);
}

} // namespace detail
} // namespace rbfknn
