// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnDensityRadius.h"
#include "rbfknnDistributed.h"
#include "rbfknnFrame.h"
#include "rbfknnInputPoints.h"
#include "rbfknnNeighborhood.h"
#include "rbfknnNormals.h"
#include "rbfknnOutput.h"
#include "rbfknnProgress.h"
#include "rbfknnSearchCloud.h"
#include "rbfknnSpiralKernel.h"
#include "rbfknnTangentFrame.h"
#include "rbfknnTangentMask.h"

#include "vtkAbstractPointLocator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkRBFKNNSmoothFilter);

namespace
{
using rbfknn::detail::NeighborScratch;
using rbfknn::detail::NeighborSearch;
using rbfknn::detail::SpiralKernel;

/// visit(o, neighbors) for the slots o in [begin, end) of a sorted cloud, with
/// neighbors = NNSearch of slot o; groups of consecutive slots (close in space) share
/// one locator query.
template <typename Visit>
void VisitNeighborhoods(const NeighborSearch& search, const double* sorted, vtkIdType size,
  vtkIdType begin, vtkIdType end, NeighborScratch& scratch, Visit&& visit)
{
  // The slots around a group (of `size` in all) bound its k-th distance
  // (NeighborSearch::BoundGuess).
  constexpr vtkIdType group = 8;
  const vtkIdType k = search.GetNumberOfNeighbors();
  for (vtkIdType o = begin; o < end; o += group)
  {
    const int count = static_cast<int>(std::min(group, end - o));
    const vtkIdType first = std::max<vtkIdType>(0, o - k);
    const vtkIdType last = std::min(size, o + count + k);
    search.BoundGuess(sorted + 3 * o, sorted + 3 * first, last - first, scratch);
    search.FindGroup(sorted + 3 * o, count, scratch,
      [&](int j, const std::vector<rbfknn::detail::Neighbor>& neighbors)
      { visit(o + j, neighbors); });
  }
}

/// The points one pass reads, sorted for locality, with a locator and NNSearch on
/// them. Serial: the cloud itself. Under MPI: this rank's points and the other ranks'
/// points within the radius of them (the halo), by global id; OwnSlot gives the slot
/// of each of this rank's points.
struct PassInput
{
  rbfknn::detail::Coordinates HaloXYZ;
  std::vector<vtkIdType> HaloIds, OwnSlot;
  const rbfknn::detail::Coordinates* Points = nullptr;
  vtkIdType Size = 0;
  rbfknn::detail::SearchCloud Cloud;
  std::unique_ptr<NeighborSearch> Search;

  /// Collective. `globalIds`: the global id of each point of q (MPI only).
  PassInput(const rbfknn::detail::Distributed& distributed, const rbfknn::detail::Coordinates& q,
    const vtkIdType* globalIds, double radius, int k, vtkAbstractPointLocator* prototype)
    : Points(&q)
  {
    if (distributed.Active())
    {
      distributed.GatherHalo(q, globalIds, radius, this->HaloXYZ, this->HaloIds);
      const vtkIdType count = static_cast<vtkIdType>(q.size() / 3);
      this->OwnSlot.resize(count);
      for (vtkIdType i = 0; i < count; ++i)
      {
        this->OwnSlot[i] =
          std::lower_bound(this->HaloIds.begin(), this->HaloIds.end(), globalIds[i]) -
          this->HaloIds.begin();
      }
      this->Points = &this->HaloXYZ;
    }
    this->Size = static_cast<vtkIdType>(this->Points->size() / 3);
    this->Cloud = rbfknn::detail::MakeSearchCloud(*this->Points, prototype);
    this->Search.reset(new NeighborSearch(this->Cloud.Locator, this->Cloud.LocationXYZ(),
      this->Cloud.LocationStart(), this->Cloud.Sorted.Order.data(), radius, k));
  }
};

/// One smoothing pass (ALGORITHM.md steps 3-5, and the class header's options) over
/// n points, threaded.
class SmoothPass
{
public:
  const double* Sorted = nullptr;   // the current normalized points in SortedCloud slots
  vtkIdType Size = 0;               // the number of slots
  const vtkIdType* Order = nullptr; // the point of each slot
  double* Out = nullptr;            // the smoothed positions, by point
  int* Counts = nullptr;            // k'_i
  unsigned char* Outlier = nullptr;
  unsigned char* MovedNow = nullptr; // set for each point this pass moves
  double* MeanDistance = nullptr;    // d_i, STATISTICAL outlier mode only
  const NeighborSearch* Search = nullptr;
  const SpiralKernel* Kernel = nullptr;
  const std::vector<double>* Mask = nullptr; // the TANGENT_PLANE mask
  int OutlierThreshold = 0;
  bool CountRule = true; // NEIGHBOR_COUNT: k' < OutlierThreshold is an outlier
  bool TangentPlane = false;
  double Radius = 0.0; // r, normalized
  int MatrixSide = 1;  // m
  int KEffective = 1;  // min(k, n), STATISTICAL only
  bool Move = true;

