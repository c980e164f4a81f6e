// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSharedDistributed.h
 * @brief What the filters need from several MPI ranks, each holding a piece of one
 * cloud: global sums, the global frame and density radius, global point ids, and a
 * halo of the other ranks' points.
 *
 * Active when the filter's controller has more than one process (pvbatch or pvserver
 * under mpirun); otherwise every call is the serial one. All calls are collective:
 * every rank makes them in the same order, including ranks with an empty piece.
 *
 * Global ids: rank r's input point i is point offset_r + i of the serial cloud, with
 * offset_r the number of input points on the ranks before r (the order of a reader's
 * pieces). NNSearch breaks distance ties by id, so sorting a rank's working set by
 * global id makes its ties fall as they do in serial.
 */
#ifndef rbfknnSharedDistributed_h
#define rbfknnSharedDistributed_h

#include "rbfknnSharedInput.h"
#include "rbfknnSharedNormalization.h"
#include "rbfknnSysBuffer.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <algorithm>
#include <vector>

class vtkMultiProcessController;
class vtkPointData;

namespace rbfknn
{
namespace detail
{

/**
 * The threads this process may use under the ALL_CORES threading policy: 0 (no
 * limit) when `controller` has one process (or none); under MPI, the cores of this
 * node divided among the ranks on it (MPI_Comm_split_type with MPI_COMM_TYPE_SHARED;
 * all ranks count as on this node without VTK::ParallelMPI), at least 1. Collective.
 */
int CoreShare(vtkMultiProcessController* controller);

class Distributed
{
public:
  /// Collective: `inputPoints` is this rank's number of input points. With
  /// `traffic`, the halo exchanges add what they move on this rank to its three
  /// counts: points received, messages sent (one a neighbour and call, each with its
  /// length first), bytes sent.
  Distributed(
    vtkMultiProcessController* controller, vtkIdType inputPoints, vtkIdType* traffic = nullptr);

  bool Active() const { return this->Controller != nullptr; }
  int GetRank() const { return this->Rank; }

  /// The global id of this rank's input point i.
  vtkIdType GlobalId(vtkIdType i) const { return this->Offset + i; }

  /// The global ids of the points of `cloud`, stored in `ids`; null in a serial run,
  /// where no call reads them.
  const vtkIdType* GlobalIds(const PointBuffer& cloud, std::vector<vtkIdType>& ids) const;

  /// In place, the sums (minima, maxima) over all ranks (serial: unchanged).
  void Sum(double* values, int count) const;
  vtkIdType Sum(vtkIdType value) const;
  void Min(double* values, int count) const;
  void Max(double* values, int count) const;

  /// The frame of the union of all pieces (serial: ComputeNormalization).
  Normalization ComputeNormalization(const Coordinates& xyz) const;

  /// EstimateDensityRadius over the union of all pieces (normalized coordinates, the
  /// seed nearest to the origin, ties to the smallest global id; serial: the plain
  /// EstimateDensityRadius, and `globalIds` is not read).
  double EstimateDensityRadius(
    const Coordinates& xyz, const vtkIdType* globalIds, int k, double r0, double step) const;

  /**
   * The points of all ranks (this one's included) within `margin` of the bounding box
   * of this rank's `xyz`, sorted by global id, into `all` and `allIds`. Nothing when
   * this rank holds no point. Only neighbours talk: ranks gather each other's boxes,
   * and rank a sends to rank b (non-blocking under MPI) when b's box grown by the
   * margin meets a's. With `data` (the point data of xyz, point for point),
   * `allData` receives the same arrays for `all`.
   */
  void GatherHalo(const Coordinates& xyz, const vtkIdType* globalIds, double margin,
    Coordinates& all, std::vector<vtkIdType>& allIds, vtkPointData* data = nullptr,
    vtkPointData* allData = nullptr) const;

private:
  void Reduce(double* values, int count, int operation) const;
  /// Send outgoing[i] to rank sendTo[i], receive one piece from each of receiveFrom.
  std::vector<vtkSmartPointer<vtkPolyData>> Exchange(const std::vector<int>& sendTo,
    const std::vector<vtkSmartPointer<vtkPolyData>>& outgoing,
    const std::vector<int>& receiveFrom) const;

