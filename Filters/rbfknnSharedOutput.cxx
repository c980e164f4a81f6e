// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
#include "rbfknnSharedOutput.h"

#include "rbfknnSysBuffer.h"
#include "rbfknnSysProgress.h"
#include "rbfknnSysThreads.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

namespace rbfknn
{
namespace detail
{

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
template <typename ArrayT>
vtkSmartPointer<vtkCellArray> VertexCells(vtkIdType n)
{
  using ValueT = typename ArrayT::ValueType;
  vtkNew<ArrayT> offsets;
  vtkNew<ArrayT> connectivity;
  rbfknn::detail::AllocateLargeArray(offsets.GetPointer(), 1, n + 1);
  rbfknn::detail::AllocateLargeArray(connectivity.GetPointer(), 1, n);
  ValueT* o = offsets->GetPointer(0);
  ValueT* c = connectivity->GetPointer(0);
  rbfknn::detail::For(0, n + 1, rbfknn::detail::Grain(n + 1, 1),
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

vtkSmartPointer<vtkPoints> NewOutputPoints(int type, vtkIdType n)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  if (type == VTK_FLOAT)
  {
    vtkNew<vtkFloatArray> data;
    AllocateLargeArray(data.GetPointer(), 3, n);
    points->SetData(data);
  }
  else
  {
    vtkNew<vtkDoubleArray> data;
    AllocateLargeArray(data.GetPointer(), 3, n);
    points->SetData(data);
  }
  return points;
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