  struct Scratch
  {
    NeighborScratch Neighbors;
    rbfknn::detail::RankWeights Weights;
    std::vector<double> Offsets; // n_j - p_i
    std::vector<double> CellSum; // the heights in each mask cell
    std::vector<int> CellCount;
  };

  void Run(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Local.Local();
    VisitNeighborhoods(*this->Search, this->Sorted, this->Size, begin, end, scratch.Neighbors,
      [&](vtkIdType o, const std::vector<rbfknn::detail::Neighbor>& neighbors)
      { this->Smooth(o, neighbors, scratch); });
  }

  /// Steps 3-5 for the point in slot o, whose neighbourhood is `neighbors`.
  void Smooth(vtkIdType o, const std::vector<rbfknn::detail::Neighbor>& neighbors, Scratch& scratch)
  {
    const vtkIdType i = this->Order[o];
    const double* x = this->Sorted + 3 * o;
    double* y = this->Out + 3 * i;
    const int kPrime = static_cast<int>(neighbors.size());
    this->Counts[i] = kPrime;
    if (this->MeanDistance)
    {
      this->MeanDistance[i] = this->CensoredMeanDistance(neighbors);
    }
    const bool outlier = this->CountRule && kPrime < this->OutlierThreshold;
    this->Outlier[i] = outlier ? 1 : 0;
    y[0] = x[0];
    y[1] = x[1];
    y[2] = x[2];
    if (outlier || !this->Move)
    {
      return;
    }
    if (this->TangentPlane)
    {
      this->MovedNow[i] = this->AlongNormal(x, neighbors, scratch, y) ? 1 : 0;
      return;
    }
    const rbfknn::detail::RankWeights& w = this->Kernel->Weights(kPrime, scratch.Weights);
    this->MovedNow[i] = 1;
    const int ranked = std::min(kPrime, this->Kernel->GetNumberOfCells());
    double acc[3] = { 0.0, 0.0, 0.0 };
    for (int j = 0; j < ranked; ++j)
    {
      const double* p = this->Sorted + 3 * neighbors[j].Slot;
      const double wj = w.Rank[j];
      acc[0] += wj * p[0];
      acc[1] += wj * p[1];
      acc[2] += wj * p[2];
    }
    if (w.Padding > 0.0)
    {
      double mean[3] = { 0.0, 0.0, 0.0 };
      for (const auto& nb : neighbors)
      {
        const double* p = this->Sorted + 3 * nb.Slot;
        mean[0] += p[0];
        mean[1] += p[1];
        mean[2] += p[2];
      }
      for (int c = 0; c < 3; ++c)
      {
        acc[c] += w.Padding * (mean[c] / kPrime);
      }
    }
    y[0] = acc[0];
    y[1] = acc[1];
    y[2] = acc[2];
  }

  /// d_i of the STATISTICAL outlier mode: the mean distance to the K - 1 nearest
  /// other points, those beyond the radius counted at the radius.
  double CensoredMeanDistance(const std::vector<rbfknn::detail::Neighbor>& neighbors) const
  {
    if (this->KEffective <= 1)
    {
      return 0.0;
    }
    double sum = 0.0;
    for (const auto& nb : neighbors)
    {
      sum += std::sqrt(nb.Dist2);
    }
    const int missing = std::max(this->KEffective - static_cast<int>(neighbors.size()), 0);
    return (sum + missing * this->Radius) / (this->KEffective - 1);
  }

