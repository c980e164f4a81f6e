// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothKernel.h
 * @brief The mapping matrix and Gaussian mask of Documentation/Algorithm.md steps 4-5, folded into
 * one weight per distance rank.
 *
 * Neighbour j (0 = the point itself) lands in spiral cell j of the m x m matrix, and
 * a g x g mask centred on the matrix covers exactly spiral cells 0 .. g*g-1 (rings
 * 0 .. (g-1)/2). So the centre of the convolution is
 *
 *   p' = sum_{j < min(k', g*g)} w_j n_j  +  P(k') mean(N),   P(k') = sum_{j = k'}^{g*g-1} w_j
 *
 * with w_j the normalized Gaussian weight of spiral cell j for sigma = SigmaScale k'/k.
 * P(k') is the weight of the cells padded with the mean (zero once k' >= g*g).
 */
#ifndef rbfknnSmoothKernel_h
#define rbfknnSmoothKernel_h

#include <cmath>
#include <cstdint>
#include <vector>

namespace rbfknn
{
namespace detail
{

/// The weights of one neighbourhood size k'.
struct RankWeights
{
  int KPrime = -1;
  std::vector<double> Rank; ///< w_j for j < min(k', g*g)
  double Padding = 0.0;     ///< P(k'), the weight of the mean
};

class SpiralKernel
{
public:
  /// The smallest odd m with m*m >= k.
  static int MatrixSide(int k)
  {
    int m = static_cast<int>(std::sqrt(static_cast<double>(k)));
    m -= (m % 2 == 0) ? 1 : 0; // odd, and m*m <= k up to rounding
    m = m < 1 ? 1 : m;
    while (static_cast<std::int64_t>(m) * m < k)
    {
      m += 2;
    }
    return m;
  }

  /**
   * Row and column offset, from the centre, of spiral cell `rank`: the centre, then
   * ring r (8r cells) clockwise from (-r, 0): right along the top edge to (-r, r),
   * down to (r, r), left to (r, -r), up to (-r, -r), right to (-r, -1).
   */
  static void SpiralCell(int rank, int& row, int& col)
  {
    if (rank == 0)
    {
      row = col = 0;
      return;
    }
    int r = 1;
    while ((2 * r + 1) * (2 * r + 1) <= rank)
    {
      ++r;
    }
    const int t = rank - (2 * r - 1) * (2 * r - 1); // 0 .. 8r-1 within the ring
    if (t <= r)
    {
      row = -r;
      col = t;
    }
    else if (t <= 3 * r)
    {
      row = -r + (t - r);
      col = r;
    }
    else if (t <= 5 * r)
    {
      row = r;
      col = r - (t - 3 * r);
    }
    else if (t <= 7 * r)
    {
      row = r - (t - 5 * r);
      col = -r;
    }
    else
    {
      row = -r;
      col = -r + (t - 7 * r);
    }
  }

  /// k neighbours, a g x g mask (g odd, at most MatrixSide(k)), sigma = sigmaScale k'/k.
  SpiralKernel(int k, int g, double sigmaScale)
    : K(k)
    , Side(g)
    , Cells(g * g)
    , SigmaScale(sigmaScale)
  {
    this->Radius2.resize(this->Cells);
    for (int j = 0; j < this->Cells; ++j)
    {
      int row, col;
      SpiralCell(j, row, col);
      this->Radius2[j] = static_cast<double>(row * row + col * col);
    }
    this->Compute(k, this->Full);
  }

  /// g*g, the number of cells the mask covers.
  int GetNumberOfCells() const { return this->Cells; }

  /// g, the side of the mask.
  int GetMaskSide() const { return this->Side; }

  /// The weights for k' neighbours; `cache` holds those of the last k' other than k.
  const RankWeights& Weights(int kPrime, RankWeights& cache) const
  {
    if (kPrime == this->K)
    {
      return this->Full;
    }
    if (cache.KPrime != kPrime)
    {
      this->Compute(kPrime, cache);
    }
    return cache;
  }

private:
  void Compute(int kPrime, RankWeights& out) const
  {
    const double sigma = this->SigmaScale * static_cast<double>(kPrime) / this->K;
    const double inv2s2 = 1.0 / (2.0 * sigma * sigma);
    std::vector<double> raw(this->Cells);
    double total = 0.0;
    for (int j = 0; j < this->Cells; ++j)
    {
      raw[j] = std::exp(-this->Radius2[j] * inv2s2);
      total += raw[j];
    }
    const int ranked = kPrime < this->Cells ? kPrime : this->Cells;
    out.KPrime = kPrime;
    out.Rank.resize(ranked);
    for (int j = 0; j < ranked; ++j)
    {
      out.Rank[j] = raw[j] / total;
    }
    double padding = 0.0;
    for (int j = ranked; j < this->Cells; ++j)
    {
      padding += raw[j];
    }
    out.Padding = padding / total;
  }

  int K;
  int Side;
  int Cells;
  double SigmaScale;
  std::vector<double> Radius2; ///< squared distance of spiral cell j to the centre
  RankWeights Full;            ///< the weights for k' = k
};

} // namespace detail
} // namespace rbfknn

#endif
