// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnPointCloud.h
 * @brief What both filters do to a cloud before their threaded pass: gather its
 * finite points in double, normalize them (ALGORITHM.md step 1), estimate the
 * density radius (step 2), build a locator on them, and assemble vtkPolyData output.
 */
#ifndef rbfknnPointCloud_h
#define rbfknnPointCloud_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

class vtkAbstractPointLocator;
class vtkAlgorithm;
class vtkCellArray;
class vtkDataArray;
class vtkFieldData;
class vtkPoints;
class vtkPointSet;
class vtkPolyData;

namespace rbfknn
{
namespace detail
{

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
};

/// A large buffer that threaded loops fill (see DefaultInitAllocator).
template <typename T>
using Buffer = std::vector<T, DefaultInitAllocator<T>>;

/// Coordinates, 3 doubles a point.
using Coordinates = Buffer<double>;

/// A cloud's points in double, with the input ids they came from.
struct PointBuffer
{
  Coordinates XYZ;                 ///< 3 values a point
  Buffer<vtkIdType> Ids;           ///< input point id of each point; empty: the identity
  vtkIdType NumberOfNonFinite = 0; ///< input points skipped for a NaN or Inf coordinate

  vtkIdType Size() const { return static_cast<vtkIdType>(this->XYZ.size() / 3); }
  vtkIdType InputId(vtkIdType i) const { return this->Ids.empty() ? i : this->Ids[i]; }
  /// The input ids as an array, or null for the identity.
  const vtkIdType* IdMap() const { return this->Ids.empty() ? nullptr : this->Ids.data(); }
  /// Store the identity explicitly, before points are dropped.
  void MaterializeIds()
  {
    if (this->Ids.empty())
    {
      this->Ids.resize(this->Size());
      for (vtkIdType i = 0; i < this->Size(); ++i)
      {
        this->Ids[i] = i;
      }
    }
  }
};

/// Copy the points of `points` whose three coordinates are finite into `buffer`.
void GatherFinitePoints(vtkPoints* points, PointBuffer& buffer);

/// GatherFinitePoints() on the input of `filter`, with the warning both filters give
/// when points are skipped.
void GatherInputPoints(vtkAlgorithm* filter, vtkPointSet* input, PointBuffer& buffer);

/// Add to `fieldData` a one-tuple double array `name` holding `values`.
void AddFieldArray(vtkFieldData* fieldData, const char* name, const double* values, int components);

/**
 * ALGORITHM.md step 1: mean and isotropic scale s = sqrt((sd_x^2 + sd_y^2 + sd_z^2)/3)
 * (population standard deviations), both accumulated in double in a fixed order.
 */
struct Frame
{
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Scale = 0.0;
};
/// With `reduce`, the sums (coordinates, count, squared deviations) are reduced
/// over all pieces of a distributed cloud before use (rbfknnDistributed.h).
Frame ComputeFrame(
  const Coordinates& xyz, const std::function<void(double*, int)>& reduce = nullptr);

/// xyz <- (xyz - Center) / Scale (Scale > 0).
void ToFrame(const Frame& frame, Coordinates& xyz);

/// Morton codes in a bounding box: 21 bits an axis, positions outside it clamped.
struct MortonFrame
{
  double Lo[3] = { 0.0, 0.0, 0.0 };
  double Scale[3] = { 0.0, 0.0, 0.0 }; ///< 2^21 - 1 over the box's side (0: flat axis)
  std::uint64_t Code(const double x[3]) const;
};

/**
 * The point indices of `xyz` in Morton (Z-curve) order of their position in the
 * bounding box, 21 bits an axis: consecutive indices are close in space, so a pass
 * that visits the points in this order finds its neighbours in the caches. Points of
 * one Morton cell follow by coordinates, then index, so exact duplicates are
 * consecutive and in index order. The order changes no result; it only makes the
 * queries of a thread spatially coherent.
 */
Buffer<vtkIdType> SpatialOrder(const Coordinates& xyz, MortonFrame* frame = nullptr,
  Buffer<std::uint64_t>* sortedCodes = nullptr);

/// A copy of a cloud's coordinates in SpatialOrder: slot j holds point Order[j].
/// Searches built on it read their candidates from nearby memory.
struct SortedCloud
{
  Coordinates XYZ;
  Buffer<vtkIdType> Order;
  Buffer<std::uint64_t> Codes; ///< the Morton code of each slot, ascending
  MortonFrame Morton;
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
 * What a NeighborSearch reads: a cloud's SortedCopy, its distinct positions, and a
 * locator of the prototype's class built on those positions (the slots themselves
 * when there is no duplicate). DataSet holds the locator's points; it references the
 * buffers, which a move keeps in place.
 */
struct SearchCloud
{
  SortedCloud Sorted;
  Locations Unique;
  vtkSmartPointer<vtkAbstractPointLocator> Locator;
  vtkSmartPointer<vtkPolyData> DataSet;

  /// The locator's points: the distinct positions, 3 doubles each.
  const double* LocationXYZ() const
  {
    return this->Unique.Empty() ? this->Sorted.XYZ.data() : this->Unique.XYZ.data();
  }
  /// Locations::Start, or null when each slot is its own location.
  const vtkIdType* LocationStart() const
  {
    return this->Unique.Empty() ? nullptr : this->Unique.Start.data();
  }
};
/// The SearchCloud of `xyz`, its locator like `prototype` (NewLocatorLike), built
/// when xyz is not empty; `withCodes` as for SortedCopy().
SearchCloud MakeSearchCloud(
  const Coordinates& xyz, vtkAbstractPointLocator* prototype, bool withCodes = false);

/**
 * ALGORITHM.md step 2 in the units of `xyz`: seed = the point nearest to `center`
 * (ties to the smallest index); d_k = distance from the seed to its k-th nearest
 * point, the seed counted first (the farthest point when there are fewer than k);
 * returns r0 when d_k <= r0, else r0 + step * ceil((d_k - r0) / step).
 * Exact and O(n): one pass and one std::nth_element, no locator.
 */
double EstimateDensityRadius(
  const Coordinates& xyz, const double center[3], int k, double r0, double step);

/// The radius of the arithmetic search r0, r0 + step, ... that reaches dk.
double RadiusReaching(double dk, double r0, double step);

/**
 * Build `locator` (or, when it is null, nothing) on the points `xyz` through a
 * vtkPolyData that references the buffer without copying; the returned data set
 * must outlive the queries.
 */
vtkSmartPointer<vtkPolyData> BuildLocator(vtkAbstractPointLocator* locator, Coordinates& xyz);

/// A locator of the same class as `prototype` (VTK's vtkKdTreePointLocator when null),
/// carrying its vtkLocator settings, so the user's own locator is never reconfigured.
vtkSmartPointer<vtkAbstractPointLocator> NewLocatorLike(vtkAbstractPointLocator* prototype);

/// One vertex cell per point, 0..n-1.
vtkSmartPointer<vtkCellArray> MakeVertexCells(vtkIdType n);

/// Output points of VTK_FLOAT or VTK_DOUBLE for the OutputPointsPrecision `precision`
/// (vtkAlgorithm::DEFAULT_PRECISION: double unless the input points are float).
int OutputPointsType(int precision, vtkPoints* inputPoints);

/**
 * Copy the lines, polys and strips of `input` to `output`, with point ids mapped by
 * `inputToOutput` (-1: removed); a cell using a removed point is dropped.
 */
void CopyKeptCells(vtkPolyData* input, const std::vector<vtkIdType>& inputToOutput,
  vtkIdType numberOfRemoved, vtkPolyData* output);

} // namespace detail
} // namespace rbfknn

#endif
