// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothSlabCloud.h
 * @brief A pass's search structure streamed by slabs: the cloud cut across its longest
 * axis into slabs at least the search radius thick, and only the slabs a pass is
 * reading held in memory.
 */
#ifndef rbfknnSmoothSlabCloud_h
#define rbfknnSmoothSlabCloud_h

#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSysBuffer.h"
#include "rbfknnSysProgress.h"
#include "rbfknnSysSpatialOrder.h"

#include "vtkSmartPointer.h"

#include <algorithm>
#include <memory>
#include <vector>

class vtkAbstractPointLocator;
class vtkPolyData;

namespace rbfknn
{
namespace detail
{

/**
 * The search structure of one pass over a cloud, streamed (Documentation/Performance.md,
 * "Memory of the smoothing"). The points are ordered by slab, the slabs cut across the
 * longest side of the cloud's box, each at least `radius` thick, and in Morton order
 * within a slab; so every point within the radius of a point of slab s lies in slab
 * s - 1, s or s + 1. A pass over slab s needs those three loaded (Load(): their
 * coordinates copied into their slots and their locators built); once it is done
 * with slab s it unloads slab s - 1 (Unload(): its locators freed and its slots' pages
 * given back to the system). The slots span the whole cloud, as in a SortedCloud,
 * but only the loaded slabs' pages are resident, with their locators: about 3 / S of
 * what a whole-cloud SearchCloud holds for S slabs.
 *
 * The NeighborSearch answers a query at a point of a slab whose neighbour slabs are
 * loaded as it would on the whole cloud: it skips the unloaded slabs' pieces, whose
 * points all lie farther than the radius from the query. Exact duplicates share a
 * slab and are next to each other in it, in id order; when there are any
 * (HasDuplicates()), the locators hold each distinct position once, as a SearchCloud's
 * do: a loaded slab also holds its locations (LocationXYZ(), and the first slot of
 * each), streamed like its slots. A cloud too small or too thin for two slabs has one
 * (NumberOfSlabs() is then 1, and loading it loads the whole cloud).
 */
class SlabCloud
{
public:
  /// At most this many slabs: 3 loaded of 32 hold under a tenth of the cloud.
  static constexpr vtkIdType MaximumSlabs = 32;
  /// At least this many points a slab, where the cloud has that many.
  static constexpr vtkIdType MinimumSlabPoints = 131072;
  /// Whether streaming a pass over n points saves memory: from 4 slabs on (with 3
  /// of 4 loaded, little); below, the pass searches the whole cloud, which costs less
  /// time, since the slabs' boundaries split query groups.
  static bool Pays(vtkIdType n) { return n / MinimumSlabPoints >= 4; }
  /// A slab's locators: one a thread, each on at least this many points.
  static constexpr vtkIdType MinimumPiece = 4096;

  /**
   * The slabs of the points `xyz` (3 doubles each), which must stay in place and keep
   * their values until each slab is loaded; a NeighborSearch of NNSearch(p, k, radius)
   * on them, locators like `prototype` (NewLocatorLike). No slab is loaded yet.
   * `slabPoints`: the least number of points a slab (tests take fewer).
   */
  SlabCloud(const Coordinates& xyz, double radius, int k, vtkAbstractPointLocator* prototype,
    vtkIdType slabPoints = MinimumSlabPoints);
  ~SlabCloud();
  SlabCloud(const SlabCloud&) = delete;
  SlabCloud& operator=(const SlabCloud&) = delete;

  /// True when two points share their coordinates (their slots are then next to each
  /// other, and they are one location).
  bool HasDuplicates() const { return this->Duplicates; }

  vtkIdType NumberOfSlabs() const { return static_cast<vtkIdType>(this->SlabFirst.size()) - 1; }
  /// The slots of slab s: SlabBegin(s) .. SlabEnd(s) - 1.
  vtkIdType SlabBegin(vtkIdType s) const { return this->SlabFirst[s]; }
  vtkIdType SlabEnd(vtkIdType s) const { return this->SlabFirst[s + 1]; }

  /// Copy slab s's points into its slots and build its locators (threaded); nothing
  /// when it is loaded.
  void Load(vtkIdType s);
  /// Free slab s's locators and its slots' pages; nothing when it is not loaded.
  void Unload(vtkIdType s);
  /// The slots of the loaded slabs (which must be consecutive): LoadedBegin() ..
  /// LoadedEnd() - 1; only these may be read.
  vtkIdType LoadedBegin() const { return this->SlabFirst[this->FirstLoaded]; }
  vtkIdType LoadedEnd() const { return this->SlabFirst[this->EndLoaded]; }

  vtkIdType Size() const { return static_cast<vtkIdType>(this->Order.size()); }
  /// The coordinates by slot (only the loaded slots hold theirs).
  const double* Sorted() const { return this->XYZ.data(); }
  /// The point of each slot.
  const vtkIdType* SlotOrder() const { return this->Order.data(); }
  /// The distinct positions the locators hold, 3 doubles each, by location: Sorted()
  /// when there is no duplicate (each slot its own location); only the loaded slabs'
  /// locations hold theirs. Slab s has the locations LocationBegin(s) ..
  /// LocationBegin(s + 1) - 1.
  const double* LocationXYZ() const
  {
    return this->Duplicates ? this->Distinct.data() : this->XYZ.data();
  }
  vtkIdType LocationBegin(vtkIdType s) const { return this->LocationFirst[s]; }
  const NeighborSearch& Search() const { return *this->Searcher; }

