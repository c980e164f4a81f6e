// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGridDecimatePoints.h"

#include "rbfknnDistributed.h"
#include "rbfknnFrame.h"
#include "rbfknnInputPoints.h"
#include "rbfknnNeighborhood.h"
#include "rbfknnOutput.h"
#include "rbfknnPointDataReduction.h"
#include "rbfknnProgress.h"
#include "rbfknnSMPScope.h"
#include "rbfknnSearchCloud.h"

#include "vtkAbstractPointLocator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h> // GetCorners(): SSE2, part of every x86-64
#endif

vtkStandardNewMacro(vtkGridDecimatePoints);

namespace
{
using rbfknn::detail::Buffer;
using rbfknn::detail::Coordinates;
using rbfknn::detail::Neighbor;
using rbfknn::detail::NeighborScratch;
using rbfknn::detail::NeighborSearch;

/// More candidate (point, node) pairs than this is a radius far too large for the
/// grid: each pair costs 8 bytes, so this caps the enumeration at 1 GiB.
constexpr std::int64_t MaximumCandidatePairs = std::int64_t(1) << 27;

/// Boxes holding more than this many nodes per point on average make the binning
/// strategy's point-node pairs redundant (a dense cluster seen by the same nodes over
/// and over): the candidate nodes then come from the occupied grid cells instead.
constexpr std::int64_t DenseBoxes = 32;

/// The binning strategy counts its pairs in 32 bits.
constexpr std::int64_t MaximumBinnedPairs = std::numeric_limits<std::uint32_t>::max();
/// The binning visits each point's box once up to this many points, its pairs kept in
/// a second buffer (0.75-0.8x the time of two visits at 40K and 400K points, on one
/// thread or two; 0.7-0.87x at 4M), and twice beyond, where a second copy of the pairs
/// (16 bytes each, about 13 a point at the default radius) would add half the input's
/// size to the peak.
constexpr vtkIdType StagedPoints = vtkIdType(1) << 20;

/// TotalBoxVolume() counts up to this, above both limits.
constexpr std::int64_t BoxVolumeCap = std::int64_t(1) << 40;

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

/// a * b, or -1 when it overflows int64 (a, b > 0).
std::int64_t CheckedProduct(std::int64_t a, std::int64_t b)
{
  return a > std::numeric_limits<std::int64_t>::max() / b ? -1 : a * b;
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
  bool Define(const double range[3], const int resolution[3])
  {
    std::int64_t total = 1;
    for (int a = 0; a < 3; ++a)
    {
      if (range[a] > 0.0)
      {
        this->Spacing[a] = range[a] / resolution[a];
        this->InverseSpacing[a] = 1.0 / this->Spacing[a];
        this->Count[a] = static_cast<std::int64_t>(resolution[a]) + 1;
      }
      total = total < 0 ? -1 : CheckedProduct(total, this->Count[a]);
    }
    this->NumberOfNodes = total;
    return total > 0;
  }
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
  std::int64_t TotalBoxVolume(const Coordinates& q) const
  {
    const vtkIdType n = static_cast<vtkIdType>(q.size() / 3);
    std::atomic<std::int64_t> boxes{ 0 };
    rbfknn::detail::For(0, n, rbfknn::detail::Grain(n, 10),
      [&](vtkIdType b, vtkIdType e)
      {
        std::int64_t local = 0;
        for (vtkIdType i = b; i < e; ++i)
        {
          local = std::min(local + this->BoxVolume(&q[3 * i]), BoxVolumeCap);
        }
        boxes += local;
      });
    return std::min(boxes.load(), BoxVolumeCap);
  }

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

bool DecimationGrid::CandidateNodes(
  const Coordinates& q, bool byCells, Buffer<std::int64_t>& nodes) const
{
  if (!(byCells ? this->DilatedCells(q, nodes) : this->BoxNodes(q, nodes)))
  {
    return false;
  }
  vtkSMPTools::Sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return true;
}

/// The nodes in each point's box, with repetition; false beyond MaximumCandidatePairs.
bool DecimationGrid::BoxNodes(const Coordinates& q, Buffer<std::int64_t>& nodes) const
{
  const vtkIdType n = static_cast<vtkIdType>(q.size() / 3);
  Buffer<std::int64_t> offsets(n + 1);
  offsets[0] = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets[i + 1] = offsets[i] + this->BoxVolume(&q[3 * i]);
    if (offsets[i + 1] > MaximumCandidatePairs)
    {
      return false;
    }
  }
  nodes.resize(offsets[n]);
  rbfknn::detail::For(0, n, rbfknn::detail::Grain(n, 20),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        std::int64_t* out = nodes.data() + offsets[i];
        this->ForEachBoxNode(&q[3 * i], [&](std::int64_t id, const double*) { *out++ = id; });
      }
    });
  return true;
}

/// The occupied grid cells (cell c spans [h c, h (c + 1)] per axis), each once.
std::vector<DecimationGrid::Cell> DecimationGrid::OccupiedCells(const Coordinates& q) const
{
  const vtkIdType n = static_cast<vtkIdType>(q.size() / 3);
  Buffer<std::int64_t> ids(n); // the node id of each point's cell's lower corner
  rbfknn::detail::For(0, n, rbfknn::detail::Grain(n, 10),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        std::int64_t c[3];
        for (int a = 0; a < 3; ++a)
        {
          const double h = this->Spacing[a];
          const double index = h > 0.0 ? std::floor(q[3 * i + a] / h) : 0.0;
          c[a] = static_cast<std::int64_t>(
            std::max(0.0, std::min(index, static_cast<double>(this->Count[a] - 1))));
        }
        ids[i] = this->Id(c[0], c[1], c[2]);
      }
    });
  vtkSMPTools::Sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<Cell> cells(ids.size());
  for (size_t k = 0; k < ids.size(); ++k)
  {
    cells[k][0] = ids[k] % this->Count[0];
    cells[k][1] = (ids[k] / this->Count[0]) % this->Count[1];
    cells[k][2] = ids[k] / (this->Count[0] * this->Count[1]);
  }
  return cells;
}

/**
 * A superset of the nodes within r of some point, each once, from the occupied
 * cells: a point in cell c lies within r only of nodes c - A .. c + 1 + A along each
 * axis, A = floor(r / h): a node j within r of x has |j h - x| <= r, so
 * c - r / h <= j <= c + 1 + r / h, up to a rounding of x / h far below the 1e-6 added
 * to r / h. Their union is the occupied cells dilated by that range, one axis after
 * the other (DilateAlong()), so its cost is that of its output, however many points
 * share a cell and however far r reaches. False when the union exceeds
 * MaximumCandidatePairs.
 */
bool DecimationGrid::DilatedCells(const Coordinates& q, Buffer<std::int64_t>& nodes) const
{
  std::vector<Cell> cells = this->OccupiedCells(q);
  std::vector<Cell> dilated;
  for (int a = 0; a < 3; ++a)
  {
    if (!this->DilateAlong(a, cells, dilated))
    {
      return false;
    }
    cells.swap(dilated);
  }
  nodes.resize(cells.size());
  for (size_t k = 0; k < cells.size(); ++k)
  {
    nodes[k] = this->Id(cells[k][0], cells[k][1], cells[k][2]);
  }
  return true;
}

