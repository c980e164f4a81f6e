// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnNeighborhood.h
 * @brief NNSearch(x, k, r) of ALGORITHM.md on top of any vtkAbstractPointLocator.
 *
 * NNSearch(x, k, r) is the up-to-k points nearest to x within distance r (inclusive),
 * sorted by distance, ties broken by point id. It is answered with radius queries
 * (FindPointsWithinRadius, an order of magnitude cheaper than FindClosestNPoints on
 * VTK's locators), an exact filter and a partial selection:
 *
 * - the first query uses a guess g <= r: the k-th distance of the thread's previous
 *   query, plus a quarter. When at least k points lie within g, they include the k
 *   nearest (every point outside g is farther than all of them), so the answer is
 *   exact; otherwise g doubles, up to r. The paper's radius is rounded up to a coarse
 *   step and is often several times the k-th distance, so this saves most of the
 *   candidates on dense clouds without changing a single result;
 * - the locator is asked for a slightly larger radius, because vtkKdTree stores its
 *   points in float and so may miss a point whose double distance is exactly g;
 * - every candidate's squared distance is recomputed in double from the coordinates
 *   the search was built on and kept when <= g*g, so the set is the same whichever
 *   locator, precision, thread or guess answers the query;
 * - std::nth_element on (distance, id) picks the k nearest, then only those are sorted;
 * - FindGroup() answers a few nearby queries (consecutive in a spatial order) with one
 *   locator query: the ball of radius rho + g around their centre, rho their spread,
 *   holds the ball of radius g around each of them, so each is then filtered exactly
 *   as above from that shared candidate list. One locator call serves the group.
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

/// One member of a neighbourhood: squared distance to the query, point id (which
/// breaks ties), and its slot in the coordinate buffer the search was built on.
struct Neighbor
{
  double Dist2;
  vtkIdType Id;
  vtkIdType Slot;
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
  std::vector<double> Gathered; ///< a group's candidates: x, y, z, slot (FindGroup)
  double Guess = 0.0;           ///< the first query radius of the next Find(); 0: the full radius

  NeighborScratch() = default;
  NeighborScratch(const NeighborScratch& other)
    : Neighbors(other.Neighbors)
    , Guess(other.Guess)
  {
  }
  NeighborScratch& operator=(const NeighborScratch& other)
  {
    this->Neighbors = other.Neighbors;
    this->Guess = other.Guess;
    return *this;
  }
};

class NeighborSearch
{
public:
  /**
   * `locator` must already be built on a point set whose coordinates are `xyz`
   * (3 doubles a slot, slots as the locator's point ids). `slotIds` gives the point id
   * of each slot (null: the slot itself), so that a buffer sorted for locality
   * (SortedCloud) still breaks ties by the points' own ids. `maxAbsCoordinate` bounds
   * |coordinate| over the points and the queries; it sizes the query margin.
   */
  NeighborSearch(vtkAbstractPointLocator* locator, const double* xyz, const vtkIdType* slotIds,
    double radius, int numberOfNeighbors, double maxAbsCoordinate)
    : Locator(locator)
    , Points(xyz)
    , SlotIds(slotIds)
    , Radius(radius)
    , K(numberOfNeighbors)
  {
    // float has 24 significant bits: a stored coordinate is off by at most
    // 2^-24 |c|, a distance by sqrt(3) times twice that. Ask for 1e-6 more.
    this->Margin = 1e-6 * maxAbsCoordinate;
  }

  /**
   * NNSearch(x, k, r) into scratch.Neighbors, nearest first (the query point itself,
   * when it is one of the points, comes first with distance 0).
   */
  void Find(const double x[3], NeighborScratch& scratch) const
  {
    std::vector<Neighbor>& neighbors = scratch.Neighbors;
    double g = this->Radius;
    if (scratch.Guess > 0.0 && scratch.Guess < g)
    {
      g = scratch.Guess;
    }
    for (;;)
    {
      this->Collect(x, g, scratch);
      if (neighbors.size() >= static_cast<size_t>(this->K) || g >= this->Radius)
      {
        break;
      }
      g = std::min(2.0 * g, this->Radius);
    }
    this->Select(neighbors, scratch);
  }

  /**
   * NNSearch for `count` query points (3 doubles each, consecutive) that lie close to
   * each other: calls visit(j, neighbors) for j = 0 .. count-1 in order, with the same
   * neighbourhoods as Find() would give, from one locator query when their spread is
   * small against the guess.
   */
  template <typename Visit>
  void FindGroup(const double* xs, int count, NeighborScratch& scratch, Visit&& visit) const
  {
    double center[3] = { 0.0, 0.0, 0.0 };
    for (int j = 0; j < count; ++j)
    {
      for (int a = 0; a < 3; ++a)
      {
        center[a] += xs[3 * j + a] / count;
      }
    }
    double spread2 = 0.0;
    for (int j = 0; j < count; ++j)
    {
      const double* x = xs + 3 * j;
      const double dx = x[0] - center[0], dy = x[1] - center[1], dz = x[2] - center[2];
      spread2 = std::max(spread2, dx * dx + dy * dy + dz * dz);
    }
    const double spread = std::sqrt(spread2) * (1.0 + 1e-9);
    const double g = scratch.Guess > 0.0 ? std::min(scratch.Guess, this->Radius) : this->Radius;
    // A wide group would gather far more candidates than its members need (measured:
    // groups of 8 spread over up to 2 g are fastest).
    if (count == 1 || spread > 2.0 * g)
    {
      for (int j = 0; j < count; ++j)
      {
        this->Find(xs + 3 * j, scratch);
        visit(j, scratch.Neighbors);
      }
      return;
    }
    // One query for the group, its candidates gathered next to each other.
    vtkIdList* candidates = scratch.Candidates;
    this->Locator->FindPointsWithinRadius(
      (spread + g) * (1.0 + 1e-6) + 2.0 * this->Margin, center, candidates);
    const vtkIdType n = candidates->GetNumberOfIds();
    const vtkIdType* ids = candidates->GetPointer(0);
    std::vector<double>& gathered = scratch.Gathered;
    gathered.resize(4 * n);
    for (vtkIdType c = 0; c < n; ++c)
    {
      const double* p = this->Points + 3 * ids[c];
      gathered[4 * c] = p[0];
      gathered[4 * c + 1] = p[1];
      gathered[4 * c + 2] = p[2];
      gathered[4 * c + 3] = static_cast<double>(ids[c]);
    }
    const double g2 = g * g;
    std::vector<Neighbor>& neighbors = scratch.Neighbors;
    for (int j = 0; j < count; ++j)
    {
      const double* x = xs + 3 * j;
      neighbors.clear();
      for (vtkIdType c = 0; c < n; ++c)
      {
        const double* p = &gathered[4 * c];
        const double dx = p[0] - x[0];
        const double dy = p[1] - x[1];
        const double dz = p[2] - x[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 <= g2)
        {
          const vtkIdType slot = static_cast<vtkIdType>(p[3]);
          neighbors.push_back(this->MakeNeighbor(d2, slot));
        }
      }
      if (neighbors.size() >= static_cast<size_t>(this->K) || g >= this->Radius)
      {
        this->Select(neighbors, scratch);
      }
      else
      {
        this->Find(x, scratch); // too few within the guess: the doubling search
      }
      visit(j, scratch.Neighbors);
    }
  }

private:
  /// The neighbour in `slot`, with the point id that breaks ties.
  Neighbor MakeNeighbor(double d2, vtkIdType slot) const
  {
    return Neighbor{ d2, this->SlotIds ? this->SlotIds[slot] : slot, slot };
  }

  /// Keep the K nearest of `neighbors`, sorted, and update the guess.
  void Select(std::vector<Neighbor>& neighbors, NeighborScratch& scratch) const
  {
    if (neighbors.size() > static_cast<size_t>(this->K))
    {
      std::nth_element(neighbors.begin(), neighbors.begin() + this->K, neighbors.end());
      neighbors.resize(this->K);
    }
    std::sort(neighbors.begin(), neighbors.end());
    if (neighbors.size() == static_cast<size_t>(this->K))
    {
      scratch.Guess = 1.25 * std::sqrt(neighbors.back().Dist2);
    }
  }

  /// The points within g of x (g <= Radius), unordered, into scratch.Neighbors.
  void Collect(const double x[3], double g, NeighborScratch& scratch) const
  {
    vtkIdList* candidates = scratch.Candidates;
    this->Locator->FindPointsWithinRadius(g * (1.0 + 1e-6) + this->Margin, x, candidates);
    const vtkIdType n = candidates->GetNumberOfIds();
    const vtkIdType* ids = candidates->GetPointer(0);
    const double g2 = g * g;
    std::vector<Neighbor>& neighbors = scratch.Neighbors;
    neighbors.clear();
    for (vtkIdType c = 0; c < n; ++c)
    {
      const double* p = this->Points + 3 * ids[c];
      const double dx = p[0] - x[0];
      const double dy = p[1] - x[1];
      const double dz = p[2] - x[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 <= g2)
      {
        neighbors.push_back(this->MakeNeighbor(d2, ids[c]));
      }
    }
  }

  vtkAbstractPointLocator* Locator;
  const double* Points;
  const vtkIdType* SlotIds;
  double Radius;
  double Margin;
  int K;
};

} // namespace detail
} // namespace rbfknn

#endif
