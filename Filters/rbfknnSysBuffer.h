// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSysBuffer.h
 * @brief Large buffers that threaded loops fill without first zeroing them (in huge
 * pages from 16 MiB on, output arrays from 1 MiB on), and the prefetch hints for
 * reading or writing such buffers at random.
 */
#ifndef rbfknnSysBuffer_h
#define rbfknnSysBuffer_h

#include "vtkType.h"

#include <cstddef>
#include <memory>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

namespace rbfknn
{
namespace detail
{

/// A hint that `address` will be read soon (random reads of a large buffer).
inline void PrefetchRead(const void* address)
{
#if defined(__GNUC__)
  __builtin_prefetch(address);
#else
  (void)address;
#endif
}

/// A hint that `address` will be written soon: a store to a line not in the cache
/// holds up the stores behind it until the line arrives.
inline void PrefetchWrite(void* address)
{
#if defined(__GNUC__)
  __builtin_prefetch(address, 1);
#else
  (void)address;
#endif
}

/// The size from which AllocateLarge() maps memory of its own.
constexpr std::size_t LargeArrayBytes = std::size_t(16) << 20;
/// The size from which AllocateLargeArray() gives an output array memory of its own.
constexpr std::size_t LargeOutputBytes = std::size_t(1) << 20;

/// `bytes` of memory: from 16 MiB on (Linux), a mapping of its own that starts on a
/// 2 MiB boundary, its whole 2 MiB pages marked for transparent huge pages, so that a
/// first touch faults once per 2 MiB instead of once per 4 KiB; below, operator new.
void* AllocateLarge(std::size_t bytes);
/// Free what AllocateLarge(bytes) returned.
void FreeLarge(void* p, std::size_t bytes) noexcept;

/// An allocator whose value-less construct() leaves trivial types uninitialized, so
/// that resize() of a large buffer neither zeroes it nor touches its pages: the
/// threaded loop that fills it first touches them, on every thread at once.
template <typename T>
struct DefaultInitAllocator : std::allocator<T>
{
  template <typename U>
  struct rebind
  {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept
  {
  }
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  T* allocate(std::size_t n) { return static_cast<T*>(AllocateLarge(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { FreeLarge(p, n * sizeof(T)); }
};

/**
 * Give the whole pages within [p, p + bytes) of a buffer the caller owns back to the
 * system (on Linux; elsewhere nothing happens): they read as zero afterwards, and
 * count again once written. A pass that streams a large buffer frees what it is done
 * with this way, long before the buffer itself is freed.
 */
void ReleasePages(void* p, std::size_t bytes) noexcept;

/**
 * The memory of a filter instance's output arrays, kept between its executions for the
 * next array of the same length (up to 64 MiB, the oldest given back first), so that an
 * execution writes its output into pages that are resident already. Owned by the
 * filter; an array freed after the filter is gone, or while Keep is off (the filter's
 * ReleaseDataFlag), gives its memory back to the system at once. Thread-safe.
 */
class OutputMemory
{
public:
  OutputMemory() = default;
  ~OutputMemory();
  OutputMemory(const OutputMemory&) = delete;
  OutputMemory& operator=(const OutputMemory&) = delete;

  /// Whether freed arrays are kept; off gives back what is kept.
  void SetKeep(bool keep);
  /// The bytes kept now.
  std::size_t KeptBytes() const;

  /// A kept mapping of exactly `length` bytes, taken out; else null.
  void* Take(std::size_t length);
  /// Keep the mapping at p of `length` bytes; false when it must be given back.
  bool Keep(void* p, std::size_t length);

private:
  void GiveBackBeyond(std::size_t limit);
  mutable std::mutex Mutex;
  std::vector<std::pair<void*, std::size_t>> Mappings;
  bool Keeping = true;
};

/**
 * While it lives, the output arrays AllocateLargeArray() makes on this thread take
 * their memory from, and are kept by, `memory` (the executing filter's). Without one
 * they are given back to the system when freed.
 */
class OutputMemoryScope
{
public:
  explicit OutputMemoryScope(std::shared_ptr<OutputMemory> memory);
  ~OutputMemoryScope();
  OutputMemoryScope(const OutputMemoryScope&) = delete;
  OutputMemoryScope& operator=(const OutputMemoryScope&) = delete;

private:
  std::shared_ptr<OutputMemory> Previous;
};

/// `bytes` of memory for an output array: on Linux a mapping of its own in whole huge
/// pages, all marked (up to one huge page more resident than the array), headed by its
/// length and its owner; a kept mapping of the same length where the scope's
/// OutputMemory has one.
void* AllocateLargeArrayMemory(std::size_t bytes);
/// Free what AllocateLargeArrayMemory() returned (the free function of the VTK arrays
/// AllocateLargeArray() gives that memory to): kept by its OutputMemory, or unmapped.
void FreeLargeArray(void* p);
/// Whether p is memory AllocateLargeArrayMemory() returned; for tests.
bool IsLargeArrayMemory(const void* p);

/**
 * Give `array` (a vtkAOSDataArrayTemplate) `tuples` tuples of `components` values,
 * uninitialized; from LargeOutputBytes on, in memory of AllocateLargeArrayMemory()
 * (huge pages) that the array frees through FreeLargeArray(). The filters write their
 * output arrays once, in full, into new memory at every execution, where a first touch
 * of a small page faults.
 */
template <typename ArrayT>
void AllocateLargeArray(ArrayT* array, int components, vtkIdType tuples)
{
  using ValueT = typename ArrayT::ValueType;
  array->SetNumberOfComponents(components);
  const vtkIdType values = static_cast<vtkIdType>(components) * tuples;
  const std::size_t bytes = static_cast<std::size_t>(values) * sizeof(ValueT);
  if (bytes < LargeOutputBytes)
  {
    array->SetNumberOfTuples(tuples);
    return;
  }
  auto* memory = static_cast<ValueT*>(AllocateLargeArrayMemory(bytes));
  array->SetArray(memory, values, 0, ArrayT::VTK_DATA_ARRAY_USER_DEFINED);
  array->SetArrayFreeFunction(&FreeLargeArray);
}

/// A large buffer that threaded loops fill (see DefaultInitAllocator).
template <typename T>
using Buffer = std::vector<T, DefaultInitAllocator<T>>;

/// Coordinates, 3 doubles a point.
using Coordinates = Buffer<double>;

} // namespace detail
} // namespace rbfknn

#endif
