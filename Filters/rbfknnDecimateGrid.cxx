// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnDecimateGrid.h"

#include "rbfknnSysProgress.h"

#include "vtkSMPTools.h"

#include <atomic>
#include <limits>

namespace rbfknn
{
namespace detail
{

namespace
{
/// TotalBoxVolume() counts up to this, above both limits.
constexpr std::int64_t BoxVolumeCap = std::int64_t(1) << 40;

/// a * b, or -1 when it overflows int64 (a, b > 0).
std::int64_t CheckedProduct(std::int64_t a, std::int64_t b)
{
  return a > std::numeric_limits<std::int64_t>::max() / b ? -1 : a * b;
}
} // namespace

bool DecimationGrid::Define(const double range[3], const int resolution[3])
{
  std::int64_t total = 1;
  for (int a = 0; a < 3; ++a)
  {
    if (range[a] > 0.0)
    {
      this->Spacing[a] = range[a] / resolution[a];
      this->InverseSpacing[a] = 1.0 / this->Spacing[a];
      this->Count[a] = static_cast<std::int64_t>(resolution[a]) + 1;
    }
    total = total < 0 ? -1 : CheckedProduct(total, this->Count[a]);
  }
  this->NumberOfNodes = total;
  return total > 0;
}

std::int64_t DecimationGrid::TotalBoxVolume(const Coordinates& q) const
{
  const vtkIdType n = static_cast<vtkIdType>(q.size() / 3);
  std::atomic<std::int64_t> boxes{ 0 };
  For(0, n, Grain(n, 10),
    [&](vtkIdType b, vtkIdType e)
    {
      std::int64_t local = 0;
      for (vtkIdType i = b; i < e; ++i)
      {
        local = std::min(local + this->BoxVolume(&q[3 * i]), BoxVolumeCap);
      }
      boxes += local;
    });
  return std::min(boxes.load(), BoxVolumeCap);
}

bool DecimationGrid::CandidateNodes(
  const Coordinates& q, bool byCells, Buffer<std::int64_t>& nodes) const
{
  if (!(byCells ? this->DilatedCells(q, nodes) : this->BoxNodes(q, nodes)))
  {
    return false;
  }
  vtkSMPTools::Sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return true;
}

/// The nodes in each point's box, with repetition; false beyond MaximumCandidatePairs.
bool DecimationGrid::BoxNodes(const Coordinates& q, Buffer<std::int64_t>& nodes) const
{
  const vtkIdType n = static_cast<vtkIdType>(q.size() / 3);
  Buffer<std::int64_t> offsets(n + 1);
  offsets[0] = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets[i + 1] = offsets[i] + this->BoxVolume(&q[3 * i]);
    if (offsets[i + 1] > MaximumCandidatePairs)
    {
      return false;
    }
  }
  nodes.resize(offsets[n]);
  For(0, n, Grain(n, 20),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        std::int64_t* out = nodes.data() + offsets[i];
        this->ForEachBoxNode(&q[3 * i], [&](std::int64_t id, const double*) { *out++ = id; });
      }
    });
  return true;
}

/// The occupied grid cells (cell c spans [h c, h (c + 1)] per axis), each once.
std::vector<DecimationGrid::Cell> DecimationGrid::OccupiedCells(const Coordinates& q) const
{
  const vtkIdType n = static_cast<vtkIdType>(q.size() / 3);
  Buffer<std::int64_t> ids(n); // the node id of each point's cell's lower corner
  For(0, n, Grain(n, 10),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        std::int64_t c[3];
        for (int a = 0; a < 3; ++a)
        {
          const double h = this->Spacing[a];
          const double index = h > 0.0 ? std::floor(q[3 * i + a] / h) : 0.0;
          c[a] = static_cast<std::int64_t>(
            std::max(0.0, std::min(index, static_cast<double>(this->Count[a] - 1))));
        }
        ids[i] = this->Id(c[0], c[1], c[2]);
      }
    });
  vtkSMPTools::Sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<Cell> cells(ids.size());
  for (size_t k = 0; k < ids.size(); ++k)
  {
    cells[k][0] = ids[k] % this->Count[0];
    cells[k][1] = (ids[k] / this->Count[0]) % this->Count[1];
    cells[k][2] = ids[k] / (this->Count[0] * this->Count[1]);
  }
  return cells;
}

/**
 * A superset of the nodes within r of some point, each once, from the occupied
 * cells: a point in cell c lies within r only of nodes c - A .. c + 1 + A along each
 * axis, A = floor(r / h): a node j within r of x has |j h - x| <= r, so
 * c - r / h <= j <= c + 1 + r / h, up to a rounding of x / h far below the 1e-6 added
 * to r / h. Their union is the occupied cells dilated by that range, one axis after
 * the other (DilateAlong()), so its cost is that of its output, however many points
 * share a cell and however far r reaches. False when the union exceeds
 * MaximumCandidatePairs.
 */
bool DecimationGrid::DilatedCells(const Coordinates& q, Buffer<std::int64_t>& nodes) const
{
  std::vector<Cell> cells = this->OccupiedCells(q);
  std::vector<Cell> dilated;
  for (int a = 0; a < 3; ++a)
  {
    if (!this->DilateAlong(a, cells, dilated))
    {
      return false;
    }
    cells.swap(dilated);
  }
  nodes.resize(cells.size());
  for (size_t k = 0; k < cells.size(); ++k)
  {
    nodes[k] = this->Id(cells[k][0], cells[k][1], cells[k][2]);
  }
  return true;
}

/// `dilated` = `cells` dilated along `axis` (see DilatedCells()): each line of cells
/// along the axis merges its ranges [index - reach, index + 1 + reach].
bool DecimationGrid::DilateAlong(
  int axis, std::vector<Cell>& cells, std::vector<Cell>& dilated) const
{
  const int a = axis;
  const std::int64_t last = this->Count[a] - 1;
  const double h = this->Spacing[a];
  const std::int64_t reach = h > 0.0
    ? static_cast<std::int64_t>(
        std::min(std::floor(this->Radius / h + 1e-6), static_cast<double>(last + 1)))
    : 0;
  // Lines along axis a: sorted by the two other axes, then a.
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  vtkSMPTools::Sort(cells.begin(), cells.end(),
    [&](const Cell& x, const Cell& y)
    { return x[b] != y[b] ? x[b] < y[b] : (x[c] != y[c] ? x[c] < y[c] : x[a] < y[a]); });
  dilated.clear();
  auto emit = [&](const Cell& line, std::int64_t lo, std::int64_t hi)
  {
    for (std::int64_t v = lo; v <= hi; ++v)
    {
      dilated.push_back(line);
      dilated.back()[a] = v;
    }
  };
  for (size_t k = 0; k < cells.size();)
  {
    size_t end = k;
    std::int64_t lo = std::max<std::int64_t>(0, cells[k][a] - reach), hi = -1;
    for (; end < cells.size() && cells[end][b] == cells[k][b] && cells[end][c] == cells[k][c];
         ++end)
    {
      const std::int64_t from = std::max<std::int64_t>(0, cells[end][a] - reach);
      const std::int64_t to = std::min(last, cells[end][a] + 1 + reach);
      if (from > hi + 1 && hi >= lo)
      {
        emit(cells[k], lo, hi);
        lo = from;
      }
      hi = std::max(hi, to);
    }
    emit(cells[k], lo, hi);
    if (static_cast<std::int64_t>(dilated.size()) > MaximumCandidatePairs)
    {
      return false;
    }
    k = end;
  }
  return true;
}

} // namespace detail
} // namespace rbfknn
