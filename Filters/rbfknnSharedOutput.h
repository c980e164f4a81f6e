// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file rbfknnSharedOutput.h
 * @brief What both filters do to assemble their vtkPolyData output: vertex cells, the points' type,
 * the kept cells, field arrays.
 */
#ifndef rbfknnSharedOutput_h
#define rbfknnSharedOutput_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <vector>

class vtkCellArray;
class vtkFieldData;
class vtkPoints;
class vtkPolyData;

namespace rbfknn
{
namespace detail
{

/// Add to `fieldData` a one-tuple double array `name` holding `values`.
void AddFieldArray(vtkFieldData* fieldData, const char* name, const double* values, int components);

/// One vertex cell per point, 0..n-1.
vtkSmartPointer<vtkCellArray> MakeVertexCells(vtkIdType n);

/// n points of `type` (VTK_FLOAT or VTK_DOUBLE), uninitialized, large ones in huge
/// pages (AllocateLargeArray()).
vtkSmartPointer<vtkPoints> NewOutputPoints(int type, vtkIdType n);

/// Output points of VTK_FLOAT or VTK_DOUBLE for the OutputPointsPrecision `precision`
/// (vtkAlgorithm::DEFAULT_PRECISION: double unless the input points are float).
int OutputPointsType(int precision, vtkPoints* inputPoints);

/**
 * Copy the lines, polys and strips of `input` to `output`, with point ids mapped by
 * `inputToOutput` (-1: removed); a cell using a removed point is dropped.
 */
void CopyKeptCells(vtkPolyData* input, const std::vector<vtkIdType>& inputToOutput,
  vtkIdType numberOfRemoved, vtkPolyData* output);

} // namespace detail
} // namespace rbfknn

#endif
