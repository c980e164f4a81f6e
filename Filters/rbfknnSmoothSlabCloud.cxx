// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSmoothSlabCloud.h"

#include "rbfknnSharedSearchCloud.h"
#include "rbfknnSysProgress.h"
#include "rbfknnSysThreads.h"

#include "vtkAbstractPointLocator.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

namespace rbfknn
{
namespace detail
{

SlabCloud::SlabCloud(const Coordinates& xyz, double radius, int k,
  vtkAbstractPointLocator* prototype, vtkIdType slabPoints)
  : Source(xyz.data())
  , Prototype(prototype)
{
  this->OrderBySlab(xyz, radius, slabPoints);
  const vtkIdType n = this->Size();
  // Uninitialized: no page of them is resident before its slab is loaded.
  this->XYZ.resize(3 * static_cast<size_t>(n));
  if (this->Duplicates)
  {
    const vtkIdType locations = this->LocationFirst.back();
    this->Distinct.resize(3 * static_cast<size_t>(locations));
    this->Start.resize(static_cast<size_t>(locations) + 1);
  }
  const size_t pieces = static_cast<size_t>(this->PieceFirst.back());
  LocatorPieces parts;
  parts.Morton = this->Morton;
  parts.Locators.assign(pieces, nullptr);
  parts.First.assign(this->PieceLocation.begin(), this->PieceLocation.end() - 1);
  parts.CodeLo.assign(pieces, 0);
  parts.CodeHi.assign(pieces, 0);
  this->Locators.resize(pieces);
  this->DataSets.resize(pieces);
  this->Loaded.assign(this->NumberOfSlabs(), 0);
  this->Searcher = std::unique_ptr<NeighborSearch>(new NeighborSearch(parts, this->LocationXYZ(),
    this->Duplicates ? this->Start.data() : nullptr, this->Order.data(), radius, k));
}

SlabCloud::~SlabCloud() = default;

/// The cells across the cloud's longest axis that the slabs are made of: cell Of(i)
/// holds point i.
struct SlabCloud::Cells
{
  const double* XYZ;
  int Axis;
  vtkIdType Count;
  double PerCell; // cells a unit of length (0 for one cell)
  double Base;
  vtkIdType Of(vtkIdType i) const
  {
    const auto c =
      static_cast<vtkIdType>((this->XYZ[3 * i + this->Axis] - this->Base) * this->PerCell);
    return std::min(c, this->Count - 1);
  }
};

namespace
{
/// The points of each cell, by chunk of points (chunks rows of cells.Count), so that
/// the scatter can write each chunk's points in index order.
std::vector<vtkIdType> CountByChunk(const SlabCloud::Cells& cells, vtkIdType n, vtkIdType chunks)
{
  std::vector<vtkIdType> counts(static_cast<size_t>(chunks * cells.Count), 0);
  rbfknn::detail::For(0, chunks, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        vtkIdType* row = &counts[c * cells.Count];
        for (vtkIdType i = n * c / chunks; i < n * (c + 1) / chunks; ++i)
        {
          ++row[cells.Of(i)];
        }
      }
    });
  return counts;
}

/// The slab of each cell: slabs of whole cells, each closed once the points so far
/// reach its share of n, at most `wanted` of them.
std::vector<vtkIdType> SlabOfCell(const std::vector<vtkIdType>& counts, vtkIdType chunks,
  vtkIdType cells, vtkIdType n, vtkIdType wanted)
{
  std::vector<vtkIdType> slabOfCell(cells);
  vtkIdType slab = 0, sum = 0;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    slabOfCell[c] = slab;
    for (vtkIdType chunk = 0; chunk < chunks; ++chunk)
    {
      sum += counts[chunk * cells + c];
    }
    if (slab + 1 < wanted && c + 1 < cells && sum >= n * (slab + 1) / wanted)
    {
      ++slab;
    }
  }
  return slabOfCell;
}
} // namespace

void SlabCloud::OrderBySlab(const Coordinates& coordinates, double radius, vtkIdType slabPoints)
{
  const double* xyz = coordinates.data();
  const vtkIdType n = static_cast<vtkIdType>(coordinates.size() / 3);
  this->Order.resize(n);
  const vtkIdType wanted =
    std::max<vtkIdType>(1, std::min(MaximumSlabs, n / std::max<vtkIdType>(1, slabPoints)));
  const Cells cells = this->CutIntoCells(xyz, n, radius, wanted);
  const vtkIdType chunks = PassChunks(n);
  const std::vector<vtkIdType> counts = CountByChunk(cells, n, chunks);
  this->ScatterBySlab(cells, n, chunks, counts, SlabOfCell(counts, chunks, cells.Count, n, wanted));
  this->SortAndCutSlabs(xyz);
}