  vtkMultiProcessController* Controller = nullptr; ///< null: serial
  int Rank = 0;
  int Size = 1;
  vtkIdType Offset = 0;
  vtkIdType* Traffic = nullptr;
};

/**
 * The points a pass reads and rewrites in place, one type for serial and MPI runs.
 * Serial: the cloud itself, slot i holding point i (no halo, no copy). Under MPI: this
 * rank's points and the other ranks' points within the margin of them (the halo,
 * Distributed::GatherHalo), sorted by global id, slot Slot(i) holding this rank's
 * point i. Collective to build.
 */
class WorkingSet
{
public:
  /// `globalIds`: the global id of each point of `xyz` (read under MPI only).
  WorkingSet(
    const Distributed& distributed, Coordinates& xyz, const vtkIdType* globalIds, double margin);

  /// The points, 3 doubles a slot: `xyz` itself in a serial run.
  Coordinates& Points() { return *this->XYZ; }
  const Coordinates& Points() const { return *this->XYZ; }
  vtkIdType Size() const { return static_cast<vtkIdType>(this->XYZ->size() / 3); }

  /// The slot of this rank's point i.
  vtkIdType Slot(vtkIdType i) const { return this->Halo ? this->OwnSlot[i] : i; }

  /// The slots of this rank's points, or null when slot i is point i.
  const std::vector<vtkIdType>* OwnSlots() const { return this->Halo ? &this->OwnSlot : nullptr; }

  /**
   * own <- this rank's tuples of `values` (Size() tuples of `components`): swapped in
   * when slot i is point i, nothing at all when both are the same buffer (the points
   * of a serial run), gathered from the slots otherwise.
   */
  template <typename Container>
  void TakeOwn(Container& values, int components, Container& own) const
  {
    if (&values == &own)
    {
      return;
    }
    if (!this->Halo)
    {
      own.swap(values);
      return;
    }
    const size_t c = static_cast<size_t>(components);
    own.resize(c * this->OwnSlot.size());
    for (size_t i = 0; i < this->OwnSlot.size(); ++i)
    {
      std::copy_n(&values[c * this->OwnSlot[i]], c, &own[c * i]);
    }
  }

private:
  bool Halo = false;
  Coordinates HaloXYZ;
  std::vector<vtkIdType> HaloIds;
  std::vector<vtkIdType> OwnSlot;
  Coordinates* XYZ = nullptr;
};

} // namespace detail
} // namespace rbfknn

namespace rbfknn
{
namespace detail
{
/**
 * The working set of vtkGridDecimatePoints' node stage, one type for serial and MPI
 * runs. Serial: the cloud itself (XYZ the cloud's coordinates, Data the input's point
 * data, InputIds the cloud's id map, Owned null: every node is this rank's). Under
 * MPI: the points of all ranks within the margin of this rank's, sorted by global id,
 * with their point data (InputIds null), and Owned[j] = 1 for this rank's own points:
 * a node is computed by the rank that owns the nearest point of its support set.
 */
struct NodeStageSet
{
  const Coordinates* XYZ = nullptr;
  vtkPointData* Data = nullptr;
  const vtkIdType* InputIds = nullptr;
  const unsigned char* Owned = nullptr;

  Coordinates HaloXYZ; ///< the storage of the MPI case
  vtkSmartPointer<vtkPointData> HaloData;
  std::vector<unsigned char> HaloOwned;
};

/// The global id of each point of `cloud` (Distributed::GlobalId of its input id)
/// under MPI; empty in serial.
std::vector<vtkIdType> GlobalIds(const Distributed& distributed, const PointBuffer& cloud);

/// Fill `set` for `cloud` (whose point data is `inputData`, its ids `globalIds`);
/// collective under MPI, with the halo of `margin` (Distributed::GatherHalo()).
void GatherNodeStageSet(const Distributed& distributed, const PointBuffer& cloud,
  const std::vector<vtkIdType>& globalIds, vtkPointData* inputData, double margin,
  NodeStageSet& set);
} // namespace detail
} // namespace rbfknn

#endif