/// `dilated` = `cells` dilated along `axis` (see DilatedCells()): each line of cells
/// along the axis merges its ranges [index - reach, index + 1 + reach].
bool DecimationGrid::DilateAlong(
  int axis, std::vector<Cell>& cells, std::vector<Cell>& dilated) const
{
  const int a = axis;
  const std::int64_t last = this->Count[a] - 1;
  const double h = this->Spacing[a];
  const std::int64_t reach = h > 0.0
    ? static_cast<std::int64_t>(
        std::min(std::floor(this->Radius / h + 1e-6), static_cast<double>(last + 1)))
    : 0;
  // Lines along axis a: sorted by the two other axes, then a.
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  vtkSMPTools::Sort(cells.begin(), cells.end(),
    [&](const Cell& x, const Cell& y)
    { return x[b] != y[b] ? x[b] < y[b] : (x[c] != y[c] ? x[c] < y[c] : x[a] < y[a]); });
  dilated.clear();
  auto emit = [&](const Cell& line, std::int64_t lo, std::int64_t hi)
  {
    for (std::int64_t v = lo; v <= hi; ++v)
    {
      dilated.push_back(line);
      dilated.back()[a] = v;
    }
  };
  for (size_t k = 0; k < cells.size();)
  {
    size_t end = k;
    std::int64_t lo = std::max<std::int64_t>(0, cells[k][a] - reach), hi = -1;
    for (; end < cells.size() && cells[end][b] == cells[k][b] && cells[end][c] == cells[k][c];
         ++end)
    {
      const std::int64_t from = std::max<std::int64_t>(0, cells[end][a] - reach);
      const std::int64_t to = std::min(last, cells[end][a] + 1 + reach);
      if (from > hi + 1 && hi >= lo)
      {
        emit(cells[k], lo, hi);
        lo = from;
      }
      hi = std::max(hi, to);
    }
    emit(cells[k], lo, hi);
    if (static_cast<std::int64_t>(dilated.size()) > MaximumCandidatePairs)
    {
      return false;
    }
    k = end;
  }
  return true;
}

/**
 * The points the node stage reads, relative to p_min: a view of double or float
 * coordinates from which p_min is subtracted on reading (the input's own array in a
 * serial run, or the gathered copy, already relative, with a zero origin); their point
 * data and the input tuple of each (null: the identity), and under MPI which of them
 * this rank owns: a node is this rank's when the first point of its support set is
 * (null: every node is).
 */
class StagePoints
{
public:
  StagePoints(const double* xyz, const float* single, vtkIdType n, const double origin[3],
    vtkPointData* data, const vtkIdType* inputIds, const unsigned char* owned)
    : Double(xyz)
    , Single(single)
    , N(n)
    , Origin{ origin[0], origin[1], origin[2] }
    , Data(data)
    , InputIds(inputIds)
    , Owned(owned)
  {
  }
  vtkIdType Size() const { return this->N; }
  /// Point i relative to p_min: (double) p - p_min, the value the copy would hold.
  void Get(vtkIdType i, double q[3]) const
  {
    if (this->Double)
    {
      const double* p = this->Double + 3 * i;
      q[0] = p[0] - this->Origin[0];
      q[1] = p[1] - this->Origin[1];
      q[2] = p[2] - this->Origin[2];
    }
    else
    {
      const float* p = this->Single + 3 * i;
      q[0] = static_cast<double>(p[0]) - this->Origin[0];
      q[1] = static_cast<double>(p[1]) - this->Origin[1];
      q[2] = static_cast<double>(p[2]) - this->Origin[2];
    }
  }
  /// Ask the memory for point i ahead of its use (random reads of the node stage).
  void Prefetch(vtkIdType i) const
  {
    rbfknn::detail::PrefetchRead(this->Double ? static_cast<const void*>(this->Double + 3 * i)
                                              : static_cast<const void*>(this->Single + 3 * i));
  }
  /// The points as one relative copy (made on first use where the view is not one).
  const Coordinates& GetXYZ() const;
  vtkPointData* GetData() const { return this->Data; }
  const vtkIdType* GetInputIds() const { return this->InputIds; }
  bool Mine(vtkIdType first) const { return !this->Owned || this->Owned[first]; }

private:
  const double* Double;
  const float* Single;
  vtkIdType N;
  double Origin[3];
  vtkPointData* Data;
  const vtkIdType* InputIds;
  const unsigned char* Owned;
  mutable Coordinates Copy;
};

const Coordinates& StagePoints::GetXYZ() const
{
  if (this->Copy.empty() && this->N > 0)
  {
    this->Copy.resize(3 * this->N);
    rbfknn::detail::For(0, this->N, rbfknn::detail::Grain(this->N, 3),
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          this->Get(i, &this->Copy[3 * i]);
        }
      });
  }
  return this->Copy;
}

/**
 * What the node stage yields, written straight into the output's arrays: per kept node,
 * in node order, p_min + the mean of L (rounded once to the output type) and |L|.
 */
class Decimation
{
public:
  Decimation(int type, const double origin[3])
    : Origin{ origin[0], origin[1], origin[2] }
    , Points(rbfknn::detail::NewOutputPoints(type, 0))
  {
    this->Support->SetName("SupportCount");
  }
  /// Room for `kept` nodes.
  void Allocate(vtkIdType kept)
  {
    this->Points = rbfknn::detail::NewOutputPoints(this->Points->GetDataType(), kept);
    rbfknn::detail::AllocateLargeArray(this->Support.GetPointer(), 1, kept);
    this->Single = vtkFloatArray::FastDownCast(this->Points->GetData());
    this->Double = vtkDoubleArray::FastDownCast(this->Points->GetData());
  }
  /// Kept node o: its support count and mean (relative to p_min).
  void Set(vtkIdType o, int count, const double mean[3])
  {
    this->Support->SetValue(o, count);
    for (int a = 0; a < 3; ++a)
    {
      if (this->Single)
      {
        this->Single->SetValue(3 * o + a, static_cast<float>(this->Origin[a] + mean[a]));
      }
      else
      {
        this->Double->SetValue(3 * o + a, this->Origin[a] + mean[a]);
      }
    }
  }
  vtkPoints* GetPoints() const { return this->Points; }
  vtkIntArray* GetSupport() const { return this->Support; }

private:
  double Origin[3];
  vtkSmartPointer<vtkPoints> Points; ///< of the output's type (empty until Allocate())
  vtkNew<vtkIntArray> Support;
  vtkFloatArray* Single = nullptr;
  vtkDoubleArray* Double = nullptr;
};

