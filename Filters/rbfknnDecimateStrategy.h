// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnDecimateStrategy.h
 * @brief What both decimation strategies (binning and locator) share: the points the
 * node stage reads, the output it writes, the mean of a support set, and the rule that
 * hands a dense cluster from one strategy to the other.
 */
#ifndef rbfknnDecimateStrategy_h
#define rbfknnDecimateStrategy_h

#include "rbfknnSharedOutput.h"
#include "rbfknnSysBuffer.h"
#include "rbfknnSysProgress.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"

#include <cstdint>

class vtkPointData;

namespace rbfknn
{
namespace detail
{

/// Boxes holding more than this many nodes per point on average make the binning
/// strategy's point-node pairs redundant (a dense cluster seen by the same nodes over
/// and over): the candidate nodes then come from the occupied grid cells instead.
constexpr std::int64_t DenseBoxes = 32;

/**
 * The points the node stage reads, relative to p_min: a view of double or float
 * coordinates from which p_min is subtracted on reading (the input's own array in a
 * serial run, or the gathered copy, already relative, with a zero origin); their point
 * data and the input tuple of each (null: the identity), and under MPI which of them
 * this rank owns: a node is this rank's when the first point of its support set is
 * (null: every node is).
 */
class StagePoints
{
public:
  StagePoints(const double* xyz, const float* single, vtkIdType n, const double origin[3],
    vtkPointData* data, const vtkIdType* inputIds, const unsigned char* owned)
    : Double(xyz)
    , Single(single)
    , N(n)
    , Origin{ origin[0], origin[1], origin[2] }
    , Data(data)
    , InputIds(inputIds)
    , Owned(owned)
  {
  }
  vtkIdType Size() const { return this->N; }
  /// Point i relative to p_min: (double) p - p_min, the value the copy would hold.
  void Get(vtkIdType i, double q[3]) const
  {
    if (this->Double)
    {
      const double* p = this->Double + 3 * i;
      q[0] = p[0] - this->Origin[0];
      q[1] = p[1] - this->Origin[1];
      q[2] = p[2] - this->Origin[2];
    }
    else
    {
      const float* p = this->Single + 3 * i;
      q[0] = static_cast<double>(p[0]) - this->Origin[0];
      q[1] = static_cast<double>(p[1]) - this->Origin[1];
      q[2] = static_cast<double>(p[2]) - this->Origin[2];
    }
  }
  /// Ask the memory for point i ahead of its use (random reads of the node stage).
  void Prefetch(vtkIdType i) const
  {
    PrefetchRead(this->Double ? static_cast<const void*>(this->Double + 3 * i)
                              : static_cast<const void*>(this->Single + 3 * i));
  }
  /// The points as one relative copy (made on first use where the view is not one).
  const Coordinates& GetXYZ() const
  {
    if (this->Copy.empty() && this->N > 0)
    {
      this->Copy.resize(3 * this->N);
      For(0, this->N, Grain(this->N, 3),
        [&](vtkIdType b, vtkIdType e)
        {
          for (vtkIdType i = b; i < e; ++i)
          {
            this->Get(i, &this->Copy[3 * i]);
          }
        });
    }
    return this->Copy;
  }
  vtkPointData* GetData() const { return this->Data; }
  const vtkIdType* GetInputIds() const { return this->InputIds; }
  bool Mine(vtkIdType first) const { return !this->Owned || this->Owned[first]; }

private:
  const double* Double;
  const float* Single;
  vtkIdType N;
  double Origin[3];
  vtkPointData* Data;
  const vtkIdType* InputIds;
  const unsigned char* Owned;
  mutable Coordinates Copy;
};

/**
 * What the node stage yields, written straight into the output's arrays: per kept node,
 * in node order, p_min + the mean of L (rounded once to the output type) and |L|.
 */
class Decimation
{
public:
  Decimation(int type, const double origin[3])
    : Origin{ origin[0], origin[1], origin[2] }
    , Points(NewOutputPoints(type, 0))
  {
    this->Support->SetName("SupportCount");
  }
  /// Room for `kept` nodes.
  void Allocate(vtkIdType kept)
  {
    this->Points = NewOutputPoints(this->Points->GetDataType(), kept);
    AllocateLargeArray(this->Support.GetPointer(), 1, kept);
    this->Single = vtkFloatArray::FastDownCast(this->Points->GetData());
    this->Double = vtkDoubleArray::FastDownCast(this->Points->GetData());
  }
  /// Kept node o: its support count and mean (relative to p_min).
  void Set(vtkIdType o, int count, const double mean[3])
  {
    this->Support->SetValue(o, count);
    for (int a = 0; a < 3; ++a)
    {
      if (this->Single)
      {
        this->Single->SetValue(3 * o + a, static_cast<float>(this->Origin[a] + mean[a]));
      }
      else
      {
        this->Double->SetValue(3 * o + a, this->Origin[a] + mean[a]);
      }
    }
  }
  vtkPoints* GetPoints() const { return this->Points; }
  vtkIntArray* GetSupport() const { return this->Support; }

private:
  double Origin[3];
  vtkSmartPointer<vtkPoints> Points; ///< of the output's type (empty until Allocate())
  vtkNew<vtkIntArray> Support;
  vtkFloatArray* Single = nullptr;
  vtkDoubleArray* Double = nullptr;
};

/// The mean of the `count` points a support set names (`point(s)`: its member s),
/// summed in its order.
template <typename Point>
void Mean(int count, Point&& point, double* mean)
{
  double sum[3] = { 0.0, 0.0, 0.0 };
  for (int s = 0; s < count; ++s)
  {
    double q[3];
    point(s, q);
    for (int a = 0; a < 3; ++a)
    {
      sum[a] += q[a];
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    mean[a] = sum[a] / static_cast<double>(count);
  }
}

} // namespace detail
} // namespace rbfknn

#endif
