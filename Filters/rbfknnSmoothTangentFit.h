// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothTangentFit.h
 * @brief The tangent-plane fit of a neighbourhood, for the smoothing's TANGENT_PLANE
 * mapping and its normals: the covariance about the mean (CenteredCovariance()), its
 * principal axes (TangentBasis()), and the move along the normal (TangentFit).
 *
 * TangentBasis() solves the 3 x 3 eigenproblem in closed form rather than by
 * vtkMath::Jacobi's iterations, since it runs once a point and a pass:
 * - the eigenvalues by the trigonometric solution of the characteristic cubic;
 * - the normal n (smallest eigenvalue lambda_3) as the longest cross product of two
 *   rows of C - lambda_3 I, accurate whenever lambda_3 is separated from lambda_2,
 *   the only case where the tangent plane is defined;
 * - t1 as the major axis of C restricted to the plane normal to n (a 2 x 2
 *   eigenproblem, angle = atan2(2 b, a - c) / 2), which stays well defined as
 *   lambda_1 approaches lambda_2; t2 = n x t1.
 * The eigenvalues returned, and the test for a line, are the Rayleigh quotients of
 * the axes, which stay accurate where the cubic's roots do not. An exactly planar
 * neighbourhood gives its exact normal (the cross product of two rows in the plane),
 * so planes stay planes to the last bit of the heights.
 */
#ifndef rbfknnSmoothTangentFit_h
#define rbfknnSmoothTangentFit_h

