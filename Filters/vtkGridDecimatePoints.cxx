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

/// TotalBoxVolume() counts up to this, above both limits.
constexpr std::int64_t BoxVolumeCap = std::int64_t(1) << 40;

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
  /// margin; the exact Within() decides afterwards.
  void Range(int axis, double x, std::int64_t& lo, std::int64_t& hi) const
  {
    const double h = this->Spacing[axis];
    if (h <= 0.0)
    {
      lo = hi = 0;
      return;
    }
    const double margin = 1e-9;
    const double first = std::ceil((x - this->Radius) / h - margin);
    const double last = std::floor((x + this->Radius) / h + margin);
    lo = static_cast<std::int64_t>(std::max(first, 0.0));
    hi = static_cast<std::int64_t>(std::min(last, static_cast<double>(this->Count[axis] - 1)));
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
    vtkSMPTools::For(0, n,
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
  vtkSMPTools::For(0, n,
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
  vtkSMPTools::For(0, n,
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
 * The points the node stage reads (relative to p_min), their point data and the
 * input tuple of each (null: the identity), and under MPI which of them this rank
 * owns: a node is this rank's when the first point of its support set is (null:
 * every node is).
 */
class StagePoints
{
public:
  StagePoints(const Coordinates& xyz, vtkPointData* data, const vtkIdType* inputIds,
    const unsigned char* owned)
    : XYZ(xyz)
    , Data(data)
    , InputIds(inputIds)
    , Owned(owned)
  {
  }
  vtkIdType Size() const { return static_cast<vtkIdType>(this->XYZ.size() / 3); }
  const Coordinates& GetXYZ() const { return this->XYZ; }
  const double* Point(vtkIdType i) const { return &this->XYZ[3 * i]; }
  vtkPointData* GetData() const { return this->Data; }
  const vtkIdType* GetInputIds() const { return this->InputIds; }
  bool Mine(vtkIdType first) const { return !this->Owned || this->Owned[first]; }

private:
  const Coordinates& XYZ;
  vtkPointData* Data;
  const vtkIdType* InputIds;
  const unsigned char* Owned;
};

/// What the node stage yields: per kept node, in node order, |L| and the mean of L
/// (relative to p_min).
struct Decimation
{
  Buffer<int> Support;
  Coordinates Means;
};

/// The mean of a support set, summed in its order from `xyz` (by slot).
void Mean(const Neighbor* support, int count, const Coordinates& xyz, double* mean)
{
  double sum[3] = { 0.0, 0.0, 0.0 };
  for (int s = 0; s < count; ++s)
  {
    for (int a = 0; a < 3; ++a)
    {
      sum[a] += xyz[3 * support[s].Slot + a];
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
    if (!this->CountPairs(std::min<std::int64_t>(DenseBoxes * n, MaximumBinnedPairs)))
    {
      return false;
    }
    this->WritePairs();
    if (this->SelectSupports()) // else aborted: Execute() leaves an empty output
    {
      result = this->WriteNodes(outPD);
    }
    return true;
  }

  /// The point-node pairs tested (GetNumberOfCandidatesExamined()).
  vtkTypeInt64 GetExamined() const { return this->Examined; }

private:
  using Pair = BinningPair;
  /// Shift such that the buckets of 2^Shift node ids are about n / 2.
  static int BucketShift(const DecimationGrid& grid, vtkIdType n)
  {
    const std::int64_t target = std::max<std::int64_t>(1, n / 2);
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

  /// Buckets of 2^Shift consecutive node ids, about half as many as points;
  /// one chunk of points per thread (one for small clouds).
  void ChooseBuckets()
  {
    const vtkIdType n = this->Points.Size();
    this->Shift = BucketShift(this->Grid, n);
    this->NumberOfBuckets = ((this->Grid.GetNumberOfNodes() - 1) >> this->Shift) + 1;
    this->Mask = (std::int64_t(1) << this->Shift) - 1;
    const vtkIdType threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    this->Chunks = std::max<vtkIdType>(1, std::min<vtkIdType>(threads, n / 32768));
  }

  /// The points [first, last) of chunk c.
  void ChunkRange(vtkIdType c, vtkIdType& first, vtkIdType& last) const
  {
    const vtkIdType n = this->Points.Size();
    first = n * c / this->Chunks;
    last = n * (c + 1) / this->Chunks;
  }

  /**
   * Counts[c * NumberOfBuckets + b]: the pairs of chunk c in bucket b; then their
   * offsets, bucket after bucket, chunk after chunk within a bucket. False as soon as
   * the box nodes (the pairs tested) exceed `limit`.
   */
  bool CountPairs(std::int64_t limit)
  {
    const std::int64_t nb = this->NumberOfBuckets;
    this->Counts.resize(this->Chunks * nb);
    std::atomic<std::int64_t> tested{ 0 };
    vtkSMPTools::For(0, this->Chunks, 1,
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          std::uint32_t* row = this->Counts.data() + c * nb;
          std::fill_n(row, nb, 0u);
          vtkIdType first, last;
          this->ChunkRange(c, first, last);
          std::int64_t local = 0;
          for (vtkIdType i = first; i < last && local <= limit; ++i)
          {
            const double* p = this->Points.Point(i);
            std::int64_t box[6];
            this->Grid.Box(p, box);
            local += DecimationGrid::Volume(box);
            if (local <= limit)
            {
              this->Grid.ForEachNode(box,
                [&](std::int64_t id, const double* x)
                {
                  double d2;
                  row[id >> this->Shift] += this->Grid.Within(p, x, d2) ? 1 : 0;
                });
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
    this->BucketStart.resize(nb + 1);
    std::uint32_t running = 0;
    for (std::int64_t b = 0; b < nb; ++b)
    {
      this->BucketStart[b] = running;
      for (vtkIdType c = 0; c < this->Chunks; ++c)
      {
        const std::uint32_t count = this->Counts[c * nb + b];
        this->Counts[c * nb + b] = running;
        running += count;
      }
    }
    this->BucketStart[nb] = running;
    return true;
  }

  /// Each pair at its chunk's cursor in its bucket.
  void WritePairs()
  {
    const std::int64_t nb = this->NumberOfBuckets;
    this->Pairs.resize(this->BucketStart[nb]);
    vtkSMPTools::For(0, this->Chunks, 1,
      [&](vtkIdType c0, vtkIdType c1)
      {
        for (vtkIdType c = c0; c < c1; ++c)
        {
          std::uint32_t* cursor = this->Counts.data() + c * nb;
          vtkIdType first, last;
          this->ChunkRange(c, first, last);
          for (vtkIdType i = first; i < last; ++i)
          {
            const double* p = this->Points.Point(i);
            this->Grid.ForEachBoxNode(p,
              [&](std::int64_t id, const double* x)
              {
                double d2;
                if (this->Grid.Within(p, x, d2))
                {
                  this->Pairs[cursor[id >> this->Shift]++] = Pair{ d2,
                    static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(id & this->Mask) };
                }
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

  /// Whether the run at `first` with `size` pairs (its k nearest first) gives a point.
  bool Kept(std::int64_t first, std::int64_t size) const
  {
    return std::min<std::int64_t>(size, this->K) >= this->MinimumSupport &&
      this->Points.Mine(this->Pairs[first].Id);
  }

  /// Order each bucket by node and put each node's k nearest first, in NNSearch order;
  /// KeptBefore[b]: the kept nodes of the buckets before b. Progress over [0, 0.5];
  /// false on an abort.
  bool SelectSupports()
  {
    const std::int64_t nb = this->NumberOfBuckets;
    this->KeptBefore.resize(nb + 1);
    this->KeptBefore[0] = 0;
    const bool done = rbfknn::detail::ForWithProgress(this->Filter, nb, 0.0, 0.5,
      [&](std::int64_t b0, std::int64_t b1)
      {
        for (std::int64_t b = b0; b < b1; ++b)
        {
          Pair* first = this->Pairs.data() + this->BucketStart[b];
          Pair* last = this->Pairs.data() + this->BucketStart[b + 1];
          if (this->Shift > 0 && last - first > 1)
          {
            std::sort(first, last, [](const Pair& x, const Pair& y) { return x.Node < y.Node; });
          }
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
              std::sort(run, run + k, Nearer);
              kept += this->Kept(p, size) ? 1 : 0;
            });
          this->KeptBefore[b + 1] = kept;
        }
      });
    for (std::int64_t b = 0; done && b < nb; ++b)
    {
      this->KeptBefore[b + 1] += this->KeptBefore[b];
    }
    return done;
  }

  /// The support count, mean and point data of every kept node, in node order;
  /// progress over [0.5, 1].
  Decimation WriteNodes(vtkPointData* outPD)
  {
    const std::int64_t nb = this->NumberOfBuckets;
    const vtkIdType kept = this->KeptBefore[nb];
    Decimation result;
    result.Support.resize(kept);
    result.Means.resize(3 * kept);
    std::unique_ptr<rbfknn::detail::PointDataReduction> reduction;
    if (this->Points.GetData()->GetNumberOfArrays() > 0 && kept > 0)
    {
      reduction.reset(new rbfknn::detail::PointDataReduction(
        this->Points.GetData(), outPD, kept, this->Points.GetInputIds()));
    }
    vtkSMPThreadLocal<std::vector<Neighbor>> scratch;
    rbfknn::detail::ForWithProgress(this->Filter, nb, 0.5, 0.5,
      [&](vtkIdType b0, vtkIdType b1)
      {
        std::vector<Neighbor>& support = scratch.Local();
        for (vtkIdType b = b0; b < b1; ++b)
        {
          vtkIdType o = this->KeptBefore[b];
          this->ForEachRun(b,
            [&](std::int64_t p, std::int64_t size)
            {
              if (!this->Kept(p, size))
              {
                return;
              }
              const int count = static_cast<int>(std::min<std::int64_t>(size, this->K));
              support.resize(count);
              for (int s = 0; s < count; ++s)
              {
                const Pair& pair = this->Pairs[p + s];
                support[s] = Neighbor{ pair.Dist2, pair.Id, pair.Id };
              }
              result.Support[o] = count;
              Mean(support.data(), count, this->Points.GetXYZ(), &result.Means[3 * o]);
              if (reduction)
              {
                reduction->Reduce(support.data(), count, o);
              }
              ++o;
            });
        }
      });
    if (reduction && !this->Filter->GetAbortOutput())
    {
      reduction->Finish();
    }
    return result;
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
    , Search(this->Cloud.Locator, this->Cloud.LocationXYZ(), this->Cloud.LocationStart(),
        this->Cloud.Sorted.Order.data(), grid.GetRadius(), k)
  {
  }

  /// Steps 3-5 of Documentation/Algorithm.md on `nodes`; point data to `outPD`.
  Decimation Run(const Buffer<std::int64_t>& nodes, vtkPointData* outPD)
  {
    const bool withArrays = this->Points.GetData()->GetNumberOfArrays() > 0;
    Decimation result;
    std::vector<vtkIdType> outputIds;
    this->Means(nodes, withArrays ? 0.6 : 1.0, result, outputIds);
    const vtkIdType kept = static_cast<vtkIdType>(result.Support.size());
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
    return result;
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
  /// `result` in node order, outputIds[c] their output id (-1: dropped).
  void Means(const Buffer<std::int64_t>& nodes, double span, Decimation& result,
    std::vector<vtkIdType>& outputIds)
  {
    const vtkIdType candidates = static_cast<vtkIdType>(nodes.size());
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
          Mean(neighbors.data(), support[c], this->Cloud.Sorted.XYZ, &means[3 * c]);
        }
      });
    if (this->Filter->GetAbortOutput())
    {
      return;
    }
    outputIds.assign(candidates, -1);
    for (vtkIdType c = 0; c < candidates; ++c)
    {
      if (support[c] >= this->MinimumSupport)
      {
        outputIds[c] = static_cast<vtkIdType>(result.Support.size());
        result.Support.push_back(support[c]);
        result.Means.insert(result.Means.end(), &means[3 * c], &means[3 * c] + 3);
      }
    }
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

/// The per-axis minimum and maximum of the points (threaded; exact, so the same for
/// any thread count).
void Bounds(const Coordinates& xyz, double lo[3], double hi[3])
{
  using Box = std::array<double, 6>;
  const Box empty = { HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  vtkSMPThreadLocal<Box> boxes(empty);
  vtkSMPTools::For(0, static_cast<vtkIdType>(xyz.size() / 3),
    [&](vtkIdType b, vtkIdType e)
    {
      Box& box = boxes.Local();
      for (vtkIdType i = b; i < e; ++i)
      {
        for (int a = 0; a < 3; ++a)
        {
          box[a] = std::min(box[a], xyz[3 * i + a]);
          box[3 + a] = std::max(box[3 + a], xyz[3 * i + a]);
        }
      }
    });
  std::copy_n(empty.data(), 3, lo);
  std::copy_n(empty.data() + 3, 3, hi);
  for (const Box& box : boxes)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], box[a]);
      hi[a] = std::max(hi[a], box[3 + a]);
    }
  }
}

/**
 * Steps 1-3 of Documentation/Algorithm.md, global under MPI: p_min into `origin`, the
 * spacing and node counts (64-bit, checked) and the radius into `grid`. False, with
 * an error, when the box's squared extent or the node count overflows.
 */
bool DefineGrid(vtkGridDecimatePoints* self, const rbfknn::detail::PointBuffer& cloud,
  const rbfknn::detail::Distributed& distributed, const std::vector<vtkIdType>& globalIds,
  DecimationGrid& grid, double origin[3])
{
  double lo[3], hi[3], range[3];
  Bounds(cloud.XYZ, lo, hi);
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
bool DecimateNodes(vtkGridDecimatePoints* self, const rbfknn::detail::NodeStageSet& set,
  const DecimationGrid& grid, BinningBuffers& buffers, vtkPointData* outPD, Decimation& result,
  vtkTypeInt64& examined)
{
  const StagePoints points(*set.XYZ, set.Data, set.InputIds, set.Owned);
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
  result = search.Run(nodes, outPD);
  examined += search.GetExamined();
  return true;
}

/// Output: the kept nodes in node order (means back in data units), one vertex each,
/// the reduced point data, SupportCount and the field arrays.
void AssembleOutput(vtkGridDecimatePoints* self, vtkPointSet* input, const double origin[3],
  const Decimation& result, vtkPointData* outPD, vtkPolyData* output)
{
  const vtkIdType kept = static_cast<vtkIdType>(result.Support.size());
  vtkNew<vtkPoints> points;
  points->SetDataType(
    rbfknn::detail::OutputPointsType(self->GetOutputPointsPrecision(), input->GetPoints()));
  points->SetNumberOfPoints(kept);
  vtkNew<vtkIntArray> supportArray;
  supportArray->SetName("SupportCount");
  supportArray->SetNumberOfValues(kept);
  int* support = supportArray->GetPointer(0);
  // x = p_min + mean, rounded once to the output type.
  auto write = [&](auto* xyz)
  {
    using Value = typename std::remove_pointer<decltype(xyz)>::type;
    vtkSMPTools::For(0, kept,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType o = b; o < e; ++o)
        {
          for (int a = 0; a < 3; ++a)
          {
            xyz[3 * o + a] = static_cast<Value>(origin[a] + result.Means[3 * o + a]);
          }
          support[o] = result.Support[o];
        }
      });
  };
  if (auto* single = vtkFloatArray::FastDownCast(points->GetData()))
  {
    write(single->GetPointer(0));
  }
  else
  {
    write(vtkDoubleArray::FastDownCast(points->GetData())->GetPointer(0));
  }
  output->SetPoints(points);
  output->SetVerts(rbfknn::detail::MakeVertexCells(kept));
  output->GetPointData()->ShallowCopy(outPD);
  output->GetPointData()->AddArray(supportArray);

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

  rbfknn::detail::PointBuffer cloud;
  rbfknn::detail::GatherInputPoints(this, input, cloud);
  // Under MPI: this rank's piece of one cloud (every call on `distributed` is
  // collective, so even an empty piece goes through all of them).
  const rbfknn::detail::Distributed distributed(
    this->GetController(), input->GetNumberOfPoints(), this->HaloTraffic);
  const bool any = distributed.Sum(cloud.Size()) > 0;
  const std::vector<vtkIdType> globalIds = rbfknn::detail::GlobalIds(distributed, cloud);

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
  Decimation result;
  vtkNew<vtkPointData> outPD;
  rbfknn::detail::NodeStageSet set;
  if (any)
  {
    const rbfknn::detail::Frame local{ { origin[0], origin[1], origin[2] }, 1.0 };
    rbfknn::detail::ToFrame(local, cloud.XYZ);
    rbfknn::detail::GatherNodeStageSet(
      distributed, cloud, globalIds, input->GetPointData(), 2.0 * grid.GetRadius(), set);
  }
  vtkTypeInt64 examined = 0;
  if (set.XYZ && !set.XYZ->empty() &&
    !DecimateNodes(this, set, grid, this->Internals->Binning, outPD, result, examined))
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
  AssembleOutput(this, input, origin, result, outPD, output);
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
