// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGridDecimatePoints.h"

#include "rbfknnNeighborhood.h"
#include "rbfknnPointCloud.h"
#include "rbfknnPointDataReduction.h"
#include "rbfknnSMPScope.h"

#include "vtkAbstractPointLocator.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkKdTreePointLocator.h"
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
#include <cstdint>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkGridDecimatePoints);
vtkCxxSetObjectMacro(vtkGridDecimatePoints, Locator, vtkAbstractPointLocator);

namespace
{
using rbfknn::detail::NeighborScratch;
using rbfknn::detail::NeighborSearch;

/// More candidate (point, node) pairs than this is a radius far too large for the
/// grid: each pair costs 8 bytes, so this caps the enumeration at 1 GiB.
constexpr std::int64_t MaximumCandidatePairs = std::int64_t(1) << 27;

/// The grid of ALGORITHM.md in the frame of p_min: node (i, j, l) at h * (i, j, l).
struct Grid
{
  double Spacing[3] = { 0.0, 0.0, 0.0 };
  std::int64_t Count[3] = { 1, 1, 1 }; ///< nodes per axis
  double Radius = 0.0;

  /// Node indices along `axis` within Radius of coordinate x (local frame), widened by
  /// a rounding margin; the exact NNSearch decides afterwards.
  void Range(int axis, double x, std::int64_t& lo, std::int64_t& hi) const
  {
    const double h = this->Spacing[axis];
    if (h <= 0.0)
    {
      lo = hi = 0;
      return;
    }
    const double margin = 1e-9;
    const double first = std::ceil((x - this->Radius) / h - margin);
    const double last = std::floor((x + this->Radius) / h + margin);
    lo = static_cast<std::int64_t>(std::max(first, 0.0));
    hi = static_cast<std::int64_t>(std::min(last, static_cast<double>(this->Count[axis] - 1)));
  }

  void Node(std::int64_t id, double x[3]) const
  {
    const std::int64_t i = id % this->Count[0];
    const std::int64_t j = (id / this->Count[0]) % this->Count[1];
    const std::int64_t l = id / (this->Count[0] * this->Count[1]);
    x[0] = this->Spacing[0] * static_cast<double>(i);
    x[1] = this->Spacing[1] * static_cast<double>(j);
    x[2] = this->Spacing[2] * static_cast<double>(l);
  }
};

/// a * b, or -1 when it overflows int64 (a, b > 0).
std::int64_t CheckedProduct(std::int64_t a, std::int64_t b)
{
  return a > std::numeric_limits<std::int64_t>::max() / b ? -1 : a * b;
}

/// Per-thread scratch of the node passes.
struct NodeScratch
{
  NeighborScratch Neighbors;
};
} // namespace

//------------------------------------------------------------------------------
vtkGridDecimatePoints::vtkGridDecimatePoints()
{
  vtkNew<vtkKdTreePointLocator> locator;
  this->SetLocator(locator);
}

//------------------------------------------------------------------------------
vtkGridDecimatePoints::~vtkGridDecimatePoints()
{
  this->SetLocator(nullptr);
}

