// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSharedNeighborhood.h
 * @brief NNSearch(x, k, r) of Documentation/Algorithm.md on top of any vtkAbstractPointLocator.
 *
 * NNSearch(x, k, r) is the up-to-k points nearest to x within distance r (inclusive),
 * sorted by distance, ties broken by point id. It is answered with radius queries
 * (FindPointsWithinRadius, an order of magnitude cheaper than FindClosestNPoints on
 * VTK's locators), an exact filter and a partial selection:
 *
 * - the first query uses a guess g <= r: the k-th distance of the thread's previous
 *   query, plus a quarter. When at least k points lie within g, they include the k
 *   nearest (every point outside g is farther than all of them), so the answer is
 *   exact; otherwise g grows (2 times, 4 while it holds nothing), up to r. The
 *   paper's radius is rounded up to a coarse step and is often several times the
 *   k-th distance, so this saves most of the candidates on dense clouds without
 *   changing a single result;
 * - the locator is asked for a slightly larger radius, because vtkKdTree stores its
 *   points in float and so may miss a point whose double distance is exactly g;
 * - every candidate's squared distance is recomputed in double from the coordinates
 *   the search was built on and kept when <= g*g, so the set is the same whichever
 *   locator, precision, thread or guess answers the query;
 * - std::nth_element on (distance, id) picks the k nearest, then only those are sorted;
 * - FindGroup() answers a few nearby queries (consecutive in a spatial order) with one
 *   locator query: the ball of radius rho + g around their centre, rho their spread,
 *   holds the ball of radius g around each of them, so each is then filtered exactly
 *   as above from that shared candidate list. One locator call serves the group, and
 *   a query at the position of the one before it reuses its answer;
 * - exact duplicates count once (Documentation/Robustness.md): the locator holds each
 *   distinct position (a location, CollapseDuplicates()) once, and a location within
 *   g contributes at most k of its points, those with the smallest ids (its slots are
 *   in id order). All its points lie at the same distance, so the others can never
 *   be among the k nearest. A query thus costs O(locations within g * k), never the
 *   number of copies: a cloud of 2 positions x 100,000 copies is not quadratic;
 * - every query counts the candidates it examines (NeighborScratch::Examined), so
 *   tests can bound the search's work without timing it;
 * - the locations may be split into pieces of consecutive locations, a locator on
 *   each (LocatorPieces), so that the locators build in parallel; a query asks only
 *   the pieces its ball can reach, and the answer is the same set of candidates. A
 *   piece without a locator is not asked: a streamed pass (SlabCloud) builds only the
 *   pieces its queries can find a neighbour in.
 *
 * Concurrency: Find() is const and takes its scratch space from the caller, so
 * threads may share one NeighborSearch. The locators must answer FindPointsWithinRadius
 * concurrently once built: vtkKdTreePointLocator (its queries only read the tree;
 * BuildLocator() returns at once when the tree is up to date) and
 * vtkStaticPointLocator do. Build them before the threaded loop.
 */
#ifndef rbfknnSharedNeighborhood_h
#define rbfknnSharedNeighborhood_h

#include "rbfknnSysSpatialOrder.h"

#include "vtkAbstractPointLocator.h"
#include "vtkIdList.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace rbfknn
{
namespace detail
{

/// One member of a neighbourhood: squared distance to the query, point id (which
/// breaks ties), and its slot in the sorted coordinate buffer.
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
  vtkSmartPointer<vtkIdList> PieceCandidates = vtkSmartPointer<vtkIdList>::New(); ///< Query()
  std::vector<Neighbor> Neighbors;
  std::vector<double> Gathered;          ///< a group's candidates: all x, all y, all z (FindGroup)
  std::vector<vtkIdType> Locations;      ///< a group's candidates' locations (FindGroup)
  std::vector<double> Window;            ///< squared distances (BoundGuess, FindGroup)
  std::vector<double> Within;            ///< those within the guess (FindGroup)
  std::vector<vtkIdType> WithinLocation; ///< their locations
  std::vector<Neighbor> Ranked;          ///< the K nearest by rank (Select)
  double KthDistance = -1.0;             ///< of the last query with k neighbours; < 0: none yet
  double Last[3] = { 0.0, 0.0, 0.0 };    ///< that query's position
  vtkTypeInt64 Examined = 0; ///< candidates examined: locator results and duplicates taken

  NeighborScratch() = default;
  NeighborScratch(const NeighborScratch& other)
    : Neighbors(other.Neighbors)
    , KthDistance(other.KthDistance)
    , Examined(other.Examined)
  {
    std::copy_n(other.Last, 3, this->Last);
  }
  NeighborScratch& operator=(const NeighborScratch& other)
  {
    this->Neighbors = other.Neighbors;
    this->KthDistance = other.KthDistance;
    std::copy_n(other.Last, 3, this->Last);
    this->Examined = other.Examined;
    return *this;
  }
};

/**
 * The locators a NeighborSearch asks: one on each piece of consecutive locations,
 * answering with ids within its piece. The locations are in Morton order
 * (SpatialOrder), so piece p holds every location whose code lies in
 * CodeLo[p] .. CodeHi[p], and only those; a Morton code grows with each coordinate,
 * so every point of a box has a code between those of the box's lowest and highest
 * corners, and a query asks only the pieces whose codes meet that range.
 */
struct LocatorPieces
{
  std::vector<vtkAbstractPointLocator*> Locators;
  std::vector<vtkIdType> First; ///< the first location of each piece
  std::vector<std::uint64_t> CodeLo, CodeHi;
  MortonGrid Morton; ///< the frame of the codes
};

class NeighborSearch
{
public:
  /**
   * The locators of `pieces` must already be built, each on its piece of `xyz` (3
   * doubles a location; location First[p] + i is point i of piece p's locator).
   * `start` lists the slots of each location (Locations::Start: location u holds the
   * slots start[u] to start[u + 1] - 1, in id order); null: each slot is its own
   * location. `slotIds` gives the point id of each slot (null: the slot itself), so
   * that a buffer sorted for locality (SortedCloud) still breaks ties by the points'
   * own ids.
   */
  NeighborSearch(const LocatorPieces& pieces, const double* xyz, const vtkIdType* start,
    const vtkIdType* slotIds, double radius, int numberOfNeighbors)
    : Pieces(pieces)
    , Points(xyz)
    , Start(start)
    , SlotIds(slotIds)
    , Radius(radius)
    , K(numberOfNeighbors)
  {
  }

  int GetNumberOfNeighbors() const { return this->K; }

  /**
   * Piece p's locator, built on its locations, whose codes lie in lo .. hi; null: the
   * piece is not asked (SlabCloud: its points are out of reach of every query until
   * it is set). Not thread-safe: between threaded loops only.
   */
  void SetPiece(size_t p, vtkAbstractPointLocator* locator, std::uint64_t lo, std::uint64_t hi)
  {
    this->Pieces.Locators[p] = locator;
    this->Pieces.CodeLo[p] = lo;
    this->Pieces.CodeHi[p] = hi;
  }
  /// Only the pieces begin .. end - 1 hold a locator: a query looks at no other (all
  /// of them until this is called). Between threaded loops only.
  void SetPiecesInUse(size_t begin, size_t end)
  {
    this->FirstInUse = begin;
    this->EndInUse = end;
  }

  /**
   * The radius to ask the locator for, so that it returns every point within g of x
   * even when it stores its points in float (vtkKdTree does): float has 24
   * significant bits, so a point p within g of x is stored off by at most
   * sqrt(3) 2^-24 max|p_c| <= 1.1e-7 (max|x_c| + g); ask for 1e-6 (max|x_c| + g)
   * more. The margin follows the query, not the cloud's extent: a tiny cluster near
   * the origin next to one far point keeps a tiny margin.
   */
  static double LocatorRadius(const double x[3], double g)
  {
    const double size = std::max({ std::abs(x[0]), std::abs(x[1]), std::abs(x[2]) }) + g;
    return g * (1.0 + 1e-6) + 1e-6 * size;
  }

  /**
   * Seed the guess with an upper bound of the k-th distance from x: the k-th
   * smallest distance from x to the `count` points at `window` (any k points bound
   * it), typically x's neighbours in a spatial order, when it is below the guess
   * carried over from the previous query (FirstRadius()). It resets a guess from a
   * region of other density (a thread's previous chunk, a tiny cluster next to a
   * sparse surface) before it gathers far more candidates than the query needs.
   * Nothing when count < k.
   */
  void BoundGuess(
    const double x[3], const double* window, vtkIdType count, NeighborScratch& scratch) const
  {
    if (count < this->K)
    {
      return;
    }
    std::vector<double>& d2s = scratch.Window;
    d2s.resize(count);
    for (vtkIdType c = 0; c < count; ++c)
    {
      const double* p = window + 3 * c;
      const double dx = p[0] - x[0], dy = p[1] - x[1], dz = p[2] - x[2];
      d2s[c] = dx * dx + dy * dy + dz * dz;
    }
    scratch.Examined += count;
    std::nth_element(d2s.begin(), d2s.begin() + (this->K - 1), d2s.end());
    // A hair more, so that rounding g * g keeps the k-th of them.
    const double bound = std::sqrt(d2s[this->K - 1]) * (1.0 + 1e-12);
    if (bound < this->FirstRadius(x, scratch))
    {
      scratch.KthDistance = bound;
      std::copy_n(x, 3, scratch.Last);
    }
  }

  /**
   * NNSearch(x, k, r) into scratch.Neighbors, nearest first (the query point itself,
   * when it is one of the points, comes first with distance 0).
   */
  void Find(const double x[3], NeighborScratch& scratch) const
  {
    std::vector<Neighbor>& neighbors = scratch.Neighbors;
    double g = this->FirstRadius(x, scratch);
    for (;;)
    {
      this->Collect(x, g, scratch);
      const size_t found = neighbors.size();
      if (found >= static_cast<size_t>(this->K) || g >= this->Radius)
      {
        break;
      }
      // Twice the radius near points (at most 8 times the candidates a ball of the
      // right size would hold, even at the edge of a dense cluster), 4 times while
      // there is nothing: a query far from the previous one's region takes half the
      // steps.
      const double grown = (found > 0 ? 2.0 : 4.0) * g;
      g = grown > g ? std::min(grown, this->Radius) : this->Radius; // g = 0: straight to r
    }
    this->Select(neighbors, x, scratch);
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
    this->FindRun(xs, 0, count, scratch, visit);
  }

private:
  /**
   * FindGroup() for the members begin .. end-1. A run spread over more than 2 g would
   * gather far more candidates than its members need (measured: groups spread over
   * up to 2 g are fastest): it is split where consecutive members lie farthest
   * apart (a jump of the spatial order), down to single queries.
   */
  template <typename Visit>
  void FindRun(const double* xs, int begin, int end, NeighborScratch& scratch, Visit& visit) const
  {
    if (end <= begin)
    {
      return;
    }
    double center[3];
    const double spread = Spread(xs, begin, end, center);
    const double g = this->FirstRadius(center, scratch);
    if (end - begin == 1)
    {
      if (begin == 0 || !SamePosition(xs + 3 * begin, xs + 3 * (begin - 1)))
      {
        this->Find(xs + 3 * begin, scratch);
      }
      visit(begin, scratch.Neighbors);
      return;
    }
    if (spread > 2.0 * g)
    {
      const int split = LargestGap(xs, begin, end);
      this->FindRun(xs, begin, split, scratch, visit);
      this->FindRun(xs, split, end, scratch, visit);
      return;
    }
    // One query for the group, its candidates gathered next to each other.
    vtkIdList* candidates = scratch.Candidates;
    this->Query(LocatorRadius(center, spread + g), center, scratch);
    const vtkIdType n = candidates->GetNumberOfIds();
    scratch.Examined += n;
    this->Gather(candidates->GetPointer(0), n, scratch);
    const double g2 = g * g;
    for (int j = begin; j < end; ++j)
    {
      const double* x = xs + 3 * j;
      if (j > 0 && SamePosition(x, x - 3))
      {
        visit(j, scratch.Neighbors); // a duplicate of the query before: the same answer
        continue;
      }
      this->Distances(x, n, scratch);
      this->Keep(n, g2, scratch);
      double reached = g;
      if (scratch.Neighbors.size() < static_cast<size_t>(this->K) && g < this->Radius)
      {
        // Too few within g, but the candidates hold every point within
        // spread + g - |x - center| of x: look that far before another query.
        const double dx = x[0] - center[0], dy = x[1] - center[1], dz = x[2] - center[2];
        const double reach =
          std::min(spread + g - std::sqrt(dx * dx + dy * dy + dz * dz), this->Radius);
        if (reach > g)
        {
          this->Keep(n, reach * reach, scratch);
          reached = reach;
        }
      }
      if (scratch.Neighbors.size() >= static_cast<size_t>(this->K) || reached >= this->Radius)
      {
        this->Select(scratch.Neighbors, x, scratch);
      }
      else
      {
        this->Find(x, scratch); // too few within the guess: the doubling search
      }
      visit(j, scratch.Neighbors);
    }
  }

  /**
   * The radius of a query's first locator call. After a query at y with k
   * neighbours within d_k, those k points lie within d_k + |x - y| of x, a bound that
   * stays tight where consecutive queries are close (nodes of a fine grid outside a
   * cluster, copies); 1.25 d_k is the better guess where they are not (it may fall
   * short, and then grows). Without a previous query (a thread's first), r / 2^20,
   * which grows to r in 10 calls at most where nothing is found: starting at r would
   * gather a whole dense cluster that r spans.
   */
  double FirstRadius(const double x[3], const NeighborScratch& scratch) const
  {
    if (scratch.KthDistance < 0.0)
    {
      return std::ldexp(this->Radius, -20);
    }
    const double dx = x[0] - scratch.Last[0], dy = x[1] - scratch.Last[1],
                 dz = x[2] - scratch.Last[2];
    double g = (scratch.KthDistance + std::sqrt(dx * dx + dy * dy + dz * dz)) * (1.0 + 1e-12);
    if (scratch.KthDistance > 0.0)
    {
      g = std::min(g, 1.25 * scratch.KthDistance);
    }
    return std::min(g, this->Radius);
  }

  /// The coordinates of the n candidate locations `ids` into scratch.Gathered (all x,
  /// then all y, then all z) and their locations into scratch.Locations.
  void Gather(const vtkIdType* ids, vtkIdType n, NeighborScratch& scratch) const
  {
    scratch.Gathered.resize(3 * static_cast<size_t>(n));
    scratch.Locations.assign(ids, ids + n);
    double* gx = scratch.Gathered.data();
    double* gy = gx + n;
    double* gz = gy + n;
    for (vtkIdType c = 0; c < n; ++c)
    {
      const double* p = this->Points + 3 * ids[c];
      gx[c] = p[0];
      gy[c] = p[1];
      gz[c] = p[2];
    }
  }

  /// The squared distances from x to the n gathered candidates into scratch.Window
  /// (a loop the compiler vectorizes).
  void Distances(const double x[3], vtkIdType n, NeighborScratch& scratch) const
  {
    std::vector<double>& d2s = scratch.Window;
    d2s.resize(n);
    const double* gx = scratch.Gathered.data();
    const double* gy = gx + n;
    const double* gz = gy + n;
    double* d2 = d2s.data();
    for (vtkIdType c = 0; c < n; ++c)
    {
      const double dx = gx[c] - x[0];
      const double dy = gy[c] - x[1];
      const double dz = gz[c] - x[2];
      d2[c] = dx * dx + dy * dy + dz * dz;
    }
  }

  /**
   * The gathered candidates with squared distance <= g2 (Distances()), unordered,
   * into scratch.Neighbors; when more than K locations lie within g2, only those
   * within a smaller bound that still holds K locations. That keeps every point of
   * the K nearest (each location holds at least one point, so the K-th nearest point
   * is no farther than the bound) and all its ties, so Select() picks the same points
   * from a few more than K candidates instead of all within g.
   */
  void Keep(vtkIdType n, double g2, NeighborScratch& scratch) const
  {
    scratch.Neighbors.clear();
    const double* d2 = scratch.Window.data();
    // Those within g2, compacted without a branch: their distances and locations.
    const vtkIdType* locations = scratch.Locations.data();
    std::vector<double>& within = scratch.Within;
    std::vector<vtkIdType>& location = scratch.WithinLocation;
    within.resize(n);
    location.resize(n);
    vtkIdType count = 0;
    for (vtkIdType c = 0; c < n; ++c)
    {
      within[count] = d2[c];
      location[count] = locations[c];
      count += d2[c] <= g2 ? 1 : 0;
    }
    double bound = g2;
    if (count > this->K)
    {
      // Any bound within which K locations lie will do: a few bisection steps, each a
      // branch-free count, bring it near the K-th distance (a selection's unpredictable
      // branches cost more).
      double below = 0.0;
      for (int step = 0; step < 5; ++step)
      {
        const double middle = 0.5 * (below + bound);
        vtkIdType inside = 0;
        for (vtkIdType c = 0; c < count; ++c)
        {
          inside += within[c] <= middle ? 1 : 0;
        }
        (inside >= this->K ? bound : below) = middle;
      }
    }
    for (vtkIdType j = 0; j < count; ++j)
    {
      if (within[j] <= bound)
      {
        this->Add(within[j], location[j], scratch);
      }
    }
  }

  /// The centroid of the points begin .. end-1 of xs into center; returns their
  /// largest distance from it (a hair more).
  static double Spread(const double* xs, int begin, int end, double center[3])
  {
    const int count = end - begin;
    center[0] = center[1] = center[2] = 0.0;
    for (int j = begin; j < end; ++j)
    {
      for (int a = 0; a < 3; ++a)
      {
        center[a] += xs[3 * j + a] / count;
      }
    }
    double spread2 = 0.0;
    for (int j = begin; j < end; ++j)
    {
      const double* x = xs + 3 * j;
      const double dx = x[0] - center[0], dy = x[1] - center[1], dz = x[2] - center[2];
      spread2 = std::max(spread2, dx * dx + dy * dy + dz * dz);
    }
    return std::sqrt(spread2) * (1.0 + 1e-9);
  }

  /// The member j in begin+1 .. end-1 farthest from member j - 1 (the first such).
  static int LargestGap(const double* xs, int begin, int end)
  {
    int split = begin + 1;
    double largest = -1.0;
    for (int j = begin + 1; j < end; ++j)
    {
      const double* x = xs + 3 * j;
      const double dx = x[0] - x[-3], dy = x[1] - x[-2], dz = x[2] - x[-1];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 > largest)
      {
        split = j;
        largest = d2;
      }
    }
    return split;
  }

  /// The neighbour in `slot`, with the point id that breaks ties.
  Neighbor MakeNeighbor(double d2, vtkIdType slot) const
  {
    return Neighbor{ d2, this->SlotIds ? this->SlotIds[slot] : slot, slot };
  }

  /// Append the points of `location`, at squared distance d2, to scratch.Neighbors:
  /// at most K of them, the first in id order (the others cannot be among the K
  /// nearest, since these K tie with them at a smaller id).
  void Add(double d2, vtkIdType location, NeighborScratch& scratch) const
  {
    if (!this->Start)
    {
      scratch.Neighbors.push_back(this->MakeNeighbor(d2, location));
      return;
    }
    const vtkIdType begin = this->Start[location];
    const vtkIdType end = std::min(this->Start[location + 1], begin + this->K);
    scratch.Examined += end - begin - 1;
    for (vtkIdType slot = begin; slot < end; ++slot)
    {
      scratch.Neighbors.push_back(this->MakeNeighbor(d2, slot));
    }
  }

  /**
   * Select()'s result, by rank, for at most 64 candidates at distinct distances (Keep()
   * leaves a few more than K): a candidate's place is the number of candidates nearer
   * than it, counted without a branch, where a sort of so few mispredicts about every
   * other comparison. False, `neighbors` unchanged, for more candidates or a tie in
   * distance (the ids then decide: the caller sorts).
   */
  static bool RankSelect(std::vector<Neighbor>& neighbors, int k, NeighborScratch& scratch)
  {
    const size_t n = neighbors.size();
    if (n > 64)
    {
      return false;
    }
    double d2[64];
    for (size_t i = 0; i < n; ++i)
    {
      d2[i] = neighbors[i].Dist2;
    }
    std::vector<Neighbor>& ranked = scratch.Ranked;
    ranked.resize(std::min(n, static_cast<size_t>(k)));
    std::uint64_t taken = 0;
    for (size_t i = 0; i < n; ++i)
    {
      const double own = d2[i];
      std::int64_t nearer = 0;
      for (size_t j = 0; j < n; ++j)
      {
        nearer += d2[j] < own ? 1 : 0;
      }
      taken |= std::uint64_t(1) << nearer;
      if (nearer < k)
      {
        ranked[nearer] = neighbors[i];
      }
    }
    if (taken != (n == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << n) - 1))
    {
      return false; // two candidates share a place: a tie
    }
    neighbors.swap(ranked);
    return true;
  }

  /// Keep the K nearest of `neighbors` (of the query x), sorted, and update the guess.
  void Select(std::vector<Neighbor>& neighbors, const double x[3], NeighborScratch& scratch) const
  {
    if (!RankSelect(neighbors, this->K, scratch))
    {
      if (neighbors.size() > static_cast<size_t>(this->K))
      {
        std::nth_element(neighbors.begin(), neighbors.begin() + this->K, neighbors.end());
        neighbors.resize(this->K);
      }
      std::sort(neighbors.begin(), neighbors.end());
    }
    if (neighbors.size() == static_cast<size_t>(this->K))
    {
      scratch.KthDistance = std::sqrt(neighbors.back().Dist2);
      std::copy_n(x, 3, scratch.Last);
    }
  }

  /// The points within g of x (g <= Radius), unordered, into scratch.Neighbors.
  void Collect(const double x[3], double g, NeighborScratch& scratch) const
  {
    vtkIdList* candidates = scratch.Candidates;
    this->Query(LocatorRadius(x, g), x, scratch);
    const vtkIdType n = candidates->GetNumberOfIds();
    const vtkIdType* ids = candidates->GetPointer(0);
    scratch.Examined += n;
    const double g2 = g * g;
    scratch.Neighbors.clear();
    for (vtkIdType c = 0; c < n; ++c)
    {
      const double* p = this->Points + 3 * ids[c];
      const double dx = p[0] - x[0];
      const double dy = p[1] - x[1];
      const double dz = p[2] - x[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 <= g2)
      {
        this->Add(d2, ids[c], scratch);
      }
    }
  }

  /// The locations within `radius` of x, as the locators find them (unordered), into
  /// scratch.Candidates: from each piece the ball's bounding box can reach.
  void Query(double radius, const double x[3], NeighborScratch& scratch) const
  {
    const LocatorPieces& pieces = this->Pieces;
    vtkIdList* candidates = scratch.Candidates;
    const size_t count = pieces.Locators.size();
    if (count == 1 && pieces.Locators[0])
    {
      pieces.Locators[0]->FindPointsWithinRadius(radius, x, candidates);
      return;
    }
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = x[a] - radius;
      hi[a] = x[a] + radius;
    }
    const std::uint64_t low = pieces.Morton.Code(lo);
    const std::uint64_t high = pieces.Morton.Code(hi);
    candidates->Reset();
    for (size_t p = this->FirstInUse; p < std::min(count, this->EndInUse); ++p)
    {
      if (!pieces.Locators[p] || pieces.CodeHi[p] < low || pieces.CodeLo[p] > high)
      {
        continue;
      }
      vtkIdList* found = scratch.PieceCandidates;
      pieces.Locators[p]->FindPointsWithinRadius(radius, x, found);
      const vtkIdType m = found->GetNumberOfIds();
      const vtkIdType first = pieces.First[p];
      const vtkIdType* ids = found->GetPointer(0);
      vtkIdType* out = candidates->WritePointer(candidates->GetNumberOfIds(), m);
      for (vtkIdType i = 0; i < m; ++i)
      {
        out[i] = ids[i] + first;
      }
    }
  }

  LocatorPieces Pieces;
  size_t FirstInUse = 0, EndInUse = static_cast<size_t>(-1); ///< SetPiecesInUse()
  const double* Points;                                      ///< by location
  const vtkIdType* Start; ///< the slots of each location; null: one slot each
  const vtkIdType* SlotIds;
  double Radius;
  int K;
};

} // namespace detail
} // namespace rbfknn

#endif
