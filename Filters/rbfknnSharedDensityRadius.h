// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSharedDensityRadius.h
 * @brief The density radius of a cloud (Documentation/Algorithm.md step 2).
 */
#ifndef rbfknnSharedDensityRadius_h
#define rbfknnSharedDensityRadius_h

#include "rbfknnSysBuffer.h"

namespace rbfknn
{
namespace detail
{

/**
 * Documentation/Algorithm.md step 2 in the units of `xyz`: seed = the point nearest to `center`
 * (ties to the smallest index); d_k = distance from the seed to its k-th nearest
 * point, the seed counted first (the farthest point when there are fewer than k);
 * returns r0 when d_k <= r0, else r0 + step * ceil((d_k - r0) / step).
 * Exact and O(n): one pass and one std::nth_element, no locator.
 */
double EstimateDensityRadius(
  const Coordinates& xyz, const double center[3], int k, double r0, double step);

/// The radius of the arithmetic search r0, r0 + step, ... that reaches dk.
double RadiusReaching(double dk, double r0, double step);

} // namespace detail
} // namespace rbfknn

#endif
