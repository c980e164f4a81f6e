// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSMPScope.h
 * @brief Run a filter's threaded work on a parallel vtkSMPTools backend.
 *
 * Debian's VTK 9.2 is built with Sequential as its default vtkSMPTools backend
 * (STDThread is compiled in). A filter that used vtkSMPTools as it comes would run
 * on one core unless the user set VTK_SMP_BACKEND_IN_USE. RunOnParallelBackend()
 * runs the given work inside vtkSMPTools::LocalScope with a parallel backend when,
 * and only when, the active backend is Sequential and nobody chose it:
 *
 * - VTK_SMP_BACKEND_IN_USE set in the environment: the user's choice, kept as is;
 * - an active backend other than Sequential (set by the build or by
 *   vtkSMPTools::SetBackend()): kept as is, with its thread count;
 * - otherwise the first of TBB, OpenMP, STDThread that this VTK has, with the
 *   thread count of vtkSMPTools::Initialize(0), which honours VTK_SMP_MAX_THREADS.
 *
 * Everything the work creates with vtkSMPThreadLocal must be created inside the
 * work, since thread-local storage belongs to the backend active at its creation.
 */
#ifndef rbfknnSMPScope_h
#define rbfknnSMPScope_h

#include "vtkAlgorithm.h"
#include "vtkSMP.h" // for VTK_SMP_ENABLE_*
#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace rbfknn
{
namespace detail
{

/// The parallel backend RunOnParallelBackend() switches to, or nullptr when it keeps the
/// active one (see the file documentation).
inline const char* ParallelBackendToUse()
{
  if (std::getenv("VTK_SMP_BACKEND_IN_USE") != nullptr || vtkSMPTools::IsParallelScope())
  {
    return nullptr;
  }
  if (std::strcmp(vtkSMPTools::GetBackend(), "Sequential") != 0)
  {
    return nullptr;
  }
#if VTK_SMP_ENABLE_TBB
  return "TBB";
#elif VTK_SMP_ENABLE_OPENMP
  return "OpenMP";
#elif VTK_SMP_ENABLE_STDTHREAD
  return "STDThread";
#else
  return nullptr;
#endif
}

/// Run `work()` on a parallel backend where the active one is an unchosen Sequential.
template <typename Work>
void RunOnParallelBackend(Work&& work)
{
  const char* backend = ParallelBackendToUse();
  if (!backend)
  {
    work();
    return;
  }
  vtkSMPTools::Config config;
  config.Backend = backend;
  config.MaxNumberOfThreads = 0; // all cores, or VTK_SMP_MAX_THREADS
  vtkSMPTools::LocalScope(config, std::forward<Work>(work));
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
 * There are up to 32 slabs of at least 4096 items: a live progress bar for long runs,
 * one parallel loop for small inputs. Each slab is split into chunks of at least 256
 * items, about 8 per thread, for an even load.
 */
template <typename Work>
bool ForWithProgress(vtkAlgorithm* algorithm, vtkIdType n, double begin, double span, Work&& work)
{
  constexpr vtkIdType maxSlabs = 32;
  constexpr vtkIdType minSlab = 4096;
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
    const vtkIdType grain = std::max<vtkIdType>(256, (e - b) / (8 * threads));
    vtkSMPTools::For(b, e, grain, work);
  }
  return !algorithm->CheckAbort();
}

} // namespace detail
} // namespace rbfknn

#endif
