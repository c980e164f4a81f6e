// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnDecimateSizing.h
 * @brief The decimation's grid resolution from a spacing in data units or from a target
 * number of output points, and the count of kept nodes without the reductions.
 */
#ifndef rbfknnDecimateSizing_h
#define rbfknnDecimateSizing_h

#include "rbfknnDecimateGrid.h"
#include "rbfknnDecimateStrategy.h"

#include <cstdint>
#include <functional>

namespace rbfknn
{
namespace detail
{

/**
 * The resolution a spacing S gives on a box of `range`, vtkVoxelGrid's divisions for
 * LeafSize S: T_a = floor(range_a / S_a), at least 1 (1 on a flat axis). False when an
 * axis would need more than VTK_INT_MAX intervals.
 */
bool ResolutionFromSpacing(const double range[3], const double spacing[3], int resolution[3]);

/**
 * The nodes of `grid` that would yield an output point: those with at least
 * `minimumSupport` points of `points` within r (none when minimumSupport > k, since
 * |L| <= k). Enumerates each point's nodes within r into a bitmap of the nodes
 * (MinimumSupport 1 on a grid of moderate size) or lists and sorts their ids: no
 * support set is selected and nothing reduced. -1 when the points' boxes exceed
 * MaximumCandidatePairs nodes.
 */
std::int64_t CountKeptNodes(
  const DecimationGrid& grid, const StagePoints& points, int k, int minimumSupport);

/// What SearchTargetResolution() found.
struct TargetSearchResult
{
  int Resolution[3] = { 1, 1, 1 };
  std::int64_t Count = 0;    ///< the output count of that grid
  std::int64_t Coarsest = 0; ///< the count of the coarsest grid (1 1 1)
  int Evaluations = 0;       ///< the distinct grids counted
};

/**
 * GridSizing TARGET_COUNT: among the grids of cubic spacing s (ResolutionFromSpacing()
 * with S = (s, s, s)), the one with the largest output count at most `target`.
 * `count(resolution)` gives a grid's output count, or -1 for a grid that cannot be
 * used (too many nodes or candidate pairs: treated as too fine). From s = the box's
 * largest extent, s shrinks until the count exceeds `target`; the bracket is then
 * narrowed down to two consecutive grids, the finer above `target`, and the two grids
 * after it are counted too (the count is not monotone in s). Returns the best grid
 * counted, never one above `target`. Refining stops early when two steps add no point
 * at a count of at least `plateau` (the finest useful grid: `target` at least what any
 * grid gives), or when s is too fine for an int resolution or a 64-bit node count. False when even
 * the coarsest grid gives more than `target` points.
 */
bool SearchTargetResolution(const double range[3], std::int64_t target, std::int64_t plateau,
  const std::function<std::int64_t(const int resolution[3])>& count, TargetSearchResult& result);

} // namespace detail
} // namespace rbfknn

#endif