/// The mean of the `count` points a support set names (`point(s)`: its member s),
/// summed in its order.
template <typename Point>
void Mean(int count, Point&& point, double* mean)
{
  double sum[3] = { 0.0, 0.0, 0.0 };
  for (int s = 0; s < count; ++s)
  {
    double q[3];
    point(s, q);
    for (int a = 0; a < 3; ++a)
    {
      sum[a] += q[a];
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    mean[a] = sum[a] / static_cast<double>(count);
  }
}

/// One point within r of one node (BinningStrategy): the node as its offset in its
/// bucket.
struct BinningPair
{
  double Dist2;
  std::uint32_t Id;
  std::uint32_t Node;
};

/**
 * The binning strategy's buffers, kept by the filter from one execution to the next
 * (their capacity is reused: no allocation, no page faults when the cloud does not
 * grow).
 */
struct BinningBuffers
{
  Buffer<std::uint32_t> Counts;      ///< per chunk and bucket: counts, then cursors
  Buffer<std::uint32_t> BucketStart; ///< the first pair of each bucket, and the total
  Buffer<std::uint32_t> KeptBefore;  ///< per bucket: the kept nodes before it
  Buffer<BinningPair> Pairs;
  /// A chunk's pairs in point order, alone on its cache lines: the threads staging
  /// side by side each move their own vector's end at every pair.
  struct alignas(64) StagedChunk
  {
    Buffer<BinningPair> Pairs;
  };
  std::vector<StagedChunk> Staged; ///< per chunk
  /// A kept node's support count and mean, from the selection (staged runs).
  struct NodeMean
  {
    double Mean[3];
    int Count;
  };
  std::vector<Buffer<NodeMean>> Means; ///< per bucket, its kept nodes in node order
};

/**
 * SearchStrategy BINNING: every point is binned to the nodes within r of it, with its
 * exact distance, by a counting sort on buckets of consecutive node ids (two passes
 * over the points, threaded over chunks of points); each bucket is then ordered by
 * node and each node keeps its k nearest by (distance, id), with std::nth_element and
 * a sort of those k only (threaded over buckets). No search structure and no
 * comparison sort of the whole pair list. The pairs of a node may arrive in any
 * order: (distance, id) is a total order, so the output does not depend on threads.
 */
class BinningStrategy
{
public:
  BinningStrategy(vtkGridDecimatePoints* filter, const DecimationGrid& grid,
    const StagePoints& points, int k, int minimumSupport, BinningBuffers& buffers)
    : Filter(filter)
    , Grid(grid)
    , Points(points)
    , K(k)
    , MinimumSupport(minimumSupport)
    , Counts(buffers.Counts)
    , BucketStart(buffers.BucketStart)
    , KeptBefore(buffers.KeptBefore)
    , Pairs(buffers.Pairs)
    , Staged(buffers.Staged)
    , Means(buffers.Means)
  {
  }

  /// Steps 3-5 of Documentation/Algorithm.md; the reduced point data go to `outPD`.
  /// False, having done nothing else, when the points do not fit the strategy: their
  /// boxes hold more than DenseBoxes nodes a point in all (a dense cluster: the pairs
  /// are redundant) or more than 32-bit counts, or ids or node offsets need more bits.
  bool Run(vtkPointData* outPD, Decimation& result)
  {
    const vtkIdType n = this->Points.Size();
    if (n > MaximumBinnedPairs || BucketShift(this->Grid, n) > 32)
    {
      return false;
    }
    this->ChooseBuckets();
    const std::int64_t limit = std::min<std::int64_t>(DenseBoxes * n, MaximumBinnedPairs);
    // Up to StagedPoints points (and node ids of 32 bits), the point boxes are visited
    // once, their pairs kept in point order by chunk, then moved to their buckets;
    // beyond, twice (a count, then the write), with no second copy of the pairs.
    const bool staged = n <= StagedPoints &&
      this->Grid.GetNumberOfNodes() <= std::int64_t(std::numeric_limits<std::uint32_t>::max());
    if (!(staged ? this->StagePairs(limit) : this->CountPairs(limit)))
    {
      return false;
    }
    // Staged runs may compute the means as they select (SelectSupports()); beyond,
    // WriteNodes() does, with no buffer of means.
    this->MeansSelected = staged;
    // Progress (and the abort check) between the stages too, on the calling thread.
    this->Filter->UpdateProgress(0.15);
    if (staged)
    {
      this->MoveStagedPairs();
    }
    else
    {
      this->WritePairs();
    }
    if (this->Filter->CheckAbort())
    {
      return true; // Execute() leaves an empty output
    }
    this->Filter->UpdateProgress(0.3);
    if (this->SelectSupports()) // else aborted, as above
    {
      this->WriteNodes(outPD, result);
    }
    return true;
  }

  /// The point-node pairs tested (GetNumberOfCandidatesExamined()).
  vtkTypeInt64 GetExamined() const { return this->Examined; }

private:
  using Pair = BinningPair;
  /// Shift such that the buckets of 2^Shift node ids are about n / 4096 (at most
  /// 1024): few enough that writing the pairs into them streams through the cache and
  /// the TLB, small enough that each bucket's pairs are then ordered by node in cache.
  static int BucketShift(const DecimationGrid& grid, vtkIdType n)
  {
    const std::int64_t target = std::min<std::int64_t>(1024, std::max<std::int64_t>(1, n / 4096));
    const std::int64_t last = grid.GetNumberOfNodes() - 1;
    int shift = 0;
    while ((last >> shift) + 1 > target)
    {
      ++shift;
    }
    return shift;
  }

  static bool Nearer(const Pair& a, const Pair& b)
  {
    return a.Dist2 < b.Dist2 || (a.Dist2 == b.Dist2 && a.Id < b.Id);
  }

  static bool ByNode(const Pair& a, const Pair& b) { return a.Node < b.Node; }

  /// Sort the pairs [first, last) by `less`: an insertion sort in place for the few of
  /// a node or a sub-bucket (at most k = 25 nearest by default; std::sort's call and
  /// set-up cost more than the sort), std::sort beyond.
  template <typename Less>
  static void SortPairs(Pair* first, Pair* last, Less less)
  {
    if (last - first > 32)
    {
      std::sort(first, last, less);
      return;
    }
    for (Pair* p = first + 1; p < last; ++p)
    {
      const Pair pair = *p;
      Pair* q = p;
      for (; q > first && less(pair, *(q - 1)); --q)
      {
        *q = *(q - 1);
      }
      *q = pair;
    }
  }

  /// Buckets of 2^Shift consecutive node ids (BucketShift()), each ordered by node in
  /// OrderByNode(). Chunks of points of at least 32768 (a millisecond of work: one
  /// chunk, on the calling thread, for a small cloud; see Grain() in rbfknnProgress.h),
  /// up to 8 a thread, which the threads take as they come free (one on one thread).
  /// With one chunk a thread, the count of a 4M-point decimation at 400^3 took 55 ms on
  /// one of this project's two cores and 70 on the other (which one varied from run to
  /// run, on a cloud in random order: the cores differed, not the halves); with 16
  /// chunks, 61-63 ms. A bucket holds its chunks' pairs chunk after chunk, in point
  /// order whatever the chunks: same output.
  void ChooseBuckets()
  {
    const vtkIdType n = this->Points.Size();
    this->Shift = BucketShift(this->Grid, n);
    this->NumberOfBuckets = ((this->Grid.GetNumberOfNodes() - 1) >> this->Shift) + 1;
    this->Mask = (std::int64_t(1) << this->Shift) - 1;
    this->Chunks = rbfknn::detail::ChunkCount(n, 32768, 8);
  }

  /// The distance between two chunks' rows of Counts: a cache line more than a row, so
  /// that two threads never write to the same line (a few buckets share one otherwise).
  std::int64_t CountStride() const { return this->NumberOfBuckets + 64 / sizeof(std::uint32_t); }

  /// The points [first, last) of chunk c.
  void ChunkRange(vtkIdType c, vtkIdType& first, vtkIdType& last) const
  {
    const vtkIdType n = this->Points.Size();
    first = n * c / this->Chunks;
    last = n * (c + 1) / this->Chunks;
  }

  /**
   * The visit of the point boxes that CountPairs() and StagePairs() share, threaded
   * over the chunks: chunk c's row of Counts zeroed, start(c), then
   * visit(c, row, i, p, box) for each of its points while the box nodes (the pairs
   * tested) stay within `limit`. False as soon as they exceed it; else Examined counts
   * them and Counts become offsets (Offsets()).
   */
  template <typename Start, typename Visit>
  bool VisitBoxes(std::int64_t limit, Start&& start, Visit&& visit)
  {
    const std::int64_t nb = this->NumberOfBuckets;
    const std::int64_t stride = this->CountStride();
    this->Counts.resize(this->Chunks * stride);
    std::atomic<std::int64_t> tested{ 0 };
    rbfknn::detail::For(0, this->Chunks, 1,
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          std::uint32_t* row = this->Counts.data() + c * stride;
          std::fill_n(row, nb, 0u);
          start(c);
          vtkIdType first, last;
          this->ChunkRange(c, first, last);
          std::int64_t local = 0;
          for (vtkIdType i = first; i < last && local <= limit; ++i)
          {
            double p[3];
            this->Points.Get(i, p);
            std::int64_t box[6];
            this->Grid.Box(p, box);
            local += DecimationGrid::Volume(box);
            if (local <= limit)
            {
              visit(c, row, i, p, box);
            }
          }
          tested += local;
        }
      });
    if (tested.load() > limit)
    {
      return false;
    }
    this->Examined += tested.load();
    this->Offsets();
    return true;
  }

  /**
   * Counts[c * CountStride() + b]: the pairs of chunk c in bucket b; then their
   * offsets, bucket after bucket, chunk after chunk within a bucket. False as soon as
   * the box nodes (the pairs tested) exceed `limit`.
   */
  bool CountPairs(std::int64_t limit)
  {
    return this->VisitBoxes(
      limit, [](vtkIdType) {},
      [&](vtkIdType, std::uint32_t* row, vtkIdType, const double* p, const std::int64_t* box)
      {
        const auto count = [&](std::int64_t id, double) { ++row[id >> this->Shift]; };
        DecimationGrid::Corners corners;
        if (!this->Grid.GetCorners(p, box, corners))
        {
          this->Grid.ForEachWithin(p, box, count);
        }
        else if ((corners.Base >> this->Shift) == (corners.Last() >> this->Shift))
        {
          // The common case: all 8 corners in one bucket.
          row[corners.Base >> this->Shift] += corners.Number;
        }
        else
        {
          corners.ForEach(count);
        }
      });
  }

  /// Counts (the pairs of each chunk in each bucket) to each chunk's first offset in
  /// each bucket, bucket after bucket, chunk after chunk within a bucket; BucketStart.
  void Offsets()
  {
    const std::int64_t nb = this->NumberOfBuckets;
    const std::int64_t stride = this->CountStride();
    this->BucketStart.resize(nb + 1);
    std::uint32_t running = 0;
    for (std::int64_t b = 0; b < nb; ++b)
    {
      this->BucketStart[b] = running;
      for (vtkIdType c = 0; c < this->Chunks; ++c)
      {
        const std::uint32_t count = this->Counts[c * stride + b];
        this->Counts[c * stride + b] = running;
        running += count;
      }
    }
    this->BucketStart[nb] = running;
  }

  /**
   * CountPairs() and the pairs themselves, in one visit of each point's box: chunk c's
   * pairs in point order into Staged[c] (Node the whole node id), counted by bucket.
   * False as soon as the box nodes exceed `limit`.
   */
  bool StagePairs(std::int64_t limit)
  {
    this->Staged.resize(this->Chunks);
    return this->VisitBoxes(
      limit, [&](vtkIdType c) { this->Staged[c].Pairs.clear(); },
      [&](vtkIdType c, std::uint32_t* row, vtkIdType i, const double* p, const std::int64_t* box)
      {
        Buffer<Pair>& staged = this->Staged[c].Pairs;
        this->Grid.ForEachWithin(p, box,
          [&](std::int64_t id, double d2)
          {
            ++row[id >> this->Shift];
            staged.push_back(
              Pair{ d2, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(id) });
          });
      });
  }

  /// The staged pairs at their chunk's cursors in their buckets, as WritePairs() puts
  /// them (the same order).
  void MoveStagedPairs()
  {
    const std::int64_t stride = this->CountStride();
    this->Pairs.resize(this->BucketStart[this->NumberOfBuckets]);
    rbfknn::detail::For(0, this->Chunks, 1,
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          std::uint32_t* cursor = this->Counts.data() + c * stride;
          for (const Pair& pair : this->Staged[c].Pairs)
          {
            this->Pairs[cursor[pair.Node >> this->Shift]++] =
              Pair{ pair.Dist2, pair.Id, static_cast<std::uint32_t>(pair.Node & this->Mask) };
          }
        }
      });
  }

  /// Each pair at its chunk's cursor in its bucket.
  void WritePairs()
  {
    const std::int64_t stride = this->CountStride();
    this->Pairs.resize(this->BucketStart[this->NumberOfBuckets]);
    rbfknn::detail::For(0, this->Chunks, 1,
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          std::uint32_t* cursor = this->Counts.data() + c * stride;
          vtkIdType first, last;
          this->ChunkRange(c, first, last);
          for (vtkIdType i = first; i < last; ++i)
          {
            double p[3];
            this->Points.Get(i, p);
            std::int64_t box[6];
            this->Grid.Box(p, box);
            this->Grid.ForEachWithin(p, box,
              [&](std::int64_t id, double d2)
              {
                this->Pairs[cursor[id >> this->Shift]++] = Pair{ d2, static_cast<std::uint32_t>(i),
                  static_cast<std::uint32_t>(id & this->Mask) };
              });
          }
        }
      });
  }

  /// Call visit(first, size) for each node's run of pairs in bucket b (ordered by node).
  template <typename Visit>
  void ForEachRun(std::int64_t b, Visit&& visit) const
  {
    const std::int64_t end = this->BucketStart[b + 1];
    for (std::int64_t p = this->BucketStart[b]; p < end;)
    {
      std::int64_t e = p + 1;
      while (e < end && this->Pairs[e].Node == this->Pairs[p].Node)
      {
        ++e;
      }
      visit(p, e - p);
      p = e;
    }
  }

  /// Call visit(first, size) for each run of bucket b once SelectSupports() has marked
  /// them: a jump from run to run, no comparison of nodes.
  template <typename Visit>
  void ForEachSelectedRun(std::int64_t b, Visit&& visit) const
  {
    const std::int64_t end = this->BucketStart[b + 1];
    for (std::int64_t p = this->BucketStart[b]; p < end; p += this->Pairs[p].Node)
    {
      visit(p, static_cast<std::int64_t>(this->Pairs[p].Node));
    }
  }

  /// Whether the run at `first` with `size` pairs (its k nearest first) gives a point.
  bool Kept(std::int64_t first, std::int64_t size) const
  {
    return std::min<std::int64_t>(size, this->K) >= this->MinimumSupport &&
      this->Points.Mine(this->Pairs[first].Id);
  }

  /// The scratch of OrderByNode(): the bucket by part, the part and sub-bucket counts.
  struct OrderScratch
  {
    std::vector<Pair> Copy;
    std::vector<std::uint32_t> PartCounts;
    std::vector<std::uint32_t> Counts;
  };

  /// A counting sort of the `size` pairs at `from` into `to` by key(pair), in
  /// [0, keys): `counts` ends as the end of each key's run in `to`.
  template <typename Key>
  static void CountingSort(const Pair* from, std::uint32_t size, Pair* to, std::uint32_t keys,
    Key&& key, std::vector<std::uint32_t>& counts)
  {
    counts.assign(keys + 1, 0);
    for (std::uint32_t p = 0; p < size; ++p)
    {
      ++counts[key(from[p]) + 1];
    }
    for (std::uint32_t s = 0; s < keys; ++s)
    {
      counts[s + 1] += counts[s];
    }
    for (std::uint32_t p = 0; p < size; ++p)
    {
      to[counts[key(from[p])]++] = from[p];
    }
  }

  /// The bits of a sub-bucket's counts in a part of a bucket (see OrderByNode()).
  static constexpr int PartSubBits = 14;

  /**
   * Order the pairs of bucket b by node: a counting sort by sub-bucket, then a sort of
   * each sub-bucket that holds more than one pair. The bucket has about as many
   * sub-buckets as pairs (one node each at most): with a fixed 2^14 of them, a bucket of
   * 75,000 pairs (50M points at 400^3) held 4.6 pairs a sub-bucket, nearly every one a
   * sort, and the selection took 1.5x its time a point at 4M; with one node a
   * sub-bucket, 0.6x that. Up to 2^PartSubBits sub-buckets, one counting sort from a
   * copy into place; beyond, first by part of 2^PartSubBits sub-buckets into the copy,
   * then each part into place, its counts and its pairs within a core's second-level
   * cache. Any order of a node's pairs gives the same output (SelectSupports()).
   */
  void OrderByNode(std::int64_t b, OrderScratch& scratch)
  {
    Pair* first = this->Pairs.data() + this->BucketStart[b];
    const std::uint32_t size = this->BucketStart[b + 1] - this->BucketStart[b];
    if (this->Shift == 0 || size < 2)
    {
      return;
    }
    int subBits = std::min(this->Shift, PartSubBits);
    while (subBits < this->Shift && (std::uint32_t(1) << subBits) < size)
    {
      ++subBits;
    }
    const int fine = this->Shift - subBits;         // the bits of a node in its sub-bucket
    const int low = std::min(subBits, PartSubBits); // the bits of a sub-bucket in its part
    const std::uint32_t parts = std::uint32_t(1) << (subBits - low);
    scratch.Copy.resize(size);
    if (parts == 1)
    {
      std::copy(first, first + size, scratch.Copy.data());
      scratch.PartCounts.assign(1, size);
    }
    else
    {
      const int partShift = fine + low;
      CountingSort(
        first, size, scratch.Copy.data(), parts,
        [&](const Pair& pair) { return pair.Node >> partShift; }, scratch.PartCounts);
    }
    // PartCounts[q] is now the end of part q in the copy.
    const std::uint32_t subBuckets = std::uint32_t(1) << low;
    const std::uint32_t subMask = subBuckets - 1;
    for (std::uint32_t q = 0, begin = 0; q < parts; begin = scratch.PartCounts[q++])
    {
      const std::uint32_t end = scratch.PartCounts[q];
      Pair* part = first + begin;
      if (end - begin < 2)
      {
        std::copy(scratch.Copy.data() + begin, scratch.Copy.data() + end, part);
        continue;
      }
      CountingSort(
        scratch.Copy.data() + begin, end - begin, part, subBuckets,
        [&](const Pair& pair) { return (pair.Node >> fine) & subMask; }, scratch.Counts);
      // Counts[s] is now the end of sub-bucket s in the part.
      for (std::uint32_t s = 0, at = 0; fine > 0 && s < subBuckets; at = scratch.Counts[s++])
      {
        if (scratch.Counts[s] - at > 1)
        {
          SortPairs(part + at, part + scratch.Counts[s], ByNode);
        }
      }
    }
  }

  /// Order each bucket by node and put each node's k nearest first, in NNSearch order,
  /// the first pair's Node then the run's size (ForEachSelectedRun()); KeptBefore[b]:
  /// the kept nodes of the buckets before b. Where MeansSelected and the bucket holds
  /// DenseRuns pairs or more a kept node, also the means of its kept nodes (HasMeans()).
  /// Progress over [0.3, 0.6]; false on an abort.
  bool SelectSupports()
  {
    const std::int64_t nb = this->NumberOfBuckets;
    this->KeptBefore.resize(nb + 1);
    this->KeptBefore[0] = 0;
    vtkSMPThreadLocal<OrderScratch> order;
    if (this->MeansSelected)
    {
      this->Means.resize(nb);
    }
    const bool done = rbfknn::detail::ForWithProgress(
      this->Filter, nb, 0.3, 0.3,
      [&](std::int64_t b0, std::int64_t b1)
      {
        for (std::int64_t b = b0; b < b1; ++b)
        {
          this->OrderByNode(b, order.Local());
          std::uint32_t kept = 0;
          this->ForEachRun(b,
            [&](std::int64_t p, std::int64_t size)
            {
              Pair* run = this->Pairs.data() + p;
              const std::int64_t k = std::min<std::int64_t>(size, this->K);
              if (size > k)
              {
                std::nth_element(run, run + k - 1, run + size, Nearer);
              }
              SortPairs(run, run + k, Nearer); // a total order: one result
              kept += this->Kept(p, size) ? 1 : 0;
              // The node is no longer needed, the run's size is (ForEachSelectedRun()).
              run[0].Node = static_cast<std::uint32_t>(size);
            });
          if (this->MeansSelected)
          {
            const std::uint32_t pairs = this->BucketStart[b + 1] - this->BucketStart[b];
            this->Means[b].clear();
            if (std::uint64_t(pairs) >= std::uint64_t(DenseRuns) * kept)
            {
              this->BucketMeans(b, this->Means[b]);
            }
          }
          this->KeptBefore[b + 1] = kept;
        }
      },
      16); // 16 buckets (about 65,536 points) or more a chunk
    for (std::int64_t b = 0; done && b < nb; ++b)
    {
      this->KeptBefore[b + 1] += this->KeptBefore[b];
    }
    return done;
  }

  /**
   * The pairs a kept node a bucket must hold (on average) for SelectSupports() to take
   * the bucket's means: then a node's pairs are many, read once instead of twice and on
   * the core that has them in its cache (400,000 points at 50^3, 160 pairs a kept node,
   * on 2 threads: select and means 4.0 against 4.7 ms). Where the nodes hold few (a
   * fine grid) that gains nothing (at 400^3, 2 pairs a kept node: 0.98-1.0x the time)
   * and the buffer of means costs 32 bytes a kept node (a peak of 33 against 22 MiB).
   */
  static constexpr std::uint32_t DenseRuns = 8;

  /// Whether SelectSupports() took the means of bucket b's kept nodes (Means[b]).
  bool HasMeans(std::int64_t b) const
  {
    return this->MeansSelected &&
      this->Means[b].size() == this->KeptBefore[b + 1] - this->KeptBefore[b];
  }

  /// The kept nodes ahead of the one whose mean is taken whose points are prefetched
  /// (the points are read in the order of the pairs, random in the cloud).
  static constexpr int MeanAhead = 4;

  /// Ask the memory for the `count` points of the selected run at `run`.
  void PrefetchRun(const Pair* run, std::int64_t count) const
  {
    for (std::int64_t s = 0; s < count; ++s)
    {
      this->Points.Prefetch(run[s].Id);
    }
  }

  /// The mean of the `count` points of the selected run at `run`, summed in its order.
  void RunMean(const Pair* run, int count, double mean[3]) const
  {
    Mean(
      count, [&](int s, double q[3]) { this->Points.Get(run[s].Id, q); }, mean);
  }

  /// The support count and mean of each kept node of bucket b, once selected, into
  /// `means`, while the bucket's pairs are still in this core's cache; the points of
  /// the kept nodes MeanAhead ahead are prefetched.
  void BucketMeans(std::int64_t b, Buffer<BinningBuffers::NodeMean>& means) const
  {
    const Pair* pairs = this->Pairs.data();
    const std::int64_t end = this->BucketStart[b + 1];
    const auto nextKept = [&](std::int64_t& p)
    {
      while (p < end && !this->Kept(p, pairs[p].Node))
      {
        p += pairs[p].Node;
      }
    };
    const auto prefetch = [&](std::int64_t& p)
    {
      this->PrefetchRun(pairs + p, std::min<std::int64_t>(pairs[p].Node, this->K));
      p += pairs[p].Node;
      nextKept(p);
    };
    means.clear();
    std::int64_t p = this->BucketStart[b];
    nextKept(p);
    std::int64_t q = p; // the prefetch's cursor, MeanAhead kept nodes before p
    for (int a = 0; a < MeanAhead && q < end; ++a)
    {
      prefetch(q);
    }
    for (; p < end; p += pairs[p].Node, nextKept(p))
    {
      if (q < end)
      {
        prefetch(q);
      }
      BinningBuffers::NodeMean node;
      node.Count = static_cast<int>(std::min<std::int64_t>(pairs[p].Node, this->K));
      this->RunMean(pairs + p, node.Count, node.Mean);
      means.push_back(node);
    }
  }

  /// A kept node's support (its first pair and count) and output id.
  struct KeptRun
  {
    std::int64_t First;
    int Count;
    vtkIdType Output;
    bool HasMean; ///< its mean in Means (HasMeans())
  };

  /// Call flush(runs) with the kept nodes of the buckets in [b0, b1) that `wanted`
  /// accepts, a block at a time.
  template <typename Wanted, typename Flush>
  void ForEachKeptBlock(std::int64_t b0, std::int64_t b1, std::vector<KeptRun>& runs,
    Wanted&& wanted, Flush&& flush) const
  {
    const size_t block = 256;
    runs.clear();
    for (std::int64_t b = b0; b < b1; ++b)
    {
      vtkIdType o = this->KeptBefore[b];
      const bool hasMean = this->HasMeans(b);
      if (wanted(b))
      {
        this->ForEachSelectedRun(b,
          [&](std::int64_t p, std::int64_t size)
          {
            if (this->Kept(p, size))
            {
              runs.push_back(KeptRun{
                p, static_cast<int>(std::min<std::int64_t>(size, this->K)), o++, hasMean });
            }
          });
      }
      if (runs.size() >= block || b + 1 == b1)
      {
        flush(runs);
        runs.clear();
      }
    }
  }

  /// The support count, mean and point data of every kept node, in node order, into
  /// `result` and `outPD`; progress over [0.6, 1]. The points are read in the order of
  /// the pairs (random in the cloud), so those of the nodes a few ahead are prefetched.
  void WriteNodes(vtkPointData* outPD, Decimation& result)
  {
    const vtkIdType kept = this->KeptBefore[this->NumberOfBuckets];
    result.Allocate(kept);
    std::unique_ptr<rbfknn::detail::PointDataReduction> reduction;
    if (this->Points.GetData()->GetNumberOfArrays() > 0 && kept > 0)
    {
      reduction.reset(new rbfknn::detail::PointDataReduction(
        this->Points.GetData(), outPD, kept, this->Points.GetInputIds()));
    }
    struct Scratch
    {
      std::vector<KeptRun> Runs;
      std::vector<Neighbor> Support;
    };
    vtkSMPThreadLocal<Scratch> scratch;
    const auto write = [&](const std::vector<KeptRun>& runs, std::vector<Neighbor>& support)
    {
      for (size_t r = 0; r < runs.size(); ++r)
      {
        const size_t a = r + MeanAhead;
        if (a < runs.size() && !runs[a].HasMean)
        {
          this->PrefetchRun(this->Pairs.data() + runs[a].First, runs[a].Count);
        }
        const Pair* pairs = this->Pairs.data() + runs[r].First;
        const int count = runs[r].Count;
        if (!runs[r].HasMean)
        {
          double mean[3];
          this->RunMean(pairs, count, mean);
          result.Set(runs[r].Output, count, mean);
        }
        if (reduction)
        {
          support.resize(count);
          for (int s = 0; s < count; ++s)
          {
            support[s] = Neighbor{ pairs[s].Dist2, pairs[s].Id, pairs[s].Id };
          }
          reduction->Reduce(support.data(), count, runs[r].Output);
        }
      }
    };
    rbfknn::detail::ForWithProgress(
      this->Filter, this->NumberOfBuckets, 0.6, 0.4,
      [&](vtkIdType b0, vtkIdType b1)
      {
        for (vtkIdType b = b0; b < b1; ++b)
        {
          if (!this->HasMeans(b))
          {
            continue;
          }
          vtkIdType o = this->KeptBefore[b];
          for (const BinningBuffers::NodeMean& node : this->Means[b])
          {
            result.Set(o++, node.Count, node.Mean);
          }
        }
        // The nodes whose means are not taken yet, and with point data all of them.
        Scratch& local = scratch.Local();
        this->ForEachKeptBlock(
          b0, b1, local.Runs, [&](std::int64_t b) { return reduction || !this->HasMeans(b); },
          [&](const std::vector<KeptRun>& runs) { write(runs, local.Support); });
      },
      16);
    if (reduction && !this->Filter->GetAbortOutput())
    {
      reduction->Finish();
    }
  }

  vtkGridDecimatePoints* Filter;
  const DecimationGrid& Grid;
  const StagePoints& Points;
  int K;
  int MinimumSupport;
  vtkTypeInt64 Examined = 0;
  int Shift = 0;
  std::int64_t Mask = 0; ///< 2^Shift - 1
  std::int64_t NumberOfBuckets = 1;
  vtkIdType Chunks = 1;
  Buffer<std::uint32_t>& Counts;
  Buffer<std::uint32_t>& BucketStart;
  Buffer<std::uint32_t>& KeptBefore;
  Buffer<Pair>& Pairs;
  std::vector<BinningBuffers::StagedChunk>& Staged;
  std::vector<Buffer<BinningBuffers::NodeMean>>& Means;
  bool MeansSelected = false; ///< SelectSupports() may take means (staged runs)
};