SlabCloud::Cells SlabCloud::CutIntoCells(
  const double* xyz, vtkIdType n, double radius, vtkIdType wanted)
{
  double lo[3], hi[3];
  CloudBounds(xyz, n, lo, hi);
  this->Morton = MortonGrid::Of(lo, hi);
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    axis = hi[a] - lo[a] > hi[axis] - lo[axis] ? a : axis;
  }
  const double extent = hi[axis] - lo[axis];
  // Cells across the axis at least the radius thick (a hair more, so that rounding
  // never brings two points of slabs that are not neighbours within the radius), at
  // most 64 a slab wanted; the slabs are runs of whole cells, so two points with a
  // slab between them are farther apart than the radius.
  const double thick =
    radius * (1.0 + 1e-6) + 1e-12 * std::max(std::abs(lo[axis]), std::abs(hi[axis]));
  const double fit = extent / thick; // NaN when both are 0
  const vtkIdType count = wanted < 2 || !(fit >= 2.0)
    ? 1
    : static_cast<vtkIdType>(std::min(fit, 64.0 * static_cast<double>(wanted)));
  const double perCell = count > 1 ? static_cast<double>(count) / extent : 0.0;
  return Cells{ xyz, axis, count, perCell, lo[axis] };
}

void SlabCloud::ScatterBySlab(const Cells& cells, vtkIdType n, vtkIdType chunks,
  const std::vector<vtkIdType>& counts, const std::vector<vtkIdType>& slabOfCell)
{
  const vtkIdType slabs = slabOfCell.back() + 1;
  // Where each chunk writes its first point of each slab: slab by slab, chunk by
  // chunk, so that a slab holds its points in index order before the sort.
  std::vector<vtkIdType> offsets(static_cast<size_t>(chunks * slabs), 0);
  for (vtkIdType chunk = 0; chunk < chunks; ++chunk)
  {
    for (vtkIdType c = 0; c < cells.Count; ++c)
    {
      offsets[chunk * slabs + slabOfCell[c]] += counts[chunk * cells.Count + c];
    }
  }
  this->SlabFirst.resize(slabs + 1);
  vtkIdType slot = 0;
  for (vtkIdType s = 0; s < slabs; ++s)
  {
    this->SlabFirst[s] = slot;
    for (vtkIdType chunk = 0; chunk < chunks; ++chunk)
    {
      const vtkIdType count = offsets[chunk * slabs + s];
      offsets[chunk * slabs + s] = slot;
      slot += count;
    }
  }
  this->SlabFirst[slabs] = n;
  rbfknn::detail::For(0, chunks, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        vtkIdType* row = &offsets[c * slabs];
        for (vtkIdType i = n * c / chunks; i < n * (c + 1) / chunks; ++i)
        {
          this->Order[row[slabOfCell[cells.Of(i)]]++] = i;
        }
      }
    });
}

void SlabCloud::SortAndCutSlabs(const double* xyz)
{
  const vtkIdType slabs = this->NumberOfSlabs();
  // `slots`: the first slot of each slab's pieces, and its end; `locations`: the
  // distinct positions of each piece.
  std::vector<std::vector<vtkIdType>> slots(slabs), locations(slabs);
  rbfknn::detail::For(0, slabs, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType s = b; s < e; ++s)
      {
        this->SortAndCutSlab(xyz, s, slots[s], locations[s]);
      }
    });
  this->PieceFirst.assign(1, 0);
  this->LocationFirst.assign(1, 0);
  vtkIdType location = 0;
  for (vtkIdType s = 0; s < slabs; ++s)
  {
    for (size_t p = 0; p < locations[s].size(); ++p)
    {
      this->PieceSlot.push_back(slots[s][p]);
      this->PieceLocation.push_back(location);
      location += locations[s][p];
    }
    this->PieceFirst.push_back(static_cast<vtkIdType>(this->PieceSlot.size()));
    this->LocationFirst.push_back(location);
  }
  const vtkIdType n = this->Size();
  this->PieceSlot.push_back(n);
  this->PieceLocation.push_back(location);
  this->Duplicates = location < n;
}

