// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGridDecimatePoints.h"

#include "rbfknnDecimateBinning.h"
#include "rbfknnDecimateGrid.h"
#include "rbfknnDecimateLocator.h"
#include "rbfknnDecimateSizing.h"
#include "rbfknnDecimateStrategy.h"
#include "rbfknnSharedDistributed.h"
#include "rbfknnSharedInput.h"
#include "rbfknnSharedNormalization.h"
#include "rbfknnSharedOutput.h"
#include "rbfknnSysSpatialOrder.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkGridDecimatePoints);

namespace
{
using rbfknn::detail::BinningBuffers;
using rbfknn::detail::BinningStrategy;
using rbfknn::detail::Buffer;
using rbfknn::detail::Coordinates;
using rbfknn::detail::Decimation;
using rbfknn::detail::DecimationGrid;
using rbfknn::detail::DenseBoxes;
using rbfknn::detail::LocatorStrategy;
using rbfknn::detail::MaximumCandidatePairs;
using rbfknn::detail::StagePoints;

/**
 * The input points as the filter reads them: in place where it can (a serial run with
 * the Binning strategy and a radius that needs no density estimate, on finite float or
 * double coordinates: no copy of the cloud at all), else the double copy of the finite
 * points GatherInputPoints() makes. Either way the bounds of the points.
 */
struct InputCloud
{
  rbfknn::detail::PointBuffer Copy;
  const double* Double = nullptr; ///< in place: the input's coordinates
  const float* Single = nullptr;
  vtkIdType InPlaceSize = 0;
  double Lo[3] = { 0.0, 0.0, 0.0 };
  double Hi[3] = { 0.0, 0.0, 0.0 };

  bool InPlace() const { return this->Double || this->Single; }
  vtkIdType Size() const { return this->InPlace() ? this->InPlaceSize : this->Copy.Size(); }

