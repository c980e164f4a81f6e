// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnDistributed.h"

#include "vtkCommunicator.h"
#include "vtkDistributedPointCloudFilter.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rbfknn
{
namespace detail
{

double RadiusReaching(double dk, double r0, double step)
{
  return dk <= r0 ? r0 : r0 + step * std::ceil((dk - r0) / step);
}

Distributed::Distributed(vtkMultiProcessController* controller, vtkIdType inputPoints)
{
  // The halo exchange is vtkDistributedPointCloudFilter's, which speaks MPI only.
  if (!vtkMPIController::SafeDownCast(controller) || controller->GetNumberOfProcesses() < 2)
  {
    return;
  }
  this->Controller = controller;
  this->Rank = controller->GetLocalProcessId();
  this->Size = controller->GetNumberOfProcesses();
  std::vector<vtkIdType> counts(this->Size);
  controller->AllGather(&inputPoints, counts.data(), 1);
  this->Offset = std::accumulate(counts.begin(), counts.begin() + this->Rank, vtkIdType(0));
}

void Distributed::Reduce(double* values, int count, int operation) const
{
  if (!this->Controller)
  {
    return;
  }
  std::vector<double> local(values, values + count);
  this->Controller->AllReduce(local.data(), values, count, operation);
}

void Distributed::Sum(double* values, int count) const
{
  this->Reduce(values, count, vtkCommunicator::SUM_OP);
}

void Distributed::Min(double* values, int count) const
{
  this->Reduce(values, count, vtkCommunicator::MIN_OP);
}

void Distributed::Max(double* values, int count) const
{
  this->Reduce(values, count, vtkCommunicator::MAX_OP);
}

vtkIdType Distributed::Sum(vtkIdType value) const
{
  if (!this->Controller)
  {
    return value;
  }
  vtkIdType total = 0;
  this->Controller->AllReduce(&value, &total, 1, vtkCommunicator::SUM_OP);
  return total;
}

Frame Distributed::ComputeFrame(const Coordinates& xyz) const
{
  const size_t n = xyz.size() / 3;
  double sums[4] = { 0.0, 0.0, 0.0, static_cast<double>(n) };
  for (size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      sums[c] += xyz[3 * i + c];
    }
  }
  this->Sum(sums, 4);
  Frame frame;
  if (sums[3] == 0.0)
  {
    return frame;
  }
  for (int c = 0; c < 3; ++c)
  {
    frame.Center[c] = sums[c] / sums[3];
  }
  double var[3] = { 0.0, 0.0, 0.0 };
  for (size_t i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = xyz[3 * i + c] - frame.Center[c];
      var[c] += d * d;
    }
  }
  this->Sum(var, 3);
  frame.Scale = std::sqrt((var[0] + var[1] + var[2]) / (3.0 * sums[3]));
  return frame;
}

double Distributed::EstimateDensityRadius(
  const Coordinates& xyz, const vtkIdType* globalIds, int k, double r0, double step) const
{
  const size_t n = xyz.size() / 3;
  // This rank's point nearest to the origin (the first among equals: ids increase),
  // then the nearest of all ranks, ties to the smallest global id.
  double mine[5] = { HUGE_VAL, 0.0, 0.0, 0.0, 0.0 };
  for (size_t i = 0; i < n; ++i)
  {
    const double* p = &xyz[3 * i];
    const double d2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    if (d2 < mine[0])
    {
      mine[0] = d2;
      mine[1] = static_cast<double>(globalIds[i]);
      std::copy_n(p, 3, mine + 2);
    }
  }
  std::vector<double> all(5 * static_cast<size_t>(this->Size));
  this->Controller->AllGather(mine, all.data(), 5);
  int best = 0;
  for (int r = 1; r < this->Size; ++r)
  {
    if (all[5 * r] < all[5 * best] || (all[5 * r] == all[5 * best] && all[5 * r + 1] < all[5 * best + 1]))
    {
      best = r;
    }
  }
  const double* seed = &all[5 * best + 2];
  // The k smallest distances of every rank to the seed, then the k-th of them all.
  std::vector<double> d2s(n);
  for (size_t i = 0; i < n; ++i)
  {
    const double* p = &xyz[3 * i];
    const double dx = p[0] - seed[0], dy = p[1] - seed[1], dz = p[2] - seed[2];
    d2s[i] = dx * dx + dy * dy + dz * dz;
  }
  const vtkIdType keep = std::min<vtkIdType>(std::max(k, 1), static_cast<vtkIdType>(n));
  std::partial_sort(d2s.begin(), d2s.begin() + keep, d2s.end());
  std::vector<vtkIdType> lengths(this->Size), offsets(this->Size);
  vtkIdType keepCopy = keep;
  this->Controller->AllGather(&keepCopy, lengths.data(), 1);
  std::partial_sum(lengths.begin(), lengths.end() - 1, offsets.begin() + 1);
  offsets[0] = 0;
  std::vector<double> candidates(offsets.back() + lengths.back());
  this->Controller->AllGatherV(d2s.data(), candidates.data(), keep, lengths.data(), offsets.data());
  if (candidates.empty())
  {
    return r0;
  }
  const size_t kth = std::min(static_cast<size_t>(std::max(k, 1)), candidates.size()) - 1;
  std::nth_element(candidates.begin(), candidates.begin() + kth, candidates.end());
  return RadiusReaching(std::sqrt(candidates[kth]), r0, step);
}

