// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSmoothRun.h"

#include "rbfknnSharedOutput.h"
#include "rbfknnSmoothFeatureFit.h"
#include "rbfknnSmoothKernel.h"
#include "rbfknnSmoothNoise.h"
#include "rbfknnSmoothNormalPass.h"
#include "rbfknnSmoothNormals.h"
#include "rbfknnSmoothOutliers.h"
#include "rbfknnSmoothPass.h"
#include "rbfknnSmoothTangentFit.h"
#include "rbfknnSmoothTangentMask.h"
#include "rbfknnSysBuffer.h"
#include "rbfknnSysThreads.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace rbfknn
{
namespace detail
{
namespace
{

/// Drop the points whose flag is set from the arrays that follow the points.
void Compact(
  const FlagArray& drop, PointBuffer& cloud, IntArray& counts, FlagArray& moved, FlagArray& flagged)
{
  if (std::find(drop.begin(), drop.end(), 1) == drop.end())
  {
    return;
  }
  cloud.MaterializeIds();
  Coordinates& q = cloud.XYZ;
  Buffer<vtkIdType>& ids = cloud.Ids;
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
/// What VIEWPOINT normals face: each point's own scanner, one fixed point, or nothing
/// (another mode); Source names it for GetUsedViewpoint().
struct Facing
{
  vtkDataArray* PerPoint = nullptr;
  double Fixed[3] = { 0.0, 0.0, 0.0 };
  const char* Source = "";
};

/// The filter's UseScannerPosition rule: a 3-component point array (already copied to the
/// output's points), else a 3-component field array of the input, else Viewpoint.
Facing ResolveFacing(vtkRBFKNNSmoothFilter* self, vtkFieldData* inFD, vtkPointData* outPD)
{
  Facing facing;
  if (!self->GetComputeNormals() ||
    self->GetNormalOrientationMode() != vtkRBFKNNSmoothFilter::VIEWPOINT)
  {
    return facing;
  }
  std::copy_n(self->GetViewpoint(), 3, facing.Fixed);
  facing.Source = "Viewpoint";
  if (!self->GetUseScannerPosition())
  {
    return facing;
  }
  vtkDataArray* perPoint = outPD->GetArray("ScannerPosition");
  vtkDataArray* fixed = inFD ? inFD->GetArray("ScannerPosition") : nullptr;
  if (perPoint && perPoint->GetNumberOfComponents() == 3)
  {
    facing.PerPoint = perPoint;
    facing.Source = "point data ScannerPosition";
  }
  else if (fixed && fixed->GetNumberOfComponents() == 3 && fixed->GetNumberOfTuples() > 0)
  {
    double p[3];
    fixed->GetTuple(0, p);
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      std::copy_n(p, 3, facing.Fixed);
      facing.Source = "field data ScannerPosition";
    }
  }
  return facing;
}

/// The output's "Normals" (T like the output points, signed as the orientation mode
/// says, on the stored values) and "Curvature".
template <typename T, typename ArrayT>
void AddNormalArrays(vtkRBFKNNSmoothFilter* self, const DoubleArray& normals,
  const DoubleArray& curvature, const T* points, vtkIdType n, const Facing& target,
  vtkPointData* outPD)
{
  vtkNew<ArrayT> normalArray;
  normalArray->SetName("Normals");
  AllocateLargeArray(normalArray.GetPointer(), 3, n);
  vtkNew<vtkFloatArray> curvatureArray;
  curvatureArray->SetName("Curvature");
  AllocateLargeArray(curvatureArray.GetPointer(), 1, n);
  T* out = normalArray->GetPointer(0);
  float* c = curvatureArray->GetPointer(0);
  const int mode = self->GetNormalOrientationMode();
  For(0, n, Grain(n, 5),
    [&](vtkIdType b, vtkIdType e)
    {
      double own[3];
      for (vtkIdType i = b; i < e; ++i)
      {
        const double* v = target.Fixed;
        if (target.PerPoint)
        {
          target.PerPoint->GetTuple(i, own);
          v = own;
        }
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
          facing = std::isfinite(facing) ? facing : 0.0; // a NaN scanner: the sign rule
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
          ApplySignRule(m);
        }
      }
    });
  outPD->SetNormals(normalArray);
  outPD->AddArray(curvatureArray);
}

/// The output's "RBFKNNDisplacement": output minus input position (0 where unmoved).
template <typename T, typename ArrayT>
void AddDisplacement(const T* points, vtkIdType n, vtkPoints* inPoints, const PointBuffer& cloud,
  const FlagArray& moved, vtkPointData* outPD)
{
  vtkNew<ArrayT> displacement;
  displacement->SetName("RBFKNNDisplacement");
  AllocateLargeArray(displacement.GetPointer(), 3, n);
  T* out = displacement->GetPointer(0);
  For(0, n, Grain(n, 20),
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
  const PointBuffer& cloud, const FlagArray& moved, const DoubleArray& normals,
  const DoubleArray& curvature, const Facing& target, vtkPointData* outPD)
{
  const T* points = ArrayT::SafeDownCast(outPoints->GetData())->GetPointer(0);
  const vtkIdType n = outPoints->GetNumberOfPoints();
  if (self->GetComputeNormals())
  {
    AddNormalArrays<T, ArrayT>(self, normals, curvature, points, n, target, outPD);
  }
  if (self->GetComputeDisplacement())
  {
    AddDisplacement<T, ArrayT>(points, n, inPoints, cloud, moved, outPD);
  }
}
} // namespace

SmoothRun::SmoothRun(vtkRBFKNNSmoothFilter* filter, vtkPointSet* input, vtkIdType* traffic)
  : Filter(filter)
  , K(filter->GetNumberOfNeighbors())
  , Side(SpiralKernel::MatrixSide(filter->GetNumberOfNeighbors()))
  , Ranks(filter->GetController(), input->GetNumberOfPoints(), traffic)
  , InputPoints(input->GetPoints())
{
  GatherInputPoints(filter, input, this->Cloud);
}

SmoothRun::~SmoothRun() = default;

bool SmoothRun::Automatic() const
{
  return this->Filter->GetNumberOfIterations() == vtkRBFKNNSmoothFilter::AUTOMATIC_ITERATIONS;
}

double SmoothRun::StageBegin(int p) const
{
  const int last = NominalPasses - 1;
  if (!this->Automatic() || p < last)
  {
    return static_cast<double>(std::min(p, this->NumberOfPasses)) / this->Stages;
  }
  if (p >= this->NumberOfPasses) // the normals
  {
    return static_cast<double>(NominalPasses) / this->Stages;
  }
  return (last + 1.0 - std::ldexp(1.0, last - p)) / this->Stages;
}

double SmoothRun::StageSpan(int p) const
{
  const int last = NominalPasses - 1;
  if (!this->Automatic() || p < last || p >= this->NumberOfPasses)
  {
    return 1.0 / this->Stages;
  }
  return std::ldexp(1.0, last - p - 1) / this->Stages;
}

bool SmoothRun::Aborted() const
{
  return this->Ranks.Sum(this->Filter->GetAbortOutput() ? 1 : 0) > 0;
}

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

bool SmoothRun::Normalize()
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
  this->Scale = this->Ranks.ComputeNormalization(this->Cloud.XYZ);
  const Normalization& frame = this->Scale;
  if (!std::isfinite(frame.Scale) || !std::isfinite(frame.Center[0]) ||
    !std::isfinite(frame.Center[1]) || !std::isfinite(frame.Center[2]))
  {
    vtkErrorWithObjectMacro(
      self, "The coordinates are too large to normalize (their variance overflows).");
    return false;
  }
  this->KernelSize = this->CheckedKernelSize();
  this->NumberOfPasses =
    this->Automatic() ? MaximumAutomaticPasses : std::max(self->GetNumberOfIterations(), 1);
  this->Stages = (this->Automatic() ? NominalPasses : this->NumberOfPasses) +
    (self->GetComputeNormals() ? 1 : 0);
  this->Counts.assign(n, static_cast<int>(std::min<vtkIdType>(this->K, n)));
  this->Moved.assign(n, 0);
  this->Flagged.assign(n, 0);
  if (this->IsNormalized())
  {
    ToNormalized(frame, this->Cloud.XYZ);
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
  const std::vector<double> mask = TangentPlaneMask(this->KernelSize, sigmaScale);
  const TangentFit tangent(mask, kernel.GetMaskSide(), this->Side);
  FeatureFit features;
  features.SetAngle(this->Filter->GetFeatureAngle());
  const bool robust = this->Filter->GetMappingMode() == vtkRBFKNNSmoothFilter::TANGENT_PLANE &&
    this->Filter->GetFeaturePreserving();
  OutlierSettings outliers;
  outliers.Threshold = this->Filter->GetOutlierThreshold();
  outliers.Deviations = this->Filter->GetOutlierDeviations();
  outliers.NumberOfNeighbors = static_cast<int>(std::min<vtkIdType>(this->K, this->GlobalCount));
  outliers.Radius = this->R;
  this->Rule = MakeOutlierRule(this->Filter->GetOutlierMode(), outliers);
  if (this->Automatic())
  {
    std::vector<vtkIdType> ids;
    this->Noise =
      EstimateNoise(this->Ranks, this->Cloud.XYZ, this->Ranks.GlobalIds(this->Cloud, ids),
        this->GlobalCount, this->R, this->Filter->GetLocator());
  }
  for (int pass = 0; pass < this->NumberOfPasses; ++pass)
  {
    if (this->Ranks.Sum(this->Cloud.Size()) == 0)
    {
      break;
    }
    if (this->Automatic())
    {
      bool completed = true;
      const bool goOn =
        this->AutomaticStep(pass, kernel, tangent, robust ? &features : nullptr, completed);
      if (!completed)
      {
        return false;
      }
      if (!goOn)
      {
        break;
      }
      continue;
    }
    if (!this->Pass(pass, kernel, tangent, robust ? &features : nullptr))
    {
      return false;
    }
    this->IterationsDone = this->Filter->GetNumberOfIterations() == 0 ? 0.0 : pass + 1.0;
  }
  return true;
}

bool SmoothRun::AutomaticStep(int pass, const SpiralKernel& kernel, const TangentFit& tangent,
  FeatureFit* features, bool& completed)
{
  const Coordinates before(this->Cloud.XYZ);
  Buffer<vtkIdType> beforeIds(this->Cloud.Size());
  for (vtkIdType i = 0; i < this->Cloud.Size(); ++i)
  {
    beforeIds[i] = this->Cloud.InputId(i);
  }
  completed = this->Pass(pass, kernel, tangent, features);
  if (!completed)
  {
    return false;
  }
  // No measurable noise (a clean cloud): the pass only finds the outliers.
  const double share = this->Noise > NoiseFloor
    ? Discrepancy(this->Ranks, this->Noise)
        .Share(before, beforeIds, this->Cloud, this->InputPoints, this->Scale)
    : 0.0;
  if (share < 1.0)
  {
    Discrepancy::Blend(before, beforeIds, this->Cloud, share);
    if (pass == 0 && share == 0.0)
    {
      // Unmoved: written back from the input, bit for bit.
      std::fill(this->Moved.begin(), this->Moved.end(), 0);
    }
  }
  this->IterationsDone = pass + share;
  return share >= 1.0;
}

bool SmoothRun::Pass(
  int pass, const SpiralKernel& kernel, const TangentFit& tangent, FeatureFit* features)
{
  vtkRBFKNNSmoothFilter* self = this->Filter;
  std::vector<vtkIdType> ids;
  // FeaturePreserving reads the normals of neighbours' neighbours: a wider halo.
  const double margin = features ? FeatureFit::MarginRadii * this->R : this->R;
  WorkingSet set(this->Ranks, this->Cloud.XYZ, this->Ranks.GlobalIds(this->Cloud, ids), margin);
  // The pass writes every count anew (TakeOwn): the old ones are dead.
  IntArray().swap(this->Counts);
  // Streamed by slabs unless the outliers or the moves are decided after the whole
  // pass (a rule that does not stream, FeaturePreserving), which then reads every old
  // position.
  auto search = std::make_unique<const PassSearch>(
    set.Points(), this->R, this->K, self->GetLocator(), this->Rule->Streams() && !features);
  PassSettings settings;
  settings.Kernel = &kernel;
  settings.Tangent =
    self->GetMappingMode() == vtkRBFKNNSmoothFilter::TANGENT_PLANE ? &tangent : nullptr;
  settings.Features = features;
  settings.Outliers = this->Rule.get();
  settings.Move = self->GetNumberOfIterations() != 0;
  PassResult result(search->Size(), this->Rule->Gathers(pass));
  if (features)
  {
    features->Reset(search->Size(), this->K);
  }
  // Reads the sorted copy, writes the new positions over the working set's points.
  SmoothPass work(*search, settings, set.Points().data(), result);
  // Streamed, each slab's outliers get back their positions from its copy, the last to
  // hold them (Outliers() does it for the whole cloud otherwise).
  search->ForEachSlot(self, this->StageBegin(pass), this->StageSpan(pass), work,
    [&](vtkIdType s)
    {
      const SlabCloud* slabs = search->Streamed();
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
  this->Outliers(set, std::move(search), result, pass);
  return true;
}

void SmoothRun::Outliers(
  WorkingSet& set, std::unique_ptr<const PassSearch> search, PassResult& result, int pass)
{
  vtkRBFKNNSmoothFilter* self = this->Filter;
  this->Rule->Decide(pass, result.Statistic, set, this->Ranks, this->Flagged, result.Outlier);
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
  if (self->GetNumberOfIterations() != 0 && self->GetRemoveOutliers())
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
  WorkingSet set(this->Ranks, this->Cloud.XYZ, this->Ranks.GlobalIds(this->Cloud, ids), this->R);
  // Normalize() refuses CONSISTENT under MPI: here, the working set is the cloud itself.
  const bool consistent = self->GetNormalOrientationMode() == vtkRBFKNNSmoothFilter::CONSISTENT;
  // Streamed by slabs unless the orientation walks the whole neighbour graph after.
  const PassSearch search(set.Points(), this->R, this->K, self->GetLocator(), !consistent);
  const vtkIdType size = search.Size();
  DoubleArray normals(3 * size, 0.0), curvature(size, 0.0);
  // The orientation graph: the first OrientationGraphDegree members of each
  // neighbourhood (the point itself first): the walk's cost grows with the degree.
  const int stride = std::min(this->K, OrientationGraphDegree);
  IdArray graph(consistent ? static_cast<size_t>(stride) * size : 0, 0);
  IntArray degree(consistent ? size : 0, 0);
  NormalPass work(search, normals.data(), curvature.data(), consistent ? graph.data() : nullptr,
    degree.data(), stride);
  search.ForEachSlot(self, this->StageBegin(this->NumberOfPasses),
    this->StageSpan(this->NumberOfPasses), work, [](vtkIdType) {});
  if (this->Aborted())
  {
    return false;
  }
  if (consistent)
  {
    const OpenParts open = OrientNormals(search, graph, stride, degree, normals);
    if (open.Points > 0)
    {
      vtkWarningWithObjectMacro(this->Filter,
        "Consistent orientation: " << open.Points << " of " << search.Size()
                                   << " points lie on parts that look open (mean normal "
                                   << open.MeanNormal
                                   << ", near 0 on a closed surface), where outward is not "
                                      "defined; for a range scan use the Viewpoint orientation.");
    }
  }
  set.TakeOwn(normals, 3, this->NormalValues);
  set.TakeOwn(curvature, 1, this->Curvature);
  return true;
}

vtkSmartPointer<vtkPoints> SmoothRun::OutputPoints(vtkPointSet* input)
{
  const vtkIdType kept = this->Cloud.Size();
  vtkSmartPointer<vtkPoints> points = NewOutputPoints(
    OutputPointsType(this->Filter->GetOutputPointsPrecision(), input->GetPoints()), kept);
  vtkDataArray* pointData = points->GetData();
  vtkPoints* inPoints = input->GetPoints();
  For(0, kept, Grain(kept, 20),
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
      ReleasePages(&this->Cloud.XYZ[3 * b], 3 * sizeof(double) * (e - b));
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
    CopyKeptCells(polyInput, inputToOutput, removed, output);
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
  Coordinates().swap(this->Cloud.XYZ);
  output->SetPoints(points);
  output->SetVerts(MakeVertexCells(kept));
  this->CopyCellsAndData(input, kept, output);

  vtkPointData* outPD = output->GetPointData();
  vtkNew<vtkIntArray> countArray;
  countArray->SetName("RBFKNNNeighborCount");
  AllocateLargeArray(countArray.GetPointer(), 1, kept);
  std::copy(this->Counts.begin(), this->Counts.begin() + kept, countArray->GetPointer(0));
  outPD->AddArray(countArray);
  IntArray().swap(this->Counts);
  const Facing target = ResolveFacing(self, input->GetFieldData(), outPD);
  this->FacedViewpoint = target.Source;
  if (points->GetDataType() == VTK_FLOAT)
  {
    AddPointArrays<float, vtkFloatArray>(self, points, input->GetPoints(), this->Cloud, this->Moved,
      this->NormalValues, this->Curvature, target, outPD);
  }
  else
  {
    AddPointArrays<double, vtkDoubleArray>(self, points, input->GetPoints(), this->Cloud,
      this->Moved, this->NormalValues, this->Curvature, target, outPD);
  }
  if (self->GetComputeOutlierFlags())
  {
    vtkNew<vtkUnsignedCharArray> flags;
    flags->SetName("RBFKNNOutlier");
    AllocateLargeArray(flags.GetPointer(), 1, kept);
    std::copy(this->Flagged.begin(), this->Flagged.begin() + kept, flags->GetPointer(0));
    outPD->AddArray(flags);
  }
  output->GetFieldData()->PassData(input->GetFieldData());
}
} // namespace detail
} // namespace rbfknn
