// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnDecimateLocator.h
 * @brief The decimation's locator strategy: each candidate node queries its k nearest
 * points through a locator.
 */
#ifndef rbfknnDecimateLocator_h
#define rbfknnDecimateLocator_h

#include "rbfknnDecimateGrid.h"
#include "rbfknnDecimateStrategy.h"
#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSharedSearchCloud.h"
#include "rbfknnSysBuffer.h"

#include "vtkSMPThreadLocal.h"

#include <cstdint>
#include <vector>

class vtkAbstractPointLocator;
class vtkAlgorithm;
class vtkPointData;

namespace rbfknn
{
namespace detail
{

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
  LocatorStrategy(vtkAlgorithm* filter, const DecimationGrid& grid, const StagePoints& points,
    int k, int minimumSupport, vtkAbstractPointLocator* prototype);

  /// Steps 3-5 of Documentation/Algorithm.md on `nodes`, into `result`; point data to
  /// `outPD`.
  void Run(const Buffer<std::int64_t>& nodes, vtkPointData* outPD, Decimation& result);

  /// The candidates the searches examined (GetNumberOfCandidatesExamined()).
  vtkTypeInt64 GetExamined();

private:
  vtkIdType Means(const Buffer<std::int64_t>& nodes, double span, Decimation& result,
    std::vector<vtkIdType>& outputIds);
  template <typename Wanted, typename Visit>
  void ForEachSupport(
    const Buffer<std::int64_t>& nodes, double begin, double span, Wanted&& wanted, Visit&& visit);

  vtkAlgorithm* Filter;
  const DecimationGrid& Grid;
  const StagePoints& Points;
  int K;
  int MinimumSupport;
  const SearchCloud Cloud;
  const NeighborSearch Search;
  vtkSMPThreadLocal<NeighborScratch> Scratch;
};

} // namespace detail
} // namespace rbfknn

#endif
