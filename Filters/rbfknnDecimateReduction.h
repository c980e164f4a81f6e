// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnDecimateReduction.h
 * @brief Reduce every point-data array over a support set, by array kind.
 *
 * The policy (see vtkGridDecimatePoints): floating-point arrays take the mean
 * (accumulated in double), the normals the re-normalized mean, single-component
 * integer arrays the most frequent value (ties to the smallest), multi-component
 * integer arrays the mean rounded to the nearest integer, other arrays the value of
 * the nearest support point.
 */
#ifndef rbfknnDecimateReduction_h
#define rbfknnDecimateReduction_h

#include "rbfknnSharedNeighborhood.h"

#include "vtkType.h"

#include <memory>
#include <vector>

class vtkPointData;

namespace rbfknn
{
namespace detail
{

/// One array's reduction; Reduce() is safe to call from several threads at once
/// for different output ids. Support ids are mapped to input tuples through InputIds
/// (null: the identity).
class ArrayReducer
{
public:
  virtual ~ArrayReducer() = default;
  const vtkIdType* InputIds = nullptr;
  vtkIdType Tuple(const Neighbor& nb) const
  {
    return this->InputIds ? this->InputIds[nb.Id] : nb.Id;
  }
  virtual void Reduce(const Neighbor* support, int count, vtkIdType outId) = 0;
  /// Serial work after all Reduce() calls.
  virtual void Finish() {}
};

class PointDataReduction
{
public:
  /**
   * Add to `output` one array per array of `input` (same name, type, components
   * and attribute role) with `numberOfOutputPoints` tuples. A support point's id j
   * reads input tuple inputIds[j] (null: j), so clouds that skipped points still read
   * the right tuples. Create it inside the vtkSMPTools scope that calls Reduce(): the
   * reducers keep thread-local scratch.
   */
  PointDataReduction(vtkPointData* input, vtkPointData* output, vtkIdType numberOfOutputPoints,
    const vtkIdType* inputIds);
  ~PointDataReduction();

  bool IsEmpty() const { return this->Reducers.empty(); }

  /// Write the reduction of `support[0 .. count-1]` (nearest first) into `outId`.
  void Reduce(const Neighbor* support, int count, vtkIdType outId) const
  {
    for (const auto& reducer : this->Reducers)
    {
      reducer->Reduce(support, count, outId);
    }
  }

  /// Call once, serially, after the last Reduce().
  void Finish() const
  {
    for (const auto& reducer : this->Reducers)
    {
      reducer->Finish();
    }
  }

private:
  std::vector<std::unique_ptr<ArrayReducer>> Reducers;
};

} // namespace detail
} // namespace rbfknn

#endif
