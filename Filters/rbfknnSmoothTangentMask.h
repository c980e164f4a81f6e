// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothTangentMask.h
 * @brief The mask of the TANGENT_PLANE mapping.
 *
 * The TANGENT_PLANE mapping convolves a matrix of heights with one fixed mask: the
 * g x g Gaussian G of sigma = SigmaScale cells, corrected to a zero second moment,
 * G'(a, b) = G(a, b) (mu2 - mu1 R) / (mu2 - mu1^2) with R = a^2 + b^2,
 * mu1 = sum G R and mu2 = sum G R^2. The centre of H (*) G' is the constant term A of
 * the least-squares fit of A + Q R to the heights H under the weights G, so a
 * paraboloid's apex is reproduced exactly and passes do not shrink curved surfaces.
 */
#ifndef rbfknnSmoothTangentMask_h
#define rbfknnSmoothTangentMask_h

#include <algorithm>
#include <cmath>
#include <vector>

namespace rbfknn
{
namespace detail
{

/// G'(a, b) at [(a + (g-1)/2) g + b + (g-1)/2] for a g x g mask (g odd): the
/// TANGENT_PLANE mask (sum 1).
inline std::vector<double> TangentPlaneMask(int side, double sigmaScale)
{
  const int cells = side * side;
  const int half = (side - 1) / 2;
  const double inv2s2 = 1.0 / (2.0 * sigmaScale * sigmaScale);
  std::vector<double> g(cells), r(cells);
  double total = 0.0;
  for (int a = -half; a <= half; ++a)
  {
    for (int b = -half; b <= half; ++b)
    {
      const int at = (a + half) * side + (b + half);
      r[at] = static_cast<double>(a * a + b * b);
      g[at] = std::exp(-r[at] * inv2s2);
      total += g[at];
    }
  }
  double mu1 = 0.0, mu2 = 0.0;
  for (int at = 0; at < cells; ++at)
  {
    g[at] /= total;
    mu1 += g[at] * r[at];
    mu2 += g[at] * r[at] * r[at];
  }
  const double det = mu2 - mu1 * mu1;
  std::vector<double> mask(cells);
  for (int at = 0; at < cells; ++at)
  {
    // g = 1, or a mask too narrow to see past the centre: the Gaussian itself.
    mask[at] = det > 1e-12 * mu2 ? g[at] * (mu2 - mu1 * r[at]) / det : g[at];
  }
  return mask;
}

/// The mapping-matrix row or column, from the centre, of a tangent coordinate t in
/// cells: the nearest integer (halves up), clamped to [-half, half].
inline int TangentCellIndex(double t, int half)
{
  const double index = std::floor(t + 0.5);
  return static_cast<int>(std::max(-static_cast<double>(half), std::min(index, double(half))));
}

} // namespace detail
} // namespace rbfknn

#endif
