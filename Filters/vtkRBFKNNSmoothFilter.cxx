// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnBuffer.h"
#include "rbfknnDensityRadius.h"
#include "rbfknnDistributed.h"
#include "rbfknnFeatureFit.h"
#include "rbfknnFrame.h"
#include "rbfknnInputPoints.h"
#include "rbfknnNeighborhood.h"
#include "rbfknnNormals.h"
#include "rbfknnOutput.h"
#include "rbfknnProgress.h"
#include "rbfknnSMPScope.h"
#include "rbfknnSearchCloud.h"
#include "rbfknnSlabCloud.h"
#include "rbfknnSmoothTangentFit.h"
#include "rbfknnSpiralKernel.h"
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

// The run's arrays by point or slot, in huge pages when large (rbfknnBuffer.h): a pass
// writes them in the input's order as it walks the slots in spatial order, so at
// random in a large cloud, where small pages cost a TLB miss a write (at 50M points,
// one Distance pass drew 1.10x the profile samples with them in small pages).
using IntArray = rbfknn::detail::Buffer<int>;
using FlagArray = rbfknn::detail::Buffer<unsigned char>;
using DoubleArray = rbfknn::detail::Buffer<double>;
using IdArray = rbfknn::detail::Buffer<vtkIdType>;

/// visit(o, neighbors) for the slots o in [begin, end) of a sorted cloud, with
/// neighbors = NNSearch of slot o; groups of consecutive slots (close in space) share
/// one locator query. Only the slots `lo` .. `hi` - 1 around them are read.
template <typename Visit>
void VisitNeighborhoods(const NeighborSearch& search, const double* sorted, vtkIdType lo,
  vtkIdType hi, vtkIdType begin, vtkIdType end, NeighborScratch& scratch, Visit&& visit)
{
  // The slots around a group bound its k-th distance (NeighborSearch::BoundGuess).
  // Groups of 32 take about 10% less time than groups of 8 (fewer locator queries;
  // FindGroup splits a group spread too wide), 64 no less.
  constexpr vtkIdType group = 32;
  const vtkIdType k = search.GetNumberOfNeighbors();
  for (vtkIdType o = begin; o < end; o += group)
  {
    const int count = static_cast<int>(std::min(group, end - o));
    const vtkIdType first = std::max(lo, o - k);
    const vtkIdType last = std::min(hi, o + count + k);
    search.BoundGuess(sorted + 3 * o, sorted + 3 * first, last - first, scratch);
    search.FindGroup(sorted + 3 * o, count, scratch,
      [&](int j, const std::vector<rbfknn::detail::Neighbor>& neighbors)
      { visit(o + j, neighbors); });
  }
}

/**
 * A pass's search structure on the working set's points, and NNSearch(p, k, r) on it:
 * a whole-cloud SearchCloud (a copy sorted for locality, locators of the prototype's
 * class on it), or, for a streamed pass, a SlabCloud, which holds only the slabs the
 * pass is reading.
 */
class PassSearch
{
public:
  PassSearch(const rbfknn::detail::Coordinates& xyz, double radius, int k,
    vtkAbstractPointLocator* prototype, bool streamed = false)
  {
    if (streamed && rbfknn::detail::SlabCloud::Pays(static_cast<vtkIdType>(xyz.size() / 3)))
    {
      this->Slabs.reset(new rbfknn::detail::SlabCloud(xyz, radius, k, prototype));
    }
    if (!this->Slabs)
    {
      this->Cloud.reset(
        new rbfknn::detail::SearchCloud(rbfknn::detail::MakeSearchCloud(xyz, prototype)));
      const rbfknn::detail::SearchCloud& cloud = *this->Cloud;
      this->Whole.reset(new NeighborSearch(cloud.Pieces, cloud.LocationXYZ(), cloud.LocationStart(),
        cloud.Sorted.Order.data(), radius, k));
    }
  }
  vtkIdType Size() const
  {
    return this->Slabs ? this->Slabs->Size()
                       : static_cast<vtkIdType>(this->Cloud->Sorted.Order.size());
  }
  const double* Sorted() const
  {
    return this->Slabs ? this->Slabs->Sorted() : this->Cloud->Sorted.XYZ.data();
  }
  const vtkIdType* Order() const
  {
    return this->Slabs ? this->Slabs->SlotOrder() : this->Cloud->Sorted.Order.data();
  }
  const NeighborSearch& Search() const
  {
    return this->Slabs ? this->Slabs->Search() : *this->Whole;
  }
  /// The SlabCloud of a streamed pass, or null.
  rbfknn::detail::SlabCloud* Streamed() const { return this->Slabs.get(); }
  /// The slots whose coordinates may be read now: all, or the loaded slabs'.
  vtkIdType ReadableBegin() const { return this->Slabs ? this->Slabs->LoadedBegin() : 0; }
  vtkIdType ReadableEnd() const { return this->Slabs ? this->Slabs->LoadedEnd() : this->Size(); }

