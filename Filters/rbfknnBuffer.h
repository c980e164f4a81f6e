// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnBuffer.h
 * @brief Large buffers that threaded loops fill without first zeroing them (in huge
 * pages from 16 MiB on, output arrays from 1 MiB on), and the prefetch hints for
 * reading or writing such buffers at random.
 */
#ifndef rbfknnBuffer_h
#define rbfknnBuffer_h

#include "vtkType.h"

#include <cstddef>
#include <memory>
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
 * Give the free memory of the C library's heaps back to the system (glibc's
 * malloc_trim; elsewhere nothing happens). What the worker threads free stays mapped
 * in their heaps, in the middle of which a pass's locators come and go: a streamed
 * pass calls this when it unloads a slab.
 */
void TrimHeaps() noexcept;

/// `bytes` of memory for an output array, its size recorded so that FreeLargeArray(p)
/// can free it: on Linux a mapping of its own, as AllocateLarge() makes, but in whole
/// huge pages, all marked (up to one huge page more resident than the array); the
/// memory of an array of the same length freed before when there is one.
void* AllocateLargeArrayMemory(std::size_t bytes);
/// Free what AllocateLargeArrayMemory() returned (the free function of the VTK arrays
/// AllocateLargeArray() gives that memory to). On Linux the memory is kept, up to
/// 64 MiB of it (the oldest given back to the system first; a larger array's at once),
/// for the next array of its length: a filter that executes again then writes its
/// output into pages that are resident already, as the C library's heap would give
/// them, with neither a fault nor a new huge page to clear.
void FreeLargeArray(void* p);
/// The blocks AllocateLargeArrayMemory() handed out that are not freed yet.
std::size_t LargeArraysInUse();

/**
 * Give `array` (a vtkAOSDataArrayTemplate) `tuples` tuples of `components` values,
 * uninitialized; from LargeOutputBytes on, in memory of AllocateLargeArrayMemory()
 * (huge pages) that the array frees through FreeLargeArray(). The filters write their
 * output arrays once, in full, into new memory at every execution: on this project's
 * VM a first touch costs 10-14 us a 4 KiB page. A 4M-point decimation at 400^3 took
 * 1.3x as long with its output points in small pages; with them in huge pages and its
 * counts and vertex cells (10 MB each) in the C library's small ones, 1.25x as long on
 * one thread and 1.3-1.5x on two (7,400 faults an execution, against 200).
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