  /// The TANGENT_PLANE mapping: y = x + h' n. False (y left at x) where the plane is
  /// undefined.
  bool AlongNormal(const double* x, const std::vector<rbfknn::detail::Neighbor>& neighbors,
    Scratch& scratch, double* y) const
  {
    const int kPrime = static_cast<int>(neighbors.size());
    if (kPrime < 3)
    {
      return false;
    }
    // Offsets from x, their mean c and covariance C.
    scratch.Offsets.resize(3 * static_cast<size_t>(kPrime));
    double* d = scratch.Offsets.data();
    double cov[3][3];
    rbfknn::detail::CenteredCovariance(
      this->Sorted, kPrime, [&](int j) { return neighbors[j].Slot; }, x, d, cov);
    double lambda[3], t1[3], t2[3], n[3];
    if (!rbfknn::detail::TangentFrame(cov, lambda, t1, t2, n))
    {
      return false;
    }

    // The mean height in each cell of the g x g mask around the centre.
    const int g = this->Kernel->GetMaskSide();
    const int halfG = (g - 1) / 2;
    const int halfM = (this->MatrixSide - 1) / 2;
    const double cell = 2.0 * std::sqrt(neighbors.back().Dist2) / this->MatrixSide;
    const size_t cells = static_cast<size_t>(g) * g;
    scratch.CellSum.assign(cells, 0.0);
    scratch.CellCount.assign(cells, 0);
    double meanHeight = 0.0;
    for (int j = 0; j < kPrime; ++j)
    {
      const double* dj = d + 3 * j;
      const double h = vtkMath::Dot(dj, n);
      meanHeight += h;
      const int col = CellIndex(vtkMath::Dot(dj, t1) / cell, halfM);
      const int row = CellIndex(vtkMath::Dot(dj, t2) / cell, halfM);
      if (std::abs(row) <= halfG && std::abs(col) <= halfG)
      {
        const size_t at = static_cast<size_t>(row + halfG) * g + (col + halfG);
        scratch.CellSum[at] += h;
        ++scratch.CellCount[at];
      }
    }
    meanHeight /= kPrime;
    const std::vector<double>& mask = *this->Mask;
    double height = 0.0;
    for (size_t at = 0; at < cells; ++at)
    {
      const int count = scratch.CellCount[at];
      height += mask[at] * (count > 0 ? scratch.CellSum[at] / count : meanHeight);
    }
    y[0] = x[0] + height * n[0];
    y[1] = x[1] + height * n[1];
    y[2] = x[2] + height * n[2];
    return true;
  }

  /// The candidates the pass's searches examined (NeighborScratch::Examined).
  vtkTypeInt64 CandidatesExamined()
  {
    vtkTypeInt64 total = 0;
    for (const Scratch& scratch : this->Local)
    {
      total += scratch.Neighbors.Examined;
    }
    return total;
  }

  /// The matrix row or column, from the centre, of a tangent coordinate in cells.
  static int CellIndex(double t, int half)
  {
    const double index = std::floor(t + 0.5);
    return static_cast<int>(std::max(-static_cast<double>(half), std::min(index, double(half))));
  }

private:
  vtkSMPThreadLocal<Scratch> Local;
};

/// ComputeNormals, threaded: the plane of each point's NNSearch(p_i, k, r) in the
/// cloud the search was built on (rbfknnNormals.h); with Graph, also each
/// neighbourhood's point indices for the CONSISTENT orientation.
class NormalPass
{
public:
  const double* Sorted = nullptr;   // the points in SortedCloud slots
  vtkIdType Size = 0;               // the number of slots
  const vtkIdType* Order = nullptr; // the point of each slot
  const NeighborSearch* Search = nullptr;
  double* Normals = nullptr;   // 3 a point
  double* Curvature = nullptr; // 1 a point
  vtkIdType* Graph = nullptr;  // Stride a slot (neighbour slots), or null
  int* Degree = nullptr;
  int Stride = 0;

  struct Scratch
  {
    NeighborScratch Neighbors;
    std::vector<double> Offsets;
  };

