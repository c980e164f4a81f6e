// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGridDecimatePoints
 * @brief   decimate a point cloud on a semi-rigid grid with k-nearest-neighbour support
 *
 * vtkGridDecimatePoints implements the decimation of R. Morales, Y. Wang, Z. Zhang,
 * "Unstructured Point Cloud Surface Denoising and Decimation Using Distance RBF
 * K-Nearest Neighbor Kernel" (section 4), as fixed by the project's ALGORITHM.md.
 * A regular grid of (u+1) x (v+1) x (w+1) nodes spans the cloud's bounding box; each
 * node gathers its support set L = NNSearch(node, k, r), the up-to-k points nearest
 * to it within r, and a node with at least MinimumSupport of them yields one output
 * point, the mean of L (Eq. 7).
 *
 * 1. p_min = the per-axis minimum of the points, range = max - min, spacing
 *    h = (range_x / u, range_y / v, range_z / w) (Eq. 6) for GridResolution (u, v, w).
 * 2. r = |h| / 3 (section 4.1); or Radius when Radius > 0; or, with
 *    RadiusMode = DENSITY_RADIUS, the density radius of vtkRBFKNNSmoothFilter computed
 *    on the input (the paper's "or (r_min)": the distance from the point nearest the
 *    mean to its k-th neighbour, rounded up on the search InitialRadius +
 *    j * RadiusStep in units of the cloud's standard deviation).
 * 3. Nodes p_min + h * (i, j, l), both ends of each axis included. An axis whose
 *    range is 0 has the single index 0 (all points equal: one node, one point).
 * 4. NNSearch(node, k, r): distances <= r, nearest first, ties by point id.
 * 5. Output order: ascending node id i + c_x (j + c_y l), c_a being the node count
 *    of axis a (u+1, or 1 on an axis of range 0). Deterministic for any thread count.
 *
 * Sparse by construction: the candidate nodes are enumerated from the points (per
 * axis, the node indices within r of each point), so neither time nor memory grows
 * with the number of empty nodes; a 2000^3 grid is fine. Node counts are computed in
 * 64 bits, and a resolution whose node count overflows them is an error.
 *
 * Point data. Every array of the input survives, reduced over each node's L:
 * - floating-point arrays (float, double): the mean, accumulated in double;
 * - the array set as the normals: the mean, re-normalized (zero stays zero);
 * - single-component integer arrays (classification, segment labels): the most
 *   frequent value of L, ties to the smallest;
 * - multi-component integer arrays (RGB colours): the mean rounded to the nearest
 *   integer (halves away from zero);
 * - other arrays (strings, variants): the value of the nearest support point.
 * Added: point data "SupportCount" (vtkIntArray, |L|); field data
 * "GridDecimateRadius" (r in data units) and "GridSpacing" (h, 3 components).
 *
 * Input: any vtkPointSet; points with a NaN or infinite coordinate are skipped with
 * a warning (their point data stays with them). Errors, with an empty output: a node
 * count that overflows 64 bits, a box whose squared extent overflows a double
 * (coordinates beyond about 1e154), a radius whose candidate nodes would number
 * more than 2^27. Progress and abort checks come only from the calling thread,
 * between slabs of the node pass; an abort request stops it at the next slab and
 * leaves an empty output. Output: vtkPolyData with one vertex cell per point; points float or
 * double as OutputPointsPrecision says (DEFAULT_PRECISION: float for float input,
 * double otherwise). Distances and means are computed in double, relative to p_min.
 *
 * Neighbour search. While the locator is the filter's own default (a
 * vtkKdTreePointLocator) or null, the filter needs no search structure: it bins every
 * point to the nodes within r of it, with its exact distance, and one sort of the
 * (node, distance, point id) triples makes each node's run its support set in
 * NNSearch order. Set a locator (SetLocator) and the candidate nodes query NNSearch
 * through it instead, as a prototype: the filter builds its own instance of that
 * class and never reconfigures the one set. Both paths compute every distance the
 * same way and give the same output, bit for bit (tested).
 *
 * Where the points' boxes overlap massively (over 32 nodes a point on average: a
 * dense cluster on an anisotropic grid, a large Radius), the candidate nodes come
 * from the occupied grid cells instead, and are queried through the locator (the
 * default kd-tree when none is set): same output, cost bounded by the nodes, not by
 * points times nodes. Exact duplicates count once in the search. See
 * GetNumberOfCandidatesExamined() and Documentation/Robustness.md.
 *
 * Distributed runs (pvbatch or pvserver under mpirun; see SetController): with
 * several MPI processes each rank's input is its piece of one cloud. The bounds, and
 * so the grid, and the radius are reduced over all ranks; every rank receives the
 * other ranks' points (with their point data) within 2r of its own, and a node is
 * computed by the one rank that holds the first point of its support set (its
 * nearest, ties to the smallest global id): that point lies within r of the node,
 * so the node's whole support set is within 2r of the rank's points. Each node thus
 * comes out once, on one rank, as in serial; each rank's output is in node order.
 *
 * @warning
 * This class is threaded with vtkSMPTools over the candidate nodes. Like
 * vtkRBFKNNSmoothFilter, it runs on a parallel backend when VTK's active one is the
 * default Sequential and VTK_SMP_BACKEND_IN_USE is unset; the output is
 * bit-identical for any thread count and backend.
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

  ///@{
  /**
   * T = (u, v, w), the number of grid intervals per axis; each at least 1 (smaller
   * values are clamped to 1). Default 50 50 50. A finer grid keeps more points.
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

protected:
  vtkGridDecimatePoints();
  ~vtkGridDecimatePoints() override;

  int Execute(vtkPointSet* input, vtkPolyData* output) override;

private:
  vtkGridDecimatePoints(const vtkGridDecimatePoints&) = delete;
  void operator=(const vtkGridDecimatePoints&) = delete;

  int GridResolution[3] = { 50, 50, 50 };
  int NumberOfNeighbors = 25;
  int RadiusMode = GRID_RADIUS;
  double Radius = 0.0;
  double InitialRadius = 1e-6;
  double RadiusStep = 0.1;
  int MinimumSupport = 1;
  int SearchStrategy = BINNING;

  double ComputedRadius = 0.0;
  double ComputedSpacing[3] = { 0.0, 0.0, 0.0 };

  class vtkInternals; // buffers reused from one execution to the next
  std::unique_ptr<vtkInternals> Internals;
};

#endif
