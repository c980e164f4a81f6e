// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothFeatureFit.h
 * @brief FeaturePreserving for the TANGENT_PLANE mapping: bilaterally filtered normals,
 * then each point near a crease moved onto the tangent planes of its neighbours on its
 * own face (Documentation/FeaturePreserving.md).
 *
 * One pass, over the slots of a working set (all in the filter's normalized frame):
 * 1. Fit(), from the pass's plain move: each point's neighbourhood N (k' members,
 *    nearest first, itself first) and, where the plain mode moved it, its plane's
 *    normal n; no normal otherwise (outliers, k' < 3, undefined planes);
 * 2. Rounds (3) times, from the normals of the round before: for every point with a
 *    normal, m = sum over the members j with a normal of w(n . n_j) sign(n . n_j) n_j,
 *    w(c) = exp(-((1 - |c|) / (1 - cos a))^2), a the FeatureAngle (default 20
 *    degrees); n becomes m / |m| (unchanged when
 *    m = 0);
 * 3. Move(): the members with a normal split into S, those with |n . n_j| >= cos a
 *    (x itself among them), and the others. Without others the plain move stays;
 *    else x moves to x + (sum over S of ((n_j - x) . n_j)(n_j . n)) / |S| n (x stays
 *    when S is empty).
 * Each value depends on the neighbourhoods within Rounds + 1 radii of the point, so on
 * the points within MarginRadii = Rounds + 2 radii, in neighbour order: the same for
 * any thread count, and exact under MPI with a halo of MarginRadii radii.
 */
#ifndef rbfknnSmoothFeatureFit_h
#define rbfknnSmoothFeatureFit_h

#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSysProgress.h"
#include "rbfknnSysThreads.h"

#include "vtkMath.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rbfknn
{
namespace detail
{

class FeatureFit
{
public:
  /// The rounds of normal filtering.
  static constexpr int Rounds = 3;
  /// The width of the normal weight and the cone of the move, in degrees
  /// (vtkRBFKNNSmoothFilter::FeatureAngle).
  void SetAngle(double degrees) { this->AngleDegrees = degrees; }
  /// The halo a pass needs under MPI, in radii.
  static constexpr int MarginRadii = Rounds + 2;

  /// Before a pass: `slots` points, neighbourhoods of at most k.
  void Reset(vtkIdType slots, int k)
  {
    this->K = k;
    this->Count.assign(slots, 0);
    this->Members.assign(static_cast<size_t>(slots) * k, 0);
    this->Normals.assign(3 * static_cast<size_t>(slots), 0.0);
    this->Valid.assign(slots, 0);
  }

  /// Step 1 for sorted slot o: its members, and n (null where the plane is undefined);
  /// safe for distinct slots at once.
  void Fit(vtkIdType o, const std::vector<Neighbor>& neighbors, const double* n)
  {
    const int count = std::min(static_cast<int>(neighbors.size()), this->K);
    this->Count[o] = count;
    vtkIdType* members = this->Members.data() + static_cast<size_t>(o) * this->K;
    for (int j = 0; j < count; ++j)
    {
      members[j] = neighbors[j].Slot;
    }
    if (n)
    {
      std::copy(n, n + 3, this->Normals.data() + 3 * o);
      this->Valid[o] = 1;
    }
  }

  /// Steps 2 and 3: writes out + 3 order[o] and moved[order[o]] for every slot with a
  /// normal whose `outlier[order[o]]` is 0.
  void Move(const double* sorted, const vtkIdType* order, const unsigned char* outlier, double* out,
    unsigned char* moved)
  {
    const vtkIdType slots = static_cast<vtkIdType>(this->Count.size());
    std::vector<double> next(this->Normals.size());
    for (int round = 0; round < Rounds; ++round)
    {
      rbfknn::detail::For(0, slots, Grain(slots, 500),
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType o = begin; o < end; ++o)
          {
            this->Filter(o, next.data() + 3 * o);
          }
        });
      this->Normals.swap(next);
    }
    const double cone = std::cos(vtkMath::RadiansFromDegrees(this->AngleDegrees));
    rbfknn::detail::For(0, slots, Grain(slots, 500),
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType o = begin; o < end; ++o)
        {
          const vtkIdType i = order[o];
          if (this->Valid[o] && !outlier[i] && this->Project(o, sorted, cone, out + 3 * i))
          {
            moved[i] = 1;
          }
        }
      });
  }

private:
  /// One round of step 2 for slot o, into m.
  void Filter(vtkIdType o, double m[3]) const
  {
    const double* n = this->Normals.data() + 3 * o;
    m[0] = n[0];
    m[1] = n[1];
    m[2] = n[2];
    if (!this->Valid[o])
    {
      return;
    }
    const double width = 1.0 - std::cos(vtkMath::RadiansFromDegrees(this->AngleDegrees));
    const vtkIdType* members = this->Members.data() + static_cast<size_t>(o) * this->K;
    double sum[3] = { 0.0, 0.0, 0.0 };
    for (int j = 0; j < this->Count[o]; ++j)
    {
      if (!this->Valid[members[j]])
      {
        continue;
      }
      const double* nj = this->Normals.data() + 3 * members[j];
      const double c = vtkMath::Dot(n, nj);
      const double u = (1.0 - std::abs(c)) / width;
      const double w = c < 0.0 ? -std::exp(-u * u) : std::exp(-u * u);
      sum[0] += w * nj[0];
      sum[1] += w * nj[1];
      sum[2] += w * nj[2];
    }
    const double norm = vtkMath::Norm(sum);
    if (norm > 0.0)
    {
      m[0] = sum[0] / norm;
      m[1] = sum[1] / norm;
      m[2] = sum[2] / norm;
    }
  }

  /// Step 3 for slot o: y = x + the mean of its own face's plane offsets along n;
  /// false (y untouched) where every member with a normal is on x's face.
  bool Project(vtkIdType o, const double* sorted, double cone, double y[3]) const
  {
    const double* x = sorted + 3 * o;
    const double* n = this->Normals.data() + 3 * o;
    const vtkIdType* members = this->Members.data() + static_cast<size_t>(o) * this->K;
    double offset = 0.0; // sum of ((n_j - x) . n_j)(n_j . n)
    int face = 0, other = 0;
    for (int j = 0; j < this->Count[o]; ++j)
    {
      const vtkIdType s = members[j];
      const double* nj = this->Normals.data() + 3 * s;
      if (!this->Valid[s])
      {
        continue;
      }
      if (std::abs(vtkMath::Dot(n, nj)) < cone)
      {
        ++other;
        continue;
      }
      const double* p = sorted + 3 * s;
      const double h = (p[0] - x[0]) * nj[0] + (p[1] - x[1]) * nj[1] + (p[2] - x[2]) * nj[2];
      offset += h * vtkMath::Dot(nj, n);
      ++face;
    }
    if (other == 0) // no crease here: the plain mode's move stays
    {
      return false;
    }
    if (face == 0) // x is not among its own members (more than k copies of it)
    {
      y[0] = x[0];
      y[1] = x[1];
      y[2] = x[2];
      return true;
    }
    y[0] = x[0] + offset / face * n[0];
    y[1] = x[1] + offset / face * n[1];
    y[2] = x[2] + offset / face * n[2];
    return true;
  }

  int K = 0;
  double AngleDegrees = 20.0;
  std::vector<int> Count;           // k', by sorted slot
  std::vector<vtkIdType> Members;   // the neighbourhoods' sorted slots, K a slot
  std::vector<double> Normals;      // n, by sorted slot
  std::vector<unsigned char> Valid; // 1: n is defined
};

} // namespace detail
} // namespace rbfknn

#endif