  void Run(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Local.Local();
    VisitNeighborhoods(*this->Search, this->Sorted, this->Size, begin, end, scratch.Neighbors,
      [&](vtkIdType o, const std::vector<rbfknn::detail::Neighbor>& neighbors)
      {
        const vtkIdType i = this->Order[o];
        const int count = static_cast<int>(neighbors.size());
        scratch.Offsets.resize(3 * static_cast<size_t>(count));
        double cov[3][3];
        rbfknn::detail::CenteredCovariance(
          this->Sorted, count, [&](int j) { return neighbors[j].Slot; }, this->Sorted + 3 * o,
          scratch.Offsets.data(), cov);
        rbfknn::detail::PlaneNormal(cov, count, this->Normals + 3 * i, this->Curvature[i]);
        if (this->Graph) // by slot: Prim's walk then reads nearby memory
        {
          this->Degree[o] = std::min(count, this->Stride);
          for (int j = 0; j < this->Degree[o]; ++j)
          {
            this->Graph[o * this->Stride + j] = neighbors[j].Slot;
          }
        }
      });
  }

private:
  vtkSMPThreadLocal<Scratch> Local;
};

/// The STATISTICAL rule: d_i > mean(d) + deviations * sd(d), over the entries `own`
/// lists (all of them when null) summed over all ranks, serially in point order.
void FlagStatisticalOutliers(const std::vector<double>& meanDistance, double deviations,
  const std::vector<vtkIdType>* own, const rbfknn::detail::Distributed& distributed,
  std::vector<unsigned char>& outlier)
{
  const size_t n = own ? own->size() : meanDistance.size();
  auto entry = [&](size_t j) { return meanDistance[own ? (*own)[j] : j]; };
  double sums[2] = { 0.0, static_cast<double>(n) };
  for (size_t j = 0; j < n; ++j)
  {
    sums[0] += entry(j);
  }
  distributed.Sum(sums, 2);
  if (sums[1] == 0.0)
  {
    return;
  }
  const double mean = sums[0] / sums[1];
  double variance = 0.0;
  for (size_t j = 0; j < n; ++j)
  {
    variance += (entry(j) - mean) * (entry(j) - mean);
  }
  distributed.Sum(&variance, 1);
  const double limit = mean + deviations * std::sqrt(variance / sums[1]);
  for (size_t i = 0; i < meanDistance.size(); ++i)
  {
    outlier[i] = meanDistance[i] > limit ? 1 : 0;
  }
}

/// Drop the points whose flag is set from the arrays that follow the points.
void Compact(const std::vector<unsigned char>& drop, rbfknn::detail::PointBuffer& cloud,
  std::vector<int>& counts, std::vector<unsigned char>& moved, std::vector<unsigned char>& flagged)
{
  if (std::find(drop.begin(), drop.end(), 1) == drop.end())
  {
    return;
  }
  cloud.MaterializeIds();
  rbfknn::detail::Coordinates& q = cloud.XYZ;
  rbfknn::detail::Buffer<vtkIdType>& ids = cloud.Ids;
  size_t kept = 0;
  for (size_t i = 0; i < ids.size(); ++i)
  {
    if (drop[i])
    {
      continue;
    }
    ids[kept] = ids[i];
    counts[kept] = counts[i];
    moved[kept] = moved[i];
    flagged[kept] = flagged[i];
    std::copy_n(&q[3 * i], 3, &q[3 * kept]);
    ++kept;
  }
  ids.resize(kept);
  counts.resize(kept);
  moved.resize(kept);
  flagged.resize(kept);
  q.resize(3 * kept);
}
/**
 * ComputeNormals on the final normalized cloud q: NNSearch(p_i, k, r) on q (with the
 * halo under MPI), the plane of each neighbourhood into normals (3 a point) and
 * curvature, then the CONSISTENT orientation when asked (serial runs only). False
 * when aborted (on any rank).
 */
bool EstimateNormals(vtkRBFKNNSmoothFilter* self, const rbfknn::detail::Distributed& distributed,
  const rbfknn::detail::Coordinates& q, const vtkIdType* globalIds, double radius, double begin,
  double span, std::vector<double>& normals, std::vector<double>& curvature)
{
  const int k = self->GetNumberOfNeighbors();
  const PassInput input(distributed, q, globalIds, radius, k, self->GetLocator());
  const bool consistent = self->GetNormalOrientationMode() == vtkRBFKNNSmoothFilter::CONSISTENT;
  std::vector<double> all(3 * input.Size), allCurvature(input.Size);
  // The orientation graph: the first OrientationGraphDegree members of each
  // neighbourhood (the point itself first); a k-graph costs about k / 10 times more.
  const int stride = std::min(k, rbfknn::detail::OrientationGraphDegree);
  std::vector<vtkIdType> graph(consistent ? static_cast<size_t>(stride) * input.Size : 0);
  std::vector<int> degree(consistent ? input.Size : 0);
  NormalPass work;
  work.Sorted = input.Cloud.Sorted.XYZ.data();
  work.Size = input.Size;
  work.Order = input.Cloud.Sorted.Order.data();
  work.Search = input.Search.get();
  work.Normals = all.data();
  work.Curvature = allCurvature.data();
  work.Graph = consistent ? graph.data() : nullptr;
  work.Degree = degree.data();
  work.Stride = stride;
  rbfknn::detail::ForWithProgress(
    self, input.Size, begin, span, [&](vtkIdType b, vtkIdType e) { work.Run(b, e); });
  if (distributed.Sum(self->GetAbortOutput() ? 1 : 0) > 0)
  {
    return false;
  }
  if (consistent) // serial: the working set is q itself
  {
    // In slot (spatial) order, with the point ids breaking the ties.
    const vtkIdType* order = input.Cloud.Sorted.Order.data();
    std::vector<double> bySlot(3 * input.Size);
    vtkSMPTools::For(0, input.Size,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType o = b; o < e; ++o)
        {
          std::copy_n(&all[3 * order[o]], 3, &bySlot[3 * o]);
        }
      });
    rbfknn::detail::OrientConsistently(input.Cloud.Sorted.XYZ.data(), input.Size, graph.data(),
      stride, degree.data(), order, bySlot.data());
    vtkSMPTools::For(0, input.Size,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType o = b; o < e; ++o)
        {
          std::copy_n(&bySlot[3 * o], 3, &all[3 * order[o]]);
        }
      });
  }
  if (!distributed.Active())
  {
    normals.swap(all);
    curvature.swap(allCurvature);
    return true;
  }
  const vtkIdType n = static_cast<vtkIdType>(q.size() / 3);
  normals.resize(3 * n);
  curvature.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType at = input.OwnSlot[i];
    std::copy_n(&all[3 * at], 3, &normals[3 * i]);
    curvature[i] = allCurvature[at];
  }
  return true;
}