#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSmoothTangentMask.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rbfknn
{
namespace detail
{

/**
 * The covariance c of `count` points (3 doubles each, read as points + 3 * slot(j)),
 * taken about their mean, from their offsets from x (p_j - x, computed again where
 * read rather than stored, which costs less than the stores). The same arithmetic
 * for the smoothing and the normals.
 */
template <typename SlotOf>
inline void CenteredCovariance(
  const double* points, int count, SlotOf&& slotOf, const double x[3], double cov[3][3])
{
  double c[3] = { 0.0, 0.0, 0.0 };
  for (int j = 0; j < count; ++j)
  {
    const double* p = points + 3 * slotOf(j);
    for (int a = 0; a < 3; ++a)
    {
      c[a] += p[a] - x[a];
    }
  }
  for (double& ca : c)
  {
    ca /= count;
  }
  // Six sums in locals: an array of the centred offset makes the compiler store it
  // and load it back, a store-forwarding stall every member.
  double xx = 0.0, xy = 0.0, xz = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;
  for (int j = 0; j < count; ++j)
  {
    const double* p = points + 3 * slotOf(j);
    const double ex = (p[0] - x[0]) - c[0];
    const double ey = (p[1] - x[1]) - c[1];
    const double ez = (p[2] - x[2]) - c[2];
    xx += ex * ex;
    xy += ex * ey;
    xz += ex * ez;
    yy += ey * ey;
    yz += ey * ez;
    zz += ez * ez;
  }
  cov[0][0] = xx;
  cov[0][1] = cov[1][0] = xy;
  cov[0][2] = cov[2][0] = xz;
  cov[1][1] = yy;
  cov[1][2] = cov[2][1] = yz;
  cov[2][2] = zz;
}

/// The index of the longest of three vectors (the first of equal ones) and its
/// squared length.
inline int Longest(const double v[3][3], double& norm2)
{
  int best = 0;
  norm2 = vtkMath::Dot(v[0], v[0]);
  for (int k = 1; k < 3; ++k)
  {
    const double norm = vtkMath::Dot(v[k], v[k]);
    if (norm > norm2)
    {
      best = k;
      norm2 = norm;
    }
  }
  return best;
}

/**
 * The principal axes of the symmetric matrix c: lambda (decreasing), t1, t2 and the
 * normal n (orthonormal). False, with nothing else defined, when the plane is
 * undefined: lambda_1 <= 0 (all points at one place) or lambda_2 <= 1e-12 lambda_1
 * (all points on a line).
 */
inline bool TangentBasis(
  const double c[3][3], double lambda[3], double t1[3], double t2[3], double n[3])
{
  const double offDiagonal = c[0][1] * c[0][1] + c[0][2] * c[0][2] + c[1][2] * c[1][2];
  const double q = (c[0][0] + c[1][1] + c[2][2]) / 3.0;
  const double spread = (c[0][0] - q) * (c[0][0] - q) + (c[1][1] - q) * (c[1][1] - q) +
    (c[2][2] - q) * (c[2][2] - q) + 2.0 * offDiagonal;
  if (spread <= 0.0)
  {
    // A multiple of the identity: isotropic (no plane) or all points equal.
    return false;
  }
  const double p = std::sqrt(spread / 6.0);
  double b[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      b[i][j] = (c[i][j] - (i == j ? q : 0.0)) / p;
    }
  }
  const double det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
    b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
    b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
  const double phi = std::acos(std::max(-1.0, std::min(1.0, det / 2.0))) / 3.0;
  constexpr double third = 2.0943951023931954923; // 2 pi / 3
  lambda[0] = q + 2.0 * p * std::cos(phi);
  lambda[2] = q + 2.0 * p * std::cos(phi + third);
  lambda[1] = 3.0 * q - lambda[0] - lambda[2];
  if (!(lambda[0] > 0.0))
  {
    return false;
  }

  // n: the longest cross product of two rows of C - lambda_3 I.
  double rows[3][3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      rows[i][j] = c[i][j] - (i == j ? lambda[2] : 0.0);
    }
  }
  double candidates[3][3];
  vtkMath::Cross(rows[0], rows[1], candidates[0]);
  vtkMath::Cross(rows[0], rows[2], candidates[1]);
  vtkMath::Cross(rows[1], rows[2], candidates[2]);
  double bestNorm;
  const int best = Longest(candidates, bestNorm);
  if (!(bestNorm > 0.0))
  {
    return false;
  }
  const double inverse = 1.0 / std::sqrt(bestNorm);
  for (int a = 0; a < 3; ++a)
  {
    n[a] = candidates[best][a] * inverse;
  }

  // t1: the major axis of C within the plane normal to n.
  double e1[3], e2[3];
  double axis[3] = { 0.0, 0.0, 0.0 };
  int least = std::abs(n[0]) <= std::abs(n[1]) ? 0 : 1;
  least = std::abs(n[2]) < std::abs(n[least]) ? 2 : least;
  axis[least] = 1.0; // the coordinate axis farthest from n
  vtkMath::Cross(n, axis, e1);
  vtkMath::Normalize(e1);
  vtkMath::Cross(n, e1, e2);
  double ce1[3], ce2[3];
  for (int i = 0; i < 3; ++i)
  {
    ce1[i] = c[i][0] * e1[0] + c[i][1] * e1[1] + c[i][2] * e1[2];
    ce2[i] = c[i][0] * e2[0] + c[i][1] * e2[1] + c[i][2] * e2[2];
  }
  const double a11 = vtkMath::Dot(e1, ce1), a12 = vtkMath::Dot(e1, ce2),
               a22 = vtkMath::Dot(e2, ce2);
  const double angle = 0.5 * std::atan2(2.0 * a12, a11 - a22);
  const double cosine = std::cos(angle), sine = std::sin(angle);
  for (int a = 0; a < 3; ++a)
  {
    t1[a] = cosine * e1[a] + sine * e2[a];
  }
  vtkMath::Cross(n, t1, t2);

  // The cubic's roots lose half their digits where two eigenvalues nearly coincide
  // (a line: lambda_2 ~ lambda_3 ~ 0); the Rayleigh quotients of the axes do not.
  double ct[3];
  const double* axes[3] = { t1, t2, n };
  for (int k = 0; k < 3; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      ct[i] = c[i][0] * axes[k][0] + c[i][1] * axes[k][1] + c[i][2] * axes[k][2];
    }
    lambda[k] = vtkMath::Dot(axes[k], ct);
  }
  return lambda[0] > 0.0 && lambda[1] > 1e-12 * lambda[0];
}

