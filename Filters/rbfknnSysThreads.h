// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSysThreads.h
 * @brief The threading policy of vtkRBFKNNPointCloudAlgorithm: the vtkSMPTools backend
 * an execution runs on, the threads it may use, and the parallel loop that keeps to them.
 *
 * vtkSMPTools' backend and thread count are process-wide, and its loops and thread-local
 * storage read them at every call: changing them while another thread executes breaks
 * that thread's loops. So an execution changes nothing global, with one exception made
 * under a lock: where the active backend is Sequential and VTK_SMP_BACKEND_IN_USE is
 * unset (Debian's VTK as it comes), the first ALL_CORES execution switches the process to
 * the first parallel backend VTK has, and leaves it switched (ParallelBackendToUse()).
 * Every execution holds ExecutionScope for its whole run, and the switch is only made
 * while no other execution runs: one that finds others running on Sequential runs its
 * loops on the calling thread instead, without waiting.
 *
 * The threads an execution may use (under MPI its rank's share of the node's cores; one
 * where VTK_SMP_MAX_THREADS says so) are its own: a budget on the calling thread that
 * rbfknn::detail::For() keeps to, instead of vtkSMPTools::Initialize().
 */
#ifndef rbfknnSysThreads_h
#define rbfknnSysThreads_h

#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <shared_mutex>

namespace rbfknn
{
namespace detail
{

/// The parallel backend an ALL_CORES execution switches the process to, or nullptr
/// when it keeps the active one: VTK_SMP_BACKEND_IN_USE set, a parallel backend active,
/// or no parallel backend compiled in.
const char* ParallelBackendToUse();

/**
 * Held by an execution for its whole run, on the thread that called the filter: the
 * backend cannot change under it (the switch of ALL_CORES is only made while no
 * execution holds a scope), and the
 * execution's thread budget is set for rbfknn::detail::For(). `allCores`: first make
 * the switch where ParallelBackendToUse() names a backend. `share`: at most this many
 * threads (0: no limit). An execution nested in another on the same thread (from an
 * observer) neither switches nor waits.
 */
class ExecutionScope
{
public:
  ExecutionScope(bool allCores, int share);
  ~ExecutionScope();
  ExecutionScope(const ExecutionScope&) = delete;
  ExecutionScope& operator=(const ExecutionScope&) = delete;

  /// The threads this execution uses: its budget.
  int Threads() const { return this->Budget; }

private:
  std::shared_lock<std::shared_mutex> Held; ///< none for a nested execution
  int Budget = 1;
  int PreviousBudget = 0;
};

/// The threads the execution running on this thread may use (vtkSMPTools' estimate
/// outside an execution, and on the worker threads).
int Threads();

/// The budget of the execution on this thread (0 outside one); for tests.
int ThreadBudget();

/**
 * vtkSMPTools::For(first, last, grain, work) on at most Threads() threads, for a
 * callable work(b, e) over [b, e). One thread runs [first, last) in one call on the
 * calling thread; fewer threads than the backend's run as that many workers that take
 * the chunks of `grain` items as they come free.
 */
template <typename Work>
void For(vtkIdType first, vtkIdType last, vtkIdType grain, Work&& work)
{
  const vtkIdType n = last - first;
  if (n <= 0)
  {
    return;
  }
  const int threads = Threads();
  if (threads <= 1 || grain >= n)
  {
    work(first, last);
    return;
  }
  if (threads >= vtkSMPTools::GetEstimatedNumberOfThreads())
  {
    vtkSMPTools::For(first, last, grain, work);
    return;
  }
  if (grain <= 0)
  {
    grain = std::max<vtkIdType>(1, n / (4 * threads));
  }
  const vtkIdType chunks = (n + grain - 1) / grain;
  std::atomic<vtkIdType> next{ 0 };
  vtkSMPTools::For(0, threads, 1,
    [&](vtkIdType w0, vtkIdType w1)
    {
      for (vtkIdType w = w0; w < w1; ++w)
      {
        for (vtkIdType c = next++; c < chunks; c = next++)
        {
          const vtkIdType b = first + c * grain;
          work(b, std::min(b + grain, last));
        }
      }
    });
}

} // namespace detail
} // namespace rbfknn

#endif
