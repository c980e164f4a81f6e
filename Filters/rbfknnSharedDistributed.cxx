// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSharedDistributed.h"

#include "rbfknnSharedDensityRadius.h"

#include "vtkCharArray.h"
#include "vtkCommunicator.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#if VTK_MODULE_ENABLE_VTK_ParallelMPI
#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkMPIController.h"
#endif

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

namespace rbfknn
{
namespace detail
{

int CoreShare(vtkMultiProcessController* controller)
{
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return 0;
  }
  int ranksOnNode = controller->GetNumberOfProcesses();
#if VTK_MODULE_ENABLE_VTK_ParallelMPI
  if (auto* communicator = vtkMPICommunicator::SafeDownCast(controller->GetCommunicator()))
  {
    MPI_Comm node;
    MPI_Comm_split_type(
      *communicator->GetMPIComm()->GetHandle(), MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &ranksOnNode);
    MPI_Comm_free(&node);
  }
#endif
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, ranksOnNode));
}

Distributed::Distributed(
  vtkMultiProcessController* controller, vtkIdType inputPoints, vtkIdType* traffic)
  : Traffic(traffic)
{
  if (!controller || controller->GetNumberOfProcesses() < 2)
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

Normalization Distributed::ComputeNormalization(const Coordinates& xyz) const
{
  return rbfknn::detail::ComputeNormalization(
    xyz, [this](double* values, int count) { this->Sum(values, count); });
}

double Distributed::EstimateDensityRadius(
  const Coordinates& xyz, const vtkIdType* globalIds, int k, double r0, double step) const
{
  if (!this->Controller)
  {
    const double origin[3] = { 0.0, 0.0, 0.0 };
    return rbfknn::detail::EstimateDensityRadius(xyz, origin, k, r0, step);
  }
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
    if (all[5 * r] < all[5 * best] ||
      (all[5 * r] == all[5 * best] && all[5 * r + 1] < all[5 * best + 1]))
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

namespace
{
/// How many boxes describe a rank's piece to the others.
constexpr int CoverBoxes = 32;

/// The piece's points cut by recursive bisection (the longest side of each part's box
/// at its median) into CoverBoxes parts, and their bounding boxes (inverted for empty
/// parts): every point lies in one of them, and they hug a curved piece much closer
/// than its bounding box.
void CoverBoxesOf(const Coordinates& xyz, double* boxes)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  std::vector<vtkIdType> ids(n);
  std::iota(ids.begin(), ids.end(), vtkIdType(0));
  // Part p of the CoverBoxes leaves holds ids[bounds[p], bounds[p + 1]).
  std::vector<vtkIdType> bounds(CoverBoxes + 1);
  for (int p = 0; p <= CoverBoxes; ++p)
  {
    bounds[p] = n * p / CoverBoxes;
  }
  auto boxOf = [&](vtkIdType b, vtkIdType e, double* box)
  {
    box[0] = box[2] = box[4] = HUGE_VAL;
    box[1] = box[3] = box[5] = -HUGE_VAL;
    for (vtkIdType j = b; j < e; ++j)
    {
      for (int c = 0; c < 3; ++c)
      {
        box[2 * c] = std::min(box[2 * c], xyz[3 * ids[j] + c]);
        box[2 * c + 1] = std::max(box[2 * c + 1], xyz[3 * ids[j] + c]);
      }
    }
  };
  // Halve [first, last) of the leaves, level by level.
  for (int width = CoverBoxes; width > 1; width /= 2)
  {
    for (int first = 0; first < CoverBoxes; first += width)
    {
      const vtkIdType b = bounds[first], e = bounds[first + width], m = bounds[first + width / 2];
      if (e - b < 2)
      {
        continue;
      }
      double box[6];
      boxOf(b, e, box);
      int axis = 0;
      for (int c = 1; c < 3; ++c)
      {
        axis = box[2 * c + 1] - box[2 * c] > box[2 * axis + 1] - box[2 * axis] ? c : axis;
      }
      std::nth_element(ids.begin() + b, ids.begin() + m, ids.begin() + e,
        [&](vtkIdType x, vtkIdType y) { return xyz[3 * x + axis] < xyz[3 * y + axis]; });
    }
  }
  for (int p = 0; p < CoverBoxes; ++p)
  {
    boxOf(bounds[p], bounds[p + 1], boxes + 6 * p);
  }
}

/// How far the box `a` grows along axis c: the margin, and a relative slack that
/// covers rounding in the comparisons.
double Slack(const double* a, int c, double margin)
{
  return margin * (1.0 + 1e-9) + 1e-12 * (std::abs(a[2 * c]) + std::abs(a[2 * c + 1]));
}

/// Does the box `a`, grown by the margin, meet the box `b`? Never for an empty box.
bool GrownMeets(const double* a, const double* b, double margin)
{
  for (int c = 0; c < 3; ++c)
  {
    if (a[2 * c] > a[2 * c + 1] || b[2 * c] > b[2 * c + 1])
    {
      return false;
    }
    const double slack = Slack(a, c, margin);
    if (a[2 * c] - slack > b[2 * c + 1] || b[2 * c] > a[2 * c + 1] + slack)
    {
      return false;
    }
  }
  return true;
}

/// Is p within the box `a` grown by the margin? Never for an empty box.
bool GrownContains(const double* a, const double* p, double margin)
{
  for (int c = 0; c < 3; ++c)
  {
    const double slack = Slack(a, c, margin);
    if (a[2 * c] > a[2 * c + 1] || p[c] < a[2 * c] - slack || p[c] > a[2 * c + 1] + slack)
    {
      return false;
    }
  }
  return true;
}
} // namespace

namespace
{
constexpr int LengthTag = 8271;
constexpr int DataTag = 8272;

/// The bytes of the pieces one rank sends and receives in one exchange.
struct Messages
{
  std::vector<vtkSmartPointer<vtkCharArray>> Sent, Received;
  std::vector<vtkIdType> SentLengths, ReceivedLengths;

  void Allocate(size_t j)
  {
    this->Received[j] = vtkSmartPointer<vtkCharArray>::New();
    this->Received[j]->SetNumberOfValues(this->ReceivedLengths[j]);
  }
};

#if VTK_MODULE_ENABLE_VTK_ParallelMPI
/// Non-blocking: every length, then every payload, in flight at once.
void ExchangeNonBlocking(vtkMPIController* mpi, const std::vector<int>& sendTo,
  const std::vector<int>& receiveFrom, Messages& messages)
{
  // A message holds at most 1 GiB.
  constexpr vtkIdType chunk = vtkIdType(1) << 30;
  std::vector<vtkMPICommunicator::Request> requests;
  auto waitAll = [&]()
  {
    mpi->WaitAll(static_cast<int>(requests.size()), requests.data());
    requests.clear();
  };
  requests.reserve(2 * (sendTo.size() + receiveFrom.size()));
  for (size_t j = 0; j < receiveFrom.size(); ++j)
  {
    requests.emplace_back();
    mpi->NoBlockReceive(
      &messages.ReceivedLengths[j], 1, receiveFrom[j], LengthTag, requests.back());
  }
  for (size_t i = 0; i < sendTo.size(); ++i)
  {
    requests.emplace_back();
    mpi->NoBlockSend(&messages.SentLengths[i], 1, sendTo[i], LengthTag, requests.back());
  }
  waitAll();
  for (size_t j = 0; j < receiveFrom.size(); ++j)
  {
    messages.Allocate(j);
  }
  auto post = [&](char* buffer, vtkIdType length, int rank, bool send)
  {
    for (vtkIdType at = 0; at < length; at += chunk)
    {
      const int size = static_cast<int>(std::min(chunk, length - at));
      requests.emplace_back();
      if (send)
      {
        mpi->NoBlockSend(buffer + at, size, rank, DataTag, requests.back());
      }
      else
      {
        mpi->NoBlockReceive(buffer + at, size, rank, DataTag, requests.back());
      }
    }
  };
  for (size_t j = 0; j < receiveFrom.size(); ++j)
  {
    post(messages.Received[j]->GetPointer(0), messages.ReceivedLengths[j], receiveFrom[j], false);
  }
  for (size_t i = 0; i < sendTo.size(); ++i)
  {
    post(messages.Sent[i]->GetPointer(0), messages.SentLengths[i], sendTo[i], true);
  }
  waitAll();
}
#endif

/// Another controller: blocking, pair by pair in one order on every rank (the lower
/// rank sends first), so that no two sends wait on each other.
void ExchangeBlocking(vtkMultiProcessController* controller, const std::vector<int>& sendTo,
  const std::vector<int>& receiveFrom, Messages& messages)
{
  const int rank = controller->GetLocalProcessId();
  const int size = controller->GetNumberOfProcesses();
  for (int a = 0; a < size; ++a)
  {
    for (int b = a + 1; b < size; ++b)
    {
      if (rank != a && rank != b)
      {
        continue;
      }
      const int other = rank == a ? b : a;
      const auto to = std::find(sendTo.begin(), sendTo.end(), other);
      const auto from = std::find(receiveFrom.begin(), receiveFrom.end(), other);
      auto send = [&]()
      {
        if (to != sendTo.end())
        {
          const size_t i = to - sendTo.begin();
          controller->Send(&messages.SentLengths[i], 1, other, LengthTag);
          controller->Send(
            messages.Sent[i]->GetPointer(0), messages.SentLengths[i], other, DataTag);
        }
      };
      auto receive = [&]()
      {
        if (from != receiveFrom.end())
        {
          const size_t j = from - receiveFrom.begin();
          controller->Receive(&messages.ReceivedLengths[j], 1, other, LengthTag);
          messages.Allocate(j);
          controller->Receive(
            messages.Received[j]->GetPointer(0), messages.ReceivedLengths[j], other, DataTag);
        }
      };
      if (rank == a)
      {
        send();
        receive();
      }
      else
      {
        receive();
        send();
      }
    }
  }
}
} // namespace

std::vector<vtkSmartPointer<vtkPolyData>> Distributed::Exchange(const std::vector<int>& sendTo,
  const std::vector<vtkSmartPointer<vtkPolyData>>& outgoing,
  const std::vector<int>& receiveFrom) const
{
  // Each piece as bytes.
  Messages messages;
  messages.Sent.resize(sendTo.size());
  messages.SentLengths.resize(sendTo.size());
  for (size_t i = 0; i < sendTo.size(); ++i)
  {
    messages.Sent[i] = vtkSmartPointer<vtkCharArray>::New();
    vtkCommunicator::MarshalDataObject(outgoing[i], messages.Sent[i]);
    messages.SentLengths[i] = messages.Sent[i]->GetNumberOfValues();
  }
  if (this->Traffic)
  {
    this->Traffic[1] += static_cast<vtkIdType>(sendTo.size());
    this->Traffic[2] +=
      std::accumulate(messages.SentLengths.begin(), messages.SentLengths.end(), vtkIdType(0));
  }
  messages.ReceivedLengths.resize(receiveFrom.size());
  messages.Received.resize(receiveFrom.size());
#if VTK_MODULE_ENABLE_VTK_ParallelMPI
  if (auto* mpi = vtkMPIController::SafeDownCast(this->Controller))
  {
    ExchangeNonBlocking(mpi, sendTo, receiveFrom, messages);
  }
  else
#endif
  {
    ExchangeBlocking(this->Controller, sendTo, receiveFrom, messages);
  }
  std::vector<vtkSmartPointer<vtkPolyData>> received(receiveFrom.size());
  for (size_t j = 0; j < receiveFrom.size(); ++j)
  {
    received[j] = vtkSmartPointer<vtkPolyData>::New();
    vtkCommunicator::UnMarshalDataObject(messages.Received[j], received[j]);
  }
  return received;
}

namespace
{
/// What a rank whose cover boxes are `cover` needs of the points `xyz`, as a polydata
/// (double points, global ids, and the point data when asked).
vtkSmartPointer<vtkPolyData> HaloPiece(const Coordinates& xyz, const vtkIdType* globalIds,
  const double* cover, double margin, vtkPointData* data)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  double whole[6] = { HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL };
  for (int a = 0; a < CoverBoxes; ++a)
  {
    for (int c = 0; c < 3; ++c)
    {
      whole[2 * c] = std::min(whole[2 * c], cover[6 * a + 2 * c]);
      whole[2 * c + 1] = std::max(whole[2 * c + 1], cover[6 * a + 2 * c + 1]);
    }
  }
  vtkNew<vtkIdList> selected;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!GrownContains(whole, &xyz[3 * i], margin))
    {
      continue; // far from all of rank's boxes, in one test
    }
    for (int a = 0; a < CoverBoxes; ++a)
    {
      if (GrownContains(cover + 6 * a, &xyz[3 * i], margin))
      {
        selected->InsertNextId(i);
        break;
      }
    }
  }
  const vtkIdType m = selected->GetNumberOfIds();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(m);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("RBFKNNGlobalId");
  ids->SetNumberOfValues(m);
  for (vtkIdType j = 0; j < m; ++j)
  {
    points->SetPoint(j, &xyz[3 * selected->GetId(j)]);
    ids->SetValue(j, globalIds[selected->GetId(j)]);
  }
  out->SetPoints(points);
  if (data)
  {
    out->GetPointData()->CopyAllocate(data, m);
    out->GetPointData()->CopyData(data, selected, static_cast<vtkIdType>(0));
  }
  out->GetPointData()->AddArray(ids);
  return out;
}

