// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSysBuffer.h"

#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <mutex>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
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

namespace
{
/// The memory of the executing filter on this thread (OutputMemoryScope).
thread_local std::shared_ptr<OutputMemory> ScopeMemory;

/// At most this much output memory is kept by one filter.
constexpr std::size_t KeptOutputBytes = std::size_t(64) << 20;

/// What heads a mapping of AllocateLargeArrayMemory(): the array's data starts
/// HeaderBytes in, so that the free function, which VTK gives the pointer only, finds
/// the mapping's length and owner.
constexpr std::uint64_t HeaderMagic = 0x52424646'4b4e4e31; // "RBFFKNN1"
struct Header
{
  std::uint64_t Magic;
  std::size_t Length;
  std::shared_ptr<OutputMemory>* Owner;
};
constexpr std::size_t HeaderBytes = 64;
static_assert(sizeof(Header) <= HeaderBytes, "the header fits before the data");

Header* HeaderOf(const void* p)
{
  return reinterpret_cast<Header*>(const_cast<char*>(static_cast<const char*>(p)) - HeaderBytes);
}

void Unmap(void* base, std::size_t length)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  munmap(base, length);
#else
  (void)length;
  ::operator delete(base);
#endif
}
} // namespace

OutputMemory::~OutputMemory()
{
  this->SetKeep(false);
}

void OutputMemory::SetKeep(bool keep)
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  this->Keeping = keep;
  if (!keep)
  {
    this->GiveBackBeyond(0);
  }
}

std::size_t OutputMemory::KeptBytes() const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  std::size_t total = 0;
  for (const auto& m : this->Mappings)
  {
    total += m.second;
  }
  return total;
}

void* OutputMemory::Take(std::size_t length)
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  // The one freed last is the likeliest to be in the caches still.
  for (auto m = this->Mappings.rbegin(); m != this->Mappings.rend(); ++m)
  {
    if (m->second == length)
    {
      void* p = m->first;
      this->Mappings.erase(std::next(m).base());
      return p;
    }
  }
  return nullptr;
}

bool OutputMemory::Keep(void* p, std::size_t length)
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  if (!this->Keeping || length > KeptOutputBytes)
  {
    return false;
  }
  this->Mappings.emplace_back(p, length);
  this->GiveBackBeyond(KeptOutputBytes);
  return true;
}

void OutputMemory::GiveBackBeyond(std::size_t limit)
{
  std::size_t total = 0;
  for (const auto& m : this->Mappings)
  {
    total += m.second;
  }
  auto first = this->Mappings.begin();
  for (; first != this->Mappings.end() && total > limit; ++first)
  {
    total -= first->second;
    Unmap(first->first, first->second);
  }
  this->Mappings.erase(this->Mappings.begin(), first);
}

OutputMemoryScope::OutputMemoryScope(std::shared_ptr<OutputMemory> memory)
  : Previous(std::move(ScopeMemory))
{
  ScopeMemory = std::move(memory);
}

OutputMemoryScope::~OutputMemoryScope()
{
  ScopeMemory = std::move(this->Previous);
}

void* AllocateLargeArrayMemory(std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Whole huge pages, the last one too: an output array is new memory at every
  // execution (where a working buffer's capacity is reused), each small page of which
  // would cost a fault at its first touch.
  const std::size_t length = (bytes + HeaderBytes + HugePage - 1) / HugePage * HugePage;
  void* base = ScopeMemory ? ScopeMemory->Take(length) : nullptr;
  if (!base)
  {
    base = MapOnHugePage(length, length);
  }
#else
  const std::size_t length = bytes + HeaderBytes;
  void* base = ::operator new(length);
#endif
  auto* header = static_cast<Header*>(base);
  header->Magic = HeaderMagic;
  header->Length = length;
  header->Owner = ScopeMemory ? new std::shared_ptr<OutputMemory>(ScopeMemory) : nullptr;
  return static_cast<char*>(base) + HeaderBytes;
}

void FreeLargeArray(void* p)
{
  if (!p)
  {
    return;
  }
  Header* header = HeaderOf(p);
  const std::size_t length = header->Length;
  std::shared_ptr<OutputMemory>* owner = header->Owner;
  header->Owner = nullptr;
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const bool kept = owner && (*owner)->Keep(header, length);
#else
  const bool kept = false;
#endif
  delete owner;
  if (!kept)
  {
    Unmap(header, length);
  }
}

bool IsLargeArrayMemory(const void* p)
{
  return p && HeaderOf(p)->Magic == HeaderMagic;
}

} // namespace detail
} // namespace rbfknn
