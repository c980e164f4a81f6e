// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGridDecimatePoints
 * @brief   decimate a point cloud on a semi-rigid grid with k-nearest-neighbour support
 *
 * vtkGridDecimatePoints implements the decimation of R. Morales, Y. Wang, Z. Zhang,
 * "Unstructured Point Cloud Surface Denoising and Decimation Using Distance RBF
 * K-Nearest Neighbor Kernel" (section 4). A regular grid of (u+1) x (v+1) x (w+1)
 * nodes spans the cloud's bounding box ((u, v, w) intervals, both ends of each axis
 * included); each node gathers its support set L = NNSearch(node, k, r), the
 * up-to-k points nearest to it within r, and a node with at least MinimumSupport of
 * them yields one output point, the mean of L (Eq. 7). Documentation/Algorithm.md
 * ("Decimation") is the exact definition; where the paper is open this class reads:
 * - r = |h| / 3 for the spacing h; or Radius when > 0; or, with RadiusMode
 *   DENSITY_RADIUS, the density radius of vtkRBFKNNSmoothFilter on the input;
 * - an axis of range 0 has one node index; all points equal give one point;
 * - output in ascending node id, ties in distance to the smaller point id.
 *
 * GridSizing chooses (u, v, w): RESOLUTION (the default) takes GridResolution;
 * SPACING takes Spacing, a cell size in data units, and makes vtkVoxelGrid's divisions
 * for that LeafSize (floor(range / Spacing), at least 1); TARGET_COUNT searches the
 * cubic spacings for the grid with the most output points at most
 * TargetNumberOfPoints. GetComputedGridResolution() reports the grid used.
 *
 * Only nodes with points within r are visited (they are enumerated from the points),
 * so time and memory do not grow with the empty nodes: a 2000^3 grid is fine. How the
 * support sets are found is SearchStrategy: BINNING (the default) bins each point to
 * the nodes within r of it, with no search structure; LOCATOR queries the locator
 * (SetLocator; a vtkKdTreePointLocator by default, used as a prototype and never
 * reconfigured). Both give the same output, bit for bit. BINNING queries the locator
 * only where the points' boxes overlap massively (a dense cluster, a large Radius),
 * from the occupied grid cells; it keeps its buffers (about 16 bytes per point-node
 * pair) for the next execution.
 *
 * Point data: every input array survives, reduced over L: floating-point arrays by
 * the mean, the normals by the re-normalized mean, single-component integer arrays
 * (labels) by the most frequent value (ties to the smallest), multi-component integer
 * arrays (colours) by the rounded mean, other arrays by the nearest point's value.
 * Added: point data "SupportCount" (|L|); field data "GridDecimateRadius" (r),
 * "GridSpacing" (h) and "GridResolution" (u, v, w), also GetComputedRadius(),
 * GetComputedSpacing() and GetComputedGridResolution().
 *
 * Input: any vtkPointSet (composite inputs block by block). Points with a NaN or
 * infinite coordinate are skipped with a warning. Errors, with an empty output: a node
 * count that overflows 64 bits, a box whose squared extent overflows a double, a
 * radius that would give over 2^27 candidate nodes (Documentation/Robustness.md); an
 * invalid GridSizing, Spacing or TargetNumberOfPoints in the mode that uses it.
 * Output: vtkPolyData with one vertex cell per point, float or double points as
 * OutputPointsPrecision says; distances and means are computed in double.
 *
 * Under MPI (SetController; the global controller by default) each node comes out
 * once, on one rank, as in serial (Documentation/Parallel.md). TARGET_COUNT is refused
 * on more than one rank.
 *
 * @warning
 * This class is threaded with vtkSMPTools over the points and the nodes, as
 * vtkRBFKNNPointCloudAlgorithm describes; the output is bit-identical for any thread
 * count and backend. Progress and abort checks run on the calling thread only.
 *
 * @sa
 * vtkRBFKNNSmoothFilter vtkVoxelGrid vtkQuadricClustering
 */