  void Read(vtkGridDecimatePoints* self, vtkPointSet* input, bool serial)
  {
    vtkDataArray* data = input->GetPoints() ? input->GetPoints()->GetData() : nullptr;
    const bool eligible = serial && data &&
      self->GetSearchStrategy() == vtkGridDecimatePoints::BINNING &&
      !(self->GetRadius() <= 0.0 && self->GetRadiusMode() == vtkGridDecimatePoints::DENSITY_RADIUS);
    const vtkIdType n = data ? data->GetNumberOfTuples() : 0;
    if (auto* d = eligible ? vtkDoubleArray::FastDownCast(data) : nullptr)
    {
      this->Double = rbfknn::detail::PointBounds(d->GetPointer(0), n, this->Lo, this->Hi)
        ? d->GetPointer(0)
        : nullptr;
    }
    else if (auto* f = eligible ? vtkFloatArray::FastDownCast(data) : nullptr)
    {
      this->Single = rbfknn::detail::PointBounds(f->GetPointer(0), n, this->Lo, this->Hi)
        ? f->GetPointer(0)
        : nullptr;
    }
    this->InPlaceSize = this->InPlace() ? n : 0;
    if (!this->InPlace())
    {
      rbfknn::detail::GatherInputPoints(self, input, this->Copy);
      rbfknn::detail::PointBounds(this->Copy.XYZ.data(), this->Copy.Size(), this->Lo, this->Hi);
    }
  }
};

/// Defines a grid of a given resolution on the box, with its support radius.
using GridDefinition = std::function<bool(const int resolution[3], DecimationGrid& grid)>;

/**
 * Step 1's T as GridSizing says: GridResolution; vtkVoxelGrid's divisions for Spacing;
 * or the target search, which counts the kept nodes of each grid it tries on the
 * points relative to p_min (serial only: the class refuses TARGET_COUNT under MPI).
 * False, with an error, when none fits.
 */
bool ChooseResolution(vtkGridDecimatePoints* self, const InputCloud& cloud, const double range[3],
  const double origin[3], const GridDefinition& define, int resolution[3])
{
  if (self->GetGridSizing() == vtkGridDecimatePoints::RESOLUTION)
  {
    std::copy_n(self->GetGridResolution(), 3, resolution);
    return true;
  }
  if (self->GetGridSizing() == vtkGridDecimatePoints::SPACING)
  {
    const double* spacing = self->GetSpacing();
    if (!rbfknn::detail::ResolutionFromSpacing(range, spacing, resolution))
    {
      vtkErrorWithObjectMacro(self,
        "Spacing " << spacing[0] << " " << spacing[1] << " " << spacing[2]
                   << " is too fine for the box of the points (range " << range[0] << " "
                   << range[1] << " " << range[2] << "): over " << VTK_INT_MAX
                   << " intervals on an axis.");
      return false;
    }
    return true;
  }
  const StagePoints points(cloud.InPlace() ? cloud.Double : cloud.Copy.XYZ.data(), cloud.Single,
    cloud.Size(), origin, nullptr, nullptr, nullptr);
  const int k = self->GetNumberOfNeighbors();
  const int minimumSupport = self->GetMinimumSupport();
  const auto count = [&](const int candidate[3]) -> std::int64_t
  {
    DecimationGrid grid;
    return define(candidate, grid) ? rbfknn::detail::CountKeptNodes(grid, points, k, minimumSupport)
                                   : -1;
  };
  rbfknn::detail::TargetSearchResult found;
  // With MinimumSupport 1 the count of fine grids levels off near 0.8 of the points (at
  // the default radius); with more, it falls back towards 0 on fine grids.
  const std::int64_t plateau = minimumSupport > 1 ? 0 : points.Size() / 2;
  if (!rbfknn::detail::SearchTargetResolution(
        range, self->GetTargetNumberOfPoints(), plateau, count, found))
  {
    vtkErrorWithObjectMacro(self,
      "TargetNumberOfPoints " << self->GetTargetNumberOfPoints()
                              << " is below the output of the coarsest grid (1 x 1 x 1 "
                                 "intervals), "
                              << found.Coarsest << " points.");
    return false;
  }
  std::copy_n(found.Resolution, 3, resolution);
  return true;
}

/**
 * Steps 1-3 of Documentation/Algorithm.md, global under MPI: p_min into `origin`, the
 * resolution (ChooseResolution()), the spacing and node counts (64-bit, checked) and
 * the radius into `grid`. False, with an error, when the box's squared extent or the
 * node count overflows, or no resolution fits.
 */
bool DefineGrid(vtkGridDecimatePoints* self, const InputCloud& input,
  const rbfknn::detail::Distributed& distributed, const std::vector<vtkIdType>& globalIds,
  DecimationGrid& grid, double origin[3], int resolution[3])
{
  const rbfknn::detail::PointBuffer& cloud = input.Copy; // read in the density mode only
  double lo[3], hi[3], range[3];
  std::copy_n(input.Lo, 3, lo);
  std::copy_n(input.Hi, 3, hi);
  distributed.Min(lo, 3);
  distributed.Max(hi, 3);
  for (int a = 0; a < 3; ++a)
  {
    origin[a] = lo[a];
    range[a] = hi[a] - lo[a];
    // Squared distances across the box must stay finite (range < 1.3e154).
    if (!std::isfinite(range[a] * range[a] * 3.0))
    {
      vtkErrorWithObjectMacro(self,
        "The bounding box of the points is too large: squared distances across it overflow a "
        "double.");
      return false;
    }
  }
  // The density radius does not depend on the grid: estimated once, before any grid.
  const bool density =
    self->GetRadius() <= 0.0 && self->GetRadiusMode() == vtkGridDecimatePoints::DENSITY_RADIUS;
  double densityRadius = 0.0;
  if (density)
  {
    const rbfknn::detail::Normalization frame = distributed.ComputeNormalization(cloud.XYZ);
    if (frame.Scale > 0.0 && std::isfinite(frame.Scale))
    {
      Coordinates q = cloud.XYZ;
      rbfknn::detail::ToNormalized(frame, q);
      densityRadius = frame.Scale *
        distributed.EstimateDensityRadius(q, globalIds.data(), self->GetNumberOfNeighbors(),
          self->GetInitialRadius(), self->GetRadiusStep());
    }
  }
  const GridDefinition define = [&](const int t[3], DecimationGrid& g)
  {
    if (!g.Define(range, t))
    {
      return false;
    }
    g.SetRadius(
      self->GetRadius() > 0.0 ? self->GetRadius() : (density ? densityRadius : g.BinRadius()));
    return true;
  };
  if (!ChooseResolution(self, input, range, origin, define, resolution))
  {
    return false;
  }
  if (!define(resolution, grid))
  {
    vtkErrorWithObjectMacro(self,
      "GridResolution " << resolution[0] << " x " << resolution[1] << " x " << resolution[2]
                        << " has more nodes than a 64-bit integer can count.");
    return false;
  }
  return true;
}

/**
 * The points the node stage reads: the input's own coordinates where `cloud` reads
 * them in place, else its copy made relative to p_min and, under MPI, gathered with
 * the points within 2r of this rank's into `set` (collective), which must outlive the
 * result.
 */
std::unique_ptr<StagePoints> StageNodePoints(const rbfknn::detail::Distributed& distributed,
  const std::vector<vtkIdType>& globalIds, vtkPointData* inPD, const DecimationGrid& grid,
  const double origin[3], InputCloud& cloud, rbfknn::detail::NodeStageSet& set)
{
  if (cloud.InPlace())
  {
    return std::unique_ptr<StagePoints>(
      new StagePoints(cloud.Double, cloud.Single, cloud.Size(), origin, inPD, nullptr, nullptr));
  }
  const rbfknn::detail::Normalization local{ { origin[0], origin[1], origin[2] }, 1.0 };
  rbfknn::detail::ToNormalized(local, cloud.Copy.XYZ);
  rbfknn::detail::GatherNodeStageSet(
    distributed, cloud.Copy, globalIds, inPD, 2.0 * grid.GetRadius(), set);
  const double zero[3] = { 0.0, 0.0, 0.0 };
  return std::unique_ptr<StagePoints>(new StagePoints(set.XYZ->data(), nullptr,
    static_cast<vtkIdType>(set.XYZ->size() / 3), zero, set.Data, set.InputIds, set.Owned));
}

/**
 * Steps 3-5 on the node stage's working set (the cloud, or under MPI its halo):
 * the strategy SearchStrategy names; the locator strategy on the candidate nodes
 * where the binning's point boxes overlap massively. Adds to `examined` the
 * candidates examined. False, with an error, when the candidate nodes are too many.
 */
bool DecimateNodes(vtkGridDecimatePoints* self, const StagePoints& points,
  const DecimationGrid& grid, BinningBuffers& buffers, vtkPointData* outPD, Decimation& result,
  vtkTypeInt64& examined)
{
  const int k = self->GetNumberOfNeighbors();
  const int minimumSupport = self->GetMinimumSupport();
  if (self->GetSearchStrategy() == vtkGridDecimatePoints::BINNING)
  {
    BinningStrategy binning(self, grid, points, k, minimumSupport, buffers);
    if (binning.Run(outPD, result))
    {
      examined += binning.GetExamined();
      return true;
    }
  }
  const std::int64_t boxes = grid.TotalBoxVolume(points.GetXYZ());
  const bool dense =
    boxes > std::min(MaximumCandidatePairs, DenseBoxes * static_cast<std::int64_t>(points.Size()));
  Buffer<std::int64_t> nodes;
  if (!grid.CandidateNodes(points.GetXYZ(), dense, nodes))
  {
    vtkErrorWithObjectMacro(self,
      "The support radius " << grid.GetRadius() << " covers too many grid nodes (over "
                            << MaximumCandidatePairs
                            << " candidate nodes): lower Radius or GridResolution.");
    return false;
  }
  LocatorStrategy search(self, grid, points, k, minimumSupport, self->GetLocator());
  search.Run(nodes, outPD, result);
  examined += search.GetExamined();
  return true;
}

/// Output: the kept nodes in node order (means back in data units), one vertex each,
/// the reduced point data, SupportCount and the field arrays.
void AssembleOutput(vtkGridDecimatePoints* self, vtkPointSet* input, const Decimation& result,
  vtkPointData* outPD, vtkPolyData* output)
{
  output->SetPoints(result.GetPoints());
  output->SetVerts(rbfknn::detail::MakeVertexCells(result.GetPoints()->GetNumberOfPoints()));
  output->GetPointData()->ShallowCopy(outPD);
  output->GetPointData()->AddArray(result.GetSupport());

  output->GetFieldData()->PassData(input->GetFieldData());
  const double radius = self->GetComputedRadius();
  rbfknn::detail::AddFieldArray(output->GetFieldData(), "GridDecimateRadius", &radius, 1);
  rbfknn::detail::AddFieldArray(
    output->GetFieldData(), "GridSpacing", self->GetComputedSpacing(), 3);
  vtkNew<vtkIntArray> resolution;
  resolution->SetName("GridResolution");
  resolution->SetNumberOfComponents(3);
  resolution->InsertNextTypedTuple(self->GetComputedGridResolution());
  output->GetFieldData()->AddArray(resolution);
}
} // namespace

