// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnPointCloud.h"

#include "vtkAbstractPointLocator.h"
#include "vtkAlgorithm.h"
#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkKdTreePointLocator.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>

namespace rbfknn
{
namespace detail
{

namespace
{
struct GatherWorker
{
  template <typename ArrayT>
  void operator()(ArrayT* array, PointBuffer& buffer) const
  {
    const auto tuples = vtk::DataArrayTupleRange<3>(array);
    const vtkIdType n = tuples.size();
    buffer.XYZ.resize(3 * n);
    // Copy in parallel; the (rare) non-finite points are dropped afterwards.
    std::atomic<vtkIdType> nonFinite{ 0 };
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        vtkIdType bad = 0;
        for (vtkIdType i = b; i < e; ++i)
        {
          const auto tuple = tuples[i];
          double* p = &buffer.XYZ[3 * i];
          p[0] = static_cast<double>(tuple[0]);
          p[1] = static_cast<double>(tuple[1]);
          p[2] = static_cast<double>(tuple[2]);
          bad += (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) ? 0 : 1;
        }
        nonFinite += bad;
      });
    buffer.NumberOfNonFinite = nonFinite.load();
    if (buffer.NumberOfNonFinite == 0)
    {
      return;
    }
    buffer.Ids.resize(n - buffer.NumberOfNonFinite);
    vtkIdType kept = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double* p = &buffer.XYZ[3 * i];
      if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
      {
        std::copy_n(p, 3, &buffer.XYZ[3 * kept]);
        buffer.Ids[kept++] = i;
      }
    }
    buffer.XYZ.resize(3 * kept);
  }
};
} // namespace

void GatherFinitePoints(vtkPoints* points, PointBuffer& buffer)
{
  buffer = PointBuffer();
  if (!points || points->GetNumberOfPoints() == 0)
  {
    return;
  }
  vtkDataArray* data = points->GetData();
  GatherWorker worker;
  using Dispatcher = vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Reals>;
  if (!Dispatcher::Execute(data, worker, buffer))
  {
    worker(data, buffer); // any other array type, through the vtkDataArray API
  }
}

void GatherInputPoints(vtkAlgorithm* filter, vtkPointSet* input, PointBuffer& buffer)
{
  GatherFinitePoints(input->GetPoints(), buffer);
  if (buffer.NumberOfNonFinite > 0)
  {
    vtkWarningWithObjectMacro(filter,
      "Skipping " << buffer.NumberOfNonFinite << " point(s) with a NaN or infinite coordinate.");
  }
}

void AddFieldArray(vtkFieldData* fieldData, const char* name, const double* values, int components)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->InsertNextTuple(values);
  fieldData->AddArray(array);
}

namespace
{
/// The sum over points of f(i) (3 values), in fixed chunks added in chunk order, so the
/// result does not depend on the thread count.
template <typename F>
void ChunkedSum(vtkIdType n, F&& f, double sum[3])
{
  constexpr vtkIdType chunk = 8192;
  const vtkIdType chunks = (n + chunk - 1) / chunk;
  std::vector<double> partial(3 * chunks, 0.0);
  vtkSMPTools::For(0, chunks, 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        double* s = &partial[3 * c];
        for (vtkIdType i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i)
        {
          f(i, s);
        }
      }
    });
  sum[0] = sum[1] = sum[2] = 0.0;
  for (vtkIdType c = 0; c < chunks; ++c)
  {
    for (int a = 0; a < 3; ++a)
    {
      sum[a] += partial[3 * c + a];
    }
  }
}
} // namespace

