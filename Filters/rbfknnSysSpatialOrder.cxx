// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSysSpatialOrder.h"

#include "rbfknnSysProgress.h"
#include "rbfknnSysThreads.h"

#include "vtkSMPThreadLocal.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace rbfknn
{
namespace detail
{

namespace
{
/// The 21 low bits of v spread to every third bit.
std::uint64_t SpreadBits(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
} // namespace

std::uint64_t MortonGrid::Code(const double x[3]) const
{
  std::uint64_t code = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double cell = std::max(0.0, std::min((x[a] - this->Lo[a]) * this->Scale[a], 2097151.0));
    code |= SpreadBits(static_cast<std::uint64_t>(cell)) << a;
  }
  return code;
}

namespace
{
/// A point's Morton code and index, the key and value the sort moves together.
struct Keyed
{
  std::uint64_t Code;
  vtkIdType Index;
};

/// The first item of chunk c of `chunks` over n items.
vtkIdType ChunkBegin(vtkIdType n, vtkIdType chunks, vtkIdType c)
{
  return n * c / chunks;
}

/**
 * Sort `items` by Code, stably (equal codes keep their order): a least-significant-
 * digit radix sort, 11 bits a digit, that skips the digits every code shares. Each
 * digit is two threaded loops over fixed chunks of the items: their histograms, then
 * the stable scatter of each chunk to its buckets' offsets. Small inputs take one
 * chunk, on the calling thread.
 */
void SortByCode(Buffer<Keyed>& items)
{
  constexpr int Bits = 11;
  constexpr vtkIdType Buckets = vtkIdType(1) << Bits;
  constexpr std::uint64_t Mask = Buckets - 1;
  const vtkIdType n = static_cast<vtkIdType>(items.size());
  const vtkIdType chunks = PassChunks(n);
  std::uint64_t varying = 0;
  for (vtkIdType i = 1; i < n; ++i)
  {
    varying |= items[i].Code ^ items[0].Code;
  }
  Buffer<Keyed> other(n);
  Keyed* source = items.data();
  Keyed* target = other.data();
  std::vector<vtkIdType> offsets(static_cast<size_t>(chunks * Buckets));
  for (int shift = 0; shift < 64; shift += Bits)
  {
    if (((varying >> shift) & Mask) == 0)
    {
      continue; // every code has this digit
    }
    rbfknn::detail::For(0, chunks, 1,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType c = b; c < e; ++c)
        {
          vtkIdType* row = &offsets[c * Buckets];
          std::fill_n(row, Buckets, 0);
          for (vtkIdType i = ChunkBegin(n, chunks, c); i < ChunkBegin(n, chunks, c + 1); ++i)
          {
            ++row[(source[i].Code >> shift) & Mask];
          }
        }
      });
    // Bucket by bucket, chunk by chunk: where each chunk writes its first item of
    // each bucket.
    vtkIdType sum = 0;
    for (vtkIdType d = 0; d < Buckets; ++d)
    {
      for (vtkIdType c = 0; c < chunks; ++c)
      {
        const vtkIdType count = offsets[c * Buckets + d];
        offsets[c * Buckets + d] = sum;
        sum += count;
      }
    }
    rbfknn::detail::For(0, chunks, 1,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType c = b; c < e; ++c)
        {
          vtkIdType* row = &offsets[c * Buckets];
          for (vtkIdType i = ChunkBegin(n, chunks, c); i < ChunkBegin(n, chunks, c + 1); ++i)
          {
            target[row[(source[i].Code >> shift) & Mask]++] = source[i];
          }
        }
      });
    std::swap(source, target);
  }
  if (source != items.data())
  {
    items.swap(other);
  }
}