/**
 * SearchStrategy LOCATOR (and the binning's dense-cluster fallback): each candidate
 * node (DecimationGrid::CandidateNodes()) queries NNSearch through a locator of the
 * prototype's class built on a copy of the points sorted for locality. Two passes:
 * the support count and mean of every candidate, then the point data of the kept
 * ones, over the same support sets.
 */
class LocatorStrategy
{
public:
  LocatorStrategy(vtkGridDecimatePoints* filter, const DecimationGrid& grid,
    const StagePoints& points, int k, int minimumSupport, vtkAbstractPointLocator* prototype)
    : Filter(filter)
    , Grid(grid)
    , Points(points)
    , K(k)
    , MinimumSupport(minimumSupport)
    , Cloud(rbfknn::detail::MakeSearchCloud(points.GetXYZ(), prototype, true))
    , Search(this->Cloud.Pieces, this->Cloud.LocationXYZ(), this->Cloud.LocationStart(),
        this->Cloud.Sorted.Order.data(), grid.GetRadius(), k)
  {
  }

  /// Steps 3-5 of Documentation/Algorithm.md on `nodes`, into `result`; point data to
  /// `outPD`.
  void Run(const Buffer<std::int64_t>& nodes, vtkPointData* outPD, Decimation& result)
  {
    const bool withArrays = this->Points.GetData()->GetNumberOfArrays() > 0;
    std::vector<vtkIdType> outputIds;
    const vtkIdType kept = this->Means(nodes, withArrays ? 0.6 : 1.0, result, outputIds);
    if (withArrays && kept > 0 && !this->Filter->GetAbortOutput())
    {
      rbfknn::detail::PointDataReduction reduction(
        this->Points.GetData(), outPD, kept, this->Points.GetInputIds());
      this->ForEachSupport(
        nodes, 0.6, 0.4, [&](vtkIdType c) { return outputIds[c] >= 0; },
        [&](vtkIdType c, const std::vector<Neighbor>& neighbors)
        { reduction.Reduce(neighbors.data(), static_cast<int>(neighbors.size()), outputIds[c]); });
      if (!this->Filter->GetAbortOutput())
      {
        reduction.Finish();
      }
    }
  }