/// `xyz` (this rank's points, with their global ids and point data) and the
/// `received` pieces, sorted by global id, into all, allIds and (with data and
/// allData) allData.
void MergeByGlobalId(const Coordinates& xyz, const vtkIdType* globalIds,
  const std::vector<vtkSmartPointer<vtkPolyData>>& received, Coordinates& all,
  std::vector<vtkIdType>& allIds, vtkPointData* data, vtkPointData* allData)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  // This rank's points and the received ones, sorted by global id.
  vtkIdType m = n;
  for (const auto& r : received)
  {
    m += r->GetNumberOfPoints();
  }
  Coordinates unsorted(3 * m);
  std::vector<vtkIdType> ids(m);
  std::copy(xyz.begin(), xyz.end(), unsorted.begin());
  std::copy_n(globalIds, n, ids.begin());
  vtkIdType at = n;
  for (const auto& r : received)
  {
    auto* gids = vtkIdTypeArray::SafeDownCast(r->GetPointData()->GetArray("RBFKNNGlobalId"));
    for (vtkIdType j = 0; j < r->GetNumberOfPoints(); ++j, ++at)
    {
      r->GetPoint(j, &unsorted[3 * at]);
      ids[at] = gids->GetValue(j);
    }
  }
  std::vector<vtkIdType> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](vtkIdType x, vtkIdType y) { return ids[x] < ids[y]; });
  all.resize(3 * m);
  allIds.resize(m);
  for (vtkIdType j = 0; j < m; ++j)
  {
    std::copy_n(&unsorted[3 * order[j]], 3, &all[3 * j]);
    allIds[j] = ids[order[j]];
  }
  if (data && allData)
  {
    // Where each point's data is: (piece, index in it), piece -1 for this rank's.
    std::vector<std::pair<int, vtkIdType>> source(m);
    for (vtkIdType i = 0; i < n; ++i)
    {
      source[i] = { -1, i };
    }
    at = n;
    for (int r = 0; r < static_cast<int>(received.size()); ++r)
    {
      for (vtkIdType j = 0; j < received[r]->GetNumberOfPoints(); ++j)
      {
        source[at++] = { r, j };
      }
    }
    allData->CopyAllocate(data, m);
    for (vtkIdType j = 0; j < m; ++j)
    {
      const auto& from = source[order[j]];
      allData->CopyData(
        from.first < 0 ? data : received[from.first]->GetPointData(), from.second, j);
    }
  }
}
} // namespace

