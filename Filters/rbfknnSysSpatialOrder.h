// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSysSpatialOrder.h
 * @brief Morton (Z-curve) order of a cloud, its sorted copy, and its distinct positions.
 */
#ifndef rbfknnSysSpatialOrder_h
#define rbfknnSysSpatialOrder_h

#include "rbfknnSysBuffer.h"

#include "vtkType.h"

#include <cstdint>

namespace rbfknn
{
namespace detail
{

/// Morton codes in a bounding box: 21 bits an axis, positions outside it clamped.
struct MortonGrid
{
  double Lo[3] = { 0.0, 0.0, 0.0 };
  double Scale[3] = { 0.0, 0.0, 0.0 }; ///< 2^21 - 1 over the box's side (0: flat axis)
  std::uint64_t Code(const double x[3]) const;
  /// The frame of the box lo .. hi.
  static MortonGrid Of(const double lo[3], const double hi[3]);
};

/// Whether two points (3 doubles each) share their coordinates exactly: the
/// duplicates that a sort by position brings next to each other.
inline bool SamePosition(const double* a, const double* b)
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/// The per-axis minimum and maximum of the n points `xyz` (3 values each; threaded,
/// exact, so the same for any thread count); lo = +inf and hi = -inf when n = 0, so
/// that an empty piece takes no part in a reduction over ranks. False when a
/// coordinate is NaN or infinite.
bool PointBounds(const double* xyz, vtkIdType n, double lo[3], double hi[3]);
bool PointBounds(const float* xyz, vtkIdType n, double lo[3], double hi[3]);

/// The bounding box of the n points at xyz (PointBounds()); lo = hi = 0 when n = 0.
void CloudBounds(const double* xyz, vtkIdType n, double lo[3], double hi[3]);

/**
 * The n points `ids` of `xyz` (null: 0 .. n-1) into `sorted` (which may be `ids`) in
 * Morton order of `frame`, points of one Morton cell by coordinates, then index;
 * with `sortedCodes`, their codes too. Threaded; SpatialOrder() is this on a whole
 * cloud in its own bounding box.
 */
void SortSpatially(const double* xyz, const MortonGrid& frame, const vtkIdType* ids, vtkIdType n,
  vtkIdType* sorted, std::uint64_t* sortedCodes = nullptr);

/**
 * The point indices of `xyz` in Morton (Z-curve) order of their position in the
 * bounding box, 21 bits an axis: consecutive indices are close in space, so a pass
 * that visits the points in this order finds its neighbours in the caches. Points of
 * one Morton cell follow by coordinates, then index, so exact duplicates are
 * consecutive and in index order. The order changes no result; it only makes the
 * queries of a thread spatially coherent.
 */
Buffer<vtkIdType> SpatialOrder(const Coordinates& xyz, MortonGrid* frame = nullptr,
  Buffer<std::uint64_t>* sortedCodes = nullptr);

/// A copy of a cloud's coordinates in SpatialOrder: slot j holds point Order[j].
/// Searches built on it read their candidates from nearby memory.
struct SortedCloud
{
  Coordinates XYZ;
  Buffer<vtkIdType> Order;
  Buffer<std::uint64_t> Codes; ///< the Morton code of each slot, ascending
  MortonGrid Morton;
  /// The first slot whose code is not below x's: the slots around it are near x.
  vtkIdType Locate(const double x[3]) const;
};
/// With `withCodes`, Codes and Morton are filled (for Locate()); else left empty.
SortedCloud SortedCopy(const Coordinates& xyz, bool withCodes = false);

/**
 * The distinct positions of a SortedCloud's coordinates (whose exact duplicates are
 * consecutive): location u holds the slots Start[u] .. Start[u + 1] - 1, all with the
 * coordinates XYZ[3u .. 3u + 2]. Both empty when there is no duplicate (each slot
 * is its own location), so clouds without duplicates pay no memory for it.
 */
struct Locations
{
  Coordinates XYZ;
  Buffer<vtkIdType> Start;
  bool Empty() const { return this->Start.empty(); }
};
Locations CollapseDuplicates(const Coordinates& sortedXYZ);

/**
 * The locations of the sorted slots begin .. end - 1 of `xyz` (3 doubles a slot, exact
 * duplicates consecutive): each distinct position into `locationXYZ` (3 doubles) and
 * its first slot into `start`, the first of them at index 0 of both; returns how many.
 * CollapseDuplicates() on a whole cloud, SlabCloud on a slab's piece.
 */
vtkIdType WriteLocations(
  const double* xyz, vtkIdType begin, vtkIdType end, double* locationXYZ, vtkIdType* start);

} // namespace detail
} // namespace rbfknn

#endif
