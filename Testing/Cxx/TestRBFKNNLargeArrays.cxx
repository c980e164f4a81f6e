// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The output arrays of 1 MiB and more live in memory of the filters' own (huge pages,
// AllocateLargeArray()) that VTK frees through a free function: such an array must
// behave as any VTK array when it is copied, shared, grown and freed; the next array of
// its size in the same filter must reuse its memory, which the filter keeps and nothing
// else does (given back once the filter is gone, or with ReleaseDataFlag); and a
// decimation whose output is that large must give what the locator strategy gives, bit
// for bit.
#include "rbfknnSysBuffer.h"

#include "rbfknnTestHelpers.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkGridDecimatePoints.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace
{
using rbfknn::detail::AllocateLargeArray;

bool Fail(const char* what)
{
  std::fprintf(stderr, "TestRBFKNNLargeArrays: %s\n", what);
  return false;
}

/// Whether the page holding p is mapped (Linux; elsewhere always true).
bool Mapped(const void* p)
{
#if defined(__linux__)
  const std::uintptr_t page = reinterpret_cast<std::uintptr_t>(p) / 4096 * 4096;
  return msync(reinterpret_cast<void*>(page), 4096, MS_ASYNC) == 0;
#else
  (void)p;
  return true;
#endif
}

/// A large array filled, shallow-copied, deep-copied, grown and freed in every order.
bool LargeArrayLifetime()
{
  const vtkIdType tuples = 1000000; // 24 MB of doubles
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  AllocateLargeArray(array.GetPointer(), 3, tuples);
  if (array->GetNumberOfTuples() != tuples || array->GetNumberOfComponents() != 3)
  {
    return Fail("a large array has the wrong shape");
  }
  const void* memory = array->GetVoidPointer(0);
  if (!rbfknn::detail::IsLargeArrayMemory(memory))
  {
    return Fail("a large array is not in memory of the filters' own");
  }
  for (vtkIdType i = 0; i < 3 * tuples; ++i)
  {
    array->SetValue(i, static_cast<double>(i));
  }
  vtkNew<vtkDoubleArray> shared;
  shared->ShallowCopy(array);
  vtkNew<vtkDoubleArray> copied;
  copied->DeepCopy(array);
  array = nullptr; // the shared buffer lives on in `shared`
  for (vtkIdType i = 0; i < 3 * tuples; i += 4099)
  {
    if (shared->GetValue(i) != static_cast<double>(i) ||
      copied->GetValue(i) != static_cast<double>(i))
    {
      return Fail("a copy of a large array lost its values");
    }
  }
  // Growing moves the values to memory of VTK's and frees ours through the function.
  shared->InsertNextValue(-1.0);
  shared->Resize(2 * tuples);
  if (shared->GetValue(3 * tuples - 1) != static_cast<double>(3 * tuples - 1))
  {
    return Fail("a grown large array lost its values");
  }
  if (Mapped(memory))
  {
    return Fail("a grown large array did not free its first memory");
  }
  // A small array is VTK's own; the free function ignores what it did not hand out.
  vtkNew<vtkIntArray> small;
  AllocateLargeArray(small.GetPointer(), 1, 10);
  if (small->GetNumberOfTuples() != 10)
  {
    return Fail("a small array has the wrong shape");
  }
  rbfknn::detail::FreeLargeArray(nullptr);
  return true;
}

/// Within a filter's OutputMemory, the memory of a freed large array goes to the next
/// one of its size (Linux), and the new array works as any other; the memory goes back
/// to the system when the OutputMemory stops keeping it, and without one at once.
bool LargeArrayReuse()
{
  const vtkIdType tuples = 300000; // 1.2 MB of ints: one huge page
  auto kept = std::make_shared<rbfknn::detail::OutputMemory>();
  const void* memory = nullptr;
  {
    const rbfknn::detail::OutputMemoryScope scope(kept);
    vtkNew<vtkIntArray> first;
    AllocateLargeArray(first.GetPointer(), 1, tuples);
    memory = first->GetVoidPointer(0);
    first->Initialize(); // frees it, into `kept`
    vtkNew<vtkIntArray> second;
    AllocateLargeArray(second.GetPointer(), 1, tuples);
#if defined(__linux__)
    if (second->GetVoidPointer(0) != memory)
    {
      return Fail("a large array did not reuse the memory of one of its size");
    }
#endif
    for (vtkIdType i = 0; i < tuples; ++i)
    {
      second->SetValue(i, static_cast<int>(i));
    }
    vtkNew<vtkIntArray> copied;
    copied->DeepCopy(second);
    if (copied->GetValue(tuples - 1) != static_cast<int>(tuples - 1))
    {
      return Fail("an array in reused memory lost its values");
    }
  }
#if defined(__linux__)
  if (kept->KeptBytes() == 0 || !Mapped(memory))
  {
    return Fail("a filter's output memory was not kept");
  }
#endif
  kept->SetKeep(false);
  if (kept->KeptBytes() != 0 || Mapped(memory))
  {
    return Fail("kept output memory was not given back");
  }
  vtkNew<vtkIntArray> alone; // no filter's scope: given back when freed
  AllocateLargeArray(alone.GetPointer(), 1, tuples);
  memory = alone->GetVoidPointer(0);
  alone->Initialize();
  return Mapped(memory) ? Fail("memory of no filter's was kept") : true;
}

/// A filter executed again writes its output into the memory of the previous one; an
/// output that outlives its filter gives its memory back when freed.
bool FilterKeepsItsOwn()
{
  auto cloud = rbfknn_test::MakeCloud(rbfknn_test::UniformBox(300000, 0.0, 1.0, 12));
  vtkNew<vtkPolyData> outlives;
  const void* memory[2] = { nullptr, nullptr };
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->SetGridResolution(100, 100, 100);
    for (int run = 0; run < 2; ++run)
    {
      filter->Modified();
      auto out = rbfknn_test::Run(filter, cloud);
      memory[run] = out->GetPoints()->GetData()->GetVoidPointer(0);
      if (!rbfknn::detail::IsLargeArrayMemory(memory[run]))
      {
        return Fail("a large output is not in memory of the filters' own");
      }
      if (run == 1)
      {
        outlives->ShallowCopy(out);
      }
    }
#if defined(__linux__)
    if (memory[1] != memory[0])
    {
      return Fail("an execution did not reuse its previous output's memory");
    }
#endif
  }
  outlives->Initialize(); // the filter is gone: nothing keeps the memory
  return Mapped(memory[1]) ? Fail("an output freed after its filter was kept") : true;
}