#ifndef vtkGridDecimatePoints_h
#define vtkGridDecimatePoints_h

#include "RBFKNNFiltersModule.h" // for export macro
#include "vtkRBFKNNPointCloudAlgorithm.h"

#include <memory> // for std::unique_ptr

class RBFKNNFILTERS_EXPORT vtkGridDecimatePoints : public vtkRBFKNNPointCloudAlgorithm
{
public:
  static vtkGridDecimatePoints* New();
  vtkTypeMacro(vtkGridDecimatePoints, vtkRBFKNNPointCloudAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How the grid resolution T is chosen.
  enum GridSizings
  {
    RESOLUTION = 0,  ///< T = GridResolution
    SPACING = 1,     ///< T from Spacing, in data units, as vtkVoxelGrid's LeafSize
    TARGET_COUNT = 2 ///< T searched for at most TargetNumberOfPoints output points
  };

  ///@{
  /**
   * RESOLUTION (the default), SPACING or TARGET_COUNT. Not clamped: another value is
   * an error at execution, with an empty output.
   */
  vtkSetMacro(GridSizing, int);
  vtkGetMacro(GridSizing, int);
  void SetGridSizingToResolution() { this->SetGridSizing(RESOLUTION); }
  void SetGridSizingToSpacing() { this->SetGridSizing(SPACING); }
  void SetGridSizingToTargetCount() { this->SetGridSizing(TARGET_COUNT); }
  const char* GetGridSizingAsString() const;
  ///@}

  ///@{
  /**
   * T = (u, v, w), the number of grid intervals per axis (GridSizing RESOLUTION); each
   * at least 1 (smaller values are clamped to 1). Default 50 50 50. A finer grid keeps
   * more points.
   */
  void SetGridResolution(int u, int v, int w);
  void SetGridResolution(const int resolution[3])
  {
    this->SetGridResolution(resolution[0], resolution[1], resolution[2]);
  }
  vtkGetVector3Macro(GridResolution, int);
  ///@}

  ///@{
  /**
   * The cell size S in data units per axis (GridSizing SPACING), like vtkVoxelGrid's
   * LeafSize: T_a = floor(range_a / S_a), at least 1, so the spacing used, range / T,
   * is at least S. Default 0 0 0; each component must be finite and > 0 in this mode
   * (else an error). A smaller spacing keeps more points.
   */
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  ///@}

  ///@{
  /**
   * N, the most output points (GridSizing TARGET_COUNT): the grid of cubic spacing with
   * the largest output count at most N (Documentation/Algorithm.md, the decimation).
   * Default 10000; at least 1 in this mode (else an error). N at or above what the finest
   * grids give (such as the input count) gives the finest useful grid.
   */
  vtkSetMacro(TargetNumberOfPoints, vtkIdType);
  vtkGetMacro(TargetNumberOfPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * k, the largest support set of a node. Default 25, at least 1. A larger k
   * averages more points into each output point.
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  /// How the support radius is chosen when Radius is 0.
  enum RadiusModes
  {
    GRID_RADIUS = 0,   ///< r = |h| / 3, the paper's r_bin
    DENSITY_RADIUS = 1 ///< the density radius r_min of vtkRBFKNNSmoothFilter
  };

  ///@{
  /**
   * GRID_RADIUS (the default): r = |h| / 3; DENSITY_RADIUS: the density radius
   * estimated on the input. Ignored when Radius > 0.
   */
  vtkSetClampMacro(RadiusMode, int, GRID_RADIUS, DENSITY_RADIUS);
  vtkGetMacro(RadiusMode, int);
  void SetRadiusModeToGridRadius() { this->SetRadiusMode(GRID_RADIUS); }
  void SetRadiusModeToDensityRadius() { this->SetRadiusMode(DENSITY_RADIUS); }
  ///@}

  ///@{
  /**
   * A fixed support radius in data units; when > 0 it overrides RadiusMode.
   * Default 0, at least 0. A larger radius lets each node gather farther points.
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * r0 and the step of the density radius search (DENSITY_RADIUS only), in units of
   * the cloud's standard deviation, as in vtkRBFKNNSmoothFilter. Defaults 1e-6 and
   * 0.1.
   */
  vtkSetClampMacro(InitialRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(InitialRadius, double);
  vtkSetClampMacro(RadiusStep, double, 1e-9, VTK_DOUBLE_MAX);
  vtkGetMacro(RadiusStep, double);
  ///@}

  ///@{
  /**
   * A node with fewer support points gives no output point. Default 1, at least 1.
   * A larger value drops nodes on sparse regions and stray points.
   */
  vtkSetClampMacro(MinimumSupport, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinimumSupport, int);
  ///@}

  /// How the support sets of the nodes are found.
  enum SearchStrategies
  {
    BINNING = 0, ///< bin every point to the nodes within r of it; no search structure
    LOCATOR = 1  ///< query NNSearch at each candidate node through the locator
  };

  ///@{
  /**
   * How each node's support set L is found; both strategies give the same output, bit
   * for bit (Documentation/Algorithm.md, the decimation). BINNING (the default) needs
   * no search structure: every point is binned to the nodes within r of it with its
   * exact distance, and each node keeps its k nearest; it ignores the locator except
   * where the points' boxes overlap massively (a dense cluster, a large Radius), where
   * the occupied cells give the candidate nodes and they query the locator instead.
   * LOCATOR: every candidate node queries NNSearch through a locator of the class of
   * GetLocator() (a vtkKdTreePointLocator by default, or when the locator is null),
   * built by the filter; the locator set is never reconfigured.
   */
  vtkSetClampMacro(SearchStrategy, int, BINNING, LOCATOR);
  vtkGetMacro(SearchStrategy, int);
  void SetSearchStrategyToBinning() { this->SetSearchStrategy(BINNING); }
  void SetSearchStrategyToLocator() { this->SetSearchStrategy(LOCATOR); }
  const char* GetSearchStrategyAsString() const;
  ///@}

  /// The support radius of the last execution in data units (0 before any).
  double GetComputedRadius() const { return this->ComputedRadius; }

  ///@{
  /// The grid spacing h of the last execution (0 0 0 before any).
  vtkGetVector3Macro(ComputedSpacing, double);
  ///@}

  ///@{
  /// The grid resolution T of the last execution, in every GridSizing (0 0 0 before
  /// any, or after an error); a flat axis has one node whatever its value.
  vtkGetVector3Macro(ComputedGridResolution, int);
  ///@}

protected:
  vtkGridDecimatePoints();
  ~vtkGridDecimatePoints() override;

  int Execute(vtkPointSet* input, vtkPolyData* output) override;

private:
  vtkGridDecimatePoints(const vtkGridDecimatePoints&) = delete;
  void operator=(const vtkGridDecimatePoints&) = delete;

  int GridSizing = RESOLUTION;
  int GridResolution[3] = { 50, 50, 50 };
  double Spacing[3] = { 0.0, 0.0, 0.0 };
  vtkIdType TargetNumberOfPoints = 10000;
  int NumberOfNeighbors = 25;
  int RadiusMode = GRID_RADIUS;
  double Radius = 0.0;
  double InitialRadius = 1e-6;
  double RadiusStep = 0.1;
  int MinimumSupport = 1;
  int SearchStrategy = BINNING;

  double ComputedRadius = 0.0;
  double ComputedSpacing[3] = { 0.0, 0.0, 0.0 };
  int ComputedGridResolution[3] = { 0, 0, 0 };

  bool ValidateSizing();

  class vtkInternals; // buffers reused from one execution to the next
  std::unique_ptr<vtkInternals> Internals;
};

#endif