/// PointBounds(). The loop waits on memory (2 ns a point, the first read of the
/// cloud): one chunk a thread from 262,144 points on (400,000 points on 2 threads:
/// 0.56-0.61 against 0.77 ms).
template <typename T>
bool Bounds(const T* xyz, vtkIdType n, double lo[3], double hi[3])
{
  const vtkIdType chunks = ChunkCount(n, 131072);
  struct Box
  {
    double Value[6] = { HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
    bool Finite = true;
  };
  vtkSMPThreadLocal<Box> boxes;
  rbfknn::detail::For(0, n, std::max<vtkIdType>(1, (n + chunks - 1) / chunks),
    [&](vtkIdType b, vtkIdType e)
    {
      Box& box = boxes.Local();
      for (vtkIdType i = b; i < e; ++i)
      {
        for (int a = 0; a < 3; ++a)
        {
          const double v = static_cast<double>(xyz[3 * i + a]);
          box.Value[a] = std::min(box.Value[a], v);
          box.Value[3 + a] = std::max(box.Value[3 + a], v);
          box.Finite = box.Finite && std::isfinite(v);
        }
      }
    });
  const Box empty;
  std::copy_n(empty.Value, 3, lo);
  std::copy_n(empty.Value + 3, 3, hi);
  bool finite = true;
  for (const Box& box : boxes)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], box.Value[a]);
      hi[a] = std::max(hi[a], box.Value[3 + a]);
    }
    finite = finite && box.Finite;
  }
  return finite;
}
} // namespace

bool PointBounds(const double* xyz, vtkIdType n, double lo[3], double hi[3])
{
  return Bounds(xyz, n, lo, hi);
}

bool PointBounds(const float* xyz, vtkIdType n, double lo[3], double hi[3])
{
  return Bounds(xyz, n, lo, hi);
}

void CloudBounds(const double* xyz, vtkIdType n, double lo[3], double hi[3])
{
  PointBounds(xyz, n, lo, hi);
  if (n == 0)
  {
    std::fill_n(lo, 3, 0.0);
    std::fill_n(hi, 3, 0.0);
  }
}

MortonGrid MortonGrid::Of(const double lo[3], const double hi[3])
{
  MortonGrid morton;
  for (int a = 0; a < 3; ++a)
  {
    morton.Lo[a] = lo[a];
    morton.Scale[a] = hi[a] > lo[a] ? 2097151.0 / (hi[a] - lo[a]) : 0.0;
  }
  return morton;
}

void SortSpatially(const double* xyz, const MortonGrid& morton, const vtkIdType* ids, vtkIdType n,
  vtkIdType* sorted, std::uint64_t* sortedCodes)
{
  if (n == 0)
  {
    return;
  }
  Buffer<Keyed> items(n);
  rbfknn::detail::For(0, n, Grain(n, 10),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType j = b; j < e; ++j)
      {
        const vtkIdType i = ids ? ids[j] : j;
        items[j] = Keyed{ morton.Code(xyz + 3 * i), i };
      }
    });
  SortByCode(items);
  // Within a code, by coordinates, then index: exact duplicates end up next to each
  // other, in index order (CollapseDuplicates). Codes rarely tie except at
  // duplicates. First the runs of one code (each found by the chunk it starts in),
  // then each run sorted.
  const vtkIdType chunks = PassChunks(n);
  std::vector<std::vector<std::pair<vtkIdType, vtkIdType>>> runs(chunks);
  rbfknn::detail::For(0, chunks, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        const vtkIdType last = ChunkBegin(n, chunks, c + 1);
        for (vtkIdType run = ChunkBegin(n, chunks, c); run < last; ++run)
        {
          if (run + 1 < n && items[run + 1].Code == items[run].Code &&
            (run == 0 || items[run - 1].Code != items[run].Code))
          {
            vtkIdType end = run + 2;
            while (end < n && items[end].Code == items[run].Code)
            {
              ++end;
            }
            runs[c].emplace_back(run, end);
          }
        }
      }
    });
  std::vector<std::pair<vtkIdType, vtkIdType>> ties;
  for (const auto& list : runs)
  {
    ties.insert(ties.end(), list.begin(), list.end());
  }
  // A run is a few points as a rule (about 200 ns to sort): grains of many runs.
  const vtkIdType numberOfTies = static_cast<vtkIdType>(ties.size());
  rbfknn::detail::For(0, numberOfTies, Grain(numberOfTies, 200),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType t = b; t < e; ++t)
      {
        std::sort(items.begin() + ties[t].first, items.begin() + ties[t].second,
          [&](const Keyed& p, const Keyed& q)
          {
            for (int a = 0; a < 3; ++a)
            {
              if (xyz[3 * p.Index + a] != xyz[3 * q.Index + a])
              {
                return xyz[3 * p.Index + a] < xyz[3 * q.Index + a];
              }
            }
            return p.Index < q.Index;
          });
      }
    });
  rbfknn::detail::For(0, n, Grain(n, 2),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType j = b; j < e; ++j)
      {
        sorted[j] = items[j].Index;
        if (sortedCodes)
        {
          sortedCodes[j] = items[j].Code;
        }
      }
    });
}

