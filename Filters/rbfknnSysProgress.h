// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSysProgress.h
 * @brief A threaded loop that reports progress and checks for an abort between its
 * slabs, on the calling thread only.
 */
#ifndef rbfknnSysProgress_h
#define rbfknnSysProgress_h

#include "rbfknnSysThreads.h"

#include "vtkAlgorithm.h"

#include <algorithm>
#include <vector>

namespace rbfknn
{
namespace detail
{

/**
 * The grain of a For() over `n` items that take about `nsPerItem` nanoseconds each:
 * about 8 chunks a thread, but none under a millisecond of work. VTK 9.2's STDThread
 * backend starts its threads for every loop, so a loop of less than a millisecond runs
 * on the calling thread (a grain of at least n is one call), where it is faster.
 */
inline vtkIdType Grain(vtkIdType n, double nsPerItem)
{
  const vtkIdType threads = Threads();
  const vtkIdType least = std::max<vtkIdType>(1, static_cast<vtkIdType>(1e6 / nsPerItem));
  return std::max(least, n / (8 * threads));
}

/// The number of chunks, up to `perThread` a thread (one on one thread), that n items
/// split into when each chunk must hold at least `least` of them: 1 for fewer than
/// 2 * least.
inline vtkIdType ChunkCount(vtkIdType n, vtkIdType least, vtkIdType perThread = 1)
{
  const vtkIdType threads = Threads();
  return threads == 1 ? 1 : std::max<vtkIdType>(1, std::min(perThread * threads, n / least));
}

/// The chunks of a threaded pass over n cheap items (a radix sort's digits, a
/// histogram): one a thread, each of at least 2^17 items (a millisecond of work and
/// more); one for small inputs.
inline vtkIdType PassChunks(vtkIdType n)
{
  return ChunkCount(n, vtkIdType(1) << 17);
}

/**
 * Run `work(b, e)` over the consecutive ranges bounds[s] .. bounds[s + 1] - 1, one
 * For() each, with before(s) and after(s) on the thread that called the
 * filter around range s; between the ranges, on that thread too, report progress over
 * [begin, begin + span] of the algorithm's range and check for an abort request
 * (vtkAlgorithm::CheckAbort). Returns false when the work was aborted, with the ranges
 * after the request not run (nor their hooks). Each range is split into chunks of at
 * least `minGrain` items, about 8 per thread, for an even load.
 *
 * Observers (a Python one above all) are thus only ever called from the calling
 * thread: VTK 9.3's Python wrapping takes the interpreter lock in an observer, which a
 * worker would wait for while the calling thread holds it waiting for the workers.
 */
template <typename Before, typename Work, typename After>
bool ForRangesWithProgress(vtkAlgorithm* algorithm, const std::vector<vtkIdType>& bounds,
  double begin, double span, Before&& before, Work&& work, After&& after, vtkIdType minGrain = 256)
{
  const vtkIdType threads = Threads();
  const vtkIdType n = std::max<vtkIdType>(bounds.back() - bounds.front(), 1);
  for (size_t s = 0; s + 1 < bounds.size(); ++s)
  {
    const vtkIdType b = bounds[s];
    const vtkIdType e = bounds[s + 1];
    if (algorithm->CheckAbort())
    {
      return false;
    }
    algorithm->UpdateProgress(begin + span * static_cast<double>(b - bounds.front()) / n);
    before(static_cast<vtkIdType>(s));
    const vtkIdType grain = std::max<vtkIdType>(minGrain, (e - b) / (8 * threads));
    rbfknn::detail::For(b, e, grain, work);
    after(static_cast<vtkIdType>(s));
  }
  return !algorithm->CheckAbort();
}

/**
 * ForRangesWithProgress() over [0, n) in up to 32 slabs of at least 4096 items (16
 * chunks of heavy ones): a live progress bar for long runs, one parallel loop for
 * small inputs.
 */
template <typename Work>
bool ForWithProgress(vtkAlgorithm* algorithm, vtkIdType n, double begin, double span, Work&& work,
  vtkIdType minGrain = 256)
{
  constexpr vtkIdType maxSlabs = 32;
  const vtkIdType minSlab = std::min<vtkIdType>(4096, 16 * minGrain);
  const vtkIdType slabs = std::max<vtkIdType>(1, std::min(maxSlabs, n / minSlab));
  std::vector<vtkIdType> bounds(slabs + 1);
  for (vtkIdType s = 0; s <= slabs; ++s)
  {
    bounds[s] = n * s / slabs;
  }
  auto nothing = [](vtkIdType) {};
  return ForRangesWithProgress(algorithm, bounds, begin, span, nothing, work, nothing, minGrain);
}

} // namespace detail
} // namespace rbfknn

#endif
