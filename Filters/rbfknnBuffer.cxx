// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnBuffer.h"

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <unordered_map>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rbfknn
{
namespace detail
{

namespace
{
constexpr std::size_t HugePage = std::size_t(2) << 20;
constexpr std::size_t LargeBuffer = LargeArrayBytes;
constexpr std::size_t SmallPage = 4096;

/// The bytes a large buffer maps: whole small pages.
std::size_t Mapped(std::size_t bytes)
{
  return (bytes + SmallPage - 1) / SmallPage * SmallPage;
}
} // namespace

void* AllocateLarge(std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= LargeBuffer)
  {
    // A mapping of its own, its start rounded up to a huge page: the unused head and
    // tail are unmapped at once. Freed, it goes back to the system at once too.
    const std::size_t mapped = Mapped(bytes) + HugePage;
    void* region =
      mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (region == MAP_FAILED)
    {
      throw std::bad_alloc();
    }
    const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(region);
    const std::uintptr_t aligned = (start + HugePage - 1) / HugePage * HugePage;
    const std::uintptr_t end = aligned + Mapped(bytes);
    if (aligned > start)
    {
      munmap(region, aligned - start);
    }
    if (start + mapped > end)
    {
      munmap(reinterpret_cast<void*>(end), start + mapped - end);
    }
    // Advice only (where the kernel has no transparent huge pages it changes nothing),
    // and only for the whole huge pages the data fills: the last, partial one stays in
    // small pages, so the buffer's resident size stays its own.
    void* p = reinterpret_cast<void*>(aligned);
    madvise(p, bytes / HugePage * HugePage, MADV_HUGEPAGE);
    return p;
  }
#endif
  return ::operator new(bytes);
}

void FreeLarge(void* p, std::size_t bytes) noexcept
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= LargeBuffer)
  {
    munmap(p, Mapped(bytes));
    return;
  }
#endif
  ::operator delete(p);
}

void ReleasePages(void* p, std::size_t bytes) noexcept
{
#if defined(__linux__)
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = (start + SmallPage - 1) / SmallPage * SmallPage;
  const std::uintptr_t last = (start + bytes) / SmallPage * SmallPage;
  if (last > first)
  {
    madvise(reinterpret_cast<void*>(first), last - first, MADV_DONTNEED);
  }
#else
  (void)p;
  (void)bytes;
#endif
}

void TrimHeaps() noexcept
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

namespace
{
/// The sizes of the blocks AllocateLargeArrayMemory() handed out (VTK's free function
/// takes the pointer only), by address; never destroyed, since an array may be freed
/// after this library's statics are (a data set held until the program exits).
std::mutex& LargeArraysMutex()
{
  static auto* mutex = new std::mutex;
  return *mutex;
}
std::unordered_map<void*, std::size_t>& LargeArrays()
{
  static auto* sizes = new std::unordered_map<void*, std::size_t>;
  return *sizes;
}
} // namespace

void* AllocateLargeArrayMemory(std::size_t bytes)
{
  void* p = AllocateLarge(bytes);
  std::lock_guard<std::mutex> lock(LargeArraysMutex());
  LargeArrays()[p] = bytes;
  return p;
}

std::size_t LargeArraysInUse()
{
  std::lock_guard<std::mutex> lock(LargeArraysMutex());
  return LargeArrays().size();
}

void FreeLargeArray(void* p)
{
  if (!p)
  {
    return;
  }
  std::size_t bytes = 0;
  {
    std::lock_guard<std::mutex> lock(LargeArraysMutex());
    auto found = LargeArrays().find(p);
    if (found == LargeArrays().end())
    {
      return; // not ours: never the case, but never a wrong munmap either
    }
    bytes = found->second;
    LargeArrays().erase(found);
  }
  FreeLarge(p, bytes);
}

} // namespace detail
} // namespace rbfknn