//------------------------------------------------------------------------------
class vtkGridDecimatePoints::vtkInternals
{
public:
  BinningBuffers Binning;
};

//------------------------------------------------------------------------------
vtkGridDecimatePoints::vtkGridDecimatePoints()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkGridDecimatePoints::~vtkGridDecimatePoints() = default;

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
const char* vtkGridDecimatePoints::GetSearchStrategyAsString() const
{
  return this->SearchStrategy == LOCATOR ? "Locator" : "Binning";
}

//------------------------------------------------------------------------------
const char* vtkGridDecimatePoints::GetGridSizingAsString() const
{
  switch (this->GridSizing)
  {
    case RESOLUTION:
      return "Resolution";
    case SPACING:
      return "Spacing";
    case TARGET_COUNT:
      return "TargetCount";
    default:
      return "Invalid";
  }
}

//------------------------------------------------------------------------------
bool vtkGridDecimatePoints::ValidateSizing()
{
  if (this->GridSizing == SPACING)
  {
    const double* s = this->Spacing;
    const bool valid = std::isfinite(s[0]) && std::isfinite(s[1]) && std::isfinite(s[2]) &&
      s[0] > 0.0 && s[1] > 0.0 && s[2] > 0.0;
    if (!valid)
    {
      vtkErrorMacro("Spacing " << s[0] << " " << s[1] << " " << s[2]
                               << " is invalid: with GridSizing Spacing each component must be "
                                  "finite and greater than 0.");
    }
    return valid;
  }
  if (this->GridSizing == TARGET_COUNT)
  {
    if (this->TargetNumberOfPoints < 1)
    {
      vtkErrorMacro("TargetNumberOfPoints " << this->TargetNumberOfPoints
                                            << " is invalid: with GridSizing TargetCount it "
                                               "must be at least 1.");
      return false;
    }
    // Counting a grid's nodes exactly needs each candidate grid's halo on every rank;
    // refused rather than approximated.
    vtkMultiProcessController* controller = this->GetController();
    if (controller && controller->GetNumberOfProcesses() > 1)
    {
      vtkErrorMacro("GridSizing TargetCount is not supported on more than one MPI rank ("
        << controller->GetNumberOfProcesses() << "): use Spacing or Resolution.");
      return false;
    }
    return true;
  }
  if (this->GridSizing != RESOLUTION)
  {
    vtkErrorMacro("GridSizing " << this->GridSizing
                                << " is invalid: 0 (Resolution), 1 (Spacing) or 2 (TargetCount).");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkGridDecimatePoints::Execute(vtkPointSet* input, vtkPolyData* output)
{
  this->ComputedRadius = 0.0;
  std::fill_n(this->ComputedSpacing, 3, 0.0);
  std::fill_n(this->ComputedGridResolution, 3, 0);
  if (!this->ValidateSizing())
  {
    return 0;
  }

  // Under MPI: this rank's piece of one cloud (every call on `distributed` is
  // collective, so even an empty piece goes through all of them).
  const rbfknn::detail::Distributed distributed(
    this->GetController(), input->GetNumberOfPoints(), this->HaloTraffic);
  InputCloud cloud;
  cloud.Read(this, input, !distributed.Active());
  const bool any = distributed.Sum(cloud.Size()) > 0;
  const std::vector<vtkIdType> globalIds = rbfknn::detail::GlobalIds(distributed, cloud.Copy);

  // Steps 1-3: bounds, spacing, node counts, radius.
  DecimationGrid grid;
  double origin[3] = { 0.0, 0.0, 0.0 };
  int resolution[3] = { 0, 0, 0 };
  if (any && !DefineGrid(this, cloud, distributed, globalIds, grid, origin, resolution))
  {
    return 0;
  }
  std::copy_n(resolution, 3, this->ComputedGridResolution);
  this->ComputedRadius = grid.GetRadius();
  std::copy_n(grid.GetSpacing(), 3, this->ComputedSpacing);

  // Steps 3-5: the kept nodes in node order, their support counts and means, on the
  // points relative to p_min; under MPI, on the points within 2r of this rank's (a
  // node whose nearest support point is this rank's lies within r of it, so its whole
  // support set is in there: the node is this rank's, and no other rank's).
  Decimation result(
    rbfknn::detail::OutputPointsType(this->GetOutputPointsPrecision(), input->GetPoints()), origin);
  vtkNew<vtkPointData> outPD;
  rbfknn::detail::NodeStageSet set;
  const std::unique_ptr<StagePoints> points = any
    ? StageNodePoints(distributed, globalIds, input->GetPointData(), grid, origin, cloud, set)
    : nullptr;
  vtkTypeInt64 examined = 0;
  if (points && points->Size() > 0 &&
    !DecimateNodes(this, *points, grid, this->Internals->Binning, outPD, result, examined))
  {
    output->Initialize();
    return 0;
  }
  this->AddCandidatesExamined(examined);
  if (this->GetAbortOutput())
  {
    output->Initialize();
    return 1;
  }
  AssembleOutput(this, input, result, outPD, output);
  return 1;
}

//------------------------------------------------------------------------------
void vtkGridDecimatePoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridSizing: " << this->GetGridSizingAsString() << "\n";
  os << indent << "GridResolution: " << this->GridResolution[0] << " " << this->GridResolution[1]
     << " " << this->GridResolution[2] << "\n";
  os << indent << "Spacing: " << this->Spacing[0] << " " << this->Spacing[1] << " "
     << this->Spacing[2] << "\n";
  os << indent << "TargetNumberOfPoints: " << this->TargetNumberOfPoints << "\n";
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent
     << "RadiusMode: " << (this->RadiusMode == DENSITY_RADIUS ? "DensityRadius" : "GridRadius")
     << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "InitialRadius: " << this->InitialRadius << "\n";
  os << indent << "RadiusStep: " << this->RadiusStep << "\n";
  os << indent << "MinimumSupport: " << this->MinimumSupport << "\n";
  os << indent << "SearchStrategy: " << this->GetSearchStrategyAsString() << "\n";
  os << indent << "ComputedRadius: " << this->ComputedRadius << "\n";
  os << indent << "ComputedSpacing: " << this->ComputedSpacing[0] << " " << this->ComputedSpacing[1]
     << " " << this->ComputedSpacing[2] << "\n";
  os << indent << "ComputedGridResolution: " << this->ComputedGridResolution[0] << " "
     << this->ComputedGridResolution[1] << " " << this->ComputedGridResolution[2] << "\n";
}
