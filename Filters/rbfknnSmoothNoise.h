// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothNoise.h
 * @brief The automatic NumberOfIterations of vtkRBFKNNSmoothFilter: the noise estimate
 * (EstimateNoise) and the stopping rule (Discrepancy), Documentation/Algorithm.md,
 * "Automatic iterations".
 */
#ifndef rbfknnSmoothNoise_h
#define rbfknnSmoothNoise_h

#include "rbfknnSharedDistributed.h"
#include "rbfknnSharedInput.h"
#include "rbfknnSharedNormalization.h"
#include "rbfknnSysBuffer.h"

class vtkAbstractPointLocator;
class vtkPoints;

namespace rbfknn
{
namespace detail
{

/**
 * The standard deviation of the noise across the surface, in the units of `xyz`: the
 * median over a sample of the points of the residual variance of a quadric fitted to
 * the neighbours within a radius, corrected for the neighbourhood's truncation of the
 * noise, with the radius max(`radius`, 2.5 sigma) (at most 8 `radius`) refined to a
 * fixed point. 0 when no
 * sampled neighbourhood holds enough points. Collective; the same value on every rank
 * and in a serial run.
 */
double EstimateNoise(const Distributed& ranks, Coordinates& xyz, const vtkIdType* globalIds,
  vtkIdType globalCount, double radius, vtkAbstractPointLocator* prototype);

/**
 * The discrepancy rule: passes go on until the RMS displacement of the points from the
 * input reaches the noise estimate, and the last pass is taken only in the share that
 * brings it there. Sums are in fixed point, so the result does not depend on how the
 * points are split among threads and ranks.
 */
class Discrepancy
{
public:
  Discrepancy(const Distributed& ranks, double sigma)
    : Ranks(ranks)
    , Sigma(sigma)
  {
  }

  /**
   * After a pass: `before` the positions it read (with `beforeIds`, their input ids),
   * `after` those it wrote for the points still kept (`cloud`, a subsequence of the
   * former), `input` the input points in the same frame as `frame` maps them. Returns
   * the share t in [0, 1] of the pass to keep: 1 to go on, less to stop there (after
   * Blend()).
   */
  double Share(const Coordinates& before, const Buffer<vtkIdType>& beforeIds,
    const PointBuffer& cloud, vtkPoints* input, const Normalization& frame) const;

  /// cloud <- before + t (cloud - before), point by point.
  static void Blend(
    const Coordinates& before, const Buffer<vtkIdType>& beforeIds, PointBuffer& cloud, double t);

private:
  const Distributed& Ranks;
  double Sigma;
};

} // namespace detail
} // namespace rbfknn

#endif
