// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnDecimateLocator.h"

#include "rbfknnDecimateReduction.h"
#include "rbfknnSysProgress.h"

#include "vtkAlgorithm.h"
#include "vtkPointData.h"

#include <algorithm>

namespace rbfknn
{
namespace detail
{

LocatorStrategy::LocatorStrategy(vtkAlgorithm* filter, const DecimationGrid& grid,
  const StagePoints& points, int k, int minimumSupport, vtkAbstractPointLocator* prototype)
  : Filter(filter)
  , Grid(grid)
  , Points(points)
  , K(k)
  , MinimumSupport(minimumSupport)
  , Cloud(MakeSearchCloud(points.GetXYZ(), prototype, true))
  , Search(this->Cloud.Pieces, this->Cloud.LocationXYZ(), this->Cloud.LocationStart(),
      this->Cloud.Sorted.Order.data(), grid.GetRadius(), k)
{
}

/// The support set of every candidate that `wanted` accepts, handed to `visit`, on
/// all threads, with progress over [begin, begin + span].
template <typename Wanted, typename Visit>
void LocatorStrategy::ForEachSupport(
  const Buffer<std::int64_t>& nodes, double begin, double span, Wanted&& wanted, Visit&& visit)
{
  const SortedCloud& sorted = this->Cloud.Sorted;
  ForWithProgress(this->Filter, static_cast<vtkIdType>(nodes.size()), begin, span,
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

void LocatorStrategy::Run(
  const Buffer<std::int64_t>& nodes, vtkPointData* outPD, Decimation& result)
{
  const bool withArrays = this->Points.GetData()->GetNumberOfArrays() > 0;
  std::vector<vtkIdType> outputIds;
  const vtkIdType kept = this->Means(nodes, withArrays ? 0.6 : 1.0, result, outputIds);
  if (withArrays && kept > 0 && !this->Filter->GetAbortOutput())
  {
    PointDataReduction reduction(this->Points.GetData(), outPD, kept, this->Points.GetInputIds());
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

vtkTypeInt64 LocatorStrategy::GetExamined()
{
  vtkTypeInt64 examined = 0;
  for (const NeighborScratch& local : this->Scratch)
  {
    examined += local.Examined;
  }
  return examined;
}

/// Pass 1: every candidate's support set, its size and mean; the kept ones into
/// `result` in node order, outputIds[c] their output id (-1: dropped). Returns the
/// number kept.
vtkIdType LocatorStrategy::Means(const Buffer<std::int64_t>& nodes, double span, Decimation& result,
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

} // namespace detail
} // namespace rbfknn
