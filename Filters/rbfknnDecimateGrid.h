// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnDecimateGrid.h
 * @brief The decimation's grid of nodes: node ids and positions, the nodes within r
 * of a point, and the candidate nodes enumerated from the points.
 */
#ifndef rbfknnDecimateGrid_h
#define rbfknnDecimateGrid_h

#include "rbfknnSysBuffer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h> // GetCorners(): SSE2, part of every x86-64
#endif

namespace rbfknn
{
namespace detail
{

/// More candidate (point, node) pairs than this is a radius far too large for the
/// grid: each pair costs 8 bytes, so this caps the enumeration at 1 GiB.
constexpr std::int64_t MaximumCandidatePairs = std::int64_t(1) << 27;

/// The index of the lowest set bit of bits != 0.
inline int CountTrailingZeros(unsigned bits)
{
#if defined(__GNUC__)
  return __builtin_ctz(bits);
#else
  int j = 0;
  for (; (bits & 1u) == 0; bits >>= 1)
  {
    ++j;
  }
  return j;
#endif
}

/**
 * The grid of Documentation/Algorithm.md (the decimation) in the frame of p_min: node
 * (i, j, l) at h * (i, j, l), node id i + c_x (j + c_y l), and what both search
 * strategies ask of it: the nodes near a point, distances, the candidate nodes.
 */
class DecimationGrid
{
public:
  /**
   * Spacing h = range / resolution and resolution + 1 nodes on each axis of range > 0
   * (one node on a flat axis). False when the node count overflows 64 bits.
   */
  bool Define(const double range[3], const int resolution[3]);
  void SetRadius(double radius) { this->Radius = radius; }
  double GetRadius() const { return this->Radius; }
  const double* GetSpacing() const { return this->Spacing; }
  std::int64_t GetNumberOfNodes() const { return this->NumberOfNodes; }
  /// |h| / 3, the paper's r_bin.
  double BinRadius() const
  {
    const double* h = this->Spacing;
    return std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / 3.0;
  }

  /// The node id of (i, j, l).
  std::int64_t Id(std::int64_t i, std::int64_t j, std::int64_t l) const
  {
    return i + this->Count[0] * (j + this->Count[1] * l);
  }

  /// The position of node `id`.
  void Node(std::int64_t id, double x[3]) const
  {
    const std::int64_t i = id % this->Count[0];
    const std::int64_t j = (id / this->Count[0]) % this->Count[1];
    const std::int64_t l = id / (this->Count[0] * this->Count[1]);
    x[0] = this->Spacing[0] * static_cast<double>(i);
    x[1] = this->Spacing[1] * static_cast<double>(j);
    x[2] = this->Spacing[2] * static_cast<double>(l);
  }

  /// Node indices along `axis` within Radius of coordinate x, widened by a rounding
  /// margin; the exact Within() decides afterwards. By a product with 1 / h and
  /// truncation (no division, no std::ceil): the margin covers the product's rounding.
  void Range(int axis, double x, std::int64_t& lo, std::int64_t& hi) const
  {
    if (this->Spacing[axis] <= 0.0)
    {
      lo = hi = 0;
      return;
    }
    const double inverse = this->InverseSpacing[axis];
    const double top = static_cast<double>(this->Count[axis] - 1);
    double first = (x - this->Radius) * inverse;
    double last = (x + this->Radius) * inverse;
    first -= 1e-9 + 1e-12 * std::abs(first);
    last += 1e-9 + 1e-12 * std::abs(last);
    lo = 0; // the ceiling of first, within [0, Count]
    if (first > top)
    {
      lo = this->Count[axis];
    }
    else if (first > 0.0)
    {
      lo = static_cast<std::int64_t>(first);
      lo += static_cast<double>(lo) < first ? 1 : 0;
    }
    hi = -1; // the floor of last, within [-1, Count - 1]
    if (last >= top)
    {
      hi = this->Count[axis] - 1;
    }
    else if (last >= 0.0)
    {
      hi = static_cast<std::int64_t>(last);
    }
  }

  /// The box of point p: per axis, the node indices {lo_x, hi_x, lo_y, ...} within r.
  void Box(const double* p, std::int64_t box[6]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Range(a, p[a], box[2 * a], box[2 * a + 1]);
    }
  }

