// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Output assembly: vertex cells, polydata lines and polys kept with remapped ids, a
// cell that uses a removed point dropped, point and field data carried, and a
// vtkUnstructuredGrid input.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <cstdio>
#include <cstdlib>

int TestRBFKNNSmoothCells(int, char*[])
{
  // A 30 x 30 quad grid (961 points) with, as point 0, a far point used by one extra
  // triangle, plus one line between grid points.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(30, 30);
  plane->Update();
  vtkPolyData* grid = plane->GetOutput();
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(50.0, 50.0, 50.0);
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    points->InsertNextPoint(grid->GetPoint(i));
  }
  vtkNew<vtkCellArray> polys;
  vtkIdType npts;
  const vtkIdType* pts;
  for (grid->GetPolys()->InitTraversal(); grid->GetPolys()->GetNextCell(npts, pts);)
  {
    vtkIdType shifted[4] = { pts[0] + 1, pts[1] + 1, pts[2] + 1, pts[3] + 1 };
    polys->InsertNextCell(4, shifted);
  }
  const vtkIdType triangle[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, triangle);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 5, 40 };
  lines->InsertNextCell(2, line);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(polys);
  input->SetLines(lines);
  vtkNew<vtkFloatArray> value;
  value->SetName("Value");
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    value->InsertNextValue(static_cast<float>(i) * 0.5f);
  }
  input->GetPointData()->SetScalars(value);
  vtkNew<vtkIntArray> tag;
  tag->SetName("Tag");
  tag->InsertNextValue(42);
  input->GetFieldData()->AddArray(tag);

  vtkNew<vtkRBFKNNSmoothFilter> filter;

  filter->SetMappingModeToDistance(); // written for the paper's mapping
  auto out = rbfknn_test::Run(filter, input);
  const vtkIdType n = out->GetNumberOfPoints();
  std::printf("%lld points -> %lld; polys %lld -> %lld; lines %lld -> %lld; verts %lld\n",
    static_cast<long long>(points->GetNumberOfPoints()), static_cast<long long>(n),
    static_cast<long long>(polys->GetNumberOfCells()),
    static_cast<long long>(out->GetPolys()->GetNumberOfCells()),
    static_cast<long long>(lines->GetNumberOfCells()),
    static_cast<long long>(out->GetLines()->GetNumberOfCells()),
    static_cast<long long>(out->GetVerts()->GetNumberOfCells()));
  RBFKNN_CHECK(n == 961);
  RBFKNN_CHECK(out->GetVerts()->GetNumberOfCells() == n);
  RBFKNN_CHECK(out->GetPolys()->GetNumberOfCells() == 900); // the triangle is gone
  RBFKNN_CHECK(out->GetLines()->GetNumberOfCells() == 1);
  out->GetLines()->InitTraversal();
  out->GetLines()->GetNextCell(npts, pts);
  RBFKNN_CHECK(npts == 2 && pts[0] == 4 && pts[1] == 39); // ids shift down by one
  auto* kept = vtkFloatArray::SafeDownCast(out->GetPointData()->GetScalars());
  RBFKNN_CHECK(kept && kept->GetNumberOfValues() == n && kept->GetValue(0) == 0.5f);
  RBFKNN_CHECK(out->GetPointData()->GetArray("RBFKNNNeighborCount") != nullptr);
  RBFKNN_CHECK(out->GetFieldData()->GetArray("Tag") != nullptr);
  RBFKNN_CHECK(out->GetFieldData()->GetArray("RBFKNNRadius") != nullptr);

  // Nothing removed: the cells are passed as they are.
  filter->SetRemoveOutliers(false);
  out = rbfknn_test::Run(filter, input);
  RBFKNN_CHECK(out->GetNumberOfPoints() == points->GetNumberOfPoints());
  RBFKNN_CHECK(out->GetPolys()->GetNumberOfCells() == 901);

  // Running twice replaces the neighbour-count array instead of adding a second one.
  vtkNew<vtkRBFKNNSmoothFilter> second;
  second->SetMappingModeToDistance(); // written for the paper's mapping
  second->SetInputConnection(filter->GetOutputPort());
  second->Update();
  int countArrays = 0;
  for (int a = 0; a < second->GetOutput()->GetPointData()->GetNumberOfArrays(); ++a)
  {
    countArrays +=
      std::string(second->GetOutput()->GetPointData()->GetArrayName(a)) == "RBFKNNNeighborCount";
  }
  RBFKNN_CHECK(countArrays == 1);

  // An unstructured grid is a point set too.
  vtkNew<vtkUnstructuredGrid> ugrid;
  ugrid->SetPoints(points);
  filter->SetRemoveOutliers(true);
  out = rbfknn_test::Run(filter, ugrid);
  RBFKNN_CHECK(out->GetNumberOfPoints() == 961 && out->GetVerts()->GetNumberOfCells() == 961);
  return EXIT_SUCCESS;
}
