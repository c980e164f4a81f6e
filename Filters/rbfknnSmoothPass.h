// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothPass.h
 * @brief One smoothing pass of vtkRBFKNNSmoothFilter over a working set (SmoothPass):
 * its settings, what it writes, and the outliers put back where they were.
 */
#ifndef rbfknnSmoothPass_h
#define rbfknnSmoothPass_h

#include "rbfknnSmoothKernel.h"
#include "rbfknnSmoothSearch.h"
#include "rbfknnSmoothTangentFit.h"

#include "vtkSMPThreadLocal.h"

#include <vector>

namespace rbfknn
{
namespace detail
{
class FeatureFit;
class OutlierRule;

/// What SmoothPass reads besides the points: the settings of one pass.
struct PassSettings
{
  const SpiralKernel* Kernel = nullptr;
  const TangentFit* Tangent = nullptr;   ///< TANGENT_PLANE, or null
  FeatureFit* Features = nullptr;        ///< FeaturePreserving, or null
  const OutlierRule* Outliers = nullptr; ///< the OutlierMode's rule
  bool Move = true;
};

/// What one pass writes, by working-set slot.
struct PassResult
{
  /// `gathers`: also the outlier rule's statistic of each point.
  PassResult(vtkIdType size, bool gathers)
    : Counts(size, 0)
    , Outlier(size, 0)
    , MovedNow(size, 0)
    , Statistic(gathers ? size : 0, 0.0)
  {
  }
  IntArray Counts;       ///< k'_i
  FlagArray Outlier;     ///< an outlier in this pass
  FlagArray MovedNow;    ///< moved by this pass
  DoubleArray Statistic; ///< OutlierRule::Statistic(), or empty
};

/// One smoothing pass (Documentation/Algorithm.md steps 3-5, and the class header's options) over
/// the slots of a working set, threaded: reads the sorted copy, writes the new
/// positions into `out` (3 doubles a slot) and the rest into `result`.
class SmoothPass
{
public:
  SmoothPass(
    const PassSearch& search, const PassSettings& settings, double* out, PassResult& result);

  void operator()(vtkIdType begin, vtkIdType end);

  /// The candidates the pass's searches examined (NeighborScratch::Examined).
  vtkTypeInt64 CandidatesExamined();

private:
  struct Scratch
  {
    NeighborScratch Neighbors;
    RankWeights Weights;
    TangentFit::Scratch Tangent;
  };

  /// Steps 3-5 for the point in slot o, whose neighbourhood is `neighbors`.
  void Smooth(vtkIdType o, const std::vector<Neighbor>& neighbors, Scratch& scratch);
  /// The DISTANCE mapping: y = the kernel applied to the mapping matrix.
  void Convolve(const std::vector<Neighbor>& neighbors, Scratch& scratch, double* y) const;
  /// The outputs of slot o are written in the input's order, at random in a large
  /// cloud: ask for their lines a few slots ahead.
  void PrefetchOutputs(vtkIdType o) const;

  const PassSearch* Input;
  const double* Sorted; // the current normalized points in SortedCloud slots
  PassSettings Settings;
  double* Out; // the smoothed positions, by slot
  int* Counts;
  unsigned char* Outlier;
  unsigned char* MovedNow;
  double* Statistic; // null unless the rule gathers
  vtkSMPThreadLocal<Scratch> Local;
};

/// Outliers stay where they were: their slots of `out` get back the positions the
/// pass read, for the search's slots `first` .. `last` - 1.
void KeepOutliers(
  const PassSearch& search, const FlagArray& outlier, double* out, vtkIdType first, vtkIdType last);

} // namespace detail
} // namespace rbfknn

#endif
