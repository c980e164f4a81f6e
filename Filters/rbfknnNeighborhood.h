// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnNeighborhood.h
 * @brief NNSearch(x, k, r) of ALGORITHM.md on top of any vtkAbstractPointLocator.
 *
 * NNSearch(x, k, r) is the up-to-k points nearest to x within distance r (inclusive),
 * sorted by distance, ties broken by point id. It is answered with one radius query
 * (FindPointsWithinRadius, an order of magnitude cheaper than FindClosestNPoints on
 * VTK's locators) followed by an exact filter and a partial selection:
 *
 * - the locator is asked for a slightly larger radius, because vtkKdTree stores its
 *   points in float and so may miss a point whose double distance is exactly r;
 * - every candidate's squared distance is recomputed in double from the coordinates
 *   the search was built on and kept when <= r*r, so the set is the same whichever
 *   locator, precision or thread answers the query;
 * - std::nth_element on (distance, id) picks the k nearest, then only those are sorted.
 *
 * Concurrency: Find() is const and takes its scratch space from the caller, so
 * threads may share one NeighborSearch. The locator must answer FindPointsWithinRadius
 * concurrently once built: vtkKdTreePointLocator (its queries only read the tree;
 * BuildLocator() returns at once when the tree is up to date) and
 * vtkStaticPointLocator do. Build the locator serially before the threaded loop.
 */
#ifndef rbfknnNeighborhood_h
#define rbfknnNeighborhood_h

#include "vtkAbstractPointLocator.h"
#include "vtkIdList.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace rbfknn
{
namespace detail
{

/// One member of a neighbourhood: squared distance to the query, point id.
struct Neighbor
{
  double Dist2;
  vtkIdType Id;
  bool operator<(const Neighbor& other) const
  {
    return this->Dist2 < other.Dist2 || (this->Dist2 == other.Dist2 && this->Id < other.Id);
  }
};

/// Per-thread scratch space of a NeighborSearch. Copies get a list of their own, so a
/// vtkSMPThreadLocal exemplar never shares its id list between threads.
struct NeighborScratch
{
  vtkSmartPointer<vtkIdList> Candidates = vtkSmartPointer<vtkIdList>::New();
  std::vector<Neighbor> Neighbors;

  NeighborScratch() = default;
  NeighborScratch(const NeighborScratch& other)
    : Neighbors(other.Neighbors)
  {
  }
  NeighborScratch& operator=(const NeighborScratch& other)
  {
    this->Neighbors = other.Neighbors;
    return *this;
  }
};

class NeighborSearch
{
public:
  /**
   * `locator` must already be built on a point set whose coordinates are `xyz`
   * (3 doubles a point, point ids as in the locator). `maxAbsCoordinate` bounds
   * |coordinate| over the points and the queries; it sizes the query margin.
   */
  NeighborSearch(vtkAbstractPointLocator* locator, const double* xyz, double radius,
    int numberOfNeighbors, double maxAbsCoordinate)
    : Locator(locator)
    , Points(xyz)
    , Radius2(radius * radius)
    , K(numberOfNeighbors)
  {
    // float has 24 significant bits: a stored coordinate is off by at most
    // 2^-24 |c|, a distance by sqrt(3) times twice that. Ask for 1e-6 more.
    this->QueryRadius = radius + 1e-6 * (maxAbsCoordinate + radius);
  }

  /**
   * NNSearch(x, k, r) into scratch.Neighbors, nearest first (the query point itself,
   * when it is one of the points, comes first with distance 0).
   */
  void Find(const double x[3], NeighborScratch& scratch) const
  {
    vtkIdList* candidates = scratch.Candidates;
    std::vector<Neighbor>& neighbors = scratch.Neighbors;
    this->Locator->FindPointsWithinRadius(this->QueryRadius, x, candidates);
    const vtkIdType n = candidates->GetNumberOfIds();
    const vtkIdType* ids = candidates->GetPointer(0);
    neighbors.clear();
    for (vtkIdType c = 0; c < n; ++c)
    {
      const double* p = this->Points + 3 * ids[c];
      const double dx = p[0] - x[0];
      const double dy = p[1] - x[1];
      const double dz = p[2] - x[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 <= this->Radius2)
      {
        neighbors.push_back(Neighbor{ d2, ids[c] });
      }
    }
    if (neighbors.size() > static_cast<size_t>(this->K))
    {
      std::nth_element(neighbors.begin(), neighbors.begin() + this->K, neighbors.end());
      neighbors.resize(this->K);
    }
    std::sort(neighbors.begin(), neighbors.end());
  }

private:
  vtkAbstractPointLocator* Locator;
  const double* Points;
  double Radius2;
  double QueryRadius;
  int K;
};

} // namespace detail
} // namespace rbfknn

#endif