  /// The number of nodes in a box, at most MaximumCandidatePairs + 1.
  static std::int64_t Volume(const std::int64_t box[6])
  {
    std::int64_t volume = 1;
    for (int a = 0; a < 3; ++a)
    {
      const std::int64_t lo = box[2 * a], hi = box[2 * a + 1];
      volume = hi < lo ? 0 : std::min(volume * (hi - lo + 1), MaximumCandidatePairs + 1);
    }
    return volume;
  }

  /// The number of nodes in the box of point p.
  std::int64_t BoxVolume(const double* p) const
  {
    std::int64_t box[6];
    this->Box(p, box);
    return Volume(box);
  }

  /// Call visit(node id, node position) for each node in the box of point p.
  template <typename Visit>
  void ForEachBoxNode(const double* p, Visit&& visit) const
  {
    std::int64_t box[6];
    this->Box(p, box);
    this->ForEachNode(box, visit);
  }

  /// Call visit(node id, node position) for each node of `box`.
  template <typename Visit>
  void ForEachNode(const std::int64_t box[6], Visit&& visit) const
  {
    for (std::int64_t l = box[4]; l <= box[5]; ++l)
    {
      for (std::int64_t j = box[2]; j <= box[3]; ++j)
      {
        for (std::int64_t i = box[0]; i <= box[1]; ++i)
        {
          const double x[3] = { this->Spacing[0] * static_cast<double>(i),
            this->Spacing[1] * static_cast<double>(j), this->Spacing[2] * static_cast<double>(l) };
          visit(this->Id(i, j, l), x);
        }
      }
    }
  }

  /**
   * Call visit(node id, squared distance) for each node of `box` within r of point p,
   * in node order, with the bits Within() gives ((dx^2 + dy^2) + dz^2). Boxes of at
   * most 2 nodes an axis (the default radius |h| / 3 always gives those) take their 8
   * corners' distances without data-dependent branches, then visit the set bits of
   * the corners' Within mask only (Corners).
   */
  template <typename Visit>
  void ForEachWithin(const double* p, const std::int64_t box[6], Visit&& visit) const
  {
    Corners corners;
    if (this->GetCorners(p, box, corners))
    {
      corners.ForEach(visit);
      return;
    }
    // More than 2 nodes on an axis (an empty box visits nothing).
    this->ForEachNode(box,
      [&](std::int64_t id, const double* x)
      {
        double d2;
        if (this->Within(p, x, d2))
        {
          visit(id, d2);
        }
      });
  }

  /// A box of at most 2 nodes an axis as its 8 corners j = a + 2 b + 4 c (a, b, c: the
  /// second node on x, y, z): the lowest node's id, the id steps to the second node of
  /// each axis (0 where there is none: that corner repeats the first one at an
  /// infinite distance), each corner's squared distance and a bit j for each within r.
  struct Corners
  {
    std::int64_t Base;
    std::int64_t Step[3];
    double D2[8];
    unsigned Within; ///< bit j: corner j within r
    unsigned Number; ///< the corners within r

    std::int64_t Id(int j) const
    {
      return this->Base + (j & 1) * this->Step[0] + ((j >> 1) & 1) * this->Step[1] +
        ((j >> 2) & 1) * this->Step[2];
    }
    std::int64_t Last() const { return this->Base + this->Step[0] + this->Step[1] + this->Step[2]; }
    /// visit(node id, squared distance) for each corner within r, in corner order (a
    /// point has fewer than one on average at the default radius: a loop over the set
    /// bits, not over 8 corners and a branch each).
    template <typename Visit>
    void ForEach(Visit&& visit) const
    {
      for (unsigned bits = this->Within; bits != 0; bits &= bits - 1)
      {
        const int j = CountTrailingZeros(bits);
        visit(this->Id(j), this->D2[j]);
      }
    }
  };

