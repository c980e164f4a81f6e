// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothOutliers.h
 * @brief The outlier rules of vtkRBFKNNSmoothFilter, one class each behind OutlierRule,
 * made from the OutlierMode value by MakeOutlierRule().
 *
 * A new rule is a class here and a value of vtkRBFKNNSmoothFilter::OutlierModes (with
 * its entry in the XML's enumeration): the passes ask the rule whether they may stream,
 * what to gather of each point, which point is an outlier at once, and which after
 * the pass.
 */
#ifndef rbfknnSmoothOutliers_h
#define rbfknnSmoothOutliers_h

#include "rbfknnSmoothSearch.h"

#include <memory>
#include <vector>

namespace rbfknn
{
namespace detail
{
class Distributed;
class WorkingSet;

/// What the rules read of the filter and the run.
struct OutlierSettings
{
  int Threshold = 0;         ///< OutlierThreshold
  double Deviations = 0.0;   ///< OutlierDeviations
  int NumberOfNeighbors = 1; ///< min(k, number of points in the cloud)
  double Radius = 0.0;       ///< r, normalized
};

/**
 * One way of finding outliers. An outlier of a pass stays where it was in that pass,
 * and is removed or flagged (RemoveOutliers, ComputeOutlierFlags). Test() and
 * Statistic() run on the pass's threads, so they only read the rule.
 */
class OutlierRule
{
public:
  virtual ~OutlierRule() = default;
  /// The OutlierMode's name (GetOutlierModeAsString()).
  virtual const char* Name() const = 0;
  /// False for a rule that decides only once every point has been seen: its passes
  /// then search the whole cloud, since a slab's points may still have to go back.
  virtual bool Streams() const = 0;
  /// Whether pass `pass` gathers Statistic() of every point for Decide().
  virtual bool Gathers(int /*pass*/) const { return false; }
  /// A point's statistic, from its neighbourhood (passes that Gathers()).
  virtual double Statistic(const std::vector<Neighbor>& /*neighbors*/) const { return 0.0; }
  /// Whether a point is an outlier of the pass as soon as its neighbourhood is known
  /// (it then does not move).
  virtual bool Test(const std::vector<Neighbor>& neighbors) const = 0;
  /// After pass `pass` (collective): the outliers decided on the whole pass, set in
  /// `outlier` (by slot of `set`) from `statistic` (by slot of `set`, empty unless
  /// Gathers()) and `flagged` (this rank's points that were outliers of an earlier
  /// pass). Nothing for a rule that decides in Test() alone.
  virtual void Decide(int /*pass*/, const DoubleArray& /*statistic*/, const WorkingSet& /*set*/,
    const Distributed& /*ranks*/, const FlagArray& /*flagged*/, FlagArray& /*outlier*/) const
  {
  }
};

/// The rule of OutlierMode `mode` (vtkRBFKNNSmoothFilter::OutlierModes; NEIGHBOR_COUNT
/// for an unknown value).
std::unique_ptr<OutlierRule> MakeOutlierRule(int mode, const OutlierSettings& settings);

} // namespace detail
} // namespace rbfknn

#endif