  /// The cells across the longest axis that OrderBySlab() groups into slabs (defined
  /// in the source).
  struct Cells;

private:
  /// The slots in slab order (Order, SlabFirst), Morton order within each slab, and
  /// the slabs' pieces and locations: CutIntoCells(), then ScatterBySlab(), then
  /// SortAndCutSlabs().
  void OrderBySlab(const Coordinates& xyz, double radius, vtkIdType slabPoints);
  /// The cells across the longest axis, at least `radius` thick and at most 64 a
  /// slab wanted; sets Morton from the cloud's box.
  Cells CutIntoCells(const double* xyz, vtkIdType n, double radius, vtkIdType wanted);
  /// Order and SlabFirst: the points slab by slab, each slab in index order.
  void ScatterBySlab(const Cells& cells, vtkIdType n, vtkIdType chunks,
    const std::vector<vtkIdType>& counts, const std::vector<vtkIdType>& slabOfCell);
  /// Each slab in Morton order and cut into pieces (threaded over the slabs); then
  /// PieceFirst, PieceSlot, PieceLocation, LocationFirst and Duplicates.
  void SortAndCutSlabs(const double* xyz);
  /// Slab s sorted, the first slots of its pieces and its end into `slots`, the
  /// number of locations of each piece into `locations`.
  void SortAndCutSlab(const double* xyz, vtkIdType s, std::vector<vtkIdType>& slots,
    std::vector<vtkIdType>& locations);
  /// After a Load() or Unload(): the loaded slabs' range, and the pieces they hold
  /// for the search (a query scans only those).
  void LoadedChanged();

  const double* Source;
  vtkSmartPointer<vtkAbstractPointLocator> Prototype;
  MortonGrid Morton;
  Buffer<vtkIdType> Order;
  Coordinates XYZ;                  ///< allocated whole, written and resident slab by slab
  Coordinates Distinct;             ///< by location, as XYZ (duplicates only)
  Buffer<vtkIdType> Start;          ///< the first slot of each location, as XYZ (duplicates only)
  std::vector<vtkIdType> SlabFirst; ///< the first slot of each slab, and Size()
  std::vector<vtkIdType> LocationFirst; ///< the first location of each slab, and their count
  std::vector<vtkIdType> PieceFirst;    ///< the first piece of each slab, and the count
  std::vector<vtkIdType> PieceSlot;     ///< the first slot of each piece, and Size()
  std::vector<vtkIdType> PieceLocation; ///< the first location of each piece, and their count
  std::vector<vtkSmartPointer<vtkAbstractPointLocator>> Locators; ///< by piece
  std::vector<vtkSmartPointer<vtkPolyData>> DataSets;             ///< by piece
  std::vector<unsigned char> Loaded;                              ///< by slab
  vtkIdType FirstLoaded = 0, EndLoaded = 0;                       ///< the loaded slabs (none: 0, 0)
  std::unique_ptr<NeighborSearch> Searcher;
  bool Duplicates = false;
};

/**
 * A streamed pass: `work(b, e)` over the slots of `slabs`, slab by slab, with
 * ForRangesWithProgress() (each slab cut into ranges for a progress bar of about 32
 * steps). Before the first range of slab s, s and s + 1 are loaded (s - 1 already is);
 * after its last, `finished(s)` runs (while the slab is still loaded) and slab s - 1,
 * which no later slab reads, is unloaded. False when aborted.
 */
template <typename Work, typename Finished>
bool ForSlabsWithProgress(vtkAlgorithm* algorithm, SlabCloud& slabs, double begin, double span,
  Work& work, Finished&& finished)
{
  const vtkIdType count = slabs.NumberOfSlabs();
  const vtkIdType steps = std::max<vtkIdType>(1, std::min<vtkIdType>(32, slabs.Size() / 4096));
  const vtkIdType cuts = std::max<vtkIdType>(1, steps / count);
  std::vector<vtkIdType> bounds, slabOf;
  for (vtkIdType s = 0; s < count; ++s)
  {
    const vtkIdType first = slabs.SlabBegin(s), size = slabs.SlabEnd(s) - first;
    for (vtkIdType c = 0; c < cuts; ++c)
    {
      bounds.push_back(first + size * c / cuts);
      slabOf.push_back(s);
    }
  }
  bounds.push_back(slabs.Size());
  slabOf.push_back(count);
  return ForRangesWithProgress(
    algorithm, bounds, begin, span,
    [&](vtkIdType r)
    {
      if (r == 0 || slabOf[r - 1] != slabOf[r])
      {
        slabs.Load(slabOf[r]);
        slabs.Load(slabOf[r] + 1);
      }
    },
    work,
    [&](vtkIdType r)
    {
      const vtkIdType s = slabOf[r];
      if (slabOf[r + 1] != s)
      {
        finished(s);
        slabs.Unload(s - 1);
      }
    });
}

} // namespace detail
} // namespace rbfknn

#endif