  /// The candidates the searches examined (GetNumberOfCandidatesExamined()).
  vtkTypeInt64 GetExamined()
  {
    vtkTypeInt64 examined = 0;
    for (const NeighborScratch& local : this->Scratch)
    {
      examined += local.Examined;
    }
    return examined;
  }

private:
  /// Pass 1: every candidate's support set, its size and mean; the kept ones into
  /// `result` in node order, outputIds[c] their output id (-1: dropped). Returns the
  /// number kept.
  vtkIdType Means(const Buffer<std::int64_t>& nodes, double span, Decimation& result,
    std::vector<vtkIdType>& outputIds)
  {
    const vtkIdType candidates = static_cast<vtkIdType>(nodes.size());
    const Coordinates& sorted = this->Cloud.Sorted.XYZ;
    std::vector<int> support(candidates, 0);
    std::vector<double> means(3 * candidates, 0.0);
    this->ForEachSupport(
      nodes, 0.0, span, [](vtkIdType) { return true; },
      [&](vtkIdType c, const std::vector<Neighbor>& neighbors)
      {
        support[c] = neighbors.empty() || !this->Points.Mine(neighbors.front().Id)
          ? 0
          : static_cast<int>(neighbors.size());
        if (support[c] >= this->MinimumSupport)
        {
          Mean(
            support[c],
            [&](int m, double q[3]) { std::copy_n(&sorted[3 * neighbors[m].Slot], 3, q); },
            &means[3 * c]);
        }
      });
    if (this->Filter->GetAbortOutput())
    {
      return 0;
    }
    outputIds.assign(candidates, -1);
    vtkIdType kept = 0;
    for (vtkIdType c = 0; c < candidates; ++c)
    {
      outputIds[c] = support[c] >= this->MinimumSupport ? kept++ : -1;
    }
    result.Allocate(kept);
    for (vtkIdType c = 0; c < candidates; ++c)
    {
      if (outputIds[c] >= 0)
      {
        result.Set(outputIds[c], support[c], &means[3 * c]);
      }
    }
    return kept;
  }