//------------------------------------------------------------------------------
void vtkGridDecimatePoints::SetGridResolution(int u, int v, int w)
{
  const int resolution[3] = { std::max(u, 1), std::max(v, 1), std::max(w, 1) };
  if (resolution[0] != this->GridResolution[0] || resolution[1] != this->GridResolution[1] ||
    resolution[2] != this->GridResolution[2])
  {
    std::copy_n(resolution, 3, this->GridResolution);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkGridDecimatePoints::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  if (this->Locator)
  {
    mtime = std::max(mtime, this->Locator->GetMTime());
  }
  return mtime;
}

//------------------------------------------------------------------------------
int vtkGridDecimatePoints::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkGridDecimatePoints::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->ComputedRadius = 0.0;
  std::fill_n(this->ComputedSpacing, 3, 0.0);
  if (!input || !output)
  {
    vtkErrorMacro("The input must be a vtkPointSet.");
    return 0;
  }

  rbfknn::detail::PointBuffer cloud;
  rbfknn::detail::GatherInputPoints(this, input, cloud);
  const vtkIdType n = cloud.Size();
  const int k = this->NumberOfNeighbors;

  // Steps 1-3: bounds, spacing, node counts (64-bit, checked), radius.
  rbfknn::detail::Frame local; // p_min, unit scale
  Grid grid;
  if (n > 0)
  {
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = hi[a] = cloud.XYZ[a];
    }
    for (vtkIdType i = 1; i < n; ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], cloud.XYZ[3 * i + a]);
        hi[a] = std::max(hi[a], cloud.XYZ[3 * i + a]);
      }
    }
    std::int64_t total = 1;
    for (int a = 0; a < 3; ++a)
    {
      local.Center[a] = lo[a];
      const double range = hi[a] - lo[a];
      if (!std::isfinite(range))
      {
        vtkErrorMacro("The bounding box of the points overflows a double.");
        return 0;
      }
      if (range > 0.0)
      {
        grid.Spacing[a] = range / this->GridResolution[a];
        grid.Count[a] = static_cast<std::int64_t>(this->GridResolution[a]) + 1;
      }
      total = total < 0 ? -1 : CheckedProduct(total, grid.Count[a]);
    }
    if (total < 0)
    {
      vtkErrorMacro("GridResolution " << this->GridResolution[0] << " x " << this->GridResolution[1]
                                      << " x " << this->GridResolution[2]
                                      << " has more nodes than a 64-bit integer can count.");
      return 0;
    }
    local.Scale = 1.0;
    if (this->Radius > 0.0)
    {
      grid.Radius = this->Radius;
    }
    else if (this->RadiusMode == DENSITY_RADIUS)
    {
      const rbfknn::detail::Frame frame = rbfknn::detail::ComputeFrame(cloud.XYZ);
      if (frame.Scale > 0.0 && std::isfinite(frame.Scale))
      {
        std::vector<double> q = cloud.XYZ;
        rbfknn::detail::ToFrame(frame, q);
        const double origin[3] = { 0.0, 0.0, 0.0 };
        grid.Radius = frame.Scale *
          rbfknn::detail::EstimateDensityRadius(
            q, origin, k, this->InitialRadius, this->RadiusStep);
      }
    }
    else
    {
      grid.Radius = std::sqrt(grid.Spacing[0] * grid.Spacing[0] +
                      grid.Spacing[1] * grid.Spacing[1] + grid.Spacing[2] * grid.Spacing[2]) /
        3.0;
    }
    this->ComputedRadius = grid.Radius;
    std::copy_n(grid.Spacing, 3, this->ComputedSpacing);
  }

  // Steps 3-5 on the candidate nodes.
  std::vector<std::int64_t> nodes;  // candidate node ids, ascending
  std::vector<int> support;         // |L| per candidate
  std::vector<double> means;        // mean of L per candidate, local frame
  std::vector<vtkIdType> outputIds; // output index per candidate, -1 when dropped
  vtkIdType kept = 0;
  bool failed = false;
  bool aborted = false;
  vtkPointData* inPD = input->GetPointData();
  vtkNew<vtkPointData> outPD;
  if (n > 0)
  {
    rbfknn::detail::RunOnParallelBackend(
      [&]()
      {
        std::vector<double>& q = cloud.XYZ;
        rbfknn::detail::ToFrame(local, q);

        // Candidates: for each point, the box of node indices within r on each axis.
        std::vector<std::int64_t> offsets(n + 1, 0);
        vtkSMPTools::For(0, n,
          [&](vtkIdType b, vtkIdType e)
          {
            for (vtkIdType i = b; i < e; ++i)
            {
              std::int64_t volume = 1;
              for (int a = 0; a < 3; ++a)
              {
                std::int64_t lo, hi;
                grid.Range(a, q[3 * i + a], lo, hi);
                volume = hi < lo ? 0 : std::min(volume * (hi - lo + 1), MaximumCandidatePairs + 1);
              }
              offsets[i + 1] = volume;
            }
          });
        for (vtkIdType i = 0; i < n; ++i)
        {
          offsets[i + 1] = std::min(offsets[i + 1] + offsets[i], MaximumCandidatePairs + 1);
        }
        if (offsets[n] > MaximumCandidatePairs)
        {
          vtkErrorMacro("The support radius " << grid.Radius << " covers too many grid nodes (over "
                                              << MaximumCandidatePairs
                                              << " point-node pairs): lower Radius or "
                                                 "GridResolution.");
          failed = true;
          return;
        }
        nodes.resize(offsets[n]);
        vtkSMPTools::For(0, n,
          [&](vtkIdType b, vtkIdType e)
          {
            for (vtkIdType i = b; i < e; ++i)
            {
              std::int64_t lo[3], hi[3];
              for (int a = 0; a < 3; ++a)
              {
                grid.Range(a, q[3 * i + a], lo[a], hi[a]);
              }
              std::int64_t* out = nodes.data() + offsets[i];
              for (std::int64_t l = lo[2]; l <= hi[2]; ++l)
              {
                for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
                {
                  for (std::int64_t c = lo[0]; c <= hi[0]; ++c)
                  {
                    *out++ = c + grid.Count[0] * (j + grid.Count[1] * l);
                  }
                }
              }
            }
          });
        std::vector<std::int64_t>().swap(offsets);
        vtkSMPTools::Sort(nodes.begin(), nodes.end());
        nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        const vtkIdType candidates = static_cast<vtkIdType>(nodes.size());

        auto locator = rbfknn::detail::NewLocatorLike(this->Locator);
        auto dataSet = rbfknn::detail::BuildLocator(locator, q);
        double extent = rbfknn::detail::MaxAbsCoordinate(q);
        for (int a = 0; a < 3; ++a)
        {
          extent = std::max(extent, grid.Spacing[a] * static_cast<double>(grid.Count[a] - 1));
        }
        const NeighborSearch search(locator, q.data(), grid.Radius, k, extent);
        const bool withArrays = inPD->GetNumberOfArrays() > 0;
        vtkSMPThreadLocal<NodeScratch> scratch;

        // Both passes: the support set of every candidate that `wanted` accepts,
        // handed to `visit`, on all threads, with progress over [begin, begin + span].
        auto forEachSupport = [&](double begin, double span, auto wanted, auto visit)
        {
          rbfknn::detail::PassProgress progress(this, candidates, begin, span);
          vtkSMPTools::For(0, candidates, rbfknn::detail::ChunkSize(candidates),
            [&](vtkIdType b, vtkIdType e)
            {
              if (!progress.Continue())
              {
                return;
              }
              auto& neighbors = scratch.Local().Neighbors;
              for (vtkIdType c = b; c < e; ++c)
              {
                if (wanted(c))
                {
                  double x[3];
                  grid.Node(nodes[c], x);
                  search.Find(x, neighbors);
                  visit(c, neighbors.Neighbors);
                }
              }
              progress.Finished(e - b);
            });
        };

        // Pass 1: every candidate's support set, its size and mean.
        support.assign(candidates, 0);
        means.assign(3 * candidates, 0.0);
        forEachSupport(
          0.0, withArrays ? 0.6 : 1.0, [](vtkIdType) { return true; },
          [&](vtkIdType c, const std::vector<rbfknn::detail::Neighbor>& neighbors)
          {
            const int count = static_cast<int>(neighbors.size());
            support[c] = count;
            if (count < this->MinimumSupport)
            {
              return;
            }
            double sum[3] = { 0.0, 0.0, 0.0 };
            for (const auto& nb : neighbors)
            {
              for (int a = 0; a < 3; ++a)
              {
                sum[a] += q[3 * nb.Id + a];
              }
            }
            for (int a = 0; a < 3; ++a)
            {
              means[3 * c + a] = sum[a] / count;
            }
          });
        if (this->GetAbortOutput())
        {
          aborted = true;
          return;
        }
        outputIds.assign(candidates, -1);
        for (vtkIdType c = 0; c < candidates; ++c)
        {
          if (support[c] >= this->MinimumSupport)
          {
            outputIds[c] = kept++;
          }
        }

        // Pass 2: the point data of the kept nodes, over the same support sets.
        if (withArrays && kept > 0)
        {
          rbfknn::detail::PointDataReduction reduction(inPD, outPD, kept);
          forEachSupport(
            0.6, 0.4, [&](vtkIdType c) { return outputIds[c] >= 0; },
            [&](vtkIdType c, const std::vector<rbfknn::detail::Neighbor>& neighbors) {
              reduction.Reduce(neighbors.data(), static_cast<int>(neighbors.size()), outputIds[c]);
            });
          aborted = this->GetAbortOutput();
          if (!aborted)
          {
            reduction.Finish();
          }
        }
      });
  }
  if (failed)
  {
    output->Initialize();
    return 0;
  }
  if (aborted)
  {
    output->Initialize();
    return 1;
  }

  // Output: kept nodes in node order, one vertex each.
  vtkNew<vtkPoints> points;
  points->SetDataType(
    rbfknn::detail::OutputPointsType(this->OutputPointsPrecision, input->GetPoints()));
  points->SetNumberOfPoints(kept);
  vtkDataArray* pointData = points->GetData();
  vtkNew<vtkIntArray> supportArray;
  supportArray->SetName("SupportCount");
  supportArray->SetNumberOfValues(kept);
  for (size_t c = 0; c < outputIds.size(); ++c)
  {
    const vtkIdType o = outputIds[c];
    if (o < 0)
    {
      continue;
    }
    double x[3];
    for (int a = 0; a < 3; ++a)
    {
      x[a] = local.Center[a] + means[3 * c + a];
    }
    pointData->SetTuple(o, x);
    supportArray->SetValue(o, support[c]);
  }
  output->SetPoints(points);
  output->SetVerts(rbfknn::detail::MakeVertexCells(kept));
  output->GetPointData()->ShallowCopy(outPD);
  output->GetPointData()->AddArray(supportArray);

  output->GetFieldData()->PassData(input->GetFieldData());
  rbfknn::detail::AddFieldArray(
    output->GetFieldData(), "GridDecimateRadius", &this->ComputedRadius, 1);
  rbfknn::detail::AddFieldArray(output->GetFieldData(), "GridSpacing", this->ComputedSpacing, 3);
  return 1;
}

//------------------------------------------------------------------------------
void vtkGridDecimatePoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridResolution: " << this->GridResolution[0] << " " << this->GridResolution[1]
     << " " << this->GridResolution[2] << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent
     << "RadiusMode: " << (this->RadiusMode == DENSITY_RADIUS ? "DensityRadius" : "GridRadius")
     << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "InitialRadius: " << this->InitialRadius << "\n";
  os << indent << "RadiusStep: " << this->RadiusStep << "\n";
  os << indent << "MinimumSupport: " << this->MinimumSupport << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "Locator: " << this->Locator << "\n";
  os << indent << "ComputedRadius: " << this->ComputedRadius << "\n";
  os << indent << "ComputedSpacing: " << this->ComputedSpacing[0] << " " << this->ComputedSpacing[1]
     << " " << this->ComputedSpacing[2] << "\n";
}