/// 1.1M points in a cube on a 200^3 grid keep about 840,000 nodes: 20 MB of double
/// points, 3 MB of counts, 7 MB of vertex cells. Binning (beyond 2^20 points: its two
/// visits of the boxes, no staging) and locator strategies agree.
bool LargeDecimation()
{
  auto cloud = rbfknn_test::MakeCloud(rbfknn_test::UniformBox(1100000, 0.0, 1.0, 11));
  vtkPolyData* out[2] = { nullptr, nullptr };
  vtkNew<vtkPolyData> kept[2];
  for (int s = 0; s < 2; ++s)
  {
    vtkNew<vtkGridDecimatePoints> filter;
    filter->SetGridResolution(200, 200, 200);
    if (s == 1)
    {
      filter->SetSearchStrategyToLocator();
    }
    filter->SetInputData(cloud);
    filter->Update();
    kept[s]->ShallowCopy(filter->GetOutput()); // outlives the filter
    out[s] = kept[s];
  }
  const vtkIdType n = out[0]->GetNumberOfPoints();
  const void* points = out[0]->GetPoints()->GetData()->GetVoidPointer(0);
  if (!rbfknn::detail::IsLargeArrayMemory(points) ||
    !rbfknn::detail::IsLargeArrayMemory(out[1]->GetPoints()->GetData()->GetVoidPointer(0)))
  {
    return Fail("the large outputs are not in memory of the filters' own");
  }
  if (n < 700000 || n * 24 < (vtkIdType(16) << 20))
  {
    return Fail("the decimation's output is not large enough to test");
  }
  if (out[1]->GetNumberOfPoints() != n || out[0]->GetNumberOfVerts() != n)
  {
    return Fail("large outputs differ in size, or lack a vertex a point");
  }
  if (!rbfknn_test::SameBits(rbfknn_test::Bits(out[0]), rbfknn_test::Bits(out[1])))
  {
    return Fail("the binning and locator strategies differ on a large output");
  }
  vtkNew<vtkIdList> ids;
  out[0]->GetVerts()->GetCellAtId(n - 1, ids);
  if (ids->GetNumberOfIds() != 1 || ids->GetId(0) != n - 1)
  {
    return Fail("the last vertex cell is not the last point");
  }
  vtkNew<vtkPolyData> deep;
  deep->DeepCopy(out[0]);
  kept[0]->Initialize(); // frees its large arrays
  if (Mapped(points))
  {
    return Fail("a released large output did not free its arrays");
  }
  double bounds[6];
  deep->GetBounds(bounds);
  if (!(bounds[0] >= 0.0 && bounds[1] <= 1.0 && bounds[4] >= 0.0 && bounds[5] <= 1.0))
  {
    return Fail("a deep copy of a large output lies outside the cloud");
  }
  return true;
}
} // namespace

int TestRBFKNNLargeArrays(int, char*[])
{
  const bool ok =
    LargeArrayLifetime() && LargeArrayReuse() && FilterKeepsItsOwn() && LargeDecimation();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