/**
 * The TANGENT_PLANE mapping of one point x (Documentation/Algorithm.md, "The Tangent
 * Plane mapping"): the plane of its neighbourhood (TangentBasis() of the
 * CenteredCovariance()), the neighbours' heights above it averaged in the cells of the
 * g x g mask around x (cells 2 d_k' / m wide, d_k' the farthest neighbour's distance),
 * and x moved along the normal by the mask applied to those means.
 */
class TangentFit
{
public:
  /// A thread's scratch: the heights summed in each mask cell, and their count.
  struct Scratch
  {
    std::vector<double> CellSum;
    std::vector<int> CellCount;
  };

  /// `mask`: the g x g TangentPlaneMask(), which must outlive the fit; `matrixSide`: m.
  TangentFit(const std::vector<double>& mask, int maskSide, int matrixSide)
    : Mask(&mask)
    , MaskSide(maskSide)
    , MatrixSide(matrixSide)
  {
  }

  /// y = x + h' n and n into `normal`, for the neighbours of x in `points` (3 doubles
  /// a slot). False, y and `normal` untouched, where the plane is undefined.
  bool Move(const double* points, const std::vector<Neighbor>& neighbors, const double* x,
    Scratch& scratch, double* y, double* normal) const
  {
    const int kPrime = static_cast<int>(neighbors.size());
    if (kPrime < 3)
    {
      return false;
    }
    double cov[3][3];
    CenteredCovariance(
      points, kPrime, [&](int j) { return neighbors[j].Slot; }, x, cov);
    double lambda[3], t1[3], t2[3], n[3];
    if (!TangentBasis(cov, lambda, t1, t2, n))
    {
      return false;
    }
    const double height = this->MaskedHeight(points, neighbors, x, t1, t2, n, scratch);
    y[0] = x[0] + height * n[0];
    y[1] = x[1] + height * n[1];
    y[2] = x[2] + height * n[2];
    std::copy(n, n + 3, normal);
    return true;
  }

private:
  /// The mask applied to the mean height of the neighbours in each cell (the mean
  /// height of all of them in an empty cell).
  double MaskedHeight(const double* points, const std::vector<Neighbor>& neighbors, const double* x,
    const double* t1, const double* t2, const double* n, Scratch& scratch) const
  {
    const int kPrime = static_cast<int>(neighbors.size());
    const int g = this->MaskSide;
    const int halfG = (g - 1) / 2;
    const int halfM = (this->MatrixSide - 1) / 2;
    const double cell = 2.0 * std::sqrt(neighbors.back().Dist2) / this->MatrixSide;
    const size_t cells = static_cast<size_t>(g) * g;
    scratch.CellSum.assign(cells, 0.0);
    scratch.CellCount.assign(cells, 0);
    double meanHeight = 0.0;
    for (int j = 0; j < kPrime; ++j)
    {
      const double* p = points + 3 * neighbors[j].Slot;
      const double dj[3] = { p[0] - x[0], p[1] - x[1], p[2] - x[2] };
      const double h = vtkMath::Dot(dj, n);
      meanHeight += h;
      const int col = TangentCellIndex(vtkMath::Dot(dj, t1) / cell, halfM);
      const int row = TangentCellIndex(vtkMath::Dot(dj, t2) / cell, halfM);
      if (std::abs(row) <= halfG && std::abs(col) <= halfG)
      {
        const size_t at = static_cast<size_t>(row + halfG) * g + (col + halfG);
        scratch.CellSum[at] += h;
        ++scratch.CellCount[at];
      }
    }
    meanHeight /= kPrime;
    const std::vector<double>& mask = *this->Mask;
    double height = 0.0;
    for (size_t at = 0; at < cells; ++at)
    {
      const int count = scratch.CellCount[at];
      height += mask[at] * (count > 0 ? scratch.CellSum[at] / count : meanHeight);
    }
    return height;
  }

  const std::vector<double>* Mask;
  int MaskSide;   // g
  int MatrixSide; // m
};

} // namespace detail
} // namespace rbfknn

#endif