void SlabCloud::SortAndCutSlab(
  const double* xyz, vtkIdType s, std::vector<vtkIdType>& slots, std::vector<vtkIdType>& locations)
{
  // Morton order within the slab puts exact duplicates, which share a cell, next to
  // each other in id order; the pieces (one a thread) start at the first slot of a
  // location, so that a location lies in one piece. An empty slab has no piece.
  const vtkIdType begin = this->SlabFirst[s], end = this->SlabFirst[s + 1];
  vtkIdType* ids = this->Order.data() + begin;
  SortSpatially(xyz, this->Morton, ids, end - begin, ids);
  auto fresh = [&](vtkIdType o) // slot o is the first of its location
  { return o == begin || !SamePosition(xyz + 3 * this->Order[o], xyz + 3 * this->Order[o - 1]); };
  const vtkIdType pieces = end > begin ? ChunkCount(end - begin, MinimumPiece) : 0;
  vtkIdType cut = begin;
  for (vtkIdType p = 0; p < pieces; ++p)
  {
    cut = std::max(cut, begin + (end - begin) * p / pieces);
    while (cut < end && !fresh(cut))
    {
      ++cut;
    }
    slots.push_back(cut);
  }
  slots.push_back(end);
  for (vtkIdType p = 0; p < pieces; ++p)
  {
    vtkIdType count = 0;
    for (vtkIdType o = slots[p]; o < slots[p + 1]; ++o)
    {
      count += fresh(o) ? 1 : 0;
    }
    locations.push_back(count);
  }
}

void SlabCloud::Load(vtkIdType s)
{
  if (s < 0 || s >= this->NumberOfSlabs() || this->Loaded[s])
  {
    return;
  }
  this->Loaded[s] = 1;
  const vtkIdType first = this->PieceFirst[s], last = this->PieceFirst[s + 1];
  std::vector<std::uint64_t> lo(last - first), hi(last - first);
  // Each piece's points copied (and, with duplicates, its locations: the first slot
  // of each position) and its locator built, on the thread that takes it. A piece
  // that a long run of copies left without a slot gets no locator.
  rbfknn::detail::For(first, last, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType p = b; p < e; ++p)
      {
        const vtkIdType begin = this->PieceSlot[p], end = this->PieceSlot[p + 1];
        for (vtkIdType j = begin; j < end; ++j)
        {
          std::copy_n(this->Source + 3 * this->Order[j], 3, &this->XYZ[3 * j]);
        }
        const vtkIdType u0 = this->PieceLocation[p], u1 = this->PieceLocation[p + 1];
        if (this->Duplicates)
        {
          WriteLocations(
            this->XYZ.data(), begin, end, this->Distinct.data() + 3 * u0, this->Start.data() + u0);
        }
        if (u1 > u0)
        {
          const double* at = this->LocationXYZ();
          this->Locators[p] = NewLocatorLike(this->Prototype);
          this->DataSets[p] = BuildLocator(this->Locators[p], at + 3 * u0, u1 - u0);
          lo[p - first] = this->Morton.Code(at + 3 * u0);
          hi[p - first] = this->Morton.Code(at + 3 * (u1 - 1));
        }
      }
    });
  if (this->Duplicates)
  {
    // The end of the slab's last location: the next slab's first slot.
    this->Start[this->LocationFirst[s + 1]] = this->SlabFirst[s + 1];
  }
  for (vtkIdType p = first; p < last; ++p)
  {
    this->Searcher->SetPiece(p, this->Locators[p], lo[p - first], hi[p - first]);
  }
  this->LoadedChanged();
}

void SlabCloud::LoadedChanged()
{
  // The loaded slabs are consecutive: their slots and pieces too.
  const auto first = std::find(this->Loaded.begin(), this->Loaded.end(), 1);
  const auto end = std::find(first, this->Loaded.end(), 0);
  this->FirstLoaded = first == end ? 0 : first - this->Loaded.begin();
  this->EndLoaded = first == end ? 0 : end - this->Loaded.begin();
  this->Searcher->SetPiecesInUse(static_cast<size_t>(this->PieceFirst[this->FirstLoaded]),
    static_cast<size_t>(this->PieceFirst[this->EndLoaded]));
}

void SlabCloud::Unload(vtkIdType s)
{
  if (s < 0 || s >= this->NumberOfSlabs() || !this->Loaded[s])
  {
    return;
  }
  this->Loaded[s] = 0;
  for (vtkIdType p = this->PieceFirst[s]; p < this->PieceFirst[s + 1]; ++p)
  {
    this->Searcher->SetPiece(p, nullptr, 0, 0);
    this->Locators[p] = nullptr;
    this->DataSets[p] = nullptr;
  }
  this->LoadedChanged();
  const vtkIdType begin = this->SlabBegin(s), end = this->SlabEnd(s);
  if (end > begin)
  {
    ReleasePages(this->XYZ.data() + 3 * begin, 3 * sizeof(double) * (end - begin));
  }
  const vtkIdType u0 = this->LocationFirst[s], u1 = this->LocationFirst[s + 1];
  if (this->Duplicates && u1 > u0)
  {
    ReleasePages(this->Distinct.data() + 3 * u0, 3 * sizeof(double) * (u1 - u0));
    // Start[u0] stays: it ends the previous slab's last location, which may be loaded.
    ReleasePages(this->Start.data() + u0 + 1, sizeof(vtkIdType) * (u1 - u0 - 1));
  }
}

} // namespace detail
} // namespace rbfknn
