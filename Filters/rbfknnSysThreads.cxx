// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSysThreads.h"

#include "vtkSMP.h" // for VTK_SMP_ENABLE_*

#include <cstdlib>
#include <cstring>
#include <mutex>
#include <shared_mutex>

namespace rbfknn
{
namespace detail
{
namespace
{
/// Shared by every execution for its run, exclusive for the backend switch. Never
/// destroyed: an execution may run while the library's statics are destroyed.
std::shared_mutex& BackendMutex()
{
  static auto* mutex = new std::shared_mutex;
  return *mutex;
}

/// The budget of the execution on this thread, 0 outside one; and how deep executions
/// nest on this thread (an observer of one executing another filter).
thread_local int CallerBudget = 0;
thread_local int CallerDepth = 0;

bool IsSequential(const char* backend)
{
  return backend && std::strcmp(backend, "Sequential") == 0;
}
} // namespace

const char* ParallelBackendToUse()
{
  if (std::getenv("VTK_SMP_BACKEND_IN_USE") != nullptr || !IsSequential(vtkSMPTools::GetBackend()))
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

ExecutionScope::ExecutionScope(bool allCores, int share)
{
  if (CallerDepth == 0)
  {
    if (allCores)
    {
      bool needed = false;
      {
        std::shared_lock<std::shared_mutex> check(BackendMutex());
        needed = ParallelBackendToUse() != nullptr;
      }
      if (needed)
      {
        // Never waits: while another execution runs (on Sequential) the switch is left
        // to a later one, and this one runs its loops on the calling thread (Sequential
        // estimates one thread). Waiting could deadlock with an observer of the other.
        std::unique_lock<std::shared_mutex> exclusive(BackendMutex(), std::try_to_lock);
        const char* backend = exclusive.owns_lock() ? ParallelBackendToUse() : nullptr;
        if (backend)
        {
          vtkSMPTools::SetBackend(backend);
        }
      }
    }
    this->Held = std::shared_lock<std::shared_mutex>(BackendMutex());
  }
  ++CallerDepth;
  const int estimated = std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
  this->Budget = share > 0 ? std::min(share, estimated) : estimated;
  this->PreviousBudget = CallerBudget;
  CallerBudget = this->Budget;
}

ExecutionScope::~ExecutionScope()
{
  CallerBudget = this->PreviousBudget;
  --CallerDepth;
}

int Threads()
{
  return CallerBudget > 0 ? CallerBudget : std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
}

int ThreadBudget()
{
  return CallerBudget;
}

} // namespace detail
} // namespace rbfknn