  /// The support set of every candidate that `wanted` accepts, handed to `visit`, on
  /// all threads, with progress over [begin, begin + span].
  template <typename Wanted, typename Visit>
  void ForEachSupport(
    const Buffer<std::int64_t>& nodes, double begin, double span, Wanted&& wanted, Visit&& visit)
  {
    const rbfknn::detail::SortedCloud& sorted = this->Cloud.Sorted;
    rbfknn::detail::ForWithProgress(this->Filter, static_cast<vtkIdType>(nodes.size()), begin, span,
      [&](vtkIdType b, vtkIdType e)
      {
        NeighborScratch& neighbors = this->Scratch.Local();
        for (vtkIdType c = b; c < e; ++c)
        {
          if (!wanted(c))
          {
            continue;
          }
          double x[3];
          this->Grid.Node(nodes[c], x);
          if (c == b || nodes[c] != nodes[c - 1] + 1)
          {
            // A new line of nodes: the points near it in Morton order bound its k-th
            // distance (NeighborSearch::BoundGuess).
            const vtkIdType at = sorted.Locate(x);
            const vtkIdType first = std::max<vtkIdType>(0, at - this->K);
            const vtkIdType last = std::min<vtkIdType>(sorted.Order.size(), at + this->K);
            this->Search.BoundGuess(x, &sorted.XYZ[3 * first], last - first, neighbors);
          }
          this->Search.Find(x, neighbors);
          visit(c, neighbors.Neighbors);
        }
      });
  }