/// The output's "Normals" (T like the output points, signed as the orientation mode
/// says, on the stored values) and "Curvature".
template <typename T, typename ArrayT>
void AddNormalArrays(vtkRBFKNNSmoothFilter* self, const std::vector<double>& normals,
  const std::vector<double>& curvature, const T* points, vtkIdType n, vtkPointData* outPD)
{
  vtkNew<ArrayT> normalArray;
  normalArray->SetName("Normals");
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> curvatureArray;
  curvatureArray->SetName("Curvature");
  curvatureArray->SetNumberOfValues(n);
  T* out = normalArray->GetPointer(0);
  float* c = curvatureArray->GetPointer(0);
  const int mode = self->GetNormalOrientationMode();
  const double* v = self->GetViewpoint();
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        T* m = out + 3 * i;
        for (int a = 0; a < 3; ++a)
        {
          m[a] = static_cast<T>(normals[3 * i + a]);
        }
        c[i] = static_cast<float>(curvature[i]);
        double facing = 0.0;
        if (mode == vtkRBFKNNSmoothFilter::VIEWPOINT)
        {
          const T* p = points + 3 * i;
          for (int a = 0; a < 3; ++a)
          {
            facing += static_cast<double>(m[a]) * (v[a] - static_cast<double>(p[a]));
          }
        }
        if (facing < 0.0)
        {
          m[0] = -m[0];
          m[1] = -m[1];
          m[2] = -m[2];
        }
        else if (mode == vtkRBFKNNSmoothFilter::NONE ||
          (mode == vtkRBFKNNSmoothFilter::VIEWPOINT && facing == 0.0))
        {
          rbfknn::detail::ApplySignRule(m);
        }
      }
    });
  outPD->SetNormals(normalArray);
  outPD->AddArray(curvatureArray);
}