Frame ComputeFrame(const Coordinates& xyz, const std::function<void(double*, int)>& reduce)
{
  Frame frame;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  double sum[4];
  ChunkedSum(
    n,
    [&](vtkIdType i, double* s)
    {
      s[0] += xyz[3 * i];
      s[1] += xyz[3 * i + 1];
      s[2] += xyz[3 * i + 2];
    },
    sum);
  sum[3] = static_cast<double>(n);
  if (reduce)
  {
    reduce(sum, 4);
  }
  if (sum[3] == 0.0)
  {
    return frame;
  }
  for (int c = 0; c < 3; ++c)
  {
    frame.Center[c] = sum[c] / sum[3];
  }
  // Second pass on the centred values: no cancellation far from the origin.
  double var[3];
  ChunkedSum(
    n,
    [&](vtkIdType i, double* s)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = xyz[3 * i + c] - frame.Center[c];
        s[c] += d * d;
      }
    },
    var);
  if (reduce)
  {
    reduce(var, 3);
  }
  frame.Scale = std::sqrt((var[0] + var[1] + var[2]) / (3.0 * sum[3]));
  return frame;
}

void ToFrame(const Frame& frame, Coordinates& xyz)
{
  const double inv = 1.0 / frame.Scale;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  double* q = xyz.data();
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          q[3 * i + c] = (q[3 * i + c] - frame.Center[c]) * inv;
        }
      }
    });
}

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
  vtkSMPTools::For(0, n,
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
  vtkSMPTools::For(0, n,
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

SearchCloud MakeSearchCloud(
  const Coordinates& xyz, vtkAbstractPointLocator* prototype, bool withCodes)
{
  SearchCloud cloud;
  cloud.Sorted = SortedCopy(xyz, withCodes);
  cloud.Unique = CollapseDuplicates(cloud.Sorted.XYZ);
  cloud.Locator = NewLocatorLike(prototype);
  if (!xyz.empty())
  {
    cloud.DataSet =
      BuildLocator(cloud.Locator, cloud.Unique.Empty() ? cloud.Sorted.XYZ : cloud.Unique.XYZ);
  }
  return cloud;
}

double EstimateDensityRadius(
  const Coordinates& xyz, const double center[3], int k, double r0, double step)
{
  const size_t n = xyz.size() / 3;
  if (n == 0)
  {
    return r0;
  }
  auto dist2 = [&](size_t i, const double x[3])
  {
    const double dx = xyz[3 * i] - x[0];
    const double dy = xyz[3 * i + 1] - x[1];
    const double dz = xyz[3 * i + 2] - x[2];
    return dx * dx + dy * dy + dz * dz;
  };
  // The seed: the smallest index among the nearest, by chunks combined in order.
  constexpr size_t chunk = 8192;
  const size_t chunks = (n + chunk - 1) / chunk;
  std::vector<std::pair<double, size_t>> nearest(chunks);
  vtkSMPTools::For(0, static_cast<vtkIdType>(chunks), 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType c = b; c < e; ++c)
      {
        std::pair<double, size_t> best{ HUGE_VAL, 0 };
        for (size_t i = c * chunk; i < std::min<size_t>(n, (c + 1) * chunk); ++i)
        {
          const double d2 = dist2(i, center);
          if (d2 < best.first)
          {
            best = { d2, i };
          }
        }
        nearest[c] = best;
      }
    });
  size_t seed = nearest[0].second;
  double best = nearest[0].first;
  for (size_t c = 1; c < chunks; ++c)
  {
    if (nearest[c].first < best)
    {
      best = nearest[c].first;
      seed = nearest[c].second;
    }
  }
  std::vector<double> d2s(n);
  vtkSMPTools::For(0, static_cast<vtkIdType>(n),
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        d2s[i] = dist2(i, &xyz[3 * seed]);
      }
    });
  // The seed is its own first neighbour, so the k-th nearest is index k-1.
  const size_t kth = std::min(static_cast<size_t>(std::max(k, 1)), n) - 1;
  std::nth_element(d2s.begin(), d2s.begin() + kth, d2s.end());
  return RadiusReaching(std::sqrt(d2s[kth]), r0, step);
}

double RadiusReaching(double dk, double r0, double step)
{
  return dk <= r0 ? r0 : r0 + step * std::ceil((dk - r0) / step);
}

