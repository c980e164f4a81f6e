// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSearchCloud.h
 * @brief The locator factory and what a NeighborSearch reads: a sorted, de-duplicated copy of a
 * cloud with a locator on it.
 */
#ifndef rbfknnSearchCloud_h
#define rbfknnSearchCloud_h

#include "rbfknnBuffer.h"
#include "rbfknnSpatialOrder.h"

#include "vtkSmartPointer.h"

class vtkAbstractPointLocator;
class vtkPolyData;

namespace rbfknn
{
namespace detail
{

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
 * Build `locator` (or, when it is null, nothing) on the points `xyz` through a
 * vtkPolyData that references the buffer without copying; the returned data set
 * must outlive the queries.
 */
vtkSmartPointer<vtkPolyData> BuildLocator(vtkAbstractPointLocator* locator, Coordinates& xyz);

/// A locator of the same class as `prototype` (VTK's vtkKdTreePointLocator when null),
/// carrying its vtkLocator settings, so the user's own locator is never reconfigured.
vtkSmartPointer<vtkAbstractPointLocator> NewLocatorLike(vtkAbstractPointLocator* prototype);

} // namespace detail
} // namespace rbfknn

#endif
