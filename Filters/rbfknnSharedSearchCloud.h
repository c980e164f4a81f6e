// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSharedSearchCloud.h
 * @brief The locator factory and what a NeighborSearch reads: a sorted, de-duplicated copy of a
 * cloud with a locator on it.
 */
#ifndef rbfknnSharedSearchCloud_h
#define rbfknnSharedSearchCloud_h

#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSysBuffer.h"
#include "rbfknnSysSpatialOrder.h"

#include "vtkSmartPointer.h"

#include <vector>

class vtkAbstractPointLocator;
class vtkPolyData;

namespace rbfknn
{
namespace detail
{

/**
 * What a NeighborSearch reads: a cloud's SortedCopy, its distinct positions (the
 * slots themselves when there is no duplicate), and locators of the prototype's
 * class on them: one a thread, each on a piece of consecutive positions of at least
 * MinimumPiece, built at the same time (VTK's kd-tree builds on one thread, so one
 * tree would leave the other cores idle; Documentation/Performance.md). DataSets hold
 * the locators' points; they reference the buffers, which a move keeps in place.
 */
struct SearchCloud
{
  static constexpr vtkIdType MinimumPiece = 16384;

  SortedCloud Sorted;
  Locations Unique;
  std::vector<vtkSmartPointer<vtkAbstractPointLocator>> Locators;
  std::vector<vtkSmartPointer<vtkPolyData>> DataSets;
  LocatorPieces Pieces; ///< what NeighborSearch asks: the Locators and their pieces

  /// The locator's points: the distinct positions, 3 doubles each.
  const double* LocationXYZ() const
  {
    return this->Unique.Empty() ? this->Sorted.XYZ.data() : this->Unique.XYZ.data();
  }
  /// The number of distinct positions.
  vtkIdType NumberOfLocations() const
  {
    return static_cast<vtkIdType>(
      (this->Unique.Empty() ? this->Sorted.XYZ.size() : this->Unique.XYZ.size()) / 3);
  }
  /// Locations::Start, or null when each slot is its own location.
  const vtkIdType* LocationStart() const
  {
    return this->Unique.Empty() ? nullptr : this->Unique.Start.data();
  }
};
/// The SearchCloud of `xyz`, its locators like `prototype` (NewLocatorLike), built
/// when xyz is not empty (one unbuilt locator when it is); `withCodes` as for
/// SortedCopy().
SearchCloud MakeSearchCloud(
  const Coordinates& xyz, vtkAbstractPointLocator* prototype, bool withCodes = false);

/**
 * Build `locator` (or, when it is null, nothing) on the n points at `xyz` (3 doubles
 * each) through a vtkPolyData that references them without copying; the returned
 * data set must outlive the queries.
 */
vtkSmartPointer<vtkPolyData> BuildLocator(
  vtkAbstractPointLocator* locator, const double* xyz, vtkIdType n);

/// A locator of the same class as `prototype` (VTK's vtkKdTreePointLocator when null),
/// carrying its vtkLocator settings, so the user's own locator is never reconfigured.
vtkSmartPointer<vtkAbstractPointLocator> NewLocatorLike(vtkAbstractPointLocator* prototype);

} // namespace detail
} // namespace rbfknn

#endif
