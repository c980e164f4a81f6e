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
#include "vtkFieldData.h"
#include "vtkIdList.h"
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
#include <limits>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkGridDecimatePoints);

namespace
{
using rbfknn::detail::NeighborScratch;
using rbfknn::detail::NeighborSearch;

/// More candidate (point, node) pairs than this is a radius far too large for the
/// grid: each pair costs 8 bytes, so this caps the enumeration at 1 GiB.
constexpr std::int64_t MaximumCandidatePairs = std::int64_t(1) << 27;

/// The grid of ALGORITHM.md in the frame of p_min: node (i, j, l) at h * (i, j, l).
struct Grid
{
  double Spacing[3] = { 0.0, 0.0, 0.0 };
  std::int64_t Count[3] = { 1, 1, 1 }; ///< nodes per axis
  double Radius = 0.0;

  /// Node indices along `axis` within Radius of coordinate x (local frame), widened by
  /// a rounding margin; the exact NNSearch decides afterwards.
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

  void Node(std::int64_t id, double x[3]) const
  {
    const std::int64_t i = id % this->Count[0];
    const std::int64_t j = (id / this->Count[0]) % this->Count[1];
    const std::int64_t l = id / (this->Count[0] * this->Count[1]);
    x[0] = this->Spacing[0] * static_cast<double>(i);
    x[1] = this->Spacing[1] * static_cast<double>(j);
    x[2] = this->Spacing[2] * static_cast<double>(l);
  }
};

/// a * b, or -1 when it overflows int64 (a, b > 0).
std::int64_t CheckedProduct(std::int64_t a, std::int64_t b)
{
  return a > std::numeric_limits<std::int64_t>::max() / b ? -1 : a * b;
}

/// What the node stage yields: per kept node, in node order, |L| and the mean of L
/// (relative to p_min).
struct Decimation
{
  rbfknn::detail::Buffer<int> Support;
  rbfknn::detail::Coordinates Means;
};

/// Boxes holding more than this many nodes per point on average make the binning
/// path's point-node pairs redundant (a dense cluster seen by the same nodes over
/// and over): the candidate nodes then come from the occupied grid cells instead.
constexpr std::int64_t DenseBoxes = 32;

/**
 * Steps 3-5 of ALGORITHM.md on the candidate nodes, by either of two exact paths:
 * - ByLocator: the candidate nodes (CandidateNodes(): from the points' boxes, or
 *   from the occupied cells' boxes where the points' boxes overlap massively) each
 *   query NNSearch through a locator;
 * - ByBinning: every point is binned to the nodes within r of it, with its exact
 *   distance; sorting the (node, distance, id) triples makes each node's run its
 *   support set in NNSearch order. No search structure, one sort.
 * Both compute each distance as (point - node) in the frame of p_min, so they give
 * the same bits. A node with no point within r yields nothing on either path, so a
 * superset of the candidate nodes changes nothing but the work.
 */
struct NodeStage
{
  vtkGridDecimatePoints* Filter;
  const Grid& G;
  rbfknn::detail::Coordinates& Q; // the points relative to p_min
  int K;
  int MinimumSupport;
  vtkPointData* InPD;
  vtkPointData* OutPD;
  const vtkIdType* InputIds; // the input id of each point of Q
  /// Under MPI: 1 for the points of Q this rank owns. A node is this rank's when the
  /// first point of its support set is; null: every node is.
  const unsigned char* Owned = nullptr;

  bool Mine(vtkIdType first) const { return !this->Owned || this->Owned[first]; }

  /// The candidates examined (GetNumberOfCandidatesExamined): the point-node pairs
  /// tested by CountPairs(offsets, true), or the searches' of ByLocator().
  vtkTypeInt64 Examined = 0;

  /// The number of nodes in the box of point i (per axis, the nodes within r).
  std::int64_t BoxVolume(vtkIdType i) const
  {
    std::int64_t volume = 1;
    for (int a = 0; a < 3; ++a)
    {
      std::int64_t lo, hi;
      this->G.Range(a, this->Q[3 * i + a], lo, hi);
      volume = hi < lo ? 0 : std::min(volume * (hi - lo + 1), MaximumCandidatePairs + 1);
    }
    return volume;
  }

