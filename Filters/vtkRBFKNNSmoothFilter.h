// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkRBFKNNSmoothFilter
 * @brief   denoise a point cloud with the distance RBF k-nearest-neighbour kernel
 *
 * vtkRBFKNNSmoothFilter implements the denoising of R. Morales, Y. Wang, Z. Zhang,
 * "Unstructured Point Cloud Surface Denoising and Decimation Using Distance RBF
 * K-Nearest Neighbor Kernel" (sections 3.1-3.3), as fixed by the project's
 * ALGORITHM.md. For each point p_i the filter gathers N_i = NNSearch(p_i, k, r), the
 * up-to-k points within distance r of p_i (p_i included), nearest first; lays them
 * into an m x m "mapping matrix" (m the smallest odd integer with m*m >= k) along a
 * square spiral, nearest in the centre; and replaces p_i with the centre of the
 * matrix convolved with a normalized g x g Gaussian (g = KernelSize).
 *
 * The steps, with the paper's ambiguities resolved (*interpretation* marks a reading
 * the paper does not force):
 * 1. Normalization. mu = mean of the points, s = sqrt((sd_x^2 + sd_y^2 + sd_z^2) / 3)
 *    with population standard deviations; the filter works on q = (p - mu) / s.
 *    *Interpretation*: one isotropic scale, not one per axis, so the filter commutes
 *    with translations, rotations and uniform scaling. When s == 0 (all points
 *    equal) the points are passed through.
 * 2. Radius, once, on the input of the first iteration. seed = the input point
 *    nearest to mu (*interpretation* of the paper's NNSearch(p_mean, k, r0): the mean
 *    snapped onto the cloud, so the radius measures the sampling density on the
 *    surface); d_k = distance from the seed to its k-th nearest point, the seed
 *    counted first (the farthest point when N < k); r_min = InitialRadius when
 *    d_k <= InitialRadius, else the first radius of the arithmetic search
 *    InitialRadius + j * RadiusStep that reaches d_k. The radius is r = r_min * s in
 *    data units, or Radius when Radius > 0; GetComputedRadius() and the field data
 *    array "RBFKNNRadius" report it.
 * 3. Neighbourhood. N_i = NNSearch(p_i, k, r): distances <= r (inclusive), ties
 *    broken by increasing point id; k'_i = |N_i|. A point with
 *    k'_i < OutlierThreshold is an outlier: removed when RemoveOutliers is on,
 *    otherwise passed through unmoved.
 * 4. Mapping. N_i fills the m x m matrix (one plane per coordinate) in square-spiral
 *    order: the centre cell, then ring 1, ring 2, ...; ring j holds 8j cells visited
 *    clockwise from the cell straight above the centre (row -j, column 0): right
 *    along the top edge, down the right edge, left along the bottom, up the left
 *    edge, then right along the top edge back to (row -j, column -1); ring 1 is
 *    N, NE, E, SE, S, SW, W, NW. *Interpretation* of Remark 1: cells left over when
 *    k'_i < m*m hold the mean of N_i.
 * 5. Kernel. G(a, b) = exp(-(a^2 + b^2) / (2 sigma^2)) for a, b in
 *    [-(g-1)/2, (g-1)/2], sigma = SigmaScale * k'_i / k matrix cells, normalized to
 *    sum 1 (*interpretation* of Eq. 5's 1/MN: a constant matrix convolves to
 *    itself). Only the centre of the convolution is needed: p'_i = sum of
 *    G(a, b) M(centre + a, centre + b). The g x g window covers exactly the first
 *    g*g spiral cells, so the filter precomputes one weight per distance rank (and
 *    one for the mean padding) for each k' and never builds the matrix; the tests
 *    check this against the literal matrix-and-convolution form to 1e-12.
 *    KernelSize must be odd and at most m: an even value is lowered to the odd one
 *    below it, a larger one to m (with a warning).
 * 6. Iterations. Steps 3-5 repeat NumberOfIterations times, each on the previous
 *    iteration's points, with the locator rebuilt and r kept from step 2. Outliers
 *    removed in one iteration are gone from the next. NumberOfIterations = 0 moves
 *    and removes nothing, but still counts the neighbourhoods.
 *
 * Beyond the paper, two options (their defaults are the paper's method, bit for bit):
 *
 * MappingMode TANGENT_PLANE (the paper's conclusion: "use tangent plane approximation
 * to modify the tensor M, taking the direction as well as the distance to derive the
 * mapping"). The Distance mode's weighted average also slides points along the
 * surface, so they clump and leave gaps; this mode moves each point along its local
 * normal only. For p_i with neighbourhood N_i (step 3, n_j its members):
 * - the plane: c = the mean of N_i, C = sum_j (n_j - c)(n_j - c)^T; its principal
 *   axes by decreasing eigenvalue lambda_1 >= lambda_2 >= lambda_3 are t1, t2 and the
 *   normal n (*interpretation*: all members weigh the same; with the step-5 rank
 *   weights the plane of a noisy point leans towards the point itself, and the
 *   quality benchmark's RMS got 1.05-1.3x worse);
 * - the mapping: each member's tangent coordinates u_j = (n_j - p_i).t1,
 *   v_j = (n_j - p_i).t2 and height h_j = (n_j - p_i).n; with rho = the distance of
 *   the farthest member and cell = 2 rho / m, it lands in matrix cell
 *   (row, column) = (clamp(floor(v_j / cell + 1/2)), clamp(floor(u_j / cell + 1/2)))
 *   from the centre, clamp limiting to [-(m-1)/2, (m-1)/2]. p_i is in the centre cell.
 *   A cell holds the mean height of its members; an empty cell the mean height of
 *   N_i (Remark 1's padding, as in step 4);
 * - the kernel: the g x g Gaussian G of step 5 with sigma = SigmaScale cells (not
 *   scaled by k'/k: the cells already scale with the neighbourhood), corrected to a
 *   zero second moment, G'(a, b) = G(a, b) (mu2 - mu1 R) / (mu2 - mu1^2) with
 *   R = a^2 + b^2, mu1 = sum G R and mu2 = sum G R^2. The centre of the height
 *   matrix convolved with G' is the constant term of the weighted least-squares fit
 *   of A + Q R to the heights, so a paraboloid's apex is kept: a plain Gaussian would
 *   shrink curved surfaces a little more at every pass (the RMS of 8 passes was
 *   1.5x that of 4);
 * - p'_i = p_i + h' n, h' the convolved height.
 * The plane is undefined, and the point is not moved, when k'_i < 3, when the
 * members are all at one place or spread isotropically (C a multiple of the
 * identity), or when lambda_2 <= 1e-12 lambda_1 (all on a line, where every height
 * over any normal of the line is 0 anyway). G' is symmetric under mirroring and
 * swapping the axes, so the sign and order of t1 and t2 do not matter, only the axis
 * of t1; where lambda_1 and lambda_2 are nearly equal that axis, and so the cells,
 * are ill-determined, and a rotated input can land a member in a neighbouring cell.
 * Exact planes stay planes. The principal axes are computed in closed form
 * (rbfknnTangentFrame.h); the tests check the mode against a literal version built on
 * vtkMath::Jacobi.
 *
 * OutlierMode STATISTICAL replaces the neighbour-count rule (OutlierThreshold is
 * then unused) with the rule of vtkStatisticalOutlierRemoval, computed from the first
 * pass's neighbourhoods (no second search): with K = min(k, number of points),
 * d_i = the mean distance from p_i to its K - 1 nearest other points, where a point
 * beyond the search radius r counts as r (*interpretation*: the censoring keeps
 * the far outliers from inflating the standard deviation and hiding the near ones):
 * d_i = (sum of |n_j - p_i| over N_i + (K - k'_i) r) / (K - 1). p_i is an outlier
 * when d_i > mean(d) + OutlierDeviations * sd(d), mean and population standard
 * deviation over all the input's points (summed serially in point order, so the
 * decision is the same for any thread count). The decision is taken once, on the
 * input: later passes only smooth (*interpretation*: testing again after each pass
 * would trim the tail of the true points' distribution every time; measured on the
 * quality benchmark, 0.5-1.1% of the true points with four passes instead of
 * 0.0-0.1%). Outliers are removed or passed through unmoved as RemoveOutliers says;
 * with one point (K = 1) nothing is flagged.
 *
 * ComputeNormals (off by default; Documentation/Normals.md gives the full account)
 * adds point data "Normals" (the active normals, float or double like the output
 * points) and "Curvature" (float). After the last pass and the outlier removal, one
 * closing neighbour pass takes, for every output point p_i, N_i = NNSearch(p_i, k, r)
 * in the output cloud (same k, same r; the halo under MPI); its covariance about its
 * mean C = sum_j (n_j - c)(n_j - c)^T, with eigenvalues lambda_1 >= lambda_2 >=
 * lambda_3, gives the normal (the eigenvector of lambda_3, in the closed form of the
 * TANGENT_PLANE mode) and the curvature lambda_3 / (lambda_1 + lambda_2 + lambda_3)
 * (0 on a plane, 1/3 at most). So the normal describes the points the filter returns,
 * in either mapping mode, and NumberOfIterations 0 makes the filter a normal
 * estimator of its input. Where the plane is undefined (the TANGENT_PLANE test: fewer
 * than 3 members, all at one place, C a multiple of the identity, lambda_2 <=
 * 1e-12 lambda_1) the normal is a defined unit vector, never NaN: for members on a line
 * (two distinct members included), d x e / |d x e|, d the line's direction and e the
 * coordinate axis least aligned with it; otherwise (0, 0, 1). Their curvature is 0, or
 * 1/3 when isotropic. The sign, by NormalOrientationMode:
 * - NONE: the component of largest magnitude is positive (the first of equal ones);
 * - VIEWPOINT: n . (Viewpoint - p) >= 0, tested on the stored (float or double)
 *   values, so a check of the output holds on every point; NONE's rule where it is 0;
 * - CONSISTENT (in the spirit of Hoppe et al. 1992): a minimum spanning tree of the
 *   graph joining each point to the 10 nearest members of N_i (itself included;
 *   symmetric), weights 1 - |n_i . n_j|, grown by Prim's algorithm from the smallest
 *   point id of each connected part, each normal flipped to agree with its parent's;
 *   then each part flipped so that the normal at its point farthest from the part's
 *   centroid points away from it (outward on closed surfaces). O(n k log n), serial,
 *   with ties broken by point id: the same for any thread count. Under MPI with more
 *   than one rank it is refused with an error (and an empty output): the tree needs
 *   the whole graph. NONE and VIEWPOINT are exact under MPI: each rank's normals are
 *   those of its points in the serial run, with the same signs, to about 1e-13 (the
 *   coordinates already differ by the rounding of the distributed frame's sums).
 * vtkGridDecimatePoints averages "Normals" and re-normalizes them, which keeps
 * oriented normals (VIEWPOINT, CONSISTENT) on their side; NONE's may cancel.
 *
 * Diagnostics, each off by default: ComputeDisplacement adds "RBFKNNDisplacement"
 * (output minus input position, data units, float or double like the points; 0 for
 * points no pass moved); ComputeOutlierFlags adds "RBFKNNOutlier" (vtkUnsignedCharArray,
 * 1 for a point judged an outlier in at least one pass): with RemoveOutliers off the
 * outliers can be shown or thresholded instead of dropped (with it on, the kept
 * points all read 0).
 *
 * Input: any vtkPointSet. Points with a NaN or infinite coordinate are skipped with
 * a warning: they take no part in any step and are left out of the output, like
 * removed outliers. An input that is not a vtkPointSet is refused by the pipeline
 * with an error; so is (by this filter, with an empty output) a cloud whose variance
 * overflows a double (coordinates beyond about 1e154). An empty input gives an empty
 * output. Progress events and abort checks come only from the thread that called
 * the filter, between slabs of at most 1/32 of a pass, never from a worker thread,
 * so a Python observer is safe. An abort request (vtkAlgorithm::SetAbortExecute,
 * e.g. from a progress observer) stops the pass at the next slab and leaves an
 * empty output.
 *
 * Output (vtkPolyData): the smoothed points in input order, removed points left
 * out, one vertex cell per point. When the input is a vtkPolyData with lines, polys
 * or strips, those cells are kept with remapped point ids, and a cell that uses a
 * removed point is dropped; the input's own vertex cells and all cell data are
 * replaced by the vertex cells. Point data of the kept points is copied unchanged
 * (input normals are not recomputed; ComputeNormals replaces them). Added arrays:
 * point data "RBFKNNNeighborCount" (vtkIntArray, k'_i of the last iteration), field
 * data "RBFKNNRadius" (r in data units). Points are float or double as OutputPointsPrecision says
 * (DEFAULT_PRECISION: float for float input, double otherwise); all arithmetic is
 * in double, on the normalized coordinates, so clouds far from the origin keep
 * their precision.
 *
 * Neighbour search goes through the locator (SetLocator, a vtkKdTreePointLocator
 * by default). The filter builds a locator of the same class on its own
 * normalized copy of the points, so the one you set is only a prototype and is
 * never reconfigured; it must answer FindPointsWithinRadius concurrently once
 * built, as vtkKdTreePointLocator and vtkStaticPointLocator do. The query itself
 * recomputes every distance in double, so the result does not depend on the
 * locator's precision.
 *
 * The search's cost is bounded by its answer, whatever the input: exact duplicates
 * are found once (a position with 10^5 copies costs like one with k), and the first
 * radius of each query is bounded from the previous query and from the points near
 * it in a spatial order, so a tiny cluster beside a sparse surface or one far point
 * does not make every query gather the whole cluster. GetNumberOfCandidatesExamined()
 * measures it; Documentation/Robustness.md has the account.
 *
 * Distributed runs (pvbatch or pvserver under mpirun; see SetController): with
 * several MPI processes each rank's input is its piece of one cloud, and its output
 * is exactly that piece's share of the serial result. The frame (step 1) and the
 * radius (step 2) are reduced over all ranks; before each pass every rank receives
 * the other ranks' points within r of its own (a halo), so each of its points finds
 * the neighbourhood it would find in serial; the STATISTICAL mean and deviation are
 * reduced too. Global point ids (a rank's points follow those of the ranks before it,
 * as a reader's pieces do) break distance ties as in serial. Sums over ranks round
 * differently from the serial ones: the results agree to about 1e-15.
 *
 * @warning
 * This class is threaded with vtkSMPTools over the points. When VTK's active
 * backend is the default Sequential one and VTK_SMP_BACKEND_IN_USE is unset (as on
 * Debian's ParaView), the filter runs on a parallel backend that VTK was built with
 * (STDThread there), on all cores or VTK_SMP_MAX_THREADS of them; a backend chosen
 * through the environment or vtkSMPTools::SetBackend() is used as is. Every output
 * value depends only on its own point's neighbourhood, so the output is
 * bit-identical for any thread count and backend.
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
   * g, the side of the Gaussian mask in matrix cells: odd, from 1 to m (see the
   * class documentation for other values). Default 5, range 1 to 99. A larger
   * mask reaches farther neighbours.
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
   * How the neighbours fill the mapping matrix (see the class documentation).
   * DISTANCE (the default) is the paper's method: by distance rank along the spiral,
   * the point moving to the convolved position. TANGENT_PLANE places them by their
   * position in the local tangent plane and moves the point along the local normal
   * only, so points do not drift along the surface and clump.
   */
  vtkSetClampMacro(MappingMode, int, DISTANCE, TANGENT_PLANE);
  vtkGetMacro(MappingMode, int);
  void SetMappingModeToDistance() { this->SetMappingMode(DISTANCE); }
  void SetMappingModeToTangentPlane() { this->SetMappingMode(TANGENT_PLANE); }
  const char* GetMappingModeAsString();
  ///@}

  ///@{
  /**
   * TANGENT_PLANE mapping only: fit each point to its own face rather than across a
   * crease (Documentation/FeaturePreserving.md). The plane starts from the nearest
   * half of the neighbourhood; then, twice, every member is weighted by Tukey's
   * biweight of its distance to the plane (cutoff 3 robust standard deviations,
   * 1.4826 times the median distance) and the plane refitted, so that members across
   * a crease get little or no weight; the heights are the weighted ones. On the
   * quality benchmark (4 passes) it rounds edges less (about 0.9x the error near
   * them), for 0.99-1.08x the error overall and 1.1-1.5x the time. Default off;
   * ignored in the DISTANCE mode.
   */
  vtkSetMacro(FeaturePreserving, bool);
  vtkGetMacro(FeaturePreserving, bool);
  vtkBooleanMacro(FeaturePreserving, bool);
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
   * the cloud's mean (see the class documentation); it also catches outliers close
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

  ///@{
  /**
   * How many times steps 3-5 run, each on the previous result. Default 1 (the
   * paper's figures use 4), range 0 to 1000.
   */
  vtkSetClampMacro(NumberOfIterations, int, 0, 1000);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /**
   * Add the point-data array "Normals" (the active normals; float or double like the
   * output points) and "Curvature" (float): the unit normal and the surface variation
   * lambda_3 / (lambda_1 + lambda_2 + lambda_3) of each output point's neighbourhood
   * in the output cloud (see the class documentation). Default off. With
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
   * How the normals are signed (ComputeNormals only; see the class documentation).
   * NONE (the default): the component of largest magnitude is positive. VIEWPOINT:
   * n . (Viewpoint - p) >= 0, as for a range scan seen from its scanner. CONSISTENT:
   * propagated over the neighbour graph so that neighbours agree, each connected part
   * pointing outward at its point farthest from its centroid; serial runs only.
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
  int NumberOfIterations = 1;
  int MappingMode = DISTANCE;
  bool FeaturePreserving = false;
  int OutlierMode = NEIGHBOR_COUNT;
  double OutlierDeviations = 3.0;
  bool ComputeNormals = false;
  int NormalOrientationMode = NONE;
  double Viewpoint[3] = { 0.0, 0.0, 0.0 };
  bool ComputeDisplacement = false;
  bool ComputeOutlierFlags = false;

  double ComputedRadius = 0.0;
};

#endif