void Distributed::GatherHalo(const Coordinates& xyz, const vtkIdType* globalIds, double margin,
  Coordinates& all, std::vector<vtkIdType>& allIds, vtkPointData* data, vtkPointData* allData) const
{
  // Every rank's cover boxes (CoverBoxesOf). Rank s needs this rank's points within
  // margin of its own points, all of which lie within its boxes grown by the margin;
  // so the two exchange exactly when one of s's grown boxes meets one of this rank's
  // boxes. Every rank decides alike from the same boxes, and talks to its spatial
  // neighbours only.
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  constexpr int B = CoverBoxes;
  double mine[6 * B];
  CoverBoxesOf(xyz, mine);
  std::vector<double> boxes(6 * B * static_cast<size_t>(this->Size));
  this->Controller->AllGather(mine, boxes.data(), 6 * B);
  auto anyMeets = [&](const double* grown, const double* other)
  {
    for (int a = 0; a < B; ++a)
    {
      for (int b = 0; b < B; ++b)
      {
        if (GrownMeets(grown + 6 * a, other + 6 * b, margin))
        {
          return true;
        }
      }
    }
    return false;
  };
  std::vector<int> sendTo, receiveFrom;
  for (int s = 0; s < this->Size; ++s)
  {
    if (s != this->Rank && anyMeets(&boxes[6 * B * s], mine))
    {
      sendTo.push_back(s);
    }
    if (s != this->Rank && anyMeets(mine, &boxes[6 * B * s]))
    {
      receiveFrom.push_back(s);
    }
  }

  std::vector<vtkSmartPointer<vtkPolyData>> outgoing;
  for (int s : sendTo)
  {
    outgoing.push_back(HaloPiece(xyz, globalIds, &boxes[6 * B * s], margin, data));
  }
  const std::vector<vtkSmartPointer<vtkPolyData>> received =
    this->Exchange(sendTo, outgoing, receiveFrom);
  if (this->Traffic)
  {
    for (const auto& r : received)
    {
      this->Traffic[0] += r->GetNumberOfPoints();
    }
  }

  MergeByGlobalId(xyz, globalIds, received, all, allIds, data, allData);
}

