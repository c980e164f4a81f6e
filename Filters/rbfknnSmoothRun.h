// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothRun.h
 * @brief One execution of vtkRBFKNNSmoothFilter, by stages (SmoothRun).
 */
#ifndef rbfknnSmoothRun_h
#define rbfknnSmoothRun_h

#include "rbfknnSharedDistributed.h"
#include "rbfknnSharedInput.h"
#include "rbfknnSharedNormalization.h"
#include "rbfknnSmoothSearch.h"

#include "vtkSmartPointer.h"

#include <memory>
#include <vector>

class vtkPointSet;
class vtkPoints;
class vtkPolyData;
class vtkRBFKNNSmoothFilter;

namespace rbfknn
{
namespace detail
{
class FeatureFit;
class OutlierRule;
class SpiralKernel;
class TangentFit;
struct PassResult;

/**
 * One execution of the filter, by stages (see vtkRBFKNNSmoothFilter::Execute): the
 * normalization (step 1), the radius (step 2), the passes (steps 3-5), each ending
 * with its outliers, the normals, and the output. Serial and MPI runs take the same
 * path: every collective call goes through Distributed, and each pass reads a
 * WorkingSet (the cloud itself in a serial run, with the halo under MPI).
 */
class SmoothRun
{
public:
  SmoothRun(vtkRBFKNNSmoothFilter* filter, vtkPointSet* input, vtkIdType* traffic);
  ~SmoothRun();
  SmoothRun(const SmoothRun&) = delete;
  SmoothRun& operator=(const SmoothRun&) = delete;

  /// Normalization stage: checks the settings and the coordinates, and takes the
  /// points into the normalization frame (step 1) where they are not all equal.
  /// False, with an error, for what the filter refuses.
  bool Normalize();

  /// True when Normalize() moved the points into the frame; false for no point or
  /// all equal.
  bool IsNormalized() const { return this->GlobalCount > 0 && this->Scale.Scale > 0.0; }
  vtkIdType GetGlobalCount() const { return this->GlobalCount; }

  /// Radius stage (step 2): the search radius in data units (normalized: this->R).
  double Radius();

  /// The smoothing passes (steps 3-5) with their outliers; false when aborted.
  bool Passes();

  /// ComputeNormals on the final points (when asked); false when aborted.
  bool Normals();

  /// The points back to data units.
  void ToDataUnits() { FromNormalized(this->Scale, this->Cloud.XYZ); }

  /// Output stage: the kept points in input order, their cells and arrays.
  void WriteOutput(vtkPointSet* input, vtkPolyData* output);

  vtkTypeInt64 GetCandidatesExamined() const { return this->CandidatesExamined; }
  /// After WriteOutput(): what VIEWPOINT normals faced (the filter's GetUsedViewpoint()).
  const char* GetFacedViewpoint() const { return this->FacedViewpoint; }
  /// After Passes(): the noise estimate in data units (automatic iterations, else 0),
  /// and the passes made (fractional when the last was taken in part).
  double GetEstimatedNoise() const { return this->Noise * this->Scale.Scale; }
  double GetIterationsDone() const { return this->IterationsDone; }

private:
  bool Pass(int pass, const SpiralKernel& kernel, const TangentFit& tangent, FeatureFit* features);
  /// The outliers of pass `pass`; frees `search` (the sorted copy and the locator) as
  /// soon as it has read it, before the points are compacted.
  void Outliers(
    WorkingSet& set, std::unique_ptr<const PassSearch> search, PassResult& result, int pass);
  int CheckedKernelSize() const;
  /// The progress range of pass p; the normals (p = NumberOfPasses) come last. The
  /// automatic iterations, whose count is not known ahead, give pass p of at least
  /// NominalPasses - 1 half the range left.
  double StageBegin(int p) const;
  double StageSpan(int p) const;
  bool Automatic() const;
  /// Pass `pass` with the automatic iterations' rule: false when the passes stop.
  bool AutomaticStep(int pass, const SpiralKernel& kernel, const TangentFit& tangent,
    FeatureFit* features, bool& completed);
  bool Aborted() const;
  /// The output points; the cloud's coordinates are given back to the system as
  /// they are copied (unreadable afterwards: free them next).
  vtkSmartPointer<vtkPoints> OutputPoints(vtkPointSet* input);
  void CopyCellsAndData(vtkPointSet* input, vtkIdType kept, vtkPolyData* output) const;

  /// The automatic iterations: at most this many passes; progress counts on
  /// NominalPasses; below NoiseFloor (normalized units) a cloud counts as clean.
  static constexpr int MaximumAutomaticPasses = 30;
  static constexpr int NominalPasses = 4;
  static constexpr double NoiseFloor = 1e-9;

  vtkRBFKNNSmoothFilter* Filter;
  const int K;
  const int Side; // m, the mapping matrix side
  int KernelSize = 1;
  int NumberOfPasses = 1;
  int Stages = 1;
  // Under MPI: this rank's piece of one cloud (every call on Ranks is collective, so
  // even an empty piece goes through all of them).
  const Distributed Ranks;
  PointBuffer Cloud; // normalized between Normalize() and ToDataUnits()
  vtkIdType GlobalCount = 0;
  Normalization Scale;
  double R = 0.0;              // the radius, normalized
  double Noise = 0.0;          // the automatic iterations' sigma, normalized
  double IterationsDone = 0.0; // passes made, the last in its share
  vtkPoints* InputPoints;
  std::unique_ptr<const OutlierRule> Rule; // the OutlierMode's, made by Passes()
  vtkTypeInt64 CandidatesExamined = 0;
  // What follows each point of Cloud (compacted with it).
  IntArray Counts;
  // Points that no pass moved (outliers kept, zero iterations, all points equal) are
  // written back from the input, bit for bit.
  FlagArray Moved;
  FlagArray Flagged;                   // an outlier in some pass
  DoubleArray NormalValues, Curvature; // ComputeNormals
  const char* FacedViewpoint = "";
};

} // namespace detail
} // namespace rbfknn

#endif