  vtkGridDecimatePoints* Filter;
  const DecimationGrid& Grid;
  const StagePoints& Points;
  int K;
  int MinimumSupport;
  const rbfknn::detail::SearchCloud Cloud;
  const NeighborSearch Search;
  vtkSMPThreadLocal<NeighborScratch> Scratch;
};

/**
 * The input points as the filter reads them: in place where it can (a serial run with
 * the Binning strategy and a radius that needs no density estimate, on finite float or
 * double coordinates: no copy of the cloud at all), else the double copy of the finite
 * points GatherInputPoints() makes. Either way the bounds of the points.
 */
struct InputCloud
{
  rbfknn::detail::PointBuffer Copy;
  const double* Double = nullptr; ///< in place: the input's coordinates
  const float* Single = nullptr;
  vtkIdType InPlaceSize = 0;
  double Lo[3] = { 0.0, 0.0, 0.0 };
  double Hi[3] = { 0.0, 0.0, 0.0 };

  bool InPlace() const { return this->Double || this->Single; }
  vtkIdType Size() const { return this->InPlace() ? this->InPlaceSize : this->Copy.Size(); }

  void Read(vtkGridDecimatePoints* self, vtkPointSet* input, bool serial)
  {
    vtkDataArray* data = input->GetPoints() ? input->GetPoints()->GetData() : nullptr;
    const bool eligible = serial && data &&
      self->GetSearchStrategy() == vtkGridDecimatePoints::BINNING &&
      !(self->GetRadius() <= 0.0 && self->GetRadiusMode() == vtkGridDecimatePoints::DENSITY_RADIUS);
    const vtkIdType n = data ? data->GetNumberOfTuples() : 0;
    if (auto* d = eligible ? vtkDoubleArray::FastDownCast(data) : nullptr)
    {
      this->Double = rbfknn::detail::PointBounds(d->GetPointer(0), n, this->Lo, this->Hi)
        ? d->GetPointer(0)
        : nullptr;
    }
    else if (auto* f = eligible ? vtkFloatArray::FastDownCast(data) : nullptr)
    {
      this->Single = rbfknn::detail::PointBounds(f->GetPointer(0), n, this->Lo, this->Hi)
        ? f->GetPointer(0)
        : nullptr;
    }
    this->InPlaceSize = this->InPlace() ? n : 0;
    if (!this->InPlace())
    {
      rbfknn::detail::GatherInputPoints(self, input, this->Copy);
      rbfknn::detail::PointBounds(this->Copy.XYZ.data(), this->Copy.Size(), this->Lo, this->Hi);
    }
  }
};

/**
 * Steps 1-3 of Documentation/Algorithm.md, global under MPI: p_min into `origin`, the
 * spacing and node counts (64-bit, checked) and the radius into `grid`. False, with
 * an error, when the box's squared extent or the node count overflows.
 */
bool DefineGrid(vtkGridDecimatePoints* self, const InputCloud& input,
  const rbfknn::detail::Distributed& distributed, const std::vector<vtkIdType>& globalIds,
  DecimationGrid& grid, double origin[3])
{
  const rbfknn::detail::PointBuffer& cloud = input.Copy; // read in the density mode only
  double lo[3], hi[3], range[3];
  std::copy_n(input.Lo, 3, lo);
  std::copy_n(input.Hi, 3, hi);
  distributed.Min(lo, 3);
  distributed.Max(hi, 3);
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = lo[a];
    range[a] = hi[a] - lo[a];
    // Squared distances across the box must stay finite (range < 1.3e154).
    if (!std::isfinite(range[a] * range[a] * 3.0))
    {
      vtkErrorWithObjectMacro(self,
        "The bounding box of the points is too large: squared distances across it overflow a "
        "double.");
      return false;
    }
  }
  const int* resolution = self->GetGridResolution();
  if (!grid.Define(range, resolution))
  {
    vtkErrorWithObjectMacro(self,
      "GridResolution " << resolution[0] << " x " << resolution[1] << " x " << resolution[2]
                        << " has more nodes than a 64-bit integer can count.");
    return false;
  }
  if (self->GetRadius() > 0.0)
  {
    grid.SetRadius(self->GetRadius());
  }
  else if (self->GetRadiusMode() == vtkGridDecimatePoints::DENSITY_RADIUS)
  {
    const rbfknn::detail::Frame frame = distributed.ComputeFrame(cloud.XYZ);
    if (frame.Scale > 0.0 && std::isfinite(frame.Scale))
    {
      Coordinates q = cloud.XYZ;
      rbfknn::detail::ToFrame(frame, q);
      grid.SetRadius(frame.Scale *
        distributed.EstimateDensityRadius(q, globalIds.data(), self->GetNumberOfNeighbors(),
          self->GetInitialRadius(), self->GetRadiusStep()));
    }
  }
  else
  {
    grid.SetRadius(grid.BinRadius());
  }
  return true;
}

