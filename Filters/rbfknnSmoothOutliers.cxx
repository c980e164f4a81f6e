// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSmoothOutliers.h"

#include "rbfknnSharedDistributed.h"
#include "vtkRBFKNNSmoothFilter.h"

#include <algorithm>
#include <cmath>

namespace rbfknn
{
namespace detail
{
namespace
{

/// NEIGHBOR_COUNT, the paper's rule: fewer than OutlierThreshold neighbours within the
/// radius, in each pass; a point at a time, so the passes may stream.
class NeighborCountRule : public OutlierRule
{
public:
  explicit NeighborCountRule(const OutlierSettings& settings)
    : Threshold(settings.Threshold)
  {
  }
  const char* Name() const override { return "NeighborCount"; }
  bool Streams() const override { return true; }
  bool Test(const std::vector<Neighbor>& neighbors) const override
  {
    return static_cast<int>(neighbors.size()) < this->Threshold;
  }

private:
  int Threshold;
};

/**
 * STATISTICAL: d_i, the mean distance to the K - 1 nearest other points (those beyond
 * the radius counted at the radius), above mean(d) + OutlierDeviations sd(d) over the
 * whole cloud. Decided once, on the input (the first pass), since moved points would
 * shift the statistics; the points it flags stay outliers in the later passes. The
 * limit needs every d_i, so no pass of this rule streams.
 */
class StatisticalRule : public OutlierRule
{
public:
  explicit StatisticalRule(const OutlierSettings& settings)
    : Settings(settings)
  {
  }
  const char* Name() const override { return "Statistical"; }
  bool Streams() const override { return false; }
  bool Gathers(int pass) const override { return pass == 0; }
  double Statistic(const std::vector<Neighbor>& neighbors) const override
  {
    const int k = this->Settings.NumberOfNeighbors;
    if (k <= 1)
    {
      return 0.0;
    }
    double sum = 0.0;
    for (const auto& nb : neighbors)
    {
      sum += std::sqrt(nb.Dist2);
    }
    const int missing = std::max(k - static_cast<int>(neighbors.size()), 0);
    return (sum + missing * this->Settings.Radius) / (k - 1);
  }
  bool Test(const std::vector<Neighbor>&) const override { return false; }
  void Decide(int pass, const DoubleArray& statistic, const WorkingSet& set,
    const Distributed& ranks, const FlagArray& flagged, FlagArray& outlier) const override
  {
    if (pass == 0)
    {
      this->FlagOutliers(statistic, set.OwnSlots(), ranks, outlier);
      return;
    }
    for (size_t i = 0; i < flagged.size(); ++i)
    {
      if (flagged[i])
      {
        outlier[set.Slot(static_cast<vtkIdType>(i))] = 1;
      }
    }
  }

private:
  /// d_i > mean(d) + deviations * sd(d), over the entries `own` lists (all of them
  /// when null) summed over all ranks, serially in point order.
  void FlagOutliers(const DoubleArray& meanDistance, const std::vector<vtkIdType>* own,
    const Distributed& ranks, FlagArray& outlier) const
  {
    const size_t n = own ? own->size() : meanDistance.size();
    auto entry = [&](size_t j) { return meanDistance[own ? (*own)[j] : j]; };
    double sums[2] = { 0.0, static_cast<double>(n) };
    for (size_t j = 0; j < n; ++j)
    {
      sums[0] += entry(j);
    }
    ranks.Sum(sums, 2);
    if (sums[1] == 0.0)
    {
      return;
    }
    const double mean = sums[0] / sums[1];
    double variance = 0.0;
    for (size_t j = 0; j < n; ++j)
    {
      variance += (entry(j) - mean) * (entry(j) - mean);
    }
    ranks.Sum(&variance, 1);
    const double limit = mean + this->Settings.Deviations * std::sqrt(variance / sums[1]);
    for (size_t i = 0; i < meanDistance.size(); ++i)
    {
      outlier[i] = meanDistance[i] > limit ? 1 : 0;
    }
  }

  OutlierSettings Settings;
};

} // namespace

std::unique_ptr<OutlierRule> MakeOutlierRule(int mode, const OutlierSettings& settings)
{
  switch (mode)
  {
    case vtkRBFKNNSmoothFilter::STATISTICAL:
      return std::unique_ptr<OutlierRule>(new StatisticalRule(settings));
    default:
      return std::unique_ptr<OutlierRule>(new NeighborCountRule(settings));
  }
}

} // namespace detail
} // namespace rbfknn
