// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnDecimateSizing.h"

#include "rbfknnSysThreads.h"

#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bitset>
#include <cmath>
#include <map>
#include <vector>

namespace rbfknn
{
namespace detail
{

bool ResolutionFromSpacing(const double range[3], const double spacing[3], int resolution[3])
{
  for (int a = 0; a < 3; ++a)
  {
    // vtkVoxelGrid's LEAF_SIZE style: the quotient truncated to an int, then at least 1
    // (vtkStaticPointLocator's rule), so that both make the same cells.
    const double intervals = range[a] > 0.0 ? range[a] / spacing[a] : 0.0;
    if (!(intervals < static_cast<double>(VTK_INT_MAX) + 1.0))
    {
      return false;
    }
    resolution[a] = std::max(1, static_cast<int>(intervals));
  }
  return true;
}

namespace
{
/// Points per chunk of CountKeptNodes(): fixed, so that the work does not depend on
/// the threads.
constexpr vtkIdType CountChunk = vtkIdType(1) << 14;

/**
 * visit(chunk, node id) for each node within r of each point, threaded over chunks of
 * points; false, with the enumeration cut short, when the points' boxes exceed
 * MaximumCandidatePairs nodes.
 */
template <typename Visit>
bool VisitNodesWithin(const DecimationGrid& grid, const StagePoints& points, Visit&& visit)
{
  const vtkIdType n = points.Size();
  const vtkIdType chunks = (n + CountChunk - 1) / CountChunk;
  std::atomic<std::int64_t> visited{ 0 };
  For(0, chunks, 1,
    [&](vtkIdType c0, vtkIdType c1)
    {
      for (vtkIdType c = c0; c < c1 && visited.load() <= MaximumCandidatePairs; ++c)
      {
        std::int64_t boxes = 0;
        for (vtkIdType i = c * CountChunk, e = std::min(n, (c + 1) * CountChunk); i < e; ++i)
        {
          double q[3];
          points.Get(i, q);
          std::int64_t box[6];
          grid.Box(q, box);
          // A radius covering many nodes stops the count before it enumerates them.
          boxes += DecimationGrid::Volume(box);
          if (boxes + visited.load() > MaximumCandidatePairs)
          {
            break;
          }
          grid.ForEachWithin(q, box, [&](std::int64_t id, double) { visit(c, id); });
        }
        visited += boxes;
      }
    });
  return visited.load() <= MaximumCandidatePairs;
}

/// MinimumSupport 1 on a grid of at most this many nodes (or 64 a point) counts its
/// nodes in a bitmap (at most 8 MiB, or 8 bytes a point) instead of sorting their ids.
constexpr std::int64_t BitmapNodes = std::int64_t(1) << 26;
} // namespace

std::int64_t CountKeptNodes(
  const DecimationGrid& grid, const StagePoints& points, int k, int minimumSupport)
{
  if (minimumSupport > k)
  {
    return 0;
  }
  const std::int64_t nodes = grid.GetNumberOfNodes();
  if (minimumSupport <= 1 && nodes <= std::max(BitmapNodes, 64 * std::int64_t(points.Size())))
  {
    std::vector<std::atomic<std::uint64_t>> bits(static_cast<size_t>((nodes + 63) / 64));
    if (!VisitNodesWithin(grid, points,
          [&](vtkIdType, std::int64_t id)
          {
            bits[static_cast<size_t>(id >> 6)].fetch_or(
              std::uint64_t(1) << (id & 63), std::memory_order_relaxed);
          }))
    {
      return -1;
    }
    std::int64_t kept = 0;
    for (const auto& word : bits)
    {
      kept += std::bitset<64>(word.load(std::memory_order_relaxed)).count();
    }
    return kept;
  }
  // Otherwise each chunk lists its points' nodes; the sort makes their order moot.
  std::vector<std::vector<std::int64_t>> lists(
    static_cast<size_t>((points.Size() + CountChunk - 1) / CountChunk));
  if (!VisitNodesWithin(grid, points,
        [&](vtkIdType c, std::int64_t id) { lists[static_cast<size_t>(c)].push_back(id); }))
  {
    return -1;
  }
  size_t total = 0;
  for (const auto& ids : lists)
  {
    total += ids.size();
  }
  std::vector<std::int64_t> all;
  all.reserve(total);
  for (auto& ids : lists)
  {
    all.insert(all.end(), ids.begin(), ids.end());
    std::vector<std::int64_t>().swap(ids);
  }
  vtkSMPTools::Sort(all.begin(), all.end());
  std::int64_t kept = 0;
  for (size_t i = 0; i < all.size();)
  {
    size_t j = i + 1;
    while (j < all.size() && all[j] == all[i])
    {
      ++j;
    }
    kept += static_cast<std::int64_t>(j - i) >= minimumSupport ? 1 : 0;
    i = j;
  }
  return kept;
}

namespace
{
using Resolution = std::array<int, 3>;

/// The grids past the bracket that the target search also counts.
constexpr int FinerGridsTried = 2;

/// The grids of one search and their counts, each counted once; the best so far.
class TargetCounter
{
public:
  TargetCounter(std::int64_t target,
    const std::function<std::int64_t(const int resolution[3])>& count, TargetSearchResult& result)
    : Target(target)
    , Count(count)
    , Result(result)
  {
  }
  /// Above the target (or unusable: treated as too fine).
  bool Above(const Resolution& grid)
  {
    const std::int64_t c = this->Evaluate(grid);
    return c < 0 || c > this->Target;
  }
  std::int64_t Evaluate(const Resolution& grid)
  {
    const auto found = this->Counted.find(grid);
    if (found != this->Counted.end())
    {
      return found->second;
    }
    const std::int64_t c = this->Count(grid.data());
    this->Counted[grid] = c;
    ++this->Result.Evaluations;
    // Strictly larger: among equal counts the first grid counted stays.
    if (c >= 0 && c <= this->Target && c > this->Best)
    {
      this->Best = c;
      std::copy(grid.begin(), grid.end(), this->Result.Resolution);
      this->Result.Count = c;
    }
    return c;
  }

private:
  std::int64_t Target;
  const std::function<std::int64_t(const int resolution[3])>& Count;
  TargetSearchResult& Result;
  std::map<Resolution, std::int64_t> Counted;
  std::int64_t Best = -1;
};
/// The grid of cubic spacing s (false: too fine for an int resolution).
bool GridAt(const double range[3], double s, Resolution& grid)
{
  const double spacing[3] = { s, s, s };
  return ResolutionFromSpacing(range, spacing, grid.data());
}

/// The count is not monotone in s: the few grids finer than the first one above the
/// target (at s = lo) may fall back below it, with more points than the bracket's.
void CountFinerGrids(const double range[3], double lo, TargetCounter& counter)
{
  for (int finer = 0; finer < FinerGridsTried && lo > 0.0; ++finer)
  {
    Resolution grid = { 0, 0, 0 };
    if (!GridAt(range, lo, grid))
    {
      return;
    }
    double next = 0.0; // the largest s at which one more interval appears on an axis
    for (int a = 0; a < 3; ++a)
    {
      next = range[a] > 0.0 ? std::max(next, range[a] / (grid[a] + 1.0)) : next;
    }
    Resolution stepped = grid;
    for (int nudge = 0; nudge < 4 && stepped == grid; ++nudge)
    {
      if (!GridAt(range, next, stepped))
      {
        return;
      }
      next = stepped == grid ? std::nextafter(next, 0.0) : next;
    }
    lo = next;
    counter.Evaluate(stepped);
  }
}
} // namespace

bool SearchTargetResolution(const double range[3], std::int64_t target, std::int64_t plateau,
  const std::function<std::int64_t(const int resolution[3])>& count, TargetSearchResult& result)
{
  TargetCounter counter(target, count, result);
  const double largest = std::max({ range[0], range[1], range[2] });
  const auto gridAt = [&](double s, Resolution& grid) { return GridAt(range, s, grid); };
  Resolution coarse = { 1, 1, 1 };
  result.Coarsest = counter.Evaluate(coarse);
  if (counter.Above(coarse) || !(largest > 0.0))
  {
    return !counter.Above(coarse);
  }
  // Refine s from the coarsest grid (s = the largest extent) until the count exceeds
  // the target: each step jumps by the factor a surface's count (about s^-2) asks for,
  // from 1/2 to 1/64; two steps in a row that add no point, at a count of at least
  // `plateau`, mean the grid is as fine as useful (a dense clump far from the rest can
  // hold the count still over coarse steps, hence the floor).
  double hi = largest, lo = 0.0;
  std::int64_t countHi = result.Coarsest, countLo = -1, previous = result.Coarsest;
  Resolution gridHi = coarse, gridLo = coarse;
  bool bracket = false;
  for (int step = 0, flat = 0; step < 64 && flat < 2; ++step)
  {
    const double ratio = static_cast<double>(std::max<std::int64_t>(countHi, 1)) / target;
    const double s = hi * std::min(0.5, std::max(1.0 / 64.0, std::sqrt(ratio)));
    Resolution grid = { 0, 0, 0 }; // no grid: too fine for an int resolution
    const std::int64_t c = gridAt(s, grid) ? counter.Evaluate(grid) : -1;
    if (c < 0 || c > target)
    {
      lo = s;
      gridLo = grid;
      countLo = c;
      bracket = true;
      break;
    }
    flat = c <= previous && c >= plateau ? flat + 1 : 0;
    previous = std::max(previous, c);
    hi = s;
    gridHi = grid;
    countHi = c;
  }
  // Narrow [lo, hi] (lo's grid above the target, hi's at most it) until they are
  // consecutive grids (no s strictly between them left): at the s where the log-log
  // line through both counts meets the target, kept within the middle 80% of the
  // interval, and at its geometric middle after two moves of the same end.
  bool lastAbove = false;
  for (int step = 0, sameEnd = 0; bracket && step < 200; ++step)
  {
    double fraction = 0.5; // of log(hi / lo), from lo
    if (countLo > 0 && countHi > 0 && sameEnd < 2)
    {
      const double t = (std::log(static_cast<double>(countLo)) - std::log(double(target))) /
        (std::log(static_cast<double>(countLo)) - std::log(static_cast<double>(countHi)));
      fraction = std::isfinite(t) ? std::min(0.9, std::max(0.1, t)) : 0.5;
    }
    const double s = lo * std::pow(hi / lo, fraction);
    if (!(s > lo && s < hi))
    {
      break;
    }
    Resolution grid = { 0, 0, 0 };
    const bool usable = gridAt(s, grid);
    const bool above = !usable || (grid != gridHi && (grid == gridLo || counter.Above(grid)));
    if (above)
    {
      lo = s;
      countLo = usable ? counter.Evaluate(grid) : -1;
      gridLo = usable ? grid : gridLo;
    }
    else
    {
      hi = s;
      countHi = counter.Evaluate(grid);
      gridHi = grid;
    }
    sameEnd = step > 0 && above == lastAbove ? sameEnd + 1 : 0;
    lastAbove = above;
  }
  if (bracket)
  {
    CountFinerGrids(range, lo, counter);
  }
  return true;
}

} // namespace detail
} // namespace rbfknn
