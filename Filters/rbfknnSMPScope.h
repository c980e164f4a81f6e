// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSMPScope.h
 * @brief Run a filter's threaded work on a parallel vtkSMPTools backend (the ALL_CORES
 * threading policy of vtkRBFKNNPointCloudAlgorithm).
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

#include "vtkSMP.h" // for VTK_SMP_ENABLE_*
#include "vtkSMPTools.h"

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
 * Run `work()` as the ALL_CORES threading policy says: on a parallel backend where
 * the active one is an unchosen Sequential (ParallelBackendToUse()), and on at most
 * `share` threads (0: no limit; under MPI, this rank's share of its node's cores,
 * CoreShare() in rbfknnDistributed.h). Where that leaves one thread, the work runs
 * on the Sequential backend: VTK 9.2's STDThread backend starts a worker thread for
 * every parallel loop even with one thread, which costs more than the loop on small
 * clouds.
 */
template <typename Work>
void RunOnAllCores(int share, Work&& work)
{
  auto limited = [&]()
  {
    const int threads = vtkSMPTools::GetEstimatedNumberOfThreads();
    const bool parallel = std::strcmp(vtkSMPTools::GetBackend(), "Sequential") != 0;
    if (parallel && (threads == 1 || share == 1))
    {
      const vtkSMPTools::Config config(1, "Sequential", false);
      vtkSMPTools::LocalScope(config, work);
    }
    else if (share > 0 && threads > share)
    {
      const vtkSMPTools::Config config(
        share, vtkSMPTools::GetBackend(), vtkSMPTools::GetNestedParallelism());
      vtkSMPTools::LocalScope(config, work);
    }
    else
    {
      work();
    }
  };
  if (ParallelBackendToUse())
  {
    RunOnParallelBackend(limited);
  }
  else
  {
    limited();
  }
}

} // namespace detail
} // namespace rbfknn

#endif