  /// `work(b, e)` over every slot, with progress over [begin, begin + span]: slab by
  /// slab when streamed (ForSlabsWithProgress, `finished(s)` after slab s), else over
  /// the whole cloud at once (ForWithProgress; `finished` is not called).
  template <typename Work, typename Finished>
  void ForEachSlot(
    vtkAlgorithm* algorithm, double begin, double span, Work& work, Finished&& finished) const
  {
    if (this->Slabs)
    {
      rbfknn::detail::ForSlabsWithProgress(algorithm, *this->Slabs, begin, span, work, finished);
    }
    else
    {
      rbfknn::detail::ForWithProgress(algorithm, this->Size(), begin, span, work);
    }
  }

private:
  std::unique_ptr<rbfknn::detail::SearchCloud> Cloud;
  std::unique_ptr<NeighborSearch> Whole;
  std::unique_ptr<rbfknn::detail::SlabCloud> Slabs;
};

/// What SmoothPass reads besides the points: the settings of one pass.
struct PassSettings
{
  const SpiralKernel* Kernel = nullptr;
  const rbfknn::detail::TangentFit* Tangent = nullptr; ///< TANGENT_PLANE, or null
  rbfknn::detail::FeatureFit* Features = nullptr;      ///< FeaturePreserving, or null
  int OutlierThreshold = 0;
  bool CountRule = true; ///< NEIGHBOR_COUNT: k' < OutlierThreshold is an outlier
  double Radius = 0.0;   ///< r, normalized
  int MatrixSide = 1;    ///< m
  int KEffective = 1;    ///< min(k, n), STATISTICAL only
  bool Move = true;
};

/// What one pass writes, by working-set slot.
struct PassResult
{
  /// `statistical`: also d_i, for the STATISTICAL outlier mode.
  PassResult(vtkIdType size, bool statistical)
    : Counts(size, 0)
    , Outlier(size, 0)
    , MovedNow(size, 0)
    , MeanDistance(statistical ? size : 0, 0.0)
  {
  }
  IntArray Counts;          ///< k'_i
  FlagArray Outlier;        ///< an outlier in this pass
  FlagArray MovedNow;       ///< moved by this pass
  DoubleArray MeanDistance; ///< d_i, STATISTICAL only (empty otherwise)
};

