// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothNormals.h
 * @brief The normals of vtkRBFKNNSmoothFilter's ComputeNormals: one neighbourhood's
 * plane (normal and surface variation, with the fallback where the plane is
 * undefined), the sign rules of NONE and VIEWPOINT, and the CONSISTENT orientation
 * over the neighbour graph.
 *
 * Documentation/Normals.md gives the user-facing account; the class documentation of
 * vtkRBFKNNSmoothFilter the definitions. In short:
 * - the plane: C = sum_j (n_j - c)(n_j - c)^T over the neighbourhood (c its mean),
 *   lambda_1 >= lambda_2 >= lambda_3 its eigenvalues, the normal the eigenvector of
 *   lambda_3, the curvature lambda_3 / (lambda_1 + lambda_2 + lambda_3);
 * - undefined plane (the TangentBasis() test: fewer than 3 members, all at one place,
 *   C a multiple of the identity, or lambda_2 <= 1e-12 lambda_1): members on a line
 *   get the unit normal d x e / |d x e|, d the line's direction and e the coordinate
 *   axis least aligned with it; otherwise (one place, isotropic) the normal is
 *   (0, 0, 1). Curvature 0, or 1/3 for an isotropic neighbourhood;
 * - NONE: the sign that makes the largest-magnitude component positive (the first
 *   of equal ones);
 * - CONSISTENT: a minimum spanning tree of the neighbour graph (each point joined to
 *   the nearest OrientationGraphDegree members of its neighbourhood) with the weights
 *   1 - |n_i . n_j| (Hoppe et al. 1992), grown by Prim's algorithm from the smallest
 *   index of each connected part, every normal flipped to agree with its parent's;
 *   then each part's sign chosen so that the flux sum_i (p_i - c) . n_i about the
 *   part's centroid c is positive (on a closed surface, three times the enclosed
 *   volume over the area a point stands for: every point votes).
 */
#ifndef rbfknnSmoothNormals_h
#define rbfknnSmoothNormals_h

#include "vtkType.h"

#include <cmath>

namespace rbfknn
{
namespace detail
{

/**
 * The unit normal n and the surface variation of a neighbourhood of `count` members
 * with covariance `cov` (see the file documentation, fallback included). Returns
 * false where the plane is undefined and the fallback was used.
 */
bool PlaneNormal(const double cov[3][3], int count, double n[3], double& curvature);

/// NONE's sign rule on one normal, in place: the largest |component| positive.
template <typename T>
inline void ApplySignRule(T* n)
{
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(n[a]) > std::abs(n[axis]))
    {
      axis = a;
    }
  }
  if (n[axis] < 0)
  {
    n[0] = -n[0];
    n[1] = -n[1];
    n[2] = -n[2];
  }
}

/// CONSISTENT: the graph joins each point to the first this many members of its
/// neighbourhood (all of them when k is smaller), the point itself being the first.
constexpr int OrientationGraphDegree = 10;

/**
 * CONSISTENT orientation of the unit normals `normals` (3 a vertex, flipped in place)
 * of the points `xyz` (3 a vertex), over the graph in which vertex v is joined to
 * graph[v * stride + j] for j < degree[v] (and the edges made symmetric). `ids` gives
 * each vertex's point id (null: the vertex itself), which alone breaks ties and picks
 * the roots, so vertices may be stored in any order (a spatial one is faster) with the
 * same result. Serial and deterministic: no step depends on the order of the lists.
 */
/// What OrientConsistently() found of the parts it signed: the points of the parts that
/// look open (|mean normal| above OpenPartMeanNormal, among parts of at least
/// OpenPartMinimumShare of the points), where "outward" means little, and the largest
/// such mean normal.
struct OpenParts
{
  vtkIdType Points = 0;
  double MeanNormal = 0.0;
};

/// A closed surface sampled evenly has a mean normal near 0 (the integral of the normal
/// over a closed surface is zero), a plane 1, a single range scan about 0.75.
constexpr double OpenPartMeanNormal = 0.25;
constexpr double OpenPartMinimumShare = 0.01;

OpenParts OrientConsistently(const double* xyz, vtkIdType n, const vtkIdType* graph, int stride,
  const int* degree, const vtkIdType* ids, double* normals);

} // namespace detail
} // namespace rbfknn

#endif
