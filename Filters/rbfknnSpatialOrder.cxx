// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSpatialOrder.h"

#include "rbfknnProgress.h"

#include "vtkSMPTools.h"

#include <algorithm>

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

std::uint64_t MortonFrame::Code(const double x[3]) const
{
  std::uint64_t code = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double cell = std::max(0.0, std::min((x[a] - this->Lo[a]) * this->Scale[a], 2097151.0));
    code |= SpreadBits(static_cast<std::uint64_t>(cell)) << a;
  }
  return code;
}

Buffer<vtkIdType> SpatialOrder(
  const Coordinates& xyz, MortonFrame* frame, Buffer<std::uint64_t>* sortedCodes)
{
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  Buffer<vtkIdType> order(n);
  if (n == 0)
  {
    return order;
  }
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = hi[a] = xyz[a];
  }
  for (vtkIdType i = 1; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], xyz[3 * i + a]);
      hi[a] = std::max(hi[a], xyz[3 * i + a]);
    }
  }
  MortonFrame morton;
  for (int a = 0; a < 3; ++a)
  {
    morton.Lo[a] = lo[a];
    morton.Scale[a] = hi[a] > lo[a] ? 2097151.0 / (hi[a] - lo[a]) : 0.0;
  }
  Buffer<std::uint64_t> codes(n);
  vtkSMPTools::For(0, n, Grain(n, 10),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        codes[i] = morton.Code(&xyz[3 * i]);
        order[i] = i;
      }
    });
  // Within a code, by coordinates: exact duplicates end up next to each other, in
  // index order (CollapseDuplicates). Codes rarely tie except at duplicates.
  vtkSMPTools::Sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b)
    {
      if (codes[a] != codes[b])
      {
        return codes[a] < codes[b];
      }
      for (int c = 0; c < 3; ++c)
      {
        if (xyz[3 * a + c] != xyz[3 * b + c])
        {
          return xyz[3 * a + c] < xyz[3 * b + c];
        }
      }
      return a < b;
    });
  if (frame)
  {
    *frame = morton;
  }
  if (sortedCodes)
  {
    sortedCodes->resize(n);
    for (vtkIdType j = 0; j < n; ++j)
    {
      (*sortedCodes)[j] = codes[order[j]];
    }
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
  vtkSMPTools::For(0, n, Grain(n, 5),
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
  auto same = [&](vtkIdType a, vtkIdType b)
  {
    return xyz[3 * a] == xyz[3 * b] && xyz[3 * a + 1] == xyz[3 * b + 1] &&
      xyz[3 * a + 2] == xyz[3 * b + 2];
  };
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
  vtkIdType u = 0;
  for (vtkIdType j = 0; j < n; ++j)
  {
    if (j == 0 || !same(j, j - 1))
    {
      std::copy_n(&xyz[3 * j], 3, &locations.XYZ[3 * u]);
      locations.Start[u++] = j;
    }
  }
  locations.Start[count] = n;
  return locations;
}

} // namespace detail
} // namespace rbfknn