  /// The nodes in all the points' boxes, counted with repetition, at most
  /// MaximumCandidatePairs + 1.
  std::int64_t TotalBoxVolume() const
  {
    const vtkIdType n = static_cast<vtkIdType>(this->Q.size() / 3);
    std::atomic<std::int64_t> boxes{ 0 };
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        std::int64_t local = 0;
        for (vtkIdType i = b; i < e; ++i)
        {
          local = std::min(local + this->BoxVolume(i), MaximumCandidatePairs + 1);
        }
        boxes += local;
      });
    return std::min(boxes.load(), MaximumCandidatePairs + 1);
  }

  /**
   * offsets[i + 1] - offsets[i] = the number of nodes within r of point i (the exact
   * count ByBinning needs), after TotalBoxVolume() <= MaximumCandidatePairs.
   */
  void CountPairs(rbfknn::detail::Buffer<std::int64_t>& offsets)
  {
    const vtkIdType n = static_cast<vtkIdType>(this->Q.size() / 3);
    offsets.resize(n + 1);
    offsets[0] = 0;
    std::atomic<std::int64_t> tested{ 0 };
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        std::int64_t local = 0;
        for (vtkIdType i = b; i < e; ++i)
        {
          std::int64_t count = 0;
          this->ForEachBoxNode(i,
            [&](std::int64_t, const double* x)
            {
              double d2;
              count += this->Within(i, x, d2) ? 1 : 0;
              ++local;
            });
          offsets[i + 1] = count;
        }
        tested += local;
      });
    this->Examined += tested.load();
    for (vtkIdType i = 0; i < n; ++i)
    {
      offsets[i + 1] += offsets[i];
    }
  }

  /**
   * A superset of the nodes within r of some point, each once, from the occupied
   * grid cells (cell c spans [h c, h (c + 1)] per axis): a point in cell c lies
   * within r only of nodes c - A .. c + 1 + A along each axis, A = floor(r / h): a
   * node j within r of x has |j h - x| <= r, so c - r / h <= j <= c + 1 + r / h, up
   * to a rounding of x / h far below the 1e-6 added to r / h. Their union is the occupied cells
   * dilated by that range, one axis after the other; each pass merges the ranges along each line of
   * the axis, so its cost is that of its output, however many points share a cell
   * and however far r reaches. False when the union exceeds MaximumCandidatePairs.
   */
  bool DilatedCells(rbfknn::detail::Buffer<std::int64_t>& nodes) const
  {
    using Cell = std::array<std::int64_t, 3>;
    const vtkIdType n = static_cast<vtkIdType>(this->Q.size() / 3);
    // The occupied cells, as the node id of their lower corner, each once.
    rbfknn::detail::Buffer<std::int64_t> ids(n);
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          std::int64_t c[3];
          for (int a = 0; a < 3; ++a)
          {
            const double h = this->G.Spacing[a];
            const double index = h > 0.0 ? std::floor(this->Q[3 * i + a] / h) : 0.0;
            c[a] = static_cast<std::int64_t>(
              std::max(0.0, std::min(index, static_cast<double>(this->G.Count[a] - 1))));
          }
          ids[i] = c[0] + this->G.Count[0] * (c[1] + this->G.Count[1] * c[2]);
        }
      });
    vtkSMPTools::Sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::vector<Cell> cells(ids.size());
    for (size_t k = 0; k < ids.size(); ++k)
    {
      cells[k][0] = ids[k] % this->G.Count[0];
      cells[k][1] = (ids[k] / this->G.Count[0]) % this->G.Count[1];
      cells[k][2] = ids[k] / (this->G.Count[0] * this->G.Count[1]);
    }
    rbfknn::detail::Buffer<std::int64_t>().swap(ids);
    std::vector<Cell> dilated;
    for (int a = 0; a < 3; ++a)
    {
      const std::int64_t last = this->G.Count[a] - 1;
      const double h = this->G.Spacing[a];
      const std::int64_t reach = h > 0.0
        ? static_cast<std::int64_t>(
            std::min(std::floor(this->G.Radius / h + 1e-6), static_cast<double>(last + 1)))
        : 0;
      // Lines along axis a: sorted by the two other axes, then a.
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      vtkSMPTools::Sort(cells.begin(), cells.end(),
        [&](const Cell& x, const Cell& y)
        { return x[b] != y[b] ? x[b] < y[b] : (x[c] != y[c] ? x[c] < y[c] : x[a] < y[a]); });
      dilated.clear();
      for (size_t k = 0; k < cells.size();)
      {
        // One line: merge the ranges [index - reach, index + 1 + reach].
        size_t end = k;
        std::int64_t lo = std::max<std::int64_t>(0, cells[k][a] - reach), hi = -1;
        for (; end < cells.size() && cells[end][b] == cells[k][b] && cells[end][c] == cells[k][c];
             ++end)
        {
          const std::int64_t from = std::max<std::int64_t>(0, cells[end][a] - reach);
          const std::int64_t to = std::min(last, cells[end][a] + 1 + reach);
          if (from > hi + 1 && hi >= lo)
          {
            for (std::int64_t v = lo; v <= hi; ++v)
            {
              dilated.push_back(cells[k]);
              dilated.back()[a] = v;
            }
            lo = from;
          }
          hi = std::max(hi, to);
        }
        for (std::int64_t v = lo; v <= hi; ++v)
        {
          dilated.push_back(cells[k]);
          dilated.back()[a] = v;
        }
        if (static_cast<std::int64_t>(dilated.size()) > MaximumCandidatePairs)
        {
          return false;
        }
        k = end;
      }
      cells.swap(dilated);
    }
    nodes.resize(cells.size());
    for (size_t k = 0; k < cells.size(); ++k)
    {
      nodes[k] = cells[k][0] + this->G.Count[0] * (cells[k][1] + this->G.Count[1] * cells[k][2]);
    }
    return true;
  }

  /**
   * The candidate nodes of ByLocator, sorted and distinct: the nodes in the points'
   * boxes, or with `byCells` the superset of DilatedCells(), which a dense cluster
   * occupies few times. False when they hold more than MaximumCandidatePairs nodes.
   */
  bool CandidateNodes(rbfknn::detail::Buffer<std::int64_t>& nodes, bool byCells) const
  {
    const vtkIdType n = static_cast<vtkIdType>(this->Q.size() / 3);
    if (!byCells)
    {
      rbfknn::detail::Buffer<std::int64_t> offsets(n + 1);
      offsets[0] = 0;
      for (vtkIdType i = 0; i < n; ++i)
      {
        offsets[i + 1] = offsets[i] + this->BoxVolume(i);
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
            this->ForEachBoxNode(i, [&](std::int64_t id, const double*) { *out++ = id; });
          }
        });
    }
    else if (!this->DilatedCells(nodes))
    {
      return false;
    }
    vtkSMPTools::Sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return true;
  }

  /// Whether point i lies within r of x, with its squared distance: (point - node),
  /// the expression NeighborSearch uses, so both paths agree to the bit.
  bool Within(vtkIdType i, const double* x, double& d2) const
  {
    const double* p = &this->Q[3 * i];
    const double dx = p[0] - x[0];
    const double dy = p[1] - x[1];
    const double dz = p[2] - x[2];
    d2 = dx * dx + dy * dy + dz * dz;
    return d2 <= this->G.Radius * this->G.Radius;
  }

  /// Call visit(node id) for each node of the box {lo_x, hi_x, lo_y, hi_y, lo_z, hi_z}.
  template <typename Visit>
  void ForEachNode(const std::int64_t box[6], Visit&& visit) const
  {
    for (std::int64_t l = box[4]; l <= box[5]; ++l)
    {
      for (std::int64_t j = box[2]; j <= box[3]; ++j)
      {
        for (std::int64_t c = box[0]; c <= box[1]; ++c)
        {
          visit(c + this->G.Count[0] * (j + this->G.Count[1] * l));
        }
      }
    }
  }

  /// Call visit(node id, node position) for each node in the box of point i.
  template <typename Visit>
  void ForEachBoxNode(vtkIdType i, Visit&& visit) const
  {
    std::int64_t box[6];
    for (int a = 0; a < 3; ++a)
    {
      this->G.Range(a, this->Q[3 * i + a], box[2 * a], box[2 * a + 1]);
    }
    this->ForEachNode(box,
      [&](std::int64_t id)
      {
        double x[3];
        this->G.Node(id, x);
        visit(id, x);
      });
  }

  /// The mean of a support set, summed in its order from `xyz` (by slot).
  static void Mean(const std::vector<rbfknn::detail::Neighbor>& support,
    const rbfknn::detail::Coordinates& xyz, double* mean)
  {
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (const auto& nb : support)
    {
      for (int a = 0; a < 3; ++a)
      {
        sum[a] += xyz[3 * nb.Slot + a];
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      mean[a] = sum[a] / static_cast<double>(support.size());
    }
  }

  /// `nodes` from CandidateNodes().
  Decimation ByLocator(
    const rbfknn::detail::Buffer<std::int64_t>& nodes, vtkAbstractPointLocator* prototype)
  {
    const vtkIdType candidates = static_cast<vtkIdType>(nodes.size());

    // The search reads the points from a copy sorted for locality.
    const rbfknn::detail::SearchCloud cloudSearch =
      rbfknn::detail::MakeSearchCloud(this->Q, prototype, true);
    const rbfknn::detail::SortedCloud& sorted = cloudSearch.Sorted;
    const NeighborSearch search(cloudSearch.Locator, cloudSearch.LocationXYZ(),
      cloudSearch.LocationStart(), sorted.Order.data(), this->G.Radius, this->K);
    const bool withArrays = this->InPD->GetNumberOfArrays() > 0;
    vtkSMPThreadLocal<NeighborScratch> scratch;

    // The support set of every candidate that `wanted` accepts, handed to `visit`, on
    // all threads, with progress over [begin, begin + span].
    auto forEachSupport = [&](double begin, double span, auto wanted, auto visit)
    {
      rbfknn::detail::ForWithProgress(this->Filter, candidates, begin, span,
        [&](vtkIdType b, vtkIdType e)
        {
          NeighborScratch& neighbors = scratch.Local();
          for (vtkIdType c = b; c < e; ++c)
          {
            if (wanted(c))
            {
              double x[3];
              this->G.Node(nodes[c], x);
              if (c == b || nodes[c] != nodes[c - 1] + 1)
              {
                // A new line of nodes: the points near it in Morton order bound its
                // k-th distance (NeighborSearch::BoundGuess).
                const vtkIdType at = sorted.Locate(x);
                const vtkIdType first = std::max<vtkIdType>(0, at - this->K);
                const vtkIdType last = std::min<vtkIdType>(sorted.Order.size(), at + this->K);
                search.BoundGuess(x, &sorted.XYZ[3 * first], last - first, neighbors);
              }
              search.Find(x, neighbors);
              visit(c, neighbors.Neighbors);
            }
          }
        });
    };

    // Pass 1: every candidate's support set, its size and mean.
    std::vector<int> support(candidates, 0);
    std::vector<double> means(3 * candidates, 0.0);
    forEachSupport(
      0.0, withArrays ? 0.6 : 1.0, [](vtkIdType) { return true; },
      [&](vtkIdType c, const std::vector<rbfknn::detail::Neighbor>& neighbors)
      {
        support[c] = neighbors.empty() || !this->Mine(neighbors.front().Id)
          ? 0
          : static_cast<int>(neighbors.size());
        if (support[c] >= this->MinimumSupport)
        {
          Mean(neighbors, sorted.XYZ, &means[3 * c]);
        }
      });
    Decimation result;
    auto countExamined = [&]()
    {
      for (const NeighborScratch& local : scratch)
      {
        this->Examined += local.Examined;
      }
    };
    if (this->Filter->GetAbortOutput())
    {
      countExamined();
      return result;
    }
    std::vector<vtkIdType> outputIds(candidates, -1);
    for (vtkIdType c = 0; c < candidates; ++c)
    {
      if (support[c] >= this->MinimumSupport)
      {
        outputIds[c] = static_cast<vtkIdType>(result.Support.size());
        result.Support.push_back(support[c]);
        result.Means.insert(result.Means.end(), &means[3 * c], &means[3 * c] + 3);
      }
    }
    // Pass 2: the point data of the kept nodes, over the same support sets.
    const vtkIdType kept = static_cast<vtkIdType>(result.Support.size());
    if (withArrays && kept > 0)
    {
      rbfknn::detail::PointDataReduction reduction(this->InPD, this->OutPD, kept, this->InputIds);
      forEachSupport(
        0.6, 0.4, [&](vtkIdType c) { return outputIds[c] >= 0; },
        [&](vtkIdType c, const std::vector<rbfknn::detail::Neighbor>& neighbors)
        { reduction.Reduce(neighbors.data(), static_cast<int>(neighbors.size()), outputIds[c]); });
      if (!this->Filter->GetAbortOutput())
      {
        reduction.Finish();
      }
    }
    countExamined();
    return result;
  }

  /// One point within r of one node.
  struct Pair
  {
    std::int64_t Node;
    double Dist2;
    vtkIdType Id;
    bool operator<(const Pair& o) const
    {
      return this->Node < o.Node ||
        (this->Node == o.Node &&
          (this->Dist2 < o.Dist2 || (this->Dist2 == o.Dist2 && this->Id < o.Id)));
    }
  };

  /// `offsets` from CountPairs().
  Decimation ByBinning(rbfknn::detail::Buffer<std::int64_t>& offsets)
  {
    const vtkIdType n = static_cast<vtkIdType>(this->Q.size() / 3);
    // Write the (node, distance, id) triples within r.
    rbfknn::detail::Buffer<Pair> pairs(offsets[n]);
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          Pair* out = pairs.data() + offsets[i];
          if (offsets[i + 1] > offsets[i])
          {
            this->ForEachBoxNode(i,
              [&](std::int64_t id, const double* x)
              {
                double d2;
                if (this->Within(i, x, d2))
                {
                  *out++ = Pair{ id, d2, i };
                }
              });
          }
        }
      });
    rbfknn::detail::Buffer<std::int64_t>().swap(offsets);
    vtkSMPTools::Sort(pairs.begin(), pairs.end());

    // Each node's run, cut to K, is its support set; keep those with enough.
    std::vector<std::int64_t> runs; // start of each kept run
    const std::int64_t total = static_cast<std::int64_t>(pairs.size());
    for (std::int64_t p = 0; p < total;)
    {
      std::int64_t e = p + 1;
      while (e < total && pairs[e].Node == pairs[p].Node)
      {
        ++e;
      }
      if (std::min<std::int64_t>(e - p, this->K) >= this->MinimumSupport && this->Mine(pairs[p].Id))
      {
        runs.push_back(p);
      }
      p = e;
    }
    const vtkIdType kept = static_cast<vtkIdType>(runs.size());
    Decimation result;
    result.Support.resize(kept);
    result.Means.resize(3 * kept);
    const bool withArrays = this->InPD->GetNumberOfArrays() > 0 && kept > 0;
    std::unique_ptr<rbfknn::detail::PointDataReduction> reduction;
    if (withArrays)
    {
      reduction.reset(
        new rbfknn::detail::PointDataReduction(this->InPD, this->OutPD, kept, this->InputIds));
    }
    vtkSMPThreadLocal<std::vector<rbfknn::detail::Neighbor>> scratch;
    rbfknn::detail::ForWithProgress(this->Filter, kept, 0.0, 1.0,
      [&](vtkIdType b, vtkIdType e)
      {
        std::vector<rbfknn::detail::Neighbor>& support = scratch.Local();
        for (vtkIdType o = b; o < e; ++o)
        {
          const std::int64_t start = runs[o];
          support.clear();
          for (std::int64_t p = start; p < total && pairs[p].Node == pairs[start].Node &&
               static_cast<int>(support.size()) < this->K;
               ++p)
          {
            support.push_back(rbfknn::detail::Neighbor{ pairs[p].Dist2, pairs[p].Id, pairs[p].Id });
          }
          result.Support[o] = static_cast<int>(support.size());
          Mean(support, this->Q, &result.Means[3 * o]);
          if (reduction)
          {
            reduction->Reduce(support.data(), static_cast<int>(support.size()), o);
          }
        }
      });
    if (reduction && !this->Filter->GetAbortOutput())
    {
      reduction->Finish();
    }
    return result;
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkGridDecimatePoints::vtkGridDecimatePoints() = default;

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
int vtkGridDecimatePoints::Execute(vtkPointSet* input, vtkPolyData* output)
{
  this->ComputedRadius = 0.0;
  std::fill_n(this->ComputedSpacing, 3, 0.0);

  rbfknn::detail::PointBuffer cloud;
  rbfknn::detail::GatherInputPoints(this, input, cloud);
  const vtkIdType n = cloud.Size();
  const int k = this->NumberOfNeighbors;
  // Under MPI: this rank's piece of one cloud (every call on `distributed` is
  // collective, so even an empty piece goes through all of them).
  const rbfknn::detail::Distributed distributed(
    this->GetController(), input->GetNumberOfPoints(), this->HaloTraffic);
  const bool parallel = distributed.Active();
  const vtkIdType globalN = distributed.Sum(n);
  std::vector<vtkIdType> ownIds(parallel ? n : 0);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(ownIds.size()); ++i)
  {
    ownIds[i] = distributed.GlobalId(cloud.InputId(i));
  }

  // Steps 1-3: bounds, spacing, node counts (64-bit, checked), radius, all global.
  rbfknn::detail::Frame local; // p_min, unit scale
  Grid grid;
  if (globalN > 0)
  {
    double lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], cloud.XYZ[3 * i + a]);
        hi[a] = std::max(hi[a], cloud.XYZ[3 * i + a]);
      }
    }
    distributed.Min(lo, 3);
    distributed.Max(hi, 3);
    std::int64_t total = 1;
    for (int a = 0; a < 3; ++a)
    {
      local.Center[a] = lo[a];
      const double range = hi[a] - lo[a];
      // Squared distances across the box must stay finite (range < 1.3e154).
      if (!std::isfinite(range * range * 3.0))
      {
        vtkErrorMacro("The bounding box of the points is too large: squared distances across "
                      "it overflow a double.");
        return 0;
      }
      if (range > 0.0)
      {
        grid.Spacing[a] = range / this->GridResolution[a];
        grid.Count[a] = static_cast<std::int64_t>(this->GridResolution[a]) + 1;
      }
      total = total < 0 ? -1 : CheckedProduct(total, grid.Count[a]);
    }
    if (total < 0)
    {
      vtkErrorMacro("GridResolution " << this->GridResolution[0] << " x " << this->GridResolution[1]
                                      << " x " << this->GridResolution[2]
                                      << " has more nodes than a 64-bit integer can count.");
      return 0;
    }
    local.Scale = 1.0;
    if (this->Radius > 0.0)
    {
      grid.Radius = this->Radius;
    }
    else if (this->RadiusMode == DENSITY_RADIUS)
    {
      const rbfknn::detail::Frame frame = distributed.ComputeFrame(cloud.XYZ);
      if (frame.Scale > 0.0 && std::isfinite(frame.Scale))
      {
        rbfknn::detail::Coordinates q = cloud.XYZ;
        rbfknn::detail::ToFrame(frame, q);
        grid.Radius = frame.Scale *
          distributed.EstimateDensityRadius(
            q, ownIds.data(), k, this->InitialRadius, this->RadiusStep);
      }
    }
    else
    {
      grid.Radius = std::sqrt(grid.Spacing[0] * grid.Spacing[0] +
                      grid.Spacing[1] * grid.Spacing[1] + grid.Spacing[2] * grid.Spacing[2]) /
        3.0;
    }
    this->ComputedRadius = grid.Radius;
    std::copy_n(grid.Spacing, 3, this->ComputedSpacing);
  }

  // Steps 3-5: the kept nodes in node order, their support counts and means.
  Decimation result;
  vtkNew<vtkPointData> outPD;
  rbfknn::detail::Coordinates* stagePoints = &cloud.XYZ;
  vtkPointData* stageData = input->GetPointData();
  const vtkIdType* inputIds = cloud.IdMap();
  // Under MPI: the points within 2r of this rank's, with their point data. A node
  // whose nearest support point is this rank's lies within r of it, so its whole
  // support set is in there; the node is this rank's, and no other rank's.
  rbfknn::detail::Coordinates halo;
  std::vector<vtkIdType> haloIds;
  vtkNew<vtkPointData> ownPD, haloPD;
  std::vector<unsigned char> owned;
  if (globalN > 0)
  {
    rbfknn::detail::ToFrame(local, cloud.XYZ);
  }
  if (globalN > 0 && parallel)
  {
    vtkNew<vtkIdList> inputList;
    inputList->SetNumberOfIds(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      inputList->SetId(i, cloud.InputId(i));
    }
    ownPD->CopyAllocate(input->GetPointData(), n);
    ownPD->CopyData(input->GetPointData(), inputList, static_cast<vtkIdType>(0));
    distributed.GatherHalo(
      cloud.XYZ, ownIds.data(), 2.0 * grid.Radius, halo, haloIds, ownPD, haloPD);
    owned.resize(haloIds.size());
    for (size_t j = 0; j < haloIds.size(); ++j)
    {
      owned[j] = std::binary_search(ownIds.begin(), ownIds.end(), haloIds[j]) ? 1 : 0;
    }
    stagePoints = &halo;
    stageData = haloPD;
    inputIds = nullptr;
  }
  if (!stagePoints->empty())
  {
    NodeStage stage{ this, grid, *stagePoints, k, this->MinimumSupport, stageData, outPD, inputIds,
      owned.empty() ? nullptr : owned.data() };
    // Binning while the points' boxes are small; else a locator (the default one
    // when none is set) on the candidate nodes, from the occupied cells where the
    // boxes overlap massively (a dense cluster on an anisotropic grid).
    const std::int64_t boxes = stage.TotalBoxVolume();
    const bool dense = boxes > std::min(MaximumCandidatePairs,
                                 DenseBoxes * static_cast<std::int64_t>(stagePoints->size() / 3));
    rbfknn::detail::Buffer<std::int64_t> nodes;
    if (this->HasDefaultLocator() && !dense)
    {
      rbfknn::detail::Buffer<std::int64_t> offsets;
      stage.CountPairs(offsets);
      result = stage.ByBinning(offsets);
    }
    else if (stage.CandidateNodes(nodes, dense))
    {
      result = stage.ByLocator(nodes, this->GetLocator());
    }
    else
    {
      vtkErrorMacro("The support radius " << grid.Radius << " covers too many grid nodes (over "
                                          << MaximumCandidatePairs
                                          << " candidate nodes): lower Radius or GridResolution.");
      output->Initialize();
      return 0;
    }
    this->AddCandidatesExamined(stage.Examined);
  }
  if (this->GetAbortOutput())
  {
    output->Initialize();
    return 1;
  }

  // Output: kept nodes in node order, one vertex each.
  const vtkIdType kept = static_cast<vtkIdType>(result.Support.size());
  vtkNew<vtkPoints> points;
  points->SetDataType(
    rbfknn::detail::OutputPointsType(this->GetOutputPointsPrecision(), input->GetPoints()));
  points->SetNumberOfPoints(kept);
  vtkDataArray* pointData = points->GetData();
  vtkNew<vtkIntArray> supportArray;
  supportArray->SetName("SupportCount");
  supportArray->SetNumberOfValues(kept);
  vtkSMPTools::For(0, kept,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType o = b; o < e; ++o)
      {
        double x[3];
        for (int a = 0; a < 3; ++a)
        {
          x[a] = local.Center[a] + result.Means[3 * o + a];
        }
        pointData->SetTuple(o, x);
        supportArray->SetValue(o, result.Support[o]);
      }
    });
  output->SetPoints(points);
  output->SetVerts(rbfknn::detail::MakeVertexCells(kept));
  output->GetPointData()->ShallowCopy(outPD);
  output->GetPointData()->AddArray(supportArray);

  output->GetFieldData()->PassData(input->GetFieldData());
  rbfknn::detail::AddFieldArray(
    output->GetFieldData(), "GridDecimateRadius", &this->ComputedRadius, 1);
  rbfknn::detail::AddFieldArray(output->GetFieldData(), "GridSpacing", this->ComputedSpacing, 3);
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
  os << indent << "ComputedRadius: " << this->ComputedRadius << "\n";
  os << indent << "ComputedSpacing: " << this->ComputedSpacing[0] << " " << this->ComputedSpacing[1]
     << " " << this->ComputedSpacing[2] << "\n";
}
