// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSharedInput.h"

#include "rbfknnSysProgress.h"
#include "rbfknnSysThreads.h"

#include "vtkAlgorithm.h"
#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"

#include <algorithm>
#include <atomic>
#include <cmath>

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
    rbfknn::detail::For(0, n, Grain(n, 5),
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

} // namespace detail
} // namespace rbfknn
