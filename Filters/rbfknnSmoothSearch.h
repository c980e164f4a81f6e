// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSmoothSearch.h
 * @brief The search structure of one pass of vtkRBFKNNSmoothFilter (PassSearch), and
 * the arrays its passes write by point or slot.
 */
#ifndef rbfknnSmoothSearch_h
#define rbfknnSmoothSearch_h

#include "rbfknnSharedNeighborhood.h"
#include "rbfknnSharedSearchCloud.h"
#include "rbfknnSmoothSlabCloud.h"
#include "rbfknnSysBuffer.h"
#include "rbfknnSysProgress.h"

#include <algorithm>
#include <memory>
#include <vector>

class vtkAbstractPointLocator;
class vtkAlgorithm;

namespace rbfknn
{
namespace detail
{

// The run's arrays by point or slot, in huge pages when large (rbfknnSysBuffer.h): a pass
// writes them in the input's order as it walks the slots in spatial order, so at
// random in a large cloud, where small pages would cost a TLB miss a write.
using IntArray = Buffer<int>;
using FlagArray = Buffer<unsigned char>;
using DoubleArray = Buffer<double>;
using IdArray = Buffer<vtkIdType>;

/**
 * A pass's search structure on the working set's points, and NNSearch(p, k, r) on it:
 * a whole-cloud SearchCloud (a copy sorted for locality, locators of the prototype's
 * class on it), or, for a streamed pass, a SlabCloud, which holds only the slabs the
 * pass is reading.
 */
class PassSearch
{
public:
  /// `streamed`: by slabs where that saves memory (SlabCloud::Pays()).
  PassSearch(const Coordinates& xyz, double radius, int k, vtkAbstractPointLocator* prototype,
    bool streamed = false);
  ~PassSearch();
  PassSearch(const PassSearch&) = delete;
  PassSearch& operator=(const PassSearch&) = delete;

  vtkIdType Size() const
  {
    return this->Slabs ? this->Slabs->Size()
                       : static_cast<vtkIdType>(this->Cloud->Sorted.Order.size());
  }
  const double* Sorted() const
  {
    return this->Slabs ? this->Slabs->Sorted() : this->Cloud->Sorted.XYZ.data();
  }
  const vtkIdType* Order() const
  {
    return this->Slabs ? this->Slabs->SlotOrder() : this->Cloud->Sorted.Order.data();
  }
  const NeighborSearch& Search() const
  {
    return this->Slabs ? this->Slabs->Search() : *this->Whole;
  }
  /// The SlabCloud of a streamed pass, or null.
  SlabCloud* Streamed() const { return this->Slabs.get(); }
  /// The slots whose coordinates may be read now: all, or the loaded slabs'.
  vtkIdType ReadableBegin() const { return this->Slabs ? this->Slabs->LoadedBegin() : 0; }
  vtkIdType ReadableEnd() const { return this->Slabs ? this->Slabs->LoadedEnd() : this->Size(); }

  /// visit(o, neighbors) for the slots o in [begin, end), with neighbors = NNSearch of
  /// slot o; groups of consecutive slots (close in space) share one locator query.
  template <typename Visit>
  void ForNeighborhoods(
    vtkIdType begin, vtkIdType end, NeighborScratch& scratch, Visit&& visit) const
  {
    // The slots around a group bound its k-th distance (NeighborSearch::BoundGuess).
    // Larger groups need fewer locator queries, until FindGroup has to split the
    // groups spread too wide.
    constexpr vtkIdType group = 32;
    const NeighborSearch& search = this->Search();
    const double* sorted = this->Sorted();
    const vtkIdType lo = this->ReadableBegin(), hi = this->ReadableEnd();
    const vtkIdType k = search.GetNumberOfNeighbors();
    for (vtkIdType o = begin; o < end; o += group)
    {
      const int count = static_cast<int>(std::min(group, end - o));
      const vtkIdType first = std::max(lo, o - k);
      const vtkIdType last = std::min(hi, o + count + k);
      search.BoundGuess(sorted + 3 * o, sorted + 3 * first, last - first, scratch);
      search.FindGroup(sorted + 3 * o, count, scratch,
        [&](int j, const std::vector<Neighbor>& neighbors) { visit(o + j, neighbors); });
    }
  }

  /// `work(b, e)` over every slot, with progress over [begin, begin + span]: slab by
  /// slab when streamed (ForSlabsWithProgress, `finished(s)` after slab s), else over
  /// the whole cloud at once (ForWithProgress; `finished` is not called).
  template <typename Work, typename Finished>
  void ForEachSlot(
    vtkAlgorithm* algorithm, double begin, double span, Work& work, Finished&& finished) const
  {
    if (this->Slabs)
    {
      ForSlabsWithProgress(algorithm, *this->Slabs, begin, span, work, finished);
    }
    else
    {
      ForWithProgress(algorithm, this->Size(), begin, span, work);
    }
  }

private:
  std::unique_ptr<SearchCloud> Cloud;
  std::unique_ptr<NeighborSearch> Whole;
  std::unique_ptr<SlabCloud> Slabs;
};

} // namespace detail
} // namespace rbfknn

#endif
