// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnDecimateBinning.h
 * @brief The decimation's binning strategy: each point binned to the nodes within r
 * of it by a counting sort, each node's k nearest selected in its bucket.
 */
#ifndef rbfknnDecimateBinning_h
#define rbfknnDecimateBinning_h

#include "rbfknnDecimateGrid.h"
#include "rbfknnDecimateStrategy.h"
#include "rbfknnSysBuffer.h"

#include <cstdint>
#include <vector>

class vtkAlgorithm;
class vtkPointData;

namespace rbfknn
{
namespace detail
{

/// One point within r of one node (BinningStrategy): the node as its offset in its
/// bucket.
struct BinningPair
{
  double Dist2;
  std::uint32_t Id;
  std::uint32_t Node;
};

/**
 * The binning strategy's buffers, kept by the filter from one execution to the next
 * (their capacity is reused: no allocation, no page faults when the cloud does not
 * grow).
 */
struct BinningBuffers
{
  Buffer<std::uint32_t> Counts;      ///< per chunk and bucket: counts, then cursors
  Buffer<std::uint32_t> BucketStart; ///< the first pair of each bucket, and the total
  Buffer<std::uint32_t> KeptBefore;  ///< per bucket: the kept nodes before it
  Buffer<BinningPair> Pairs;
  /// A chunk's pairs in point order, alone on its cache lines: the threads staging
  /// side by side each move their own vector's end at every pair.
  struct alignas(64) StagedChunk
  {
    Buffer<BinningPair> Pairs;
  };
  std::vector<StagedChunk> Staged; ///< per chunk
  /// A kept node's support count and mean, from the selection (staged runs).
  struct NodeMean
  {
    double Mean[3];
    int Count;
  };
  std::vector<Buffer<NodeMean>> Means; ///< per bucket, its kept nodes in node order
};

/**
 * SearchStrategy BINNING: every point is binned to the nodes within r of it, with its
 * exact distance, by a counting sort on buckets of consecutive node ids (one visit of
 * each point's box, two for a large cloud, threaded over chunks of points); each
 * bucket is then ordered by node and each node keeps its k nearest by (distance, id),
 * with std::nth_element and a sort of those k only (threaded over buckets). No search
 * structure and no comparison sort of the whole pair list. The pairs of a node may
 * arrive in any order: (distance, id) is a total order, so the output does not depend
 * on threads.
 */
class BinningStrategy
{
public:
  BinningStrategy(vtkAlgorithm* filter, const DecimationGrid& grid, const StagePoints& points,
    int k, int minimumSupport, BinningBuffers& buffers)
    : Filter(filter)
    , Grid(grid)
    , Points(points)
    , K(k)
    , MinimumSupport(minimumSupport)
    , Counts(buffers.Counts)
    , BucketStart(buffers.BucketStart)
    , KeptBefore(buffers.KeptBefore)
    , Pairs(buffers.Pairs)
    , Staged(buffers.Staged)
    , Means(buffers.Means)
  {
  }

  /// Steps 3-5 of Documentation/Algorithm.md; the reduced point data go to `outPD`.
  /// False, having done nothing else, when the points do not fit the strategy: their
  /// boxes hold more than DenseBoxes nodes a point in all (a dense cluster: the pairs
  /// are redundant) or more than 32-bit counts, or ids or node offsets need more bits.
  bool Run(vtkPointData* outPD, Decimation& result);

  /// The point-node pairs tested (GetNumberOfCandidatesExamined()).
  vtkTypeInt64 GetExamined() const { return this->Examined; }

private:
  using Pair = BinningPair;
  struct OrderScratch;
  struct KeptRun;

  // The buckets and the pairs in them (Run() up to the selection).
  void ChooseBuckets();
  std::int64_t CountStride() const;
  void ChunkRange(vtkIdType c, vtkIdType& first, vtkIdType& last) const;
  template <typename Start, typename Visit>
  bool VisitBoxes(std::int64_t limit, Start&& start, Visit&& visit);
  bool CountPairs(std::int64_t limit);
  void Offsets();
  bool StagePairs(std::int64_t limit);
  template <typename Write>
  void FillPairs(Write&& write);
  void MoveStagedPairs();
  void WritePairs();
  template <typename Visit>
  void ForEachRun(std::int64_t b, Visit&& visit) const;
  template <typename Visit>
  void ForEachSelectedRun(std::int64_t b, Visit&& visit) const;

  // Each node's support set selected in its bucket, and the output written.
  bool Kept(std::int64_t first, std::int64_t size) const;
  void OrderByNode(std::int64_t b, OrderScratch& scratch);
  bool SelectSupports();
  bool HasMeans(std::int64_t b) const;
  void PrefetchRun(const Pair* run, std::int64_t count) const;
  void RunMean(const Pair* run, int count, double mean[3]) const;
  void BucketMeans(std::int64_t b, Buffer<BinningBuffers::NodeMean>& means) const;
  template <typename Wanted, typename Flush>
  void ForEachKeptBlock(std::int64_t b0, std::int64_t b1, std::vector<KeptRun>& runs,
    Wanted&& wanted, Flush&& flush) const;
  void WriteNodes(vtkPointData* outPD, Decimation& result);

  vtkAlgorithm* Filter;
  const DecimationGrid& Grid;
  const StagePoints& Points;
  int K;
  int MinimumSupport;
  vtkTypeInt64 Examined = 0;
  int Shift = 0;
  std::int64_t Mask = 0; ///< 2^Shift - 1
  std::int64_t NumberOfBuckets = 1;
  vtkIdType Chunks = 1;
  Buffer<std::uint32_t>& Counts;
  Buffer<std::uint32_t>& BucketStart;
  Buffer<std::uint32_t>& KeptBefore;
  Buffer<Pair>& Pairs;
  std::vector<BinningBuffers::StagedChunk>& Staged;
  std::vector<Buffer<BinningBuffers::NodeMean>>& Means;
  bool MeansSelected = false; ///< SelectSupports() may take means (staged runs)
};

} // namespace detail
} // namespace rbfknn

#endif