Buffer<vtkIdType> SpatialOrder(
  const Coordinates& xyz, MortonGrid* frame, Buffer<std::uint64_t>* sortedCodes)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  Buffer<vtkIdType> order(n);
  double lo[3], hi[3];
  CloudBounds(xyz.data(), n, lo, hi);
  const MortonGrid morton = MortonGrid::Of(lo, hi);
  if (sortedCodes)
  {
    sortedCodes->resize(n);
  }
  SortSpatially(
    xyz.data(), morton, nullptr, n, order.data(), sortedCodes ? sortedCodes->data() : nullptr);
  if (frame)
  {
    *frame = morton;
  }
  return order;
}

vtkIdType SortedCloud::Locate(const double x[3]) const
{
  const std::uint64_t code = this->Morton.Code(x);
  return static_cast<vtkIdType>(
    std::lower_bound(this->Codes.begin(), this->Codes.end(), code) - this->Codes.begin());
}

SortedCloud SortedCopy(const Coordinates& xyz, bool withCodes)
{
  SortedCloud sorted;
  sorted.Order = SpatialOrder(xyz, &sorted.Morton, withCodes ? &sorted.Codes : nullptr);
  const vtkIdType n = static_cast<vtkIdType>(sorted.Order.size());
  sorted.XYZ.resize(3 * n);
  rbfknn::detail::For(0, n, Grain(n, 5),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType j = b; j < e; ++j)
      {
        std::copy_n(&xyz[3 * sorted.Order[j]], 3, &sorted.XYZ[3 * j]);
      }
    });
  return sorted;
}

Locations CollapseDuplicates(const Coordinates& xyz)
{
  Locations locations;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  auto same = [&](vtkIdType a, vtkIdType b) { return SamePosition(&xyz[3 * a], &xyz[3 * b]); };
  vtkIdType count = n > 0 ? 1 : 0;
  for (vtkIdType j = 1; j < n; ++j)
  {
    count += same(j, j - 1) ? 0 : 1;
  }
  if (count == n)
  {
    return locations; // no duplicates: each slot is its own location
  }
  locations.XYZ.resize(3 * count);
  locations.Start.resize(count + 1);
  WriteLocations(xyz.data(), 0, n, locations.XYZ.data(), locations.Start.data());
  locations.Start[count] = n;
  return locations;
}

vtkIdType WriteLocations(
  const double* xyz, vtkIdType begin, vtkIdType end, double* locationXYZ, vtkIdType* start)
{
  vtkIdType u = 0;
  for (vtkIdType j = begin; j < end; ++j)
  {
    if (j == begin || !SamePosition(xyz + 3 * j, xyz + 3 * (j - 1)))
    {
      std::copy_n(xyz + 3 * j, 3, locationXYZ + 3 * u);
      start[u++] = j;
    }
  }
  return u;
}

} // namespace detail
} // namespace rbfknn
