// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnProgress.h
 * @brief A threaded loop that reports progress and checks for an abort between its
 * slabs, on the calling thread only.
 */
#ifndef rbfknnProgress_h
#define rbfknnProgress_h

#include "vtkAlgorithm.h"
#include "vtkSMPTools.h"

#include <algorithm>

namespace rbfknn
{
namespace detail
{

/**
 * The grain of a vtkSMPTools::For over `n` items that take about `nsPerItem`
 * nanoseconds each: about 8 chunks a thread, but none under a millisecond of work.
 * A parallel loop costs VTK 9.2's STDThread backend 0.1-0.3 ms on this project's
 * 2-core machine (it starts its threads for every loop), so a loop of less than a
 * millisecond runs on the calling thread (a grain of at least n is run in one call,
 * by every backend), where it takes less time than on two.
 */
inline vtkIdType Grain(vtkIdType n, double nsPerItem)
{
  const vtkIdType threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  const vtkIdType least = std::max<vtkIdType>(1, static_cast<vtkIdType>(1e6 / nsPerItem));
  return std::max(least, n / (8 * threads));
}

/// The number of chunks, one a thread, that n items split into when each chunk must
/// hold at least `least` of them: 1 for fewer than 2 * least.
inline vtkIdType ChunkCount(vtkIdType n, vtkIdType least)
{
  const vtkIdType threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  return std::max<vtkIdType>(1, std::min(threads, n / least));
}

/**
 * Run `work(b, e)` over [0, n) with vtkSMPTools::For, in consecutive slabs, and
 * between the slabs, on the thread that called the filter, report progress over
 * [begin, begin + span] of the algorithm's range and check for an abort request
 * (vtkAlgorithm::CheckAbort). Returns false when the work was aborted, with the slabs
 * after the request not run.
 *
 * Observers (a Python one above all) are thus only ever called from the calling
 * thread: VTK 9.3's Python wrapping takes the interpreter lock in an observer, which a
 * worker would wait for while the calling thread holds it waiting for the workers.
 * There are up to 32 slabs of at least 4096 items (16 chunks of heavy ones): a live
 * progress bar for long runs, one parallel loop for small inputs. Each slab is split into chunks of
 * at least `minGrain` items (256 unless the items are heavy), about 8 per thread, for an even load.
 */
template <typename Work>
bool ForWithProgress(vtkAlgorithm* algorithm, vtkIdType n, double begin, double span, Work&& work,
  vtkIdType minGrain = 256)
{
  constexpr vtkIdType maxSlabs = 32;
  const vtkIdType minSlab = std::min<vtkIdType>(4096, 16 * minGrain);
  const vtkIdType slabs = std::max<vtkIdType>(1, std::min(maxSlabs, n / minSlab));
  const vtkIdType threads = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  for (vtkIdType s = 0; s < slabs; ++s)
  {
    const vtkIdType b = n * s / slabs;
    const vtkIdType e = n * (s + 1) / slabs;
    if (algorithm->CheckAbort())
    {
      return false;
    }
    algorithm->UpdateProgress(begin + span * static_cast<double>(b) / std::max<vtkIdType>(n, 1));
    const vtkIdType grain = std::max<vtkIdType>(minGrain, (e - b) / (8 * threads));
    vtkSMPTools::For(b, e, grain, work);
  }
  return !algorithm->CheckAbort();
}

} // namespace detail
} // namespace rbfknn

#endif