/// One smoothing pass (Documentation/Algorithm.md steps 3-5, and the class header's options) over
/// the slots of a working set, threaded: reads the sorted copy, writes the new
/// positions into `out` (3 doubles a slot) and the rest into `result`.
class SmoothPass
{
public:
  SmoothPass(
    const PassSearch& search, const PassSettings& settings, double* out, PassResult& result)
    : Input(&search)
    , Sorted(search.Sorted())
    , Settings(settings)
    , Out(out)
    , Counts(result.Counts.data())
    , Outlier(result.Outlier.data())
    , MovedNow(result.MovedNow.data())
    , MeanDistance(result.MeanDistance.empty() ? nullptr : result.MeanDistance.data())
  {
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Local.Local();
    VisitNeighborhoods(this->Input->Search(), this->Sorted, this->Input->ReadableBegin(),
      this->Input->ReadableEnd(), begin, end, scratch.Neighbors,
      [&](vtkIdType o, const std::vector<rbfknn::detail::Neighbor>& neighbors)
      { this->Smooth(o, neighbors, scratch); });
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

private:
  struct Scratch
  {
    NeighborScratch Neighbors;
    rbfknn::detail::RankWeights Weights;
    rbfknn::detail::TangentFit::Scratch Tangent;
  };

  /// Steps 3-5 for the point in slot o, whose neighbourhood is `neighbors`.
  void Smooth(vtkIdType o, const std::vector<rbfknn::detail::Neighbor>& neighbors, Scratch& scratch)
  {
    const vtkIdType i = this->Input->Order()[o];
    this->PrefetchOutputs(o + 4);
    const double* x = this->Sorted + 3 * o;
    double* y = this->Out + 3 * i;
    const int kPrime = static_cast<int>(neighbors.size());
    this->Counts[i] = kPrime;
    if (this->MeanDistance)
    {
      this->MeanDistance[i] = this->CensoredMeanDistance(neighbors);
    }
    const bool outlier = this->Settings.CountRule && kPrime < this->Settings.OutlierThreshold;
    this->Outlier[i] = outlier ? 1 : 0;
    y[0] = x[0];
    y[1] = x[1];
    y[2] = x[2];
    if (outlier || !this->Settings.Move)
    {
      return;
    }
    if (this->Settings.Tangent)
    {
      double n[3];
      const bool moved =
        this->Settings.Tangent->Move(this->Sorted, neighbors, x, scratch.Tangent, y, n);
      this->MovedNow[i] = moved ? 1 : 0;
      if (this->Settings.Features) // FeaturePreserving: the normals (moves in Pass())
      {
        this->Settings.Features->Fit(o, neighbors, moved ? n : nullptr);
      }
      return;
    }
    const rbfknn::detail::RankWeights& w = this->Settings.Kernel->Weights(kPrime, scratch.Weights);
    this->MovedNow[i] = 1;
    const int ranked = std::min(kPrime, this->Settings.Kernel->GetNumberOfCells());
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

  /// The outputs of slot o are written in the input's order, at random in a large
  /// cloud: ask for their lines a few slots ahead (4% of a pass at 4M points).
  void PrefetchOutputs(vtkIdType o) const
  {
    if (o < this->Input->Size())
    {
      const vtkIdType i = this->Input->Order()[o];
      rbfknn::detail::PrefetchWrite(this->Out + 3 * i);
      rbfknn::detail::PrefetchWrite(this->Counts + i);
      rbfknn::detail::PrefetchWrite(this->Outlier + i);
      rbfknn::detail::PrefetchWrite(this->MovedNow + i);
    }
  }

  /// d_i of the STATISTICAL outlier mode: the mean distance to the K - 1 nearest
  /// other points, those beyond the radius counted at the radius.
  double CensoredMeanDistance(const std::vector<rbfknn::detail::Neighbor>& neighbors) const
  {
    if (this->Settings.KEffective <= 1)
    {
      return 0.0;
    }
    double sum = 0.0;
    for (const auto& nb : neighbors)
    {
      sum += std::sqrt(nb.Dist2);
    }
    const int missing = std::max(this->Settings.KEffective - static_cast<int>(neighbors.size()), 0);
    return (sum + missing * this->Settings.Radius) / (this->Settings.KEffective - 1);
  }

  const PassSearch* Input;
  const double* Sorted; // the current normalized points in SortedCloud slots
  PassSettings Settings;
  double* Out; // the smoothed positions, by slot
  int* Counts;
  unsigned char* Outlier;
  unsigned char* MovedNow;
  double* MeanDistance; // null unless STATISTICAL
  vtkSMPThreadLocal<Scratch> Local;
};

/// ComputeNormals, threaded: the plane of each point's NNSearch(p_i, k, r) in the
/// working set the search was built on (rbfknnNormals.h), by slot of the working set;
/// with a graph, also each neighbourhood's slots for the CONSISTENT orientation.
class NormalPass
{
public:
  /// `graph` and `degree`: `stride` neighbour slots and their count a sorted slot, or
  /// null for no graph.
  NormalPass(const PassSearch& search, double* normals, double* curvature, vtkIdType* graph,
    int* degree, int stride)
    : Input(&search)
    , Sorted(search.Sorted())
    , Normals(normals)
    , Curvature(curvature)
    , Graph(graph)
    , Degree(degree)
    , Stride(stride)
  {
  }

  void operator()(vtkIdType begin, vtkIdType end)
  {
    Scratch& scratch = this->Local.Local();
    VisitNeighborhoods(this->Input->Search(), this->Sorted, this->Input->ReadableBegin(),
      this->Input->ReadableEnd(), begin, end, scratch.Neighbors,
      [&](vtkIdType o, const std::vector<rbfknn::detail::Neighbor>& neighbors)
      {
        const vtkIdType i = this->Input->Order()[o];
        const int count = static_cast<int>(neighbors.size());
        double cov[3][3];
        rbfknn::detail::CenteredCovariance(
          this->Sorted, count, [&](int j) { return neighbors[j].Slot; }, this->Sorted + 3 * o, cov);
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
  struct Scratch
  {
    NeighborScratch Neighbors;
  };

  const PassSearch* Input;
  const double* Sorted; // the current normalized points in SortedCloud slots
  double* Normals;      // 3 a point
  double* Curvature;    // 1 a point
  vtkIdType* Graph;     // Stride a slot (neighbour slots), or null
  int* Degree;
  int Stride;
  vtkSMPThreadLocal<Scratch> Local;
};

/// The STATISTICAL rule: d_i > mean(d) + deviations * sd(d), over the entries `own`
/// lists (all of them when null) summed over all ranks, serially in point order.
void FlagStatisticalOutliers(const DoubleArray& meanDistance, double deviations,
  const std::vector<vtkIdType>* own, const rbfknn::detail::Distributed& distributed,
  FlagArray& outlier)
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
void Compact(const FlagArray& drop, rbfknn::detail::PointBuffer& cloud, IntArray& counts,
  FlagArray& moved, FlagArray& flagged)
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
/// The CONSISTENT orientation of `normals` (by working-set slot, 3 a slot) over the
/// neighbour graph, in slot (spatial) order with the point ids breaking the ties.
void OrientNormals(const PassSearch& search, const IdArray& graph, int stride,
  const IntArray& degree, DoubleArray& normals)
{
  const vtkIdType size = search.Size();
  const vtkIdType* order = search.Order();
  DoubleArray bySlot(3 * size);
  rbfknn::detail::For(0, size, rbfknn::detail::Grain(size, 3),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType o = b; o < e; ++o)
      {
        std::copy_n(&normals[3 * order[o]], 3, &bySlot[3 * o]);
      }
    });
  rbfknn::detail::OrientConsistently(
    search.Sorted(), size, graph.data(), stride, degree.data(), order, bySlot.data());
  rbfknn::detail::For(0, size, rbfknn::detail::Grain(size, 3),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType o = b; o < e; ++o)
      {
        std::copy_n(&bySlot[3 * o], 3, &normals[3 * order[o]]);
      }
    });
}

/// The output's "Normals" (T like the output points, signed as the orientation mode
/// says, on the stored values) and "Curvature".
template <typename T, typename ArrayT>
void AddNormalArrays(vtkRBFKNNSmoothFilter* self, const DoubleArray& normals,
  const DoubleArray& curvature, const T* points, vtkIdType n, vtkPointData* outPD)
{
  vtkNew<ArrayT> normalArray;
  normalArray->SetName("Normals");
  rbfknn::detail::AllocateLargeArray(normalArray.GetPointer(), 3, n);
  vtkNew<vtkFloatArray> curvatureArray;
  curvatureArray->SetName("Curvature");
  rbfknn::detail::AllocateLargeArray(curvatureArray.GetPointer(), 1, n);
  T* out = normalArray->GetPointer(0);
  float* c = curvatureArray->GetPointer(0);
  const int mode = self->GetNormalOrientationMode();
  const double* v = self->GetViewpoint();
  rbfknn::detail::For(0, n, rbfknn::detail::Grain(n, 5),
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
void AddDisplacement(const T* points, vtkIdType n, vtkPoints* inPoints,
  const rbfknn::detail::PointBuffer& cloud, const FlagArray& moved, vtkPointData* outPD)
{
  vtkNew<ArrayT> displacement;
  displacement->SetName("RBFKNNDisplacement");
  rbfknn::detail::AllocateLargeArray(displacement.GetPointer(), 3, n);
  T* out = displacement->GetPointer(0);
  rbfknn::detail::For(0, n, rbfknn::detail::Grain(n, 20),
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

/// The normal arrays and the displacement, for output points of type T (the cloud's
/// input ids, its coordinates already freed).
template <typename T, typename ArrayT>
void AddPointArrays(vtkRBFKNNSmoothFilter* self, vtkPoints* outPoints, vtkPoints* inPoints,
  const rbfknn::detail::PointBuffer& cloud, const FlagArray& moved, const DoubleArray& normals,
  const DoubleArray& curvature, vtkPointData* outPD)
{
  const T* points = ArrayT::SafeDownCast(outPoints->GetData())->GetPointer(0);
  const vtkIdType n = outPoints->GetNumberOfPoints();
  if (self->GetComputeNormals())
  {
    AddNormalArrays<T, ArrayT>(self, normals, curvature, points, n, outPD);
  }
  if (self->GetComputeDisplacement())
  {
    AddDisplacement<T, ArrayT>(points, n, inPoints, cloud, moved, outPD);
  }
}
/// Outliers stay where they were: their slots of `out` get back the positions the
/// pass read, for the search's slots `first` .. `last` - 1.
void KeepOutliers(
  const PassSearch& search, const FlagArray& outlier, double* out, vtkIdType first, vtkIdType last)
{
  const double* sorted = search.Sorted();
  const vtkIdType* order = search.Order();
  rbfknn::detail::For(first, last, rbfknn::detail::Grain(last - first, 3),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType o = b; o < e; ++o)
      {
        const vtkIdType i = order[o];
        if (outlier[i])
        {
          std::copy_n(sorted + 3 * o, 3, out + 3 * i);
        }
      }
    });
}

/**
 * One execution of the filter, by stages (see Execute): the frame (step 1), the
 * radius (step 2), the passes (steps 3-5), each ending with its outliers, the
 * normals, and the output. Serial and MPI runs take the same path: every collective
 * call goes through Distributed, and each pass reads a WorkingSet (the cloud itself
 * in a serial run, with the halo under MPI).
 */
class SmoothRun
{
public:
  SmoothRun(vtkRBFKNNSmoothFilter* filter, vtkPointSet* input, vtkIdType* traffic)
    : Filter(filter)
    , K(filter->GetNumberOfNeighbors())
    , Side(SpiralKernel::MatrixSide(filter->GetNumberOfNeighbors()))
    , Ranks(filter->GetController(), input->GetNumberOfPoints(), traffic)
  {
    rbfknn::detail::GatherInputPoints(filter, input, this->Cloud);
  }

  /// Frame stage: checks the settings and the coordinates, and normalizes the points
  /// (step 1) where they are not all equal. False, with an error, for what the filter
  /// refuses.
  bool Frame();

  /// True when the frame normalized the points; false for no point or all equal.
  bool IsNormalized() const { return this->GlobalCount > 0 && this->Scale.Scale > 0.0; }
  vtkIdType GetGlobalCount() const { return this->GlobalCount; }

  /// Radius stage (step 2): the search radius in data units (normalized: this->R).
  double Radius();

  /// The smoothing passes (steps 3-5) with their outliers; false when aborted.
  bool Passes();

  /// ComputeNormals on the final points (when asked); false when aborted.
  bool Normals();

  /// The points back to data units.
  void ToDataUnits() { rbfknn::detail::FromFrame(this->Scale, this->Cloud.XYZ); }

  /// Output stage: the kept points in input order, their cells and arrays.
  void WriteOutput(vtkPointSet* input, vtkPolyData* output);

  vtkTypeInt64 GetCandidatesExamined() const { return this->CandidatesExamined; }

private:
  bool Pass(int pass, const SpiralKernel& kernel, const rbfknn::detail::TangentFit& tangent,
    rbfknn::detail::FeatureFit* features);
  /// The pass's outliers; frees `search` (the sorted copy and the locator) as soon as
  /// it has read it, before the points are compacted.
  void Outliers(rbfknn::detail::WorkingSet& set, std::unique_ptr<const PassSearch> search,
    PassResult& result, bool statistical, bool keepFlagged);
  int CheckedKernelSize() const;
  /// The progress range of stage s (the passes, then the normals).
  double StageBegin(int s) const { return static_cast<double>(s) / this->Stages; }
  double StageSpan() const { return 1.0 / this->Stages; }
  bool Aborted() const { return this->Ranks.Sum(this->Filter->GetAbortOutput() ? 1 : 0) > 0; }
  /// The output points; the cloud's coordinates are given back to the system as
  /// they are copied (unreadable afterwards: free them next).
  vtkSmartPointer<vtkPoints> OutputPoints(vtkPointSet* input);
  void CopyCellsAndData(vtkPointSet* input, vtkIdType kept, vtkPolyData* output) const;

  vtkRBFKNNSmoothFilter* Filter;
  const int K;
  const int Side; // m, the mapping matrix side
  int KernelSize = 1;
  int NumberOfPasses = 1;
  int Stages = 1;
  // Under MPI: this rank's piece of one cloud (every call on Ranks is collective, so
  // even an empty piece goes through all of them).
  const rbfknn::detail::Distributed Ranks;
  rbfknn::detail::PointBuffer Cloud; // normalized between Frame() and ToDataUnits()
  vtkIdType GlobalCount = 0;
  rbfknn::detail::Frame Scale;
  double R = 0.0; // the radius, normalized
  vtkTypeInt64 CandidatesExamined = 0;
  // What follows each point of Cloud (compacted with it).
  IntArray Counts;
  // Points that no pass moved (outliers kept, zero iterations, all points equal) are
  // written back from the input, bit for bit.
  FlagArray Moved;
  FlagArray Flagged;                   // an outlier in some pass
  DoubleArray NormalValues, Curvature; // ComputeNormals
};

int SmoothRun::CheckedKernelSize() const
{
  const int asked = this->Filter->GetKernelSize();
  int kernelSize = std::min(asked, this->Side);
  if (kernelSize % 2 == 0)
  {
    --kernelSize;
  }
  if (kernelSize != asked)
  {
    vtkWarningWithObjectMacro(this->Filter,
      "KernelSize " << asked << " must be odd and at most the mapping "
                    << "matrix side " << this->Side << " (k = " << this->K << "); using "
                    << kernelSize << ".");
  }
  return kernelSize;
}

bool SmoothRun::Frame()
{
  vtkRBFKNNSmoothFilter* self = this->Filter;
  if (this->Ranks.Active() && self->GetComputeNormals() &&
    self->GetNormalOrientationMode() == vtkRBFKNNSmoothFilter::CONSISTENT)
  {
    // Every rank refuses, so no collective call is left waiting.
    vtkErrorWithObjectMacro(self,
      "The CONSISTENT normal orientation needs the whole neighbour graph and "
      "runs on one process only; use VIEWPOINT or NONE under MPI.");
    return false;
  }
  const vtkIdType n = this->Cloud.Size();
  this->GlobalCount = this->Ranks.Sum(n);
  this->Scale = this->Ranks.ComputeFrame(this->Cloud.XYZ);
  const rbfknn::detail::Frame& frame = this->Scale;
  if (!std::isfinite(frame.Scale) || !std::isfinite(frame.Center[0]) ||
    !std::isfinite(frame.Center[1]) || !std::isfinite(frame.Center[2]))
  {
    vtkErrorWithObjectMacro(
      self, "The coordinates are too large to normalize (their variance overflows).");
    return false;
  }
  this->KernelSize = this->CheckedKernelSize();
  this->NumberOfPasses = std::max(self->GetNumberOfIterations(), 1);
  this->Stages = this->NumberOfPasses + (self->GetComputeNormals() ? 1 : 0);
  this->Counts.assign(n, static_cast<int>(std::min<vtkIdType>(this->K, n)));
  this->Moved.assign(n, 0);
  this->Flagged.assign(n, 0);
  if (this->IsNormalized())
  {
    rbfknn::detail::ToFrame(frame, this->Cloud.XYZ);
  }
  return true;
}

double SmoothRun::Radius()
{
  vtkRBFKNNSmoothFilter* self = this->Filter;
  this->R = self->GetRadius() / this->Scale.Scale;
  if (self->GetRadius() <= 0.0)
  {
    std::vector<vtkIdType> ids;
    this->R =
      this->Ranks.EstimateDensityRadius(this->Cloud.XYZ, this->Ranks.GlobalIds(this->Cloud, ids),
        this->K, self->GetInitialRadius(), self->GetRadiusStep());
  }
  return self->GetRadius() > 0.0 ? self->GetRadius() : this->R * this->Scale.Scale;
}

bool SmoothRun::Passes()
{
  const double sigmaScale = this->Filter->GetSigmaScale();
  const SpiralKernel kernel(this->K, this->KernelSize, sigmaScale);
  const std::vector<double> mask = rbfknn::detail::TangentPlaneMask(this->KernelSize, sigmaScale);
  const rbfknn::detail::TangentFit tangent(mask, kernel.GetMaskSide(), this->Side);
  rbfknn::detail::FeatureFit features;
  features.SetAngle(this->Filter->GetFeatureAngle());
  const bool robust = this->Filter->GetMappingMode() == vtkRBFKNNSmoothFilter::TANGENT_PLANE &&
    this->Filter->GetFeaturePreserving();
  for (int pass = 0; pass < this->NumberOfPasses; ++pass)
  {
    if (this->Ranks.Sum(this->Cloud.Size()) == 0)
    {
      break;
    }
    if (!this->Pass(pass, kernel, tangent, robust ? &features : nullptr))
    {
      return false;
    }
  }
  return true;
}

bool SmoothRun::Pass(int pass, const SpiralKernel& kernel,
  const rbfknn::detail::TangentFit& tangent, rbfknn::detail::FeatureFit* features)
{
  vtkRBFKNNSmoothFilter* self = this->Filter;
  const vtkIdType globalCount = this->Ranks.Sum(this->Cloud.Size());
  std::vector<vtkIdType> ids;
  // FeaturePreserving reads the normals of neighbours' neighbours: a wider halo.
  const double margin = features ? rbfknn::detail::FeatureFit::MarginRadii * this->R : this->R;
  rbfknn::detail::WorkingSet set(
    this->Ranks, this->Cloud.XYZ, this->Ranks.GlobalIds(this->Cloud, ids), margin);
  // The pass writes every count anew (TakeOwn): the old ones are dead.
  IntArray().swap(this->Counts);
  const bool statistical = self->GetOutlierMode() == vtkRBFKNNSmoothFilter::STATISTICAL;
  // Streamed by slabs unless the outliers or the moves are decided after the whole
  // pass (STATISTICAL, FeaturePreserving), which then reads every old position.
  auto search = std::make_unique<const PassSearch>(
    set.Points(), this->R, this->K, self->GetLocator(), !statistical && !features);
  // STATISTICAL decides once, on the input: the first pass.
  const bool testStatistical = statistical && pass == 0;
  PassSettings settings;
  settings.Kernel = &kernel;
  settings.Features = features;
  settings.OutlierThreshold = self->GetOutlierThreshold();
  settings.CountRule = !statistical;
  settings.Tangent =
    self->GetMappingMode() == vtkRBFKNNSmoothFilter::TANGENT_PLANE ? &tangent : nullptr;
  settings.Radius = this->R;
  settings.MatrixSide = this->Side;
  settings.KEffective = static_cast<int>(std::min<vtkIdType>(this->K, globalCount));
  settings.Move = self->GetNumberOfIterations() > 0;
  PassResult result(search->Size(), testStatistical);
  if (features)
  {
    features->Reset(search->Size(), this->K);
  }
  // Reads the sorted copy, writes the new positions over the working set's points.
  SmoothPass work(*search, settings, set.Points().data(), result);
  // Streamed, each slab's outliers get back their positions from its copy, the last to
  // hold them (Outliers() does it for the whole cloud otherwise).
  search->ForEachSlot(self, this->StageBegin(pass), this->StageSpan(), work,
    [&](vtkIdType s)
    {
      const rbfknn::detail::SlabCloud* slabs = search->Streamed();
      KeepOutliers(
        *search, result.Outlier, set.Points().data(), slabs->SlabBegin(s), slabs->SlabEnd(s));
    });
  this->CandidatesExamined += work.CandidatesExamined();
  if (this->Aborted()) // every rank stops when one does
  {
    return false;
  }
  if (features) // FeaturePreserving: the normals filtered, then the moves
  {
    features->Move(search->Sorted(), search->Order(), result.Outlier.data(), set.Points().data(),
      result.MovedNow.data());
  }
  // STATISTICAL: the points the first pass flagged stay outliers in the later passes.
  this->Outliers(set, std::move(search), result, testStatistical, statistical && pass > 0);
  return true;
}

void SmoothRun::Outliers(rbfknn::detail::WorkingSet& set, std::unique_ptr<const PassSearch> search,
  PassResult& result, bool statistical, bool keepFlagged)
{
  vtkRBFKNNSmoothFilter* self = this->Filter;
  if (statistical)
  {
    FlagStatisticalOutliers(result.MeanDistance, self->GetOutlierDeviations(), set.OwnSlots(),
      this->Ranks, result.Outlier);
  }
  else if (keepFlagged)
  {
    for (size_t i = 0; i < this->Flagged.size(); ++i)
    {
      if (this->Flagged[i])
      {
        result.Outlier[set.Slot(static_cast<vtkIdType>(i))] = 1;
      }
    }
  }
  if (!search->Streamed()) // a streamed pass kept each slab's outliers as it went
  {
    KeepOutliers(*search, result.Outlier, set.Points().data(), 0, search->Size());
  }
  search.reset();
  // This rank's share of the working set (in a serial run, the pass wrote it in place).
  set.TakeOwn(set.Points(), 3, this->Cloud.XYZ);
  set.TakeOwn(result.Counts, 1, this->Counts);
  FlagArray outlier, movedNow;
  set.TakeOwn(result.Outlier, 1, outlier);
  set.TakeOwn(result.MovedNow, 1, movedNow);
  for (size_t i = 0; i < outlier.size(); ++i)
  {
    // Outliers stay where they were; the others keep the mark of their move.
    this->Flagged[i] = this->Flagged[i] || outlier[i] ? 1 : 0;
    this->Moved[i] = this->Moved[i] || (movedNow[i] && !outlier[i]) ? 1 : 0;
  }
  if (self->GetNumberOfIterations() > 0 && self->GetRemoveOutliers())
  {
    Compact(outlier, this->Cloud, this->Counts, this->Moved, this->Flagged);
  }
}

bool SmoothRun::Normals()
{
  vtkRBFKNNSmoothFilter* self = this->Filter;
  if (!self->GetComputeNormals() || this->Ranks.Sum(this->Cloud.Size()) == 0)
  {
    return true;
  }
  std::vector<vtkIdType> ids;
  rbfknn::detail::WorkingSet set(
    this->Ranks, this->Cloud.XYZ, this->Ranks.GlobalIds(this->Cloud, ids), this->R);
  // Frame() refuses CONSISTENT under MPI: here, the working set is the cloud itself.
  const bool consistent = self->GetNormalOrientationMode() == vtkRBFKNNSmoothFilter::CONSISTENT;
  // Streamed by slabs unless the orientation walks the whole neighbour graph after.
  const PassSearch search(set.Points(), this->R, this->K, self->GetLocator(), !consistent);
  const vtkIdType size = search.Size();
  DoubleArray normals(3 * size, 0.0), curvature(size, 0.0);
  // The orientation graph: the first OrientationGraphDegree members of each
  // neighbourhood (the point itself first); a k-graph costs about k / 10 times more.
  const int stride = std::min(this->K, rbfknn::detail::OrientationGraphDegree);
  IdArray graph(consistent ? static_cast<size_t>(stride) * size : 0, 0);
  IntArray degree(consistent ? size : 0, 0);
  NormalPass work(search, normals.data(), curvature.data(), consistent ? graph.data() : nullptr,
    degree.data(), stride);
  search.ForEachSlot(
    self, this->StageBegin(this->NumberOfPasses), this->StageSpan(), work, [](vtkIdType) {});
  if (this->Aborted())
  {
    return false;
  }
  if (consistent)
  {
    OrientNormals(search, graph, stride, degree, normals);
  }
  set.TakeOwn(normals, 3, this->NormalValues);
  set.TakeOwn(curvature, 1, this->Curvature);
  return true;
}

vtkSmartPointer<vtkPoints> SmoothRun::OutputPoints(vtkPointSet* input)
{
  const vtkIdType kept = this->Cloud.Size();
  vtkSmartPointer<vtkPoints> points = rbfknn::detail::NewOutputPoints(
    rbfknn::detail::OutputPointsType(this->Filter->GetOutputPointsPrecision(), input->GetPoints()),
    kept);
  vtkDataArray* pointData = points->GetData();
  vtkPoints* inPoints = input->GetPoints();
  rbfknn::detail::For(0, kept, rbfknn::detail::Grain(kept, 20),
    [&](vtkIdType b, vtkIdType e)
    {
      double x[3];
      for (vtkIdType i = b; i < e; ++i)
      {
        if (this->Moved[i])
        {
          pointData->SetTuple(i, &this->Cloud.XYZ[3 * i]);
        }
        else
        {
          inPoints->GetPoint(this->Cloud.InputId(i), x);
          pointData->SetTuple(i, x);
        }
      }
      // So the output's coordinates take the place of the cloud's, not twice it.
      rbfknn::detail::ReleasePages(&this->Cloud.XYZ[3 * b], 3 * sizeof(double) * (e - b));
    });
  return points;
}

void SmoothRun::CopyCellsAndData(vtkPointSet* input, vtkIdType kept, vtkPolyData* output) const
{
  const vtkIdType numberOfInputPoints = input->GetNumberOfPoints();
  const vtkIdType removed = numberOfInputPoints - kept;
  if (vtkPolyData* polyInput = vtkPolyData::SafeDownCast(input))
  {
    // The map only where cells are renumbered (8 bytes an input point).
    const bool renumber = removed > 0 &&
      polyInput->GetNumberOfLines() + polyInput->GetNumberOfPolys() +
          polyInput->GetNumberOfStrips() >
        0;
    std::vector<vtkIdType> inputToOutput(renumber ? numberOfInputPoints : 0, -1);
    for (vtkIdType i = 0; renumber && i < kept; ++i)
    {
      inputToOutput[this->Cloud.InputId(i)] = i;
    }
    rbfknn::detail::CopyKeptCells(polyInput, inputToOutput, removed, output);
  }
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  if (removed == 0)
  {
    outPD->PassData(inPD);
  }
  else if (inPD->GetNumberOfArrays() > 0)
  {
    vtkNew<vtkIdList> sourceIds;
    sourceIds->SetNumberOfIds(kept);
    for (vtkIdType i = 0; i < kept; ++i)
    {
      sourceIds->SetId(i, this->Cloud.InputId(i));
    }
    outPD->CopyAllocate(inPD, kept);
    outPD->CopyData(inPD, sourceIds, static_cast<vtkIdType>(0));
  }
}

void SmoothRun::WriteOutput(vtkPointSet* input, vtkPolyData* output)
{
  vtkRBFKNNSmoothFilter* self = this->Filter;
  const vtkIdType kept = this->Cloud.Size();
  if (self->GetComputeNormals() && this->NormalValues.empty())
  {
    // No pass ran (all points equal, or no point): the fallback normal.
    this->NormalValues.resize(3 * kept);
    this->Curvature.assign(kept, 0.0);
    for (vtkIdType i = 0; i < kept; ++i)
    {
      this->NormalValues[3 * i] = this->NormalValues[3 * i + 1] = 0.0;
      this->NormalValues[3 * i + 2] = 1.0;
    }
  }
  vtkSmartPointer<vtkPoints> points = this->OutputPoints(input);
  // The points are in the output now: their 24 bytes a point are free for the arrays.
  rbfknn::detail::Coordinates().swap(this->Cloud.XYZ);
  output->SetPoints(points);
  output->SetVerts(rbfknn::detail::MakeVertexCells(kept));
  this->CopyCellsAndData(input, kept, output);

  vtkPointData* outPD = output->GetPointData();
  vtkNew<vtkIntArray> countArray;
  countArray->SetName("RBFKNNNeighborCount");
  rbfknn::detail::AllocateLargeArray(countArray.GetPointer(), 1, kept);
  std::copy(this->Counts.begin(), this->Counts.begin() + kept, countArray->GetPointer(0));
  outPD->AddArray(countArray);
  IntArray().swap(this->Counts);
  if (points->GetDataType() == VTK_FLOAT)
  {
    AddPointArrays<float, vtkFloatArray>(self, points, input->GetPoints(), this->Cloud, this->Moved,
      this->NormalValues, this->Curvature, outPD);
  }
  else
  {
    AddPointArrays<double, vtkDoubleArray>(self, points, input->GetPoints(), this->Cloud,
      this->Moved, this->NormalValues, this->Curvature, outPD);
  }
  if (self->GetComputeOutlierFlags())
  {
    vtkNew<vtkUnsignedCharArray> flags;
    flags->SetName("RBFKNNOutlier");
    rbfknn::detail::AllocateLargeArray(flags.GetPointer(), 1, kept);
    std::copy(this->Flagged.begin(), this->Flagged.begin() + kept, flags->GetPointer(0));
    outPD->AddArray(flags);
  }
  output->GetFieldData()->PassData(input->GetFieldData());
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
  SmoothRun run(this, input, this->HaloTraffic);
  if (!run.Frame())
  {
    return 0;
  }
  bool completed = true;
  if (run.IsNormalized())
  {
    this->ComputedRadius = run.Radius();
    completed = run.Passes() && run.Normals();
    this->AddCandidatesExamined(run.GetCandidatesExamined());
    run.ToDataUnits();
  }
  else if (run.GetGlobalCount() > 0)
  {
    // All points equal: nothing to smooth, the points pass through.
    this->ComputedRadius = this->Radius;
  }
  if (!completed) // aborted
  {
    output->Initialize();
    return 1;
  }
  run.WriteOutput(input, output);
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
  os << indent << "FeaturePreserving: " << (this->FeaturePreserving ? "On" : "Off") << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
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
