// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSharedInput.h
 * @brief A cloud's finite points in double, with the input ids they came from.
 */
#ifndef rbfknnSharedInput_h
#define rbfknnSharedInput_h

#include "rbfknnSysBuffer.h"

#include "vtkType.h"

class vtkAlgorithm;
class vtkPoints;
class vtkPointSet;

namespace rbfknn
{
namespace detail
{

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

} // namespace detail
} // namespace rbfknn

#endif