vtkSmartPointer<vtkPolyData> BuildLocator(vtkAbstractPointLocator* locator, Coordinates& xyz)
{
  vtkNew<vtkDoubleArray> data;
  data->SetNumberOfComponents(3);
  // save = 1: the array references the buffer and never frees it.
  data->SetArray(xyz.data(), static_cast<vtkIdType>(xyz.size()), 1);
  vtkNew<vtkPoints> points;
  points->SetData(data);
  auto dataSet = vtkSmartPointer<vtkPolyData>::New();
  dataSet->SetPoints(points);
  if (locator)
  {
    locator->SetDataSet(dataSet);
    locator->BuildLocator();
  }
  return dataSet;
}

vtkSmartPointer<vtkAbstractPointLocator> NewLocatorLike(vtkAbstractPointLocator* prototype)
{
  if (!prototype)
  {
    return vtkSmartPointer<vtkKdTreePointLocator>::New();
  }
  vtkSmartPointer<vtkAbstractPointLocator> locator;
  locator.TakeReference(prototype->NewInstance());
  locator->SetAutomatic(prototype->GetAutomatic());
  locator->SetTolerance(prototype->GetTolerance());
  locator->SetMaxLevel(prototype->GetMaxLevel());
  return locator;
}

namespace
{
template <typename ArrayT>
vtkSmartPointer<vtkCellArray> VertexCells(vtkIdType n)
{
  using ValueT = typename ArrayT::ValueType;
  vtkNew<ArrayT> offsets;
  vtkNew<ArrayT> connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  ValueT* o = offsets->GetPointer(0);
  ValueT* c = connectivity->GetPointer(0);
  vtkSMPTools::For(0, n + 1,
    [&](vtkIdType b, vtkIdType e)
    {
      for (vtkIdType i = b; i < e; ++i)
      {
        o[i] = static_cast<ValueT>(i);
        if (i < n)
        {
          c[i] = static_cast<ValueT>(i);
        }
      }
    });
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);
  return verts;
}
} // namespace

vtkSmartPointer<vtkCellArray> MakeVertexCells(vtkIdType n)
{
  // 32-bit storage while the ids fit: half the memory of vtkIdType.
  return n < VTK_TYPE_INT32_MAX ? VertexCells<vtkTypeInt32Array>(n)
                                : VertexCells<vtkTypeInt64Array>(n);
}

int OutputPointsType(int precision, vtkPoints* inputPoints)
{
  switch (precision)
  {
    case vtkAlgorithm::SINGLE_PRECISION:
      return VTK_FLOAT;
    case vtkAlgorithm::DOUBLE_PRECISION:
      return VTK_DOUBLE;
    default:
      return (inputPoints && inputPoints->GetDataType() == VTK_FLOAT) ? VTK_FLOAT : VTK_DOUBLE;
  }
}

void CopyKeptCells(vtkPolyData* input, const std::vector<vtkIdType>& inputToOutput,
  vtkIdType numberOfRemoved, vtkPolyData* output)
{
  vtkCellArray* inCells[3] = { input->GetLines(), input->GetPolys(), input->GetStrips() };
  vtkSmartPointer<vtkCellArray> outCells[3];
  for (int a = 0; a < 3; ++a)
  {
    vtkCellArray* cells = inCells[a];
    if (!cells || cells->GetNumberOfCells() == 0)
    {
      continue;
    }
    outCells[a] = vtkSmartPointer<vtkCellArray>::New();
    if (numberOfRemoved == 0)
    {
      outCells[a]->ShallowCopy(cells);
      continue;
    }
    outCells[a]->AllocateEstimate(cells->GetNumberOfCells(), 3);
    std::vector<vtkIdType> mapped;
    vtkIdType npts;
    const vtkIdType* pts;
    for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
    {
      mapped.resize(npts);
      bool kept = true;
      for (vtkIdType j = 0; j < npts && kept; ++j)
      {
        mapped[j] = inputToOutput[pts[j]];
        kept = mapped[j] >= 0;
      }
      if (kept)
      {
        outCells[a]->InsertNextCell(npts, mapped.data());
      }
    }
  }
  output->SetLines(outCells[0]);
  output->SetPolys(outCells[1]);
  output->SetStrips(outCells[2]);
}

} // namespace detail
} // namespace rbfknn
