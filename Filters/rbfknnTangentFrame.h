// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnTangentFrame.h
 * @brief The local frame of the TANGENT_PLANE mapping: the principal axes of a
 * neighbourhood's 3 x 3 covariance, in closed form.
 *
 * vtkMath::Jacobi iterates and costs about as much as the rest of a point's
 * tangent-plane step; this closed form is several times cheaper:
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
#ifndef rbfknnTangentFrame_h
#define rbfknnTangentFrame_h

#include "vtkMath.h"

#include <algorithm>
#include <cmath>

namespace rbfknn
{
namespace detail
{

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
inline bool TangentFrame(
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
  const double* frame[3] = { t1, t2, n };
  for (int k = 0; k < 3; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      ct[i] = c[i][0] * frame[k][0] + c[i][1] * frame[k][1] + c[i][2] * frame[k][2];
    }
    lambda[k] = vtkMath::Dot(frame[k], ct);
  }
  return lambda[0] > 0.0 && lambda[1] > 1e-12 * lambda[0];
}

} // namespace detail
} // namespace rbfknn

#endif
