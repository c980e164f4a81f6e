// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnDistributed.h"
#include "rbfknnNeighborhood.h"
#include "rbfknnPointCloud.h"
#include "rbfknnSMPScope.h"
#include "rbfknnSpiralKernel.h"
#include "rbfknnTangentFrame.h"

#include "vtkAbstractPointLocator.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkRBFKNNSmoothFilter);

namespace
{
using rbfknn::detail::NeighborScratch;
using rbfknn::detail::NeighborSearch;
using rbfknn::detail::SpiralKernel;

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
    // Groups of consecutive slots are close in space: one locator query each. The
    // slots around a group bound its k-th distance (NeighborSearch::BoundGuess).
    constexpr vtkIdType group = 8;
    const vtkIdType k = this->Search->GetNumberOfNeighbors();
    for (vtkIdType o = begin; o < end; o += group)
    {
      const int count = static_cast<int>(std::min(group, end - o));
      const vtkIdType first = std::max<vtkIdType>(0, o - k);
      const vtkIdType last = std::min(this->Size, o + count + k);
      this->Search->BoundGuess(
        this->Sorted + 3 * o, this->Sorted + 3 * first, last - first, scratch.Neighbors);
      this->Search->FindGroup(this->Sorted + 3 * o, count, scratch.Neighbors,
        [&](int j, const std::vector<rbfknn::detail::Neighbor>& neighbors)
        { this->Smooth(o + j, neighbors, scratch); });
    }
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
    double c[3] = { 0.0, 0.0, 0.0 };
    for (int j = 0; j < kPrime; ++j)
    {
      const double* p = this->Sorted + 3 * neighbors[j].Slot;
      for (int a = 0; a < 3; ++a)
      {
        d[3 * j + a] = p[a] - x[a];
        c[a] += d[3 * j + a];
      }
    }
    for (double& ca : c)
    {
      ca /= kPrime;
    }
    double cov[3][3] = { { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 } };
    for (int j = 0; j < kPrime; ++j)
    {
      const double e[3] = { d[3 * j] - c[0], d[3 * j + 1] - c[1], d[3 * j + 2] - c[2] };
      for (int a = 0; a < 3; ++a)
      {
        for (int b = a; b < 3; ++b)
        {
          cov[a][b] += e[a] * e[b];
        }
      }
    }
    cov[1][0] = cov[0][1];
    cov[2][0] = cov[0][2];
    cov[2][1] = cov[1][2];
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
      const double h = rbfknn::detail::Dot(dj, n);
      meanHeight += h;
      const int col = CellIndex(rbfknn::detail::Dot(dj, t1) / cell, halfM);
      const int row = CellIndex(rbfknn::detail::Dot(dj, t2) / cell, halfM);
      if (std::abs(row) <= halfG && std::abs(col) <= halfG)
      {
        const size_t at = static_cast<size_t>(row + halfG) * g + (col + halfG);
        scratch.CellSum[at] += h;
        ++scratch.CellCount[at];
      }
    }
    meanHeight /= kPrime;
    const std::vector<double>& mask = this->Kernel->TangentMask();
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
  std::vector<int>& counts, std::vector<unsigned char>& moved)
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
    std::copy_n(&q[3 * i], 3, &q[3 * kept]);
    ++kept;
  }
  ids.resize(kept);
  counts.resize(kept);
  moved.resize(kept);
  q.resize(3 * kept);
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
int vtkRBFKNNSmoothFilter::Execute(vtkPointSet* input, vtkPolyData* output)
{
  this->ComputedRadius = 0.0;

  rbfknn::detail::PointBuffer cloud;
  rbfknn::detail::GatherInputPoints(this, input, cloud);
  const vtkIdType n = cloud.Size();
  const int k = this->NumberOfNeighbors;
  // Under MPI: this rank's piece of one cloud (every call on `distributed` is
  // collective, so even an empty piece goes through all of them).
  const rbfknn::detail::Distributed distributed(this->GetController(), input->GetNumberOfPoints());
  const bool parallel = distributed.Active();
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
  bool aborted = false;
  // Under MPI, the global ids of this rank's points, and the pass's working set: all
  // points within the radius of them, sorted by global id.
  std::vector<vtkIdType> ownIds, ownSlot, haloIds;
  rbfknn::detail::Coordinates haloXYZ;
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
    const int passes = std::max(this->NumberOfIterations, 1);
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
      const rbfknn::detail::Coordinates* points = &q;
      if (parallel)
      {
        distributed.GatherHalo(q, globalIds(), radius, haloXYZ, haloIds);
        ownSlot.resize(count);
        for (vtkIdType i = 0; i < count; ++i)
        {
          ownSlot[i] =
            std::lower_bound(haloIds.begin(), haloIds.end(), ownIds[i]) - haloIds.begin();
        }
        haloOut.assign(haloXYZ.begin(), haloXYZ.end());
        haloCounts.assign(haloIds.size(), 0);
        points = &haloXYZ;
      }
      const vtkIdType size = static_cast<vtkIdType>(points->size() / 3);
      const rbfknn::detail::SearchCloud cloudSearch =
        rbfknn::detail::MakeSearchCloud(*points, this->GetLocator());
      const rbfknn::detail::SortedCloud& sorted = cloudSearch.Sorted;
      const NeighborSearch search(cloudSearch.Locator, cloudSearch.LocationXYZ(),
        cloudSearch.LocationStart(), sorted.Order.data(), radius, k);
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
      work.Search = &search;
      work.Kernel = &kernel;
      work.OutlierThreshold = this->OutlierThreshold;
      work.TangentPlane = this->MappingMode == TANGENT_PLANE;
      work.Radius = radius;
      work.MatrixSide = side;
      work.KEffective = static_cast<int>(std::min<vtkIdType>(k, globalCount));
      work.Move = this->NumberOfIterations > 0;
      rbfknn::detail::ForWithProgress(this, size, static_cast<double>(pass) / passes, 1.0 / passes,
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
          moved[i] = moved[i] || (movedNow[at] && !outlier[at]) ? 1 : 0;
        }
        outlier.swap(ownOutlier);
      }
      if (work.Move && this->RemoveOutliers)
      {
        Compact(outlier, cloud, counts, moved);
      }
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
  os << indent << "ComputedRadius: " << this->ComputedRadius << "\n";
}
