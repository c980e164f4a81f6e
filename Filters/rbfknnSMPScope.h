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

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <thread>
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

/// The chunk size of a pass over n items: about 1/64 of them (a live progress bar and
/// an even load), at least 256.
inline vtkIdType ChunkSize(vtkIdType n)
{
  return n / 64 > 256 ? n / 64 : 256;
}

/**
 * Progress and abort for one threaded pass over `total` items. Each chunk calls
 * Continue() first and Finished() last. One thread, the first to run a chunk, reports
 * progress and checks for an abort request (vtkAlgorithm::CheckAbort); every thread
 * stops taking work once the algorithm's AbortOutput is set.
 *
 * vtkSMPTools::GetSingleThread() would name such a thread, but in VTK 9.2 it crashes
 * when the STDThread backend runs a small range inline on the calling thread.
 */
class PassProgress
{
public:
  /// The pass covers [begin, begin + span] of the algorithm's progress range.
  PassProgress(vtkAlgorithm* algorithm, vtkIdType total, double begin, double span)
    : Algorithm(algorithm)
    , Total(total > 0 ? total : 1)
    , Begin(begin)
    , Span(span)
  {
  }

  /// False when the work should stop.
  bool Continue()
  {
    if (this->Algorithm->GetAbortOutput())
    {
      return false;
    }
    const std::thread::id self = std::this_thread::get_id();
    std::thread::id none;
    if (this->Reporter.compare_exchange_strong(none, self) || none == self)
    {
      if (this->Algorithm->CheckAbort())
      {
        return false;
      }
      this->Algorithm->UpdateProgress(
        this->Begin + this->Span * static_cast<double>(this->Done.load()) / this->Total);
    }
    return true;
  }

  void Finished(vtkIdType count) { this->Done += count; }

private:
  vtkAlgorithm* Algorithm;
  double Total;
  double Begin;
  double Span;
  std::atomic<vtkIdType> Done{ 0 };
  std::atomic<std::thread::id> Reporter{};
};

} // namespace detail
} // namespace rbfknn

#endif