/// The output's "RBFKNNDisplacement": output minus input position (0 where unmoved).
template <typename T, typename ArrayT>
void AddDisplacement(const T* points, vtkPoints* inPoints, const rbfknn::detail::PointBuffer& cloud,
  const std::vector<unsigned char>& moved, vtkPointData* outPD)
{
  const vtkIdType n = cloud.Size();
  vtkNew<ArrayT> displacement;
  displacement->SetName("RBFKNNDisplacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(n);
  T* out = displacement->GetPointer(0);
  vtkSMPTools::For(0, n,
    [&](vtkIdType b, vtkIdType e)
    {
      double x[3];
      for (vtkIdType i = b; i < e; ++i)
      {
        inPoints->GetPoint(cloud.InputId(i), x);
        for (int a = 0; a < 3; ++a)
        {
          out[3 * i + a] =
            moved[i] ? static_cast<T>(static_cast<double>(points[3 * i + a]) - x[a]) : T(0);
        }
      }
    });
  outPD->AddArray(displacement);
}

/// The normal arrays and the displacement, for output points of type T.
template <typename T, typename ArrayT>
void AddPointArrays(vtkRBFKNNSmoothFilter* self, vtkPoints* outPoints, vtkPoints* inPoints,
  const rbfknn::detail::PointBuffer& cloud, const std::vector<unsigned char>& moved,
  const std::vector<double>& normals, const std::vector<double>& curvature, vtkPointData* outPD)
{
  const T* points = ArrayT::SafeDownCast(outPoints->GetData())->GetPointer(0);
  if (self->GetComputeNormals())
  {
    AddNormalArrays<T, ArrayT>(self, normals, curvature, points, cloud.Size(), outPD);
  }
  if (self->GetComputeDisplacement())
  {
    AddDisplacement<T, ArrayT>(points, inPoints, cloud, moved, outPD);
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkRBFKNNSmoothFilter::vtkRBFKNNSmoothFilter() = default;

//------------------------------------------------------------------------------
vtkRBFKNNSmoothFilter::~vtkRBFKNNSmoothFilter() = default;

//------------------------------------------------------------------------------
int vtkRBFKNNSmoothFilter::GetMappingMatrixSide(int numberOfNeighbors)
{
  return SpiralKernel::MatrixSide(numberOfNeighbors);
}

//------------------------------------------------------------------------------
const char* vtkRBFKNNSmoothFilter::GetMappingModeAsString()
{
  return this->MappingMode == TANGENT_PLANE ? "TangentPlane" : "Distance";
}

//------------------------------------------------------------------------------
const char* vtkRBFKNNSmoothFilter::GetOutlierModeAsString()
{
  return this->OutlierMode == STATISTICAL ? "Statistical" : "NeighborCount";
}

//------------------------------------------------------------------------------
const char* vtkRBFKNNSmoothFilter::GetNormalOrientationModeAsString()
{
  switch (this->NormalOrientationMode)
  {
    case VIEWPOINT:
      return "Viewpoint";
    case CONSISTENT:
      return "Consistent";
    default:
      return "None";
  }
}

//------------------------------------------------------------------------------
int vtkRBFKNNSmoothFilter::Execute(vtkPointSet* input, vtkPolyData* output)
{
  this->ComputedRadius = 0.0;

  rbfknn::detail::PointBuffer cloud;
  rbfknn::detail::GatherInputPoints(this, input, cloud);
  const vtkIdType n = cloud.Size();
  const int k = this->NumberOfNeighbors;
  // Under MPI: this rank's piece of one cloud (every call on `distributed` is
  // collective, so even an empty piece goes through all of them).
  const rbfknn::detail::Distributed distributed(
    this->GetController(), input->GetNumberOfPoints(), this->HaloTraffic);
  const bool parallel = distributed.Active();
  if (parallel && this->ComputeNormals && this->NormalOrientationMode == CONSISTENT)
  {
    // Every rank refuses, so no collective call is left waiting.
    vtkErrorMacro("The CONSISTENT normal orientation needs the whole neighbour graph and "
                  "runs on one process only; use VIEWPOINT or NONE under MPI.");
    return 0;
  }
  const vtkIdType globalN = distributed.Sum(n);
  const rbfknn::detail::Frame frame = distributed.ComputeFrame(cloud.XYZ);
  if (!std::isfinite(frame.Scale) || !std::isfinite(frame.Center[0]) ||
    !std::isfinite(frame.Center[1]) || !std::isfinite(frame.Center[2]))
  {
    vtkErrorMacro("The coordinates are too large to normalize (their variance overflows).");
    return 0;
  }

  const int side = SpiralKernel::MatrixSide(k);
  int kernelSize = std::min(this->KernelSize, side);
  if (kernelSize % 2 == 0)
  {
    --kernelSize;
  }
  if (kernelSize != this->KernelSize)
  {
    vtkWarningMacro("KernelSize " << this->KernelSize << " must be odd and at most the mapping "
                                  << "matrix side " << side << " (k = " << k << "); using "
                                  << kernelSize << ".");
  }

  std::vector<int> counts(n, static_cast<int>(std::min<vtkIdType>(k, n)));
  // Points that no pass moved (outliers kept, zero iterations, all points equal) are
  // written back from the input, bit for bit.
  std::vector<unsigned char> moved(n, 0);
  std::vector<unsigned char> flagged(n, 0); // an outlier in some pass
  std::vector<double> normals, curvature;   // ComputeNormals
  bool aborted = false;
  // Under MPI, the global ids of this rank's points, and the pass's output over its
  // working set (all points within the radius of them, sorted by global id).
  std::vector<vtkIdType> ownIds;
  std::vector<double> haloOut;
  std::vector<int> haloCounts;
  auto globalIds = [&]()
  {
    ownIds.resize(cloud.Size());
    for (vtkIdType i = 0; i < cloud.Size(); ++i)
    {
      ownIds[i] = distributed.GlobalId(cloud.InputId(i));
    }
    return ownIds.data();
  };
  if (globalN > 0 && frame.Scale > 0.0)
  {
    rbfknn::detail::Coordinates& q = cloud.XYZ;
    rbfknn::detail::ToFrame(frame, q);
    double radius = this->Radius / frame.Scale;
    if (this->Radius <= 0.0)
    {
      radius = distributed.EstimateDensityRadius(
        q, parallel ? globalIds() : nullptr, k, this->InitialRadius, this->RadiusStep);
    }
    this->ComputedRadius = this->Radius > 0.0 ? this->Radius : radius * frame.Scale;

    const SpiralKernel kernel(k, kernelSize, this->SigmaScale);
    const std::vector<double> mask = rbfknn::detail::TangentPlaneMask(kernelSize, this->SigmaScale);
    const int passes = std::max(this->NumberOfIterations, 1);
    const int stages = passes + (this->ComputeNormals ? 1 : 0); // for the progress
    std::vector<unsigned char> outlier;
    std::vector<unsigned char> movedNow;
    std::vector<double> meanDistance;
    const bool statistical = this->OutlierMode == STATISTICAL;
    for (int pass = 0; pass < passes && !aborted; ++pass)
    {
      const vtkIdType count = cloud.Size();
      const vtkIdType globalCount = distributed.Sum(count);
      if (globalCount == 0)
      {
        break;
      }
      // Serial: the pass reads the points from a copy sorted for locality and writes
      // the new positions over q. Under MPI it reads the halo and writes haloOut.
      const PassInput input(
        distributed, q, parallel ? globalIds() : nullptr, radius, k, this->GetLocator());
      const std::vector<vtkIdType>& ownSlot = input.OwnSlot;
      if (parallel)
      {
        haloOut.assign(input.HaloXYZ.begin(), input.HaloXYZ.end());
        haloCounts.assign(input.HaloIds.size(), 0);
      }
      const vtkIdType size = input.Size;
      const rbfknn::detail::SortedCloud& sorted = input.Cloud.Sorted;
      outlier.assign(size, 0);
      movedNow.assign(size, 0);
      // STATISTICAL decides once, on the input: the first pass.
      const bool testStatistical = statistical && pass == 0;
      if (testStatistical)
      {
        meanDistance.assign(size, 0.0);
      }

      SmoothPass work;
      work.Sorted = sorted.XYZ.data();
      work.Size = size;
      work.Order = sorted.Order.data();
      work.Out = parallel ? haloOut.data() : q.data();
      work.Counts = parallel ? haloCounts.data() : counts.data();
      work.Outlier = outlier.data();
      work.MovedNow = movedNow.data();
      work.MeanDistance = testStatistical ? meanDistance.data() : nullptr;
      work.CountRule = !statistical;
      work.Search = input.Search.get();
      work.Kernel = &kernel;
      work.Mask = &mask;
      work.OutlierThreshold = this->OutlierThreshold;
      work.TangentPlane = this->MappingMode == TANGENT_PLANE;
      work.Radius = radius;
      work.MatrixSide = side;
      work.KEffective = static_cast<int>(std::min<vtkIdType>(k, globalCount));
      work.Move = this->NumberOfIterations > 0;
      rbfknn::detail::ForWithProgress(this, size, static_cast<double>(pass) / stages, 1.0 / stages,
        [&](vtkIdType b, vtkIdType e) { work.Run(b, e); });
      this->AddCandidatesExamined(work.CandidatesExamined());
      // Every rank stops when one does.
      if (distributed.Sum(this->GetAbortOutput() ? 1 : 0) > 0)
      {
        aborted = true;
        break;
      }
      if (testStatistical)
      {
        FlagStatisticalOutliers(meanDistance, this->OutlierDeviations,
          parallel ? &ownSlot : nullptr, distributed, outlier);
      }
      // Outliers stay where they were; the others keep the mark of their move.
      double* out = work.Out;
      vtkSMPTools::For(0, size,
        [&](vtkIdType b, vtkIdType e)
        {
          for (vtkIdType o = b; o < e; ++o)
          {
            const vtkIdType i = sorted.Order[o];
            if (outlier[i])
            {
              std::copy_n(&sorted.XYZ[3 * o], 3, out + 3 * i);
              if (!parallel)
              {
                flagged[i] = 1;
              }
            }
            else if (movedNow[i] && !parallel)
            {
              moved[i] = 1;
            }
          }
        });
      if (parallel)
      {
        // This rank's share of the working set.
        std::vector<unsigned char> ownOutlier(count);
        for (vtkIdType i = 0; i < count; ++i)
        {
          const vtkIdType at = ownSlot[i];
          std::copy_n(&haloOut[3 * at], 3, &q[3 * i]);
          counts[i] = haloCounts[at];
          ownOutlier[i] = outlier[at];
          flagged[i] = flagged[i] || outlier[at] ? 1 : 0;
          moved[i] = moved[i] || (movedNow[at] && !outlier[at]) ? 1 : 0;
        }
        outlier.swap(ownOutlier);
      }
      if (work.Move && this->RemoveOutliers)
      {
        Compact(outlier, cloud, counts, moved, flagged);
      }
    }
    if (this->ComputeNormals && !aborted && distributed.Sum(cloud.Size()) > 0)
    {
      aborted = !EstimateNormals(this, distributed, q, parallel ? globalIds() : nullptr, radius,
        static_cast<double>(passes) / stages, 1.0 / stages, normals, curvature);
    }
    // Back to data units.
    const vtkIdType kept = cloud.Size();
    vtkSMPTools::For(0, kept,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          for (int c = 0; c < 3; ++c)
          {
            q[3 * i + c] = frame.Center[c] + frame.Scale * q[3 * i + c];
          }
        }
      });
  }
  else if (globalN > 0)
  {
    // All points equal: nothing to smooth, the points pass through.
    this->ComputedRadius = this->Radius;
  }
  if (aborted)
  {
    output->Initialize();
    return 1;
  }

  // Assemble the output: kept points in input order, vertex cells, kept cells.
  const vtkIdType kept = cloud.Size();
  if (this->ComputeNormals && normals.empty())
  {
    // No pass ran (all points equal, or no point): the fallback normal.
    normals.resize(3 * kept);
    curvature.assign(kept, 0.0);
    for (vtkIdType i = 0; i < kept; ++i)
    {
      normals[3 * i] = normals[3 * i + 1] = 0.0;
      normals[3 * i + 2] = 1.0;
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(
    rbfknn::detail::OutputPointsType(this->GetOutputPointsPrecision(), input->GetPoints()));
  points->SetNumberOfPoints(kept);
  vtkDataArray* pointData = points->GetData();
  vtkPoints* inPoints = input->GetPoints();
  vtkSMPTools::For(0, kept,
    [&](vtkIdType b, vtkIdType e)
    {
      double x[3];
      for (vtkIdType i = b; i < e; ++i)
      {
        if (moved[i])
        {
          pointData->SetTuple(i, &cloud.XYZ[3 * i]);
        }
        else
        {
          inPoints->GetPoint(cloud.InputId(i), x);
          pointData->SetTuple(i, x);
        }
      }
    });
  output->SetPoints(points);
  output->SetVerts(rbfknn::detail::MakeVertexCells(kept));

  const vtkIdType numberOfInputPoints = input->GetNumberOfPoints();
  const vtkIdType removed = numberOfInputPoints - kept;
  if (vtkPolyData* polyInput = vtkPolyData::SafeDownCast(input))
  {
    std::vector<vtkIdType> inputToOutput(numberOfInputPoints, -1);
    for (vtkIdType i = 0; i < kept; ++i)
    {
      inputToOutput[cloud.InputId(i)] = i;
    }
    rbfknn::detail::CopyKeptCells(polyInput, inputToOutput, removed, output);
  }

  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  if (removed == 0)
  {
    outPD->PassData(inPD);
  }
  else
  {
    vtkNew<vtkIdList> sourceIds;
    sourceIds->SetNumberOfIds(kept);
    for (vtkIdType i = 0; i < kept; ++i)
    {
      sourceIds->SetId(i, cloud.InputId(i));
    }
    outPD->CopyAllocate(inPD, kept);
    outPD->CopyData(inPD, sourceIds, static_cast<vtkIdType>(0));
  }
  vtkNew<vtkIntArray> countArray;
  countArray->SetName("RBFKNNNeighborCount");
  countArray->SetNumberOfValues(kept);
  std::copy(counts.begin(), counts.begin() + kept, countArray->GetPointer(0));
  outPD->AddArray(countArray);
  if (points->GetDataType() == VTK_FLOAT)
  {
    AddPointArrays<float, vtkFloatArray>(
      this, points, inPoints, cloud, moved, normals, curvature, outPD);
  }
  else
  {
    AddPointArrays<double, vtkDoubleArray>(
      this, points, inPoints, cloud, moved, normals, curvature, outPD);
  }
  if (this->ComputeOutlierFlags)
  {
    vtkNew<vtkUnsignedCharArray> flags;
    flags->SetName("RBFKNNOutlier");
    flags->SetNumberOfValues(kept);
    std::copy(flagged.begin(), flagged.begin() + kept, flags->GetPointer(0));
    outPD->AddArray(flags);
  }

  output->GetFieldData()->PassData(input->GetFieldData());
  rbfknn::detail::AddFieldArray(output->GetFieldData(), "RBFKNNRadius", &this->ComputedRadius, 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkRBFKNNSmoothFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "KernelSize: " << this->KernelSize << "\n";
  os << indent << "SigmaScale: " << this->SigmaScale << "\n";
  os << indent << "InitialRadius: " << this->InitialRadius << "\n";
  os << indent << "RadiusStep: " << this->RadiusStep << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "OutlierThreshold: " << this->OutlierThreshold << "\n";
  os << indent << "RemoveOutliers: " << (this->RemoveOutliers ? "On" : "Off") << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "MappingMode: " << this->GetMappingModeAsString() << "\n";
  os << indent << "OutlierMode: " << this->GetOutlierModeAsString() << "\n";
  os << indent << "OutlierDeviations: " << this->OutlierDeviations << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
  os << indent << "NormalOrientationMode: " << this->GetNormalOrientationModeAsString() << "\n";
  os << indent << "Viewpoint: (" << this->Viewpoint[0] << ", " << this->Viewpoint[1] << ", "
     << this->Viewpoint[2] << ")\n";
  os << indent << "ComputeDisplacement: " << (this->ComputeDisplacement ? "On" : "Off") << "\n";
  os << indent << "ComputeOutlierFlags: " << (this->ComputeOutlierFlags ? "On" : "Off") << "\n";
  os << indent << "ComputedRadius: " << this->ComputedRadius << "\n";
}