const vtkIdType* Distributed::GlobalIds(const PointBuffer& cloud, std::vector<vtkIdType>& ids) const
{
  if (!this->Controller)
  {
    return nullptr;
  }
  ids.resize(cloud.Size());
  for (vtkIdType i = 0; i < cloud.Size(); ++i)
  {
    ids[i] = this->GlobalId(cloud.InputId(i));
  }
  return ids.data();
}

WorkingSet::WorkingSet(
  const Distributed& distributed, Coordinates& xyz, const vtkIdType* globalIds, double margin)
  : Halo(distributed.Active())
  , XYZ(&xyz)
{
  if (!this->Halo)
  {
    return;
  }
  distributed.GatherHalo(xyz, globalIds, margin, this->HaloXYZ, this->HaloIds);
  const vtkIdType count = static_cast<vtkIdType>(xyz.size() / 3);
  this->OwnSlot.resize(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    this->OwnSlot[i] = std::lower_bound(this->HaloIds.begin(), this->HaloIds.end(), globalIds[i]) -
      this->HaloIds.begin();
  }
  this->XYZ = &this->HaloXYZ;
}

} // namespace detail
} // namespace rbfknn

namespace rbfknn
{
namespace detail
{
std::vector<vtkIdType> GlobalIds(const Distributed& distributed, const PointBuffer& cloud)
{
  std::vector<vtkIdType> ids(distributed.Active() ? cloud.Size() : 0);
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(ids.size()); ++i)
  {
    ids[i] = distributed.GlobalId(cloud.InputId(i));
  }
  return ids;
}

void GatherNodeStageSet(const Distributed& distributed, const PointBuffer& cloud,
  const std::vector<vtkIdType>& globalIds, vtkPointData* inputData, double margin,
  NodeStageSet& set)
{
  if (!distributed.Active())
  {
    set.XYZ = &cloud.XYZ;
    set.Data = inputData;
    set.InputIds = cloud.IdMap();
    set.Owned = nullptr;
    return;
  }
  const vtkIdType n = cloud.Size();
  vtkNew<vtkIdList> inputList;
  inputList->SetNumberOfIds(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    inputList->SetId(i, cloud.InputId(i));
  }
  vtkNew<vtkPointData> ownData;
  ownData->CopyAllocate(inputData, n);
  ownData->CopyData(inputData, inputList, static_cast<vtkIdType>(0));
  set.HaloData = vtkSmartPointer<vtkPointData>::New();
  std::vector<vtkIdType> haloIds;
  distributed.GatherHalo(
    cloud.XYZ, globalIds.data(), margin, set.HaloXYZ, haloIds, ownData, set.HaloData);
  set.HaloOwned.resize(haloIds.size());
  for (size_t j = 0; j < haloIds.size(); ++j)
  {
    set.HaloOwned[j] = std::binary_search(globalIds.begin(), globalIds.end(), haloIds[j]) ? 1 : 0;
  }
  set.XYZ = &set.HaloXYZ;
  set.Data = set.HaloData;
  set.InputIds = nullptr;
  set.Owned = set.HaloOwned.empty() ? nullptr : set.HaloOwned.data();
}
} // namespace detail
} // namespace rbfknn
