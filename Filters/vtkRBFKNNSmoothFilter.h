// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNSmoothFilter
 * @brief   denoise a point cloud with the distance RBF k-nearest-neighbour kernel
 *
 * vtkRBFKNNSmoothFilter implements the denoising of R. Morales, Y. Wang, Z. Zhang,
 * "Unstructured Point Cloud Surface Denoising and Decimation Using Distance RBF
 * K-Nearest Neighbor Kernel" (sections 3.1-3.3). For each point p_i it gathers
 * N_i = NNSearch(p_i, k, r), the up-to-k points within r of p_i (p_i first), lays them
 * into an m x m "mapping matrix" along a square spiral, nearest in the centre, and
 * replaces p_i with the centre of that matrix convolved with a normalized
 * KernelSize x KernelSize Gaussian. Points with fewer than OutlierThreshold
 * neighbours are outliers. Documentation/Algorithm.md ("Smoothing") is the exact
 * definition; where the paper is ambiguous this class reads it as follows:
 * - normalization: one isotropic scale, s = sqrt((sd_x^2 + sd_y^2 + sd_z^2) / 3);
 * - radius: from the input point nearest the mean (the mean snapped onto the cloud),
 *   the first InitialRadius + j * RadiusStep holding k points, unless Radius > 0;
 * - matrix cells left over when k' < m*m hold the mean of N_i;
 * - the Gaussian (sigma = SigmaScale * k'/k cells) is normalized to sum 1;
 * - ties in distance go to the smaller point id; iterations reuse the first radius.
 *
 * Beyond the paper (MappingMode DISTANCE with the other defaults is the paper's method,
 * bit for bit):
 * - MappingMode TANGENT_PLANE (the default) maps each neighbour by its position in
 *   the plane of N_i and moves p_i along that plane's normal only, so the points do
 *   not clump (Algorithm.md, "The Tangent Plane mapping");
 * - FeaturePreserving (TANGENT_PLANE only, off by default) filters the normals
 *   bilaterally and moves each point near a crease onto the tangent planes of its
 *   neighbours on its own face (Documentation/FeaturePreserving.md);
 * - OutlierMode STATISTICAL flags points whose mean distance to their neighbours is
 *   more than OutlierDeviations deviations above the cloud's, once, on the input; the
 *   points it flags stay where they were in every pass, removed or kept
 *   (Algorithm.md, "The Statistical outlier test");
 * - ComputeNormals adds "Normals" and "Curvature" of the output cloud, oriented as
 *   NormalOrientationMode says (Documentation/Normals.md); ComputeDisplacement and
 *   ComputeOutlierFlags add "RBFKNNDisplacement" and "RBFKNNOutlier".
 *
 * Input: any vtkPointSet (composite inputs block by block). Points with a NaN or
 * infinite coordinate are skipped with a warning; a cloud whose variance overflows a
 * double is an error with an empty output (Documentation/Robustness.md).
 *
 * Output: vtkPolyData, the smoothed points in input order without the removed
 * outliers, one vertex cell per point; lines, polys and strips of a polydata input
 * kept with remapped ids (cells using a removed point dropped); the input point data
 * of the kept points; point data "RBFKNNNeighborCount" (k' of the last pass) and
 * field data "RBFKNNRadius" (r in data units, also GetComputedRadius()). Points are
 * float or double as OutputPointsPrecision says; arithmetic is in double.
 *
 * Neighbour search goes through a locator of the class of the one set with
 * SetLocator (vtkKdTreePointLocator by default), built on the filter's own copy: the
 * one set is a prototype, never reconfigured. The result does not depend on its class.
 * From about half a million points on, a pass holds that copy and its locators only
 * for the few slabs of the cloud it is reading (Documentation/Performance.md, "Memory
 * of the smoothing"); the STATISTICAL mode, FeaturePreserving and the CONSISTENT
 * orientation search the whole cloud at once, and so hold more.
 *
 * Under MPI (SetController; the global controller by default) each rank's output is
 * exactly its piece's share of the serial result (Documentation/Parallel.md).
 *
 * @warning
 * This class is threaded with vtkSMPTools over the points, as
 * vtkRBFKNNPointCloudAlgorithm describes; the output is bit-identical for any thread
 * count and backend. Progress and abort checks run on the calling thread only.
 *
 * @sa
 * vtkGridDecimatePoints vtkPointSmoothingFilter vtkStatisticalOutlierRemoval
 * vtkKdTreePointLocator
 */
#ifndef vtkRBFKNNSmoothFilter_h
#define vtkRBFKNNSmoothFilter_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkRBFKNNPointCloudAlgorithm.h"

class RBFKNNFILTERS_EXPORT vtkRBFKNNSmoothFilter : public vtkRBFKNNPointCloudAlgorithm
{
public:
  static vtkRBFKNNSmoothFilter* New();
  vtkTypeMacro(vtkRBFKNNSmoothFilter, vtkRBFKNNPointCloudAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * k, the size of each neighbourhood, the point itself included. It also sets the
   * mapping matrix side m (the smallest odd m with m*m >= k). Default 25, at least 1.
   * A larger k averages over more points and smooths more.
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /**
   * g, the side of the Gaussian mask in matrix cells: odd, from 1 to m (an even value
   * is lowered to the odd one below it, a larger one to m, with a warning). Default 5,
   * range 1 to 99. A larger mask reaches farther neighbours.
   */
  vtkSetClampMacro(KernelSize, int, 1, 99);
  vtkGetMacro(KernelSize, int);
  ///@}

  ///@{
  /**
   * sigma = SigmaScale * k'/k, in matrix cells. Default 1, range 1e-6 to 1e6. A
   * larger sigma spreads the weight over farther neighbours and smooths more.
   */
  vtkSetClampMacro(SigmaScale, double, 1e-6, 1e6);
  vtkGetMacro(SigmaScale, double);
  ///@}

  ///@{
  /**
   * r0, the first radius of the radius estimation, in normalized units (data units
   * divided by the cloud's standard deviation). Default 1e-6, at least 0.
   */
  vtkSetClampMacro(InitialRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(InitialRadius, double);
  ///@}

  ///@{
  /**
   * The step of the arithmetic radius search, in normalized units. Default 0.1,
   * range 1e-9 and up. A larger step rounds the radius up more coarsely.
   */
  vtkSetClampMacro(RadiusStep, double, 1e-9, VTK_DOUBLE_MAX);
  vtkGetMacro(RadiusStep, double);
  ///@}

  ///@{
  /**
   * A fixed search radius in data units; when > 0 it replaces the estimation.
   * Default 0 (estimate), at least 0.
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * A point with fewer than this many neighbours within the radius (itself
   * included) is an outlier. Default 3, at least 0 (0 and 1 flag nothing).
   */
  vtkSetClampMacro(OutlierThreshold, int, 0, VTK_INT_MAX);
  vtkGetMacro(OutlierThreshold, int);
  ///@}

  ///@{
  /**
   * Drop outliers from the output (on, the default) or pass them through unmoved.
   */
  vtkSetMacro(RemoveOutliers, bool);
  vtkGetMacro(RemoveOutliers, bool);
  vtkBooleanMacro(RemoveOutliers, bool);
  ///@}

  /// Values of MappingMode.
  enum MappingModes
  {
    DISTANCE = 0,     ///< the paper: neighbours laid out by distance rank
    TANGENT_PLANE = 1 ///< neighbours laid out by tangent-plane position, motion along the normal
  };

  ///@{
  /**
   * How the neighbours fill the mapping matrix (Documentation/Algorithm.md).
   * TANGENT_PLANE (the default) places them by their position in the local tangent
   * plane and moves the point along the local normal only, so points do not drift
   * along the surface and clump. DISTANCE is the paper's method, bit for bit: by
   * distance rank along the spiral, the point moving to the convolved position.
   */
  vtkSetClampMacro(MappingMode, int, DISTANCE, TANGENT_PLANE);
  vtkGetMacro(MappingMode, int);
  void SetMappingModeToDistance() { this->SetMappingMode(DISTANCE); }
  void SetMappingModeToTangentPlane() { this->SetMappingMode(TANGENT_PLANE); }
  const char* GetMappingModeAsString();
  ///@}

  ///@{
  /**
   * TANGENT_PLANE mapping only: keep sharp edges (Documentation/FeaturePreserving.md).
   * Each pass takes the plain mode's plane normal of every point, filters the normals
   * bilaterally (3 rounds, neighbours' normals weighted by a Gaussian of width 20
   * degrees on 1 - |cos| of their angle), then moves each point whose neighbourhood
   * holds a normal more than 20 degrees from its own along its normal by the mean of
   * its offsets to its same-face neighbours' tangent planes; the other points move as
   * in the plain mode, so creases keep their edge at some cost in time (measured in
   * Documentation/FeaturePreserving.md). Default off; ignored in the DISTANCE mode.
   */
  vtkSetMacro(FeaturePreserving, bool);
  vtkGetMacro(FeaturePreserving, bool);
  vtkBooleanMacro(FeaturePreserving, bool);
  ///@}

  ///@{
  /**
   * FeaturePreserving: the crease angle, in degrees (default 20, clamped to [1, 89]).
   * Neighbours whose normal is more than this from a point's own are on another face;
   * it is also the width of the normals' bilateral weight. Lower it for shallow
   * creases, raise it for very noisy clouds, whose normals scatter more.
   */
  vtkSetClampMacro(FeatureAngle, double, 1.0, 89.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  /// Values of OutlierMode.
  enum OutlierModes
  {
    NEIGHBOR_COUNT = 0, ///< the paper: fewer than OutlierThreshold neighbours within the radius
    STATISTICAL = 1     ///< mean neighbour distance beyond OutlierDeviations standard deviations
  };

  ///@{
  /**
   * How outliers are found. NEIGHBOR_COUNT (the default, the paper): fewer than
   * OutlierThreshold neighbours within the radius. STATISTICAL: a mean distance to
   * the k nearest neighbours more than OutlierDeviations standard deviations above
   * the cloud's mean (Documentation/Algorithm.md); it also catches outliers close
   * to a compact object, which the density radius is too wide to isolate.
   */
  vtkSetClampMacro(OutlierMode, int, NEIGHBOR_COUNT, STATISTICAL);
  vtkGetMacro(OutlierMode, int);
  void SetOutlierModeToNeighborCount() { this->SetOutlierMode(NEIGHBOR_COUNT); }
  void SetOutlierModeToStatistical() { this->SetOutlierMode(STATISTICAL); }
  const char* GetOutlierModeAsString();
  ///@}

  ///@{
  /**
   * STATISTICAL outlier mode only: how many standard deviations above the mean a
   * point's mean neighbour distance may lie. Default 3, range 0 to 1e6. A smaller
   * value removes more points.
   */
  vtkSetClampMacro(OutlierDeviations, double, 0.0, 1e6);
  vtkGetMacro(OutlierDeviations, double);
  ///@}

  /// The NumberOfIterations that lets the filter decide (the default).
  static constexpr int AUTOMATIC_ITERATIONS = -1;

  ///@{
  /**
   * How many smoothing passes run, each on the previous result: 0 to 1000, or
   * AUTOMATIC_ITERATIONS (-1, the default). Automatic: the filter estimates the noise
   * (GetEstimatedNoise()) and makes passes until the points have moved, in RMS, by 0.85
   * of that from the input, the last pass taken only in the share that reaches it, at
   * most 30 (Documentation/Algorithm.md, "Automatic iterations"); a clean cloud, or one
   * too small to fit (no sampled point with 12 neighbours within the radius), is not
   * moved. The paper's method is the DISTANCE mapping with 1 pass (its figures use 4).
   */
  vtkSetClampMacro(NumberOfIterations, int, AUTOMATIC_ITERATIONS, 1000);
  vtkGetMacro(NumberOfIterations, int);
  void SetNumberOfIterationsToAutomatic() { this->SetNumberOfIterations(AUTOMATIC_ITERATIONS); }
  ///@}

  ///@{
  /**
   * Add the point-data array "Normals" (the active normals; float or double like the
   * output points) and "Curvature" (float): the unit normal and the surface variation
   * lambda_3 / (lambda_1 + lambda_2 + lambda_3) of each output point's neighbourhood
   * in the output cloud (Documentation/Normals.md). Default off. With
   * NumberOfIterations 0 the filter is a normal estimator.
   */
  vtkSetMacro(ComputeNormals, bool);
  vtkGetMacro(ComputeNormals, bool);
  vtkBooleanMacro(ComputeNormals, bool);
  ///@}

  /// Values of NormalOrientationMode.
  enum NormalOrientationModes
  {
    NONE = 0,      ///< a local sign rule: the largest-magnitude component positive
    VIEWPOINT = 1, ///< every normal faces Viewpoint
    CONSISTENT = 2 ///< neighbours agree (minimum spanning tree), outward per connected part
  };

  ///@{
  /**
   * How the normals are signed (ComputeNormals only; Documentation/Normals.md).
   * NONE (the default): the component of largest magnitude is positive. VIEWPOINT:
   * n . (Viewpoint - p) >= 0, as for a range scan seen from its scanner (see
   * UseScannerPosition). CONSISTENT: propagated over the neighbour graph so that
   * neighbours agree, each connected part signed so that its normals' flux about its
   * centroid is positive (outward on a closed surface); a warning names the points of
   * parts that look open; serial runs only.
   */
  vtkSetClampMacro(NormalOrientationMode, int, NONE, CONSISTENT);
  vtkGetMacro(NormalOrientationMode, int);
  void SetNormalOrientationModeToNone() { this->SetNormalOrientationMode(NONE); }
  void SetNormalOrientationModeToViewpoint() { this->SetNormalOrientationMode(VIEWPOINT); }
  void SetNormalOrientationModeToConsistent() { this->SetNormalOrientationMode(CONSISTENT); }
  const char* GetNormalOrientationModeAsString();
  ///@}

  ///@{
  /**
   * The point the normals face in the VIEWPOINT orientation mode, in data units (a
   * range scan's scanner position). Default (0, 0, 0).
   */
  vtkSetVector3Macro(Viewpoint, double);
  vtkGetVector3Macro(Viewpoint, double);
  ///@}

  ///@{
  /**
   * In the VIEWPOINT mode, face the scanner position the input carries rather than
   * Viewpoint: a 3-component point-data array "ScannerPosition" (each point faces its
   * own scanner, as a cloud merged from several scans needs), else a 3-component
   * field-data array "ScannerPosition" (the PCD reader makes it from a file's VIEWPOINT).
   * Without either, Viewpoint. Default on.
   */
  vtkSetMacro(UseScannerPosition, bool);
  vtkGetMacro(UseScannerPosition, bool);
  vtkBooleanMacro(UseScannerPosition, bool);
  ///@}

  /**
   * What the last execution's VIEWPOINT normals faced: "point data ScannerPosition",
   * "field data ScannerPosition" or "Viewpoint"; "" when no normals were oriented to
   * a viewpoint.
   */
  const char* GetUsedViewpoint() const { return this->UsedViewpoint; }

  ///@{
  /**
   * Add the point-data array "RBFKNNDisplacement": output position minus input
   * position, in data units (float or double like the output points; exactly 0 for
   * points no pass moved). Default off.
   */
  vtkSetMacro(ComputeDisplacement, bool);
  vtkGetMacro(ComputeDisplacement, bool);
  vtkBooleanMacro(ComputeDisplacement, bool);
  ///@}

  ///@{
  /**
   * Add the point-data array "RBFKNNOutlier" (vtkUnsignedCharArray): 1 for a point
   * judged an outlier in at least one pass, 0 otherwise. Meant for RemoveOutliers off
   * (outliers shown or thresholded instead of dropped); with RemoveOutliers on the
   * outliers are gone and the kept points read 0. Default off.
   */
  vtkSetMacro(ComputeOutlierFlags, bool);
  vtkGetMacro(ComputeOutlierFlags, bool);
  vtkBooleanMacro(ComputeOutlierFlags, bool);
  ///@}

  /**
   * The search radius of the last execution, in data units (also in the output's
   * field data "RBFKNNRadius"). 0 before the first execution.
   */
  double GetComputedRadius() const { return this->ComputedRadius; }

  /**
   * Automatic iterations: the standard deviation of the noise the last execution
   * estimated, in data units (also field data "RBFKNNEstimatedNoise"); 0 otherwise.
   */
  double GetEstimatedNoise() const { return this->EstimatedNoise; }

  /**
   * The passes the last execution made (also field data "RBFKNNIterations" with the
   * automatic iterations): fractional when the last one was taken in part, 0 when the
   * points were not moved.
   */
  double GetIterationsDone() const { return this->IterationsDone; }

  /**
   * The side m of the mapping matrix for k neighbours: the smallest odd m with
   * m*m >= k.
   */
  static int GetMappingMatrixSide(int numberOfNeighbors);

protected:
  vtkRBFKNNSmoothFilter();
  ~vtkRBFKNNSmoothFilter() override;

  int Execute(vtkPointSet* input, vtkPolyData* output) override;

private:
  vtkRBFKNNSmoothFilter(const vtkRBFKNNSmoothFilter&) = delete;
  void operator=(const vtkRBFKNNSmoothFilter&) = delete;

  int NumberOfNeighbors = 25;
  int KernelSize = 5;
  double SigmaScale = 1.0;
  double InitialRadius = 1e-6;
  double RadiusStep = 0.1;
  double Radius = 0.0;
  int OutlierThreshold = 3;
  bool RemoveOutliers = true;
  int NumberOfIterations = AUTOMATIC_ITERATIONS;
  int MappingMode = TANGENT_PLANE;
  bool FeaturePreserving = false;
  double FeatureAngle = 20.0;
  int OutlierMode = NEIGHBOR_COUNT;
  double OutlierDeviations = 3.0;
  bool ComputeNormals = false;
  int NormalOrientationMode = NONE;
  double Viewpoint[3] = { 0.0, 0.0, 0.0 };
  bool UseScannerPosition = true;
  const char* UsedViewpoint = "";
  bool ComputeDisplacement = false;
  bool ComputeOutlierFlags = false;

  double ComputedRadius = 0.0;
  double EstimatedNoise = 0.0;
  double IterationsDone = 0.0;
};

#endif
