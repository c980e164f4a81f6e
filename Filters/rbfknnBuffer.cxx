// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnBuffer.h"

#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <mutex>
#include <new>
#include <unordered_map>
#include <vector>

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

#if defined(__linux__) && defined(MADV_HUGEPAGE)
/// A mapping of its own of `length` bytes (whole small pages) that starts on a huge
/// page, the unused head and tail of the region it was cut from unmapped at once; its
/// first `advised` bytes (whole huge pages) marked for transparent huge pages (advice
/// only: where the kernel has none it changes nothing).
void* MapOnHugePage(std::size_t length, std::size_t advised)
{
  const std::size_t mapped = length + HugePage;
  void* region = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED)
  {
    throw std::bad_alloc();
  }
  const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(region);
  const std::uintptr_t aligned = (start + HugePage - 1) / HugePage * HugePage;
  const std::uintptr_t end = aligned + length;
  if (aligned > start)
  {
    munmap(region, aligned - start);
  }
  if (start + mapped > end)
  {
    munmap(reinterpret_cast<void*>(end), start + mapped - end);
  }
  void* p = reinterpret_cast<void*>(aligned);
  madvise(p, advised, MADV_HUGEPAGE);
  return p;
}
#endif
} // namespace

void* AllocateLarge(std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes >= LargeBuffer)
  {
    // Freed, it goes back to the system at once. Only the whole huge pages the data
    // fill are advised: the last, partial one stays in small pages, so the buffer's
    // resident size stays its own.
    return MapOnHugePage(Mapped(bytes), bytes / HugePage * HugePage);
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

#if defined(__linux__) && defined(MADV_HUGEPAGE)
/// The memory of output arrays once freed, kept for the next ones of the same length
/// (FreeLargeArray()): at most KeptOutputBytes, the oldest given back first; under
/// LargeArraysMutex(). A 400K-point decimation at 400^3 executed again took 1.1-1.2x
/// as long with every execution's output in new huge pages (14 MB to clear).
struct KeptMapping
{
  void* Address;
  std::size_t Length;
};
constexpr std::size_t KeptOutputBytes = std::size_t(64) << 20;
std::vector<KeptMapping>& KeptMappings()
{
  static auto* kept = new std::vector<KeptMapping>;
  return *kept;
}

/// The kept mapping of exactly `length` bytes freed last, taken out of the kept ones;
/// else null.
void* TakeKeptMapping(std::size_t length)
{
  std::vector<KeptMapping>& kept = KeptMappings();
  for (auto m = kept.rbegin(); m != kept.rend(); ++m)
  {
    if (m->Length == length)
    {
      void* p = m->Address;
      kept.erase(std::next(m).base());
      return p;
    }
  }
  return nullptr;
}

/// Keep the mapping at p, of `length` bytes; into `unmap`, the mappings to give back
/// so that the kept ones stay within KeptOutputBytes (p itself when it is larger).
void KeepMapping(void* p, std::size_t length, std::vector<KeptMapping>& unmap)
{
  if (length > KeptOutputBytes)
  {
    unmap.push_back(KeptMapping{ p, length });
    return;
  }
  std::vector<KeptMapping>& kept = KeptMappings();
  kept.push_back(KeptMapping{ p, length });
  std::size_t total = 0;
  for (const KeptMapping& m : kept)
  {
    total += m.Length;
  }
  auto first = kept.begin();
  for (; total > KeptOutputBytes; ++first)
  {
    total -= first->Length;
    unmap.push_back(*first);
  }
  kept.erase(kept.begin(), first);
}
#endif
} // namespace

void* AllocateLargeArrayMemory(std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Whole huge pages, the last one too: an output array is new memory at every
  // execution (where a working buffer's capacity is reused), each small page of which
  // would cost a fault at its first touch.
  const std::size_t length = (bytes + HugePage - 1) / HugePage * HugePage;
  void* p = nullptr;
  {
    std::lock_guard<std::mutex> lock(LargeArraysMutex());
    p = TakeKeptMapping(length);
  }
  if (!p)
  {
    p = MapOnHugePage(length, length);
  }
#else
  const std::size_t length = bytes;
  void* p = ::operator new(bytes);
#endif
  std::lock_guard<std::mutex> lock(LargeArraysMutex());
  LargeArrays()[p] = length;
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
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  std::vector<KeptMapping> unmap;
#endif
  {
    std::lock_guard<std::mutex> lock(LargeArraysMutex());
    auto found = LargeArrays().find(p);
    if (found == LargeArrays().end())
    {
      return; // not ours: never the case, but never a wrong munmap either
    }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    KeepMapping(p, found->second, unmap);
#endif
    LargeArrays().erase(found);
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  for (const KeptMapping& m : unmap)
  {
    munmap(m.Address, m.Length);
  }
#else
  ::operator delete(p);
#endif
}

} // namespace detail
} // namespace rbfknn
