// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnDecimateBinning.h"

#include "rbfknnDecimateReduction.h"
#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSysProgress.h"

#include "vtkAlgorithm.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <memory>

namespace rbfknn
{
namespace detail
{

namespace
{
using Pair = BinningPair;

/// The binning strategy counts its pairs in 32 bits.
constexpr std::int64_t MaximumBinnedPairs = std::numeric_limits<std::uint32_t>::max();
/// The binning visits each point's box once up to this many points, its pairs kept in
/// a second buffer (faster than two visits), and twice beyond, where that second copy
/// of the pairs would add a large share of the input's size to the peak memory.
constexpr vtkIdType StagedPoints = vtkIdType(1) << 20;

/// Shift such that the buckets of 2^Shift node ids are about n / 4096 (at most
/// 1024): few enough that writing the pairs into them streams through the cache and
/// the TLB, small enough that each bucket's pairs are then ordered by node in cache.
int BucketShift(const DecimationGrid& grid, vtkIdType n)
{
  const std::int64_t target = std::min<std::int64_t>(1024, std::max<std::int64_t>(1, n / 4096));
  const std::int64_t last = grid.GetNumberOfNodes() - 1;
  int shift = 0;
  while ((last >> shift) + 1 > target)
  {
    ++shift;
  }
  return shift;
}

/// The order of a node's support set: nearer first, ties by id (a total order).
bool Nearer(const Pair& a, const Pair& b)
{
  return a.Dist2 < b.Dist2 || (a.Dist2 == b.Dist2 && a.Id < b.Id);
}

/// The order of a bucket's pairs: by node.
bool ByNode(const Pair& a, const Pair& b)
{
  return a.Node < b.Node;
}

/// Sort the pairs [first, last) by `less`: an insertion sort in place for the few of
/// a node or a sub-bucket (at most k = 25 nearest by default; std::sort's call and
/// set-up cost more than the sort), std::sort beyond.
template <typename Less>
void SortPairs(Pair* first, Pair* last, Less less)
{
  if (last - first > 32)
  {
    std::sort(first, last, less);
    return;
  }
  for (Pair* p = first + 1; p < last; ++p)
  {
    const Pair pair = *p;
    Pair* q = p;
    for (; q > first && less(pair, *(q - 1)); --q)
    {
      *q = *(q - 1);
    }
    *q = pair;
  }
}

/// A counting sort of the `size` pairs at `from` into `to` by key(pair), in
/// [0, keys): `counts` ends as the end of each key's run in `to`.
template <typename Key>
void CountingSort(const Pair* from, std::uint32_t size, Pair* to, std::uint32_t keys, Key&& key,
  std::vector<std::uint32_t>& counts)
{
  counts.assign(keys + 1, 0);
  for (std::uint32_t p = 0; p < size; ++p)
  {
    ++counts[key(from[p]) + 1];
  }
  for (std::uint32_t s = 0; s < keys; ++s)
  {
    counts[s + 1] += counts[s];
  }
  for (std::uint32_t p = 0; p < size; ++p)
  {
    to[counts[key(from[p])]++] = from[p];
  }
}

/// The bits of a sub-bucket's counts in a part of a bucket (see OrderByNode()).
constexpr int PartSubBits = 14;

/**
 * The pairs a kept node a bucket must hold (on average) for SelectSupports() to take
 * the bucket's means: then a node's pairs are many, read once instead of twice and on
 * the core that has them in its cache. Where the nodes hold few (a fine grid) that
 * gains nothing, and the buffer of means costs 32 bytes a kept node.
 */
constexpr std::uint32_t DenseRuns = 8;

/// The kept nodes ahead of the one whose mean is taken whose points are prefetched
/// (the points are read in the order of the pairs, random in the cloud).
constexpr int MeanAhead = 4;
} // namespace

/// The scratch of OrderByNode(): the bucket by part, the part and sub-bucket counts.
struct BinningStrategy::OrderScratch
{
  std::vector<Pair> Copy;
  std::vector<std::uint32_t> PartCounts;
  std::vector<std::uint32_t> Counts;
};

/// A kept node's support (its first pair and count) and output id.
struct BinningStrategy::KeptRun
{
  std::int64_t First;
  int Count;
  vtkIdType Output;
  bool HasMean; ///< its mean in Means (HasMeans())
};

bool BinningStrategy::Run(vtkPointData* outPD, Decimation& result)
{
  const vtkIdType n = this->Points.Size();
  if (n > MaximumBinnedPairs || BucketShift(this->Grid, n) > 32)
  {
    return false;
  }
  this->ChooseBuckets();
  const std::int64_t limit = std::min<std::int64_t>(DenseBoxes * n, MaximumBinnedPairs);
  // Up to StagedPoints points (and node ids of 32 bits), the point boxes are visited
  // once, their pairs kept in point order by chunk, then moved to their buckets;
  // beyond, twice (a count, then the write), with no second copy of the pairs.
  const bool staged = n <= StagedPoints &&
    this->Grid.GetNumberOfNodes() <= std::int64_t(std::numeric_limits<std::uint32_t>::max());
  if (!(staged ? this->StagePairs(limit) : this->CountPairs(limit)))
  {
    return false;
  }
  // Staged runs may compute the means as they select (SelectSupports()); beyond,
  // WriteNodes() does, with no buffer of means.
  this->MeansSelected = staged;
  // Progress (and the abort check) between the stages too, on the calling thread.
  this->Filter->UpdateProgress(0.15);
  if (staged)
  {
    this->MoveStagedPairs();
  }
  else
  {
    this->WritePairs();
  }
  if (this->Filter->CheckAbort())
  {
    return true; // Execute() leaves an empty output
  }
  this->Filter->UpdateProgress(0.3);
  if (this->SelectSupports()) // else aborted, as above
  {
    this->WriteNodes(outPD, result);
  }
  return true;
}

/// Buckets of 2^Shift consecutive node ids (BucketShift()), each ordered by node in
/// OrderByNode(). Chunks of points of at least 32768 (one chunk, on the calling
/// thread, for a small cloud; see Grain() in rbfknnSysProgress.h), up to 8 a thread,
/// which the threads take as they come free (one on one thread): cores of unequal
/// speed then share the work evenly. A bucket holds its chunks' pairs chunk after
/// chunk, in point order whatever the chunks: same output.
inline void BinningStrategy::ChooseBuckets()
{
  const vtkIdType n = this->Points.Size();
  this->Shift = BucketShift(this->Grid, n);
  this->NumberOfBuckets = ((this->Grid.GetNumberOfNodes() - 1) >> this->Shift) + 1;
  this->Mask = (std::int64_t(1) << this->Shift) - 1;
  this->Chunks = ChunkCount(n, 32768, 8);
}

/// The distance between two chunks' rows of Counts: a cache line more than a row, so
/// that two threads never write to the same line (a few buckets share one otherwise).
inline std::int64_t BinningStrategy::CountStride() const
{
  return this->NumberOfBuckets + 64 / sizeof(std::uint32_t);
}

/// The points [first, last) of chunk c.
inline void BinningStrategy::ChunkRange(vtkIdType c, vtkIdType& first, vtkIdType& last) const
{
  const vtkIdType n = this->Points.Size();
  first = n * c / this->Chunks;
  last = n * (c + 1) / this->Chunks;
}

/**
 * The visit of the point boxes that CountPairs() and StagePairs() share, threaded
 * over the chunks: chunk c's row of Counts zeroed, start(c), then
 * visit(c, row, i, p, box) for each of its points while the box nodes (the pairs
 * tested) stay within `limit`. False as soon as they exceed it; else Examined counts
 * them and Counts become offsets (Offsets()).
 */
template <typename Start, typename Visit>
bool BinningStrategy::VisitBoxes(std::int64_t limit, Start&& start, Visit&& visit)
{
  const std::int64_t nb = this->NumberOfBuckets;
  const std::int64_t stride = this->CountStride();
  this->Counts.resize(this->Chunks * stride);
  std::atomic<std::int64_t> tested{ 0 };
  For(0, this->Chunks, 1,
    [&](vtkIdType c0, vtkIdType c1)
    {
      for (vtkIdType c = c0; c < c1; ++c)
      {
        std::uint32_t* row = this->Counts.data() + c * stride;
        std::fill_n(row, nb, 0u);
        start(c);
        vtkIdType first, last;
        this->ChunkRange(c, first, last);
        std::int64_t local = 0;
        for (vtkIdType i = first; i < last && local <= limit; ++i)
        {
          double p[3];
          this->Points.Get(i, p);
          std::int64_t box[6];
          this->Grid.Box(p, box);
          local += DecimationGrid::Volume(box);
          if (local <= limit)
          {
            visit(c, row, i, p, box);
          }
        }
        tested += local;
      }
    });
  if (tested.load() > limit)
  {
    return false;
  }
  this->Examined += tested.load();
  this->Offsets();
  return true;
}

/**
 * Counts[c * CountStride() + b]: the pairs of chunk c in bucket b; then their
 * offsets, bucket after bucket, chunk after chunk within a bucket. False as soon as
 * the box nodes (the pairs tested) exceed `limit`.
 */
bool BinningStrategy::CountPairs(std::int64_t limit)
{
  return this->VisitBoxes(
    limit, [](vtkIdType) {},
    [&](vtkIdType, std::uint32_t* row, vtkIdType, const double* p, const std::int64_t* box)
    {
      const auto count = [&](std::int64_t id, double) { ++row[id >> this->Shift]; };
      DecimationGrid::Corners corners;
      if (!this->Grid.GetCorners(p, box, corners))
      {
        this->Grid.ForEachWithin(p, box, count);
      }
      else if ((corners.Base >> this->Shift) == (corners.Last() >> this->Shift))
      {
        // The common case: all 8 corners in one bucket.
        row[corners.Base >> this->Shift] += corners.Number;
      }
      else
      {
        corners.ForEach(count);
      }
    });
}

/// Counts (the pairs of each chunk in each bucket) to each chunk's first offset in
/// each bucket, bucket after bucket, chunk after chunk within a bucket; BucketStart.
inline void BinningStrategy::Offsets()
{
  const std::int64_t nb = this->NumberOfBuckets;
  const std::int64_t stride = this->CountStride();
  this->BucketStart.resize(nb + 1);
  std::uint32_t running = 0;
  for (std::int64_t b = 0; b < nb; ++b)
  {
    this->BucketStart[b] = running;
    for (vtkIdType c = 0; c < this->Chunks; ++c)
    {
      const std::uint32_t count = this->Counts[c * stride + b];
      this->Counts[c * stride + b] = running;
      running += count;
    }
  }
  this->BucketStart[nb] = running;
}

/**
 * CountPairs() and the pairs themselves, in one visit of each point's box: chunk c's
 * pairs in point order into Staged[c] (Node the whole node id), counted by bucket.
 * False as soon as the box nodes exceed `limit`.
 */
bool BinningStrategy::StagePairs(std::int64_t limit)
{
  this->Staged.resize(this->Chunks);
  return this->VisitBoxes(
    limit, [&](vtkIdType c) { this->Staged[c].Pairs.clear(); },
    [&](vtkIdType c, std::uint32_t* row, vtkIdType i, const double* p, const std::int64_t* box)
    {
      Buffer<Pair>& staged = this->Staged[c].Pairs;
      this->Grid.ForEachWithin(p, box,
        [&](std::int64_t id, double d2)
        {
          ++row[id >> this->Shift];
          staged.push_back(
            Pair{ d2, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(id) });
        });
    });
}

/// Size Pairs for all the pairs and call write(c, cursor) for each chunk c, threaded
/// over the chunks; `cursor` is chunk c's row of Counts: per bucket, where its next
/// pair of that bucket goes.
template <typename Write>
void BinningStrategy::FillPairs(Write&& write)
{
  const std::int64_t stride = this->CountStride();
  this->Pairs.resize(this->BucketStart[this->NumberOfBuckets]);
  For(0, this->Chunks, 1,
    [&](vtkIdType c0, vtkIdType c1)
    {
      for (vtkIdType c = c0; c < c1; ++c)
      {
        write(c, this->Counts.data() + c * stride);
      }
    });
}

/// The staged pairs at their chunk's cursors in their buckets, as WritePairs() puts
/// them (the same order).
inline void BinningStrategy::MoveStagedPairs()
{
  this->FillPairs(
    [&](vtkIdType c, std::uint32_t* cursor)
    {
      for (const Pair& pair : this->Staged[c].Pairs)
      {
        this->Pairs[cursor[pair.Node >> this->Shift]++] =
          Pair{ pair.Dist2, pair.Id, static_cast<std::uint32_t>(pair.Node & this->Mask) };
      }
    });
}

/// Each pair at its chunk's cursor in its bucket.
inline void BinningStrategy::WritePairs()
{
  this->FillPairs(
    [&](vtkIdType c, std::uint32_t* cursor)
    {
      vtkIdType first, last;
      this->ChunkRange(c, first, last);
      for (vtkIdType i = first; i < last; ++i)
      {
        double p[3];
        this->Points.Get(i, p);
        std::int64_t box[6];
        this->Grid.Box(p, box);
        this->Grid.ForEachWithin(p, box,
          [&](std::int64_t id, double d2)
          {
            this->Pairs[cursor[id >> this->Shift]++] = Pair{ d2, static_cast<std::uint32_t>(i),
              static_cast<std::uint32_t>(id & this->Mask) };
          });
      }
    });
}

/// Call visit(first, size) for each node's run of pairs in bucket b (ordered by node).
template <typename Visit>
void BinningStrategy::ForEachRun(std::int64_t b, Visit&& visit) const
{
  const std::int64_t end = this->BucketStart[b + 1];
  for (std::int64_t p = this->BucketStart[b]; p < end;)
  {
    std::int64_t e = p + 1;
    while (e < end && this->Pairs[e].Node == this->Pairs[p].Node)
    {
      ++e;
    }
    visit(p, e - p);
    p = e;
  }
}

/// Call visit(first, size) for each run of bucket b once SelectSupports() has marked
/// them: a jump from run to run, no comparison of nodes.
template <typename Visit>
void BinningStrategy::ForEachSelectedRun(std::int64_t b, Visit&& visit) const
{
  const std::int64_t end = this->BucketStart[b + 1];
  for (std::int64_t p = this->BucketStart[b]; p < end; p += this->Pairs[p].Node)
  {
    visit(p, static_cast<std::int64_t>(this->Pairs[p].Node));
  }
}

/// Whether the run at `first` with `size` pairs (its k nearest first) gives a point.
inline bool BinningStrategy::Kept(std::int64_t first, std::int64_t size) const
{
  return std::min<std::int64_t>(size, this->K) >= this->MinimumSupport &&
    this->Points.Mine(this->Pairs[first].Id);
}

/**
 * Order the pairs of bucket b by node: a counting sort by sub-bucket, then a sort of
 * each sub-bucket that holds more than one pair. The bucket has about as many
 * sub-buckets as pairs (one node each at most), so that few sub-buckets need a sort
 * however large the bucket grows. Up to 2^PartSubBits sub-buckets, one counting sort
 * from a copy into place; beyond, first by part of 2^PartSubBits sub-buckets into the
 * copy, then each part into place, its counts and its pairs within a core's
 * second-level cache. Any order of a node's pairs gives the same output (SelectSupports()).
 */
inline void BinningStrategy::OrderByNode(std::int64_t b, OrderScratch& scratch)
{
  Pair* first = this->Pairs.data() + this->BucketStart[b];
  const std::uint32_t size = this->BucketStart[b + 1] - this->BucketStart[b];
  if (this->Shift == 0 || size < 2)
  {
    return;
  }
  int subBits = std::min(this->Shift, PartSubBits);
  while (subBits < this->Shift && (std::uint32_t(1) << subBits) < size)
  {
    ++subBits;
  }
  const int fine = this->Shift - subBits;         // the bits of a node in its sub-bucket
  const int low = std::min(subBits, PartSubBits); // the bits of a sub-bucket in its part
  const std::uint32_t parts = std::uint32_t(1) << (subBits - low);
  scratch.Copy.resize(size);
  if (parts == 1)
  {
    std::copy(first, first + size, scratch.Copy.data());
    scratch.PartCounts.assign(1, size);
  }
  else
  {
    const int partShift = fine + low;
    CountingSort(
      first, size, scratch.Copy.data(), parts,
      [&](const Pair& pair) { return pair.Node >> partShift; }, scratch.PartCounts);
  }
  // PartCounts[q] is now the end of part q in the copy.
  const std::uint32_t subBuckets = std::uint32_t(1) << low;
  const std::uint32_t subMask = subBuckets - 1;
  for (std::uint32_t q = 0, begin = 0; q < parts; begin = scratch.PartCounts[q++])
  {
    const std::uint32_t end = scratch.PartCounts[q];
    Pair* part = first + begin;
    if (end - begin < 2)
    {
      std::copy(scratch.Copy.data() + begin, scratch.Copy.data() + end, part);
      continue;
    }
    CountingSort(
      scratch.Copy.data() + begin, end - begin, part, subBuckets,
      [&](const Pair& pair) { return (pair.Node >> fine) & subMask; }, scratch.Counts);
    // Counts[s] is now the end of sub-bucket s in the part.
    for (std::uint32_t s = 0, at = 0; fine > 0 && s < subBuckets; at = scratch.Counts[s++])
    {
      if (scratch.Counts[s] - at > 1)
      {
        SortPairs(part + at, part + scratch.Counts[s], ByNode);
      }
    }
  }
}

/// Order each bucket by node and put each node's k nearest first, in NNSearch order,
/// the first pair's Node then the run's size (ForEachSelectedRun()); KeptBefore[b]:
/// the kept nodes of the buckets before b. Where MeansSelected and the bucket holds
/// DenseRuns pairs or more a kept node, also the means of its kept nodes (HasMeans()).
/// Progress over [0.3, 0.6]; false on an abort.
bool BinningStrategy::SelectSupports()
{
  const std::int64_t nb = this->NumberOfBuckets;
  this->KeptBefore.resize(nb + 1);
  this->KeptBefore[0] = 0;
  vtkSMPThreadLocal<OrderScratch> order;
  if (this->MeansSelected)
  {
    this->Means.resize(nb);
  }
  const bool done = ForWithProgress(
    this->Filter, nb, 0.3, 0.3,
    [&](std::int64_t b0, std::int64_t b1)
    {
      for (std::int64_t b = b0; b < b1; ++b)
      {
        this->OrderByNode(b, order.Local());
        std::uint32_t kept = 0;
        this->ForEachRun(b,
          [&](std::int64_t p, std::int64_t size)
          {
            Pair* run = this->Pairs.data() + p;
            const std::int64_t k = std::min<std::int64_t>(size, this->K);
            if (size > k)
            {
              std::nth_element(run, run + k - 1, run + size, Nearer);
            }
            SortPairs(run, run + k, Nearer); // a total order: one result
            kept += this->Kept(p, size) ? 1 : 0;
            // The node is no longer needed, the run's size is (ForEachSelectedRun()).
            run[0].Node = static_cast<std::uint32_t>(size);
          });
        if (this->MeansSelected)
        {
          const std::uint32_t pairs = this->BucketStart[b + 1] - this->BucketStart[b];
          this->Means[b].clear();
          if (std::uint64_t(pairs) >= std::uint64_t(DenseRuns) * kept)
          {
            this->BucketMeans(b, this->Means[b]);
          }
        }
        this->KeptBefore[b + 1] = kept;
      }
    },
    16); // 16 buckets (about 65,536 points) or more a chunk
  for (std::int64_t b = 0; done && b < nb; ++b)
  {
    this->KeptBefore[b + 1] += this->KeptBefore[b];
  }
  return done;
}

/// Whether SelectSupports() took the means of bucket b's kept nodes (Means[b]).
inline bool BinningStrategy::HasMeans(std::int64_t b) const
{
  return this->MeansSelected &&
    this->Means[b].size() == this->KeptBefore[b + 1] - this->KeptBefore[b];
}

/// Ask the memory for the `count` points of the selected run at `run`.
inline void BinningStrategy::PrefetchRun(const Pair* run, std::int64_t count) const
{
  for (std::int64_t s = 0; s < count; ++s)
  {
    this->Points.Prefetch(run[s].Id);
  }
}

/// The mean of the `count` points of the selected run at `run`, summed in its order.
inline void BinningStrategy::RunMean(const Pair* run, int count, double mean[3]) const
{
  Mean(
    count, [&](int s, double q[3]) { this->Points.Get(run[s].Id, q); }, mean);
}

/// The support count and mean of each kept node of bucket b, once selected, into
/// `means`, while the bucket's pairs are still in this core's cache; the points of
/// the kept nodes MeanAhead ahead are prefetched.
inline void BinningStrategy::BucketMeans(std::int64_t b, Buffer<BinningBuffers::NodeMean>& means) const
{
  const Pair* pairs = this->Pairs.data();
  const std::int64_t end = this->BucketStart[b + 1];
  const auto nextKept = [&](std::int64_t& p)
  {
    while (p < end && !this->Kept(p, pairs[p].Node))
    {
      p += pairs[p].Node;
    }
  };
  const auto prefetch = [&](std::int64_t& p)
  {
    this->PrefetchRun(pairs + p, std::min<std::int64_t>(pairs[p].Node, this->K));
    p += pairs[p].Node;
    nextKept(p);
  };
  means.clear();
  std::int64_t p = this->BucketStart[b];
  nextKept(p);
  std::int64_t q = p; // the prefetch's cursor, MeanAhead kept nodes before p
  for (int a = 0; a < MeanAhead && q < end; ++a)
  {
    prefetch(q);
  }
  for (; p < end; p += pairs[p].Node, nextKept(p))
  {
    if (q < end)
    {
      prefetch(q);
    }
    BinningBuffers::NodeMean node;
    node.Count = static_cast<int>(std::min<std::int64_t>(pairs[p].Node, this->K));
    this->RunMean(pairs + p, node.Count, node.Mean);
    means.push_back(node);
  }
}

/// Call flush(runs) with the kept nodes of the buckets in [b0, b1) that `wanted`
/// accepts, a block at a time.
template <typename Wanted, typename Flush>
void BinningStrategy::ForEachKeptBlock(std::int64_t b0, std::int64_t b1, std::vector<KeptRun>& runs,
  Wanted&& wanted, Flush&& flush) const
{
  const size_t block = 256;
  runs.clear();
  for (std::int64_t b = b0; b < b1; ++b)
  {
    vtkIdType o = this->KeptBefore[b];
    const bool hasMean = this->HasMeans(b);
    if (wanted(b))
    {
      this->ForEachSelectedRun(b,
        [&](std::int64_t p, std::int64_t size)
        {
          if (this->Kept(p, size))
          {
            runs.push_back(
              KeptRun{ p, static_cast<int>(std::min<std::int64_t>(size, this->K)), o++, hasMean });
          }
        });
    }
    if (runs.size() >= block || b + 1 == b1)
    {
      flush(runs);
      runs.clear();
    }
  }
}

/// The support count, mean and point data of every kept node, in node order, into
/// `result` and `outPD`; progress over [0.6, 1]. The points are read in the order of
/// the pairs (random in the cloud), so those of the nodes a few ahead are prefetched.
void BinningStrategy::WriteNodes(vtkPointData* outPD, Decimation& result)
{
  const vtkIdType kept = this->KeptBefore[this->NumberOfBuckets];
  result.Allocate(kept);
  std::unique_ptr<PointDataReduction> reduction;
  if (this->Points.GetData()->GetNumberOfArrays() > 0 && kept > 0)
  {
    reduction.reset(
      new PointDataReduction(this->Points.GetData(), outPD, kept, this->Points.GetInputIds()));
  }
  struct Scratch
  {
    std::vector<KeptRun> Runs;
    std::vector<Neighbor> Support;
  };
  vtkSMPThreadLocal<Scratch> scratch;
  const auto write = [&](const std::vector<KeptRun>& runs, std::vector<Neighbor>& support)
  {
    for (size_t r = 0; r < runs.size(); ++r)
    {
      const size_t a = r + MeanAhead;
      if (a < runs.size() && !runs[a].HasMean)
      {
        this->PrefetchRun(this->Pairs.data() + runs[a].First, runs[a].Count);
      }
      const Pair* pairs = this->Pairs.data() + runs[r].First;
      const int count = runs[r].Count;
      if (!runs[r].HasMean)
      {
        double mean[3];
        this->RunMean(pairs, count, mean);
        result.Set(runs[r].Output, count, mean);
      }
      if (reduction)
      {
        support.resize(count);
        for (int s = 0; s < count; ++s)
        {
          support[s] = Neighbor{ pairs[s].Dist2, pairs[s].Id, pairs[s].Id };
        }
        reduction->Reduce(support.data(), count, runs[r].Output);
      }
    }
  };
  ForWithProgress(
    this->Filter, this->NumberOfBuckets, 0.6, 0.4,
    [&](vtkIdType b0, vtkIdType b1)
    {
      for (vtkIdType b = b0; b < b1; ++b)
      {
        if (!this->HasMeans(b))
        {
          continue;
        }
        vtkIdType o = this->KeptBefore[b];
        for (const BinningBuffers::NodeMean& node : this->Means[b])
        {
          result.Set(o++, node.Count, node.Mean);
        }
      }
      // The nodes whose means are not taken yet, and with point data all of them.
      Scratch& local = scratch.Local();
      this->ForEachKeptBlock(
        b0, b1, local.Runs, [&](std::int64_t b) { return reduction || !this->HasMeans(b); },
        [&](const std::vector<KeptRun>& runs) { write(runs, local.Support); });
    },
    16);
  if (reduction && !this->Filter->GetAbortOutput())
  {
    reduction->Finish();
  }
}

std::int64_t Mask = 0; ///< 2^Shift - 1

bool MeansSelected = false; ///< SelectSupports() may take means (staged runs)

} // namespace detail
} // namespace rbfknn
