// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnFeatureFit.h
 * @brief FeaturePreserving for the TANGENT_PLANE mapping: the plane and the heights of
 * one neighbourhood fitted with robust member weights, so that a point near a crease is
 * fitted to its own face (Documentation/FeaturePreserving.md).
 *
 * For the point x with neighbourhood N (k' members n_j, nearest first, x the first;
 * d_j = n_j - x), all in the filter's normalized frame:
 * - k' < 3: x is not moved;
 * - start: w_j = 1 for the ceil(k'/2) nearest members, 0 for the others; the plane is
 *   the weighted one, c = sum w_j d_j / sum w_j, C = sum w_j (d_j - c)(d_j - c)^T and
 *   its principal frame (t1, t2, n) by TangentFrame(); where that is undefined, all
 *   w_j = 1; where that is undefined too, x is not moved;
 * - Rounds (2) times: r_j = |(d_j - c) . n| for every member, s = 1.4826 times the
 *   median of the r_j (the ((k'-1)/2)-th smallest, from 0), and
 *   w_j = (1 - (r_j / (3 s))^2)^2 for r_j < 3 s, else 0 (Tukey's biweight); the plane
 *   refitted with these weights. A round stops the reweighting, keeping the plane and
 *   weights of the round before, when s = 0 or when the new plane is undefined;
 * - the heights: the TANGENT_PLANE matrix with each cell holding the w-weighted mean
 *   height d_j . n of its members, a cell without weight the weighted mean height of
 *   N; h' = the centre of that matrix convolved with G' (TangentPlaneMask(), rbfknnTangentMask.h);
 *   x moves to x + h' n.
 * Everything depends only on N, so the result is the same for any thread count and,
 * under MPI, with the halo the plain mode already uses.
 */
#ifndef rbfknnFeatureFit_h
#define rbfknnFeatureFit_h

#include "rbfknnTangentFrame.h"
#include "rbfknnTangentMask.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rbfknn
{
namespace detail
{

/// Per-thread buffers of FeatureFit.
struct FeatureScratch
{
  std::vector<double> Offsets;  // n_j - x
  std::vector<double> Weights;  // w_j
  std::vector<double> Residual; // |r_j|
  std::vector<double> Sorted;   // for the median
  std::vector<double> Previous; // the weights of the round before
  std::vector<double> CellSum;  // sum of w h in each mask cell
  std::vector<double> CellWeight;
};

class FeatureFit
{
public:
  /// The reweighting rounds after the start.
  static constexpr int Rounds = 2;
  /// Tukey's cutoff, in robust standard deviations (1.4826 times the median residual).
  static constexpr double Cutoff = 3.0;

  /// mask: G' (g x g, TangentPlaneMask()), m: the matrix side.
  FeatureFit(const std::vector<double>& mask, int g, int m)
    : Mask(&mask)
    , MaskSide(g)
    , MatrixSide(m)
  {
  }

  /**
   * y = x + h' n for the point x whose neighbourhood is the `count` points
   * points + 3 slotOf(j), nearest first (x itself first), the farthest at distance
   * `farthest`. False (y untouched) where the plane is undefined.
   */
  template <typename SlotOf>
  bool Move(const double* points, int count, SlotOf&& slotOf, double farthest, const double x[3],
    FeatureScratch& s, double y[3]) const
  {
    if (count < 3)
    {
      return false;
    }
    s.Offsets.resize(3 * static_cast<size_t>(count));
    s.Residual.resize(count);
    s.Sorted.resize(count);
    double* d = s.Offsets.data();
    for (int j = 0; j < count; ++j)
    {
      const double* p = points + 3 * slotOf(j);
      for (int a = 0; a < 3; ++a)
      {
        d[3 * j + a] = p[a] - x[a];
      }
    }
    // The start: the plane of the nearest half, else of all the members.
    std::vector<double>& w = s.Weights;
    w.assign(count, 1.0);
    std::fill(w.begin() + (count + 1) / 2, w.end(), 0.0);
    Plane plane;
    if (!Fit(d, w.data(), count, plane))
    {
      std::fill(w.begin(), w.end(), 1.0);
      if (!Fit(d, w.data(), count, plane))
      {
        return false;
      }
    }
    for (int round = 0; round < Rounds; ++round)
    {
      for (int j = 0; j < count; ++j)
      {
        double e[3];
        for (int a = 0; a < 3; ++a)
        {
          e[a] = d[3 * j + a] - plane.C[a];
        }
        s.Residual[j] = std::abs(vtkMath::Dot(e, plane.N));
      }
      std::copy(s.Residual.begin(), s.Residual.end(), s.Sorted.begin());
      const int middle = (count - 1) / 2;
      std::nth_element(s.Sorted.begin(), s.Sorted.begin() + middle, s.Sorted.end());
      const double limit = Cutoff * 1.4826 * s.Sorted[middle];
      if (!(limit > 0.0))
      {
        break;
      }
      s.Previous.assign(w.begin(), w.end());
      for (int j = 0; j < count; ++j)
      {
        const double u = s.Residual[j] / limit;
        w[j] = u < 1.0 ? (1.0 - u * u) * (1.0 - u * u) : 0.0;
      }
      Plane next;
      if (!Fit(d, w.data(), count, next))
      {
        w.swap(s.Previous);
        break;
      }
      plane = next;
    }
    const double height = this->Heights(d, s, count, farthest, plane);
    y[0] = x[0] + height * plane.N[0];
    y[1] = x[1] + height * plane.N[1];
    y[2] = x[2] + height * plane.N[2];
    return true;
  }

private:
  struct Plane
  {
    double C[3], Lambda[3], T1[3], T2[3], N[3];
  };

  /// The weighted mean C and the principal frame of sum_j w_j (d_j - C)(d_j - C)^T.
  static bool Fit(const double* d, const double* w, int count, Plane& plane)
  {
    double* c = plane.C;
    double wsum = 0.0;
    c[0] = c[1] = c[2] = 0.0;
    for (int j = 0; j < count; ++j)
    {
      wsum += w[j];
      for (int a = 0; a < 3; ++a)
      {
        c[a] += w[j] * d[3 * j + a];
      }
    }
    if (!(wsum > 0.0))
    {
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      c[a] /= wsum;
    }
    double cov[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
    for (int j = 0; j < count; ++j)
    {
      if (w[j] == 0.0)
      {
        continue;
      }
      const double e[3] = { d[3 * j] - c[0], d[3 * j + 1] - c[1], d[3 * j + 2] - c[2] };
      for (int a = 0; a < 3; ++a)
      {
        for (int b = a; b < 3; ++b)
        {
          cov[a][b] += w[j] * e[a] * e[b];
        }
      }
    }
    cov[1][0] = cov[0][1];
    cov[2][0] = cov[0][2];
    cov[2][1] = cov[1][2];
    return TangentFrame(cov, plane.Lambda, plane.T1, plane.T2, plane.N);
  }

  /// The centre of the weighted height matrix convolved with G'.
  double Heights(
    const double* d, FeatureScratch& s, int count, double farthest, const Plane& plane) const
  {
    const double* t1 = plane.T1;
    const double* t2 = plane.T2;
    const double* n = plane.N;
    const int g = this->MaskSide;
    const int halfG = (g - 1) / 2;
    const int halfM = (this->MatrixSide - 1) / 2;
    const double cell = 2.0 * farthest / this->MatrixSide;
    const size_t cells = static_cast<size_t>(g) * g;
    s.CellSum.assign(cells, 0.0);
    s.CellWeight.assign(cells, 0.0);
    double sum = 0.0, wsum = 0.0;
    for (int j = 0; j < count; ++j)
    {
      const double* dj = d + 3 * j;
      const double w = s.Weights[j];
      const double h = vtkMath::Dot(dj, n);
      sum += w * h;
      wsum += w;
      const int col = rbfknn::detail::TangentCellIndex(vtkMath::Dot(dj, t1) / cell, halfM);
      const int row = rbfknn::detail::TangentCellIndex(vtkMath::Dot(dj, t2) / cell, halfM);
      if (std::abs(row) <= halfG && std::abs(col) <= halfG)
      {
        const size_t at = static_cast<size_t>(row + halfG) * g + (col + halfG);
        s.CellSum[at] += w * h;
        s.CellWeight[at] += w;
      }
    }
    const double mean = sum / wsum;
    const std::vector<double>& mask = *this->Mask;
    double height = 0.0;
    for (size_t at = 0; at < cells; ++at)
    {
      height += mask[at] * (s.CellWeight[at] > 0.0 ? s.CellSum[at] / s.CellWeight[at] : mean);
    }
    return height;
  }

  const std::vector<double>* Mask;
  int MaskSide;
  int MatrixSide;
};

} // namespace detail
} // namespace rbfknn

#endif