/**
 * Steps 3-5 on the node stage's working set (the cloud, or under MPI its halo):
 * the strategy SearchStrategy names; the locator strategy on the candidate nodes
 * where the binning's point boxes overlap massively. Adds to `examined` the
 * candidates examined. False, with an error, when the candidate nodes are too many.
 */
bool DecimateNodes(vtkGridDecimatePoints* self, const StagePoints& points,
  const DecimationGrid& grid, BinningBuffers& buffers, vtkPointData* outPD, Decimation& result,
  vtkTypeInt64& examined)
{
  const int k = self->GetNumberOfNeighbors();
  const int minimumSupport = self->GetMinimumSupport();
  if (self->GetSearchStrategy() == vtkGridDecimatePoints::BINNING)
  {
    BinningStrategy binning(self, grid, points, k, minimumSupport, buffers);
    if (binning.Run(outPD, result))
    {
      examined += binning.GetExamined();
      return true;
    }
  }
  const std::int64_t boxes = grid.TotalBoxVolume(points.GetXYZ());
  const bool dense =
    boxes > std::min(MaximumCandidatePairs, DenseBoxes * static_cast<std::int64_t>(points.Size()));
  Buffer<std::int64_t> nodes;
  if (!grid.CandidateNodes(points.GetXYZ(), dense, nodes))
  {
    vtkErrorWithObjectMacro(self,
      "The support radius " << grid.GetRadius() << " covers too many grid nodes (over "
                            << MaximumCandidatePairs
                            << " candidate nodes): lower Radius or GridResolution.");
    return false;
  }
  LocatorStrategy search(self, grid, points, k, minimumSupport, self->GetLocator());
  search.Run(nodes, outPD, result);
  examined += search.GetExamined();
  return true;
}

/// Output: the kept nodes in node order (means back in data units), one vertex each,
/// the reduced point data, SupportCount and the field arrays.
void AssembleOutput(vtkGridDecimatePoints* self, vtkPointSet* input, const Decimation& result,
  vtkPointData* outPD, vtkPolyData* output)
{
  output->SetPoints(result.GetPoints());
  output->SetVerts(rbfknn::detail::MakeVertexCells(result.GetPoints()->GetNumberOfPoints()));
  output->GetPointData()->ShallowCopy(outPD);
  output->GetPointData()->AddArray(result.GetSupport());

  output->GetFieldData()->PassData(input->GetFieldData());
  const double radius = self->GetComputedRadius();
  rbfknn::detail::AddFieldArray(output->GetFieldData(), "GridDecimateRadius", &radius, 1);
  rbfknn::detail::AddFieldArray(
    output->GetFieldData(), "GridSpacing", self->GetComputedSpacing(), 3);
}
} // namespace

//------------------------------------------------------------------------------
class vtkGridDecimatePoints::vtkInternals
{
public:
  BinningBuffers Binning;
};

//------------------------------------------------------------------------------
vtkGridDecimatePoints::vtkGridDecimatePoints()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkGridDecimatePoints::~vtkGridDecimatePoints() = default;

//------------------------------------------------------------------------------
void vtkGridDecimatePoints::SetGridResolution(int u, int v, int w)
{
  const int resolution[3] = { std::max(u, 1), std::max(v, 1), std::max(w, 1) };
  if (resolution[0] != this->GridResolution[0] || resolution[1] != this->GridResolution[1] ||
    resolution[2] != this->GridResolution[2])
  {
    std::copy_n(resolution, 3, this->GridResolution);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkGridDecimatePoints::GetSearchStrategyAsString() const
{
  return this->SearchStrategy == LOCATOR ? "Locator" : "Binning";
}

//------------------------------------------------------------------------------
int vtkGridDecimatePoints::Execute(vtkPointSet* input, vtkPolyData* output)
{
  this->ComputedRadius = 0.0;
  std::fill_n(this->ComputedSpacing, 3, 0.0);

  // Under MPI: this rank's piece of one cloud (every call on `distributed` is
  // collective, so even an empty piece goes through all of them).
  const rbfknn::detail::Distributed distributed(
    this->GetController(), input->GetNumberOfPoints(), this->HaloTraffic);
  InputCloud cloud;
  cloud.Read(this, input, !distributed.Active());
  const bool any = distributed.Sum(cloud.Size()) > 0;
  const std::vector<vtkIdType> globalIds = rbfknn::detail::GlobalIds(distributed, cloud.Copy);

  // Steps 1-3: bounds, spacing, node counts, radius.
  DecimationGrid grid;
  double origin[3] = { 0.0, 0.0, 0.0 };
  if (any && !DefineGrid(this, cloud, distributed, globalIds, grid, origin))
  {
    return 0;
  }
  this->ComputedRadius = grid.GetRadius();
  std::copy_n(grid.GetSpacing(), 3, this->ComputedSpacing);

  // Steps 3-5: the kept nodes in node order, their support counts and means, on the
  // points relative to p_min; under MPI, on the points within 2r of this rank's (a
  // node whose nearest support point is this rank's lies within r of it, so its whole
  // support set is in there: the node is this rank's, and no other rank's).
  Decimation result(
    rbfknn::detail::OutputPointsType(this->GetOutputPointsPrecision(), input->GetPoints()), origin);
  vtkNew<vtkPointData> outPD;
  rbfknn::detail::NodeStageSet set;
  const double zero[3] = { 0.0, 0.0, 0.0 };
  std::unique_ptr<StagePoints> points;
  if (any && cloud.InPlace())
  {
    points.reset(new StagePoints(
      cloud.Double, cloud.Single, cloud.Size(), origin, input->GetPointData(), nullptr, nullptr));
  }
  else if (any)
  {
    const rbfknn::detail::Frame local{ { origin[0], origin[1], origin[2] }, 1.0 };
    rbfknn::detail::ToFrame(local, cloud.Copy.XYZ);
    rbfknn::detail::GatherNodeStageSet(
      distributed, cloud.Copy, globalIds, input->GetPointData(), 2.0 * grid.GetRadius(), set);
    points.reset(new StagePoints(set.XYZ->data(), nullptr,
      static_cast<vtkIdType>(set.XYZ->size() / 3), zero, set.Data, set.InputIds, set.Owned));
  }
  vtkTypeInt64 examined = 0;
  if (points && points->Size() > 0 &&
    !DecimateNodes(this, *points, grid, this->Internals->Binning, outPD, result, examined))
  {
    output->Initialize();
    return 0;
  }
  this->AddCandidatesExamined(examined);
  if (this->GetAbortOutput())
  {
    output->Initialize();
    return 1;
  }
  AssembleOutput(this, input, result, outPD, output);
  return 1;
}

//------------------------------------------------------------------------------
void vtkGridDecimatePoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridResolution: " << this->GridResolution[0] << " " << this->GridResolution[1]
     << " " << this->GridResolution[2] << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent
     << "RadiusMode: " << (this->RadiusMode == DENSITY_RADIUS ? "DensityRadius" : "GridRadius")
     << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "InitialRadius: " << this->InitialRadius << "\n";
  os << indent << "RadiusStep: " << this->RadiusStep << "\n";
  os << indent << "MinimumSupport: " << this->MinimumSupport << "\n";
  os << indent << "SearchStrategy: " << this->GetSearchStrategyAsString() << "\n";
  os << indent << "ComputedRadius: " << this->ComputedRadius << "\n";
  os << indent << "ComputedSpacing: " << this->ComputedSpacing[0] << " " << this->ComputedSpacing[1]
     << " " << this->ComputedSpacing[2] << "\n";
}