void Distributed::GatherHalo(const Coordinates& xyz, const vtkIdType* globalIds, double margin,
  Coordinates& all, std::vector<vtkIdType>& allIds, vtkPointData* data,
  vtkPointData* allData) const
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  vtkNew<vtkPolyData> mine;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("RBFKNNGlobalId");
  ids->SetNumberOfValues(n);
  // The exchange sends the points in float; the exact coordinates travel as data.
  vtkNew<vtkDoubleArray> exact;
  exact->SetName("RBFKNNCoordinates");
  exact->SetNumberOfComponents(3);
  exact->SetNumberOfTuples(n);
  double bounds[6] = { 1.0, -1.0, 1.0, -1.0, 1.0, -1.0 }; // empty: asks for nothing
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &xyz[3 * i]);
    exact->SetTypedTuple(i, &xyz[3 * i]);
    ids->SetValue(i, globalIds[i]);
  }
  if (n > 0)
  {
    points->GetBounds(bounds);
    for (int c = 0; c < 3; ++c)
    {
      // The ball of radius `margin` around any own point lies in the grown box; the
      // extra relative slack covers rounding in the other ranks' comparisons.
      const double slack = margin * (1.0 + 1e-9) + 1e-12 * (std::abs(bounds[2 * c]) + std::abs(bounds[2 * c + 1]));
      bounds[2 * c] -= slack;
      bounds[2 * c + 1] += slack;
    }
  }
  mine->SetPoints(points);
  if (data)
  {
    mine->GetPointData()->ShallowCopy(data);
  }
  mine->GetPointData()->AddArray(ids);
  mine->GetPointData()->AddArray(exact);
  vtkNew<vtkPolyData> gathered;
  vtkDistributedPointCloudFilter::GetPointsInsideBounds(
    vtkMPIController::SafeDownCast(this->Controller), mine, gathered, bounds);
  const vtkIdType m = gathered->GetNumberOfPoints();
  // The points' bounds were tested in float too: an own point exactly on the
  // margin's edge could be lost, hence the slack above.
  auto* gids =
    vtkIdTypeArray::SafeDownCast(gathered->GetPointData()->GetArray("RBFKNNGlobalId"));
  auto* coordinates =
    vtkDoubleArray::SafeDownCast(gathered->GetPointData()->GetArray("RBFKNNCoordinates"));
  std::vector<vtkIdType> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b) { return gids->GetValue(a) < gids->GetValue(b); });
  all.resize(3 * m);
  allIds.resize(m);
  for (vtkIdType j = 0; j < m; ++j)
  {
    coordinates->GetTypedTuple(order[j], &all[3 * j]);
    allIds[j] = gids->GetValue(order[j]);
  }
  if (data && allData)
  {
    vtkNew<vtkPointData> received;
    received->ShallowCopy(gathered->GetPointData());
    received->RemoveArray("RBFKNNGlobalId");
    received->RemoveArray("RBFKNNCoordinates");
    allData->CopyAllocate(received, m);
    for (vtkIdType j = 0; j < m; ++j)
    {
      allData->CopyData(received, order[j], j);
    }
  }
}

} // namespace detail
} // namespace rbfknn