  /// The corners of `box` around point p (ForEachWithin()); false, `corners` unset,
  /// for an empty box or one of more than 2 nodes on an axis.
  bool GetCorners(const double* p, const std::int64_t box[6], Corners& corners) const
  {
    if (box[1] - box[0] > 1 || box[3] - box[2] > 1 || box[5] - box[4] > 1 || box[1] < box[0] ||
      box[3] < box[2] || box[5] < box[4])
    {
      return false;
    }
    const double r2 = this->Radius * this->Radius;
    double square[3][2];
    const std::int64_t stride[3] = { 1, this->Count[0], this->Count[0] * this->Count[1] };
    for (int a = 0; a < 3; ++a)
    {
      const bool two = box[2 * a + 1] > box[2 * a];
      const double d0 = p[a] - this->Spacing[a] * static_cast<double>(box[2 * a]);
      const double d1 = p[a] - this->Spacing[a] * static_cast<double>(box[2 * a] + (two ? 1 : 0));
      square[a][0] = d0 * d0;
      square[a][1] = two ? d1 * d1 : HUGE_VAL;
      corners.Step[a] = two ? stride[a] : 0;
    }
    corners.Base = this->Id(box[0], box[2], box[4]);
#if defined(__SSE2__)
    // The same sums two corners at a time (x's two nodes in the two lanes), and the
    // comparisons as a mask: IEEE additions in the same order, the same bits.
    const __m128d x = _mm_set_pd(square[0][1], square[0][0]);
    const __m128d xy[2] = { _mm_add_pd(x, _mm_set1_pd(square[1][0])),
      _mm_add_pd(x, _mm_set1_pd(square[1][1])) };
    const __m128d rr = _mm_set1_pd(r2);
    unsigned within = 0;
    for (int q = 0; q < 4; ++q)
    {
      const __m128d d2 = _mm_add_pd(xy[q & 1], _mm_set1_pd(square[2][q >> 1]));
      _mm_storeu_pd(corners.D2 + 2 * q, d2);
      within |= static_cast<unsigned>(_mm_movemask_pd(_mm_cmple_pd(d2, rr))) << (2 * q);
    }
    corners.Within = within;
    corners.Number = 0;
    for (; within != 0; within &= within - 1)
    {
      ++corners.Number;
    }
#else
    corners.Within = 0;
    corners.Number = 0;
    for (int j = 0; j < 8; ++j)
    {
      const double d2 = (square[0][j & 1] + square[1][(j >> 1) & 1]) + square[2][(j >> 2) & 1];
      const unsigned within = d2 <= r2 ? 1u : 0u;
      corners.D2[j] = d2;
      corners.Within |= within << j;
      corners.Number += within;
    }
#endif
    return true;
  }

  /// Whether point p lies within r of node position x, with its squared distance:
  /// (point - node), the expression NeighborSearch uses, so both strategies agree to
  /// the bit.
  bool Within(const double* p, const double* x, double& d2) const
  {
    const double dx = p[0] - x[0];
    const double dy = p[1] - x[1];
    const double dz = p[2] - x[2];
    d2 = dx * dx + dy * dy + dz * dz;
    return d2 <= this->Radius * this->Radius;
  }

  /// The nodes in all the boxes of the points `q`, counted with repetition, at most
  /// BoxVolumeCap.
  std::int64_t TotalBoxVolume(const Coordinates& q) const;

  /**
   * The candidate nodes of the locator strategy, sorted and distinct: the nodes in
   * the points' boxes, or with `byCells` the superset DilatedCells() gives, which a
   * dense cluster occupies few times. False when they exceed MaximumCandidatePairs.
   */
  bool CandidateNodes(const Coordinates& q, bool byCells, Buffer<std::int64_t>& nodes) const;

private:
  using Cell = std::array<std::int64_t, 3>;
  bool BoxNodes(const Coordinates& q, Buffer<std::int64_t>& nodes) const;
  std::vector<Cell> OccupiedCells(const Coordinates& q) const;
  bool DilatedCells(const Coordinates& q, Buffer<std::int64_t>& nodes) const;
  bool DilateAlong(int axis, std::vector<Cell>& cells, std::vector<Cell>& dilated) const;

  double Spacing[3] = { 0.0, 0.0, 0.0 };
  double InverseSpacing[3] = { 0.0, 0.0, 0.0 };
  std::int64_t Count[3] = { 1, 1, 1 }; ///< nodes per axis
  std::int64_t NumberOfNodes = 1;
  double Radius = 0.0;
};

} // namespace detail
} // namespace rbfknn

#endif
