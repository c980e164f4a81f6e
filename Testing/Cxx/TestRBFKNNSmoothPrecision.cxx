// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// OutputPointsPrecision: float input stays float by default, double stays double,
// other types become double; SINGLE and DOUBLE are honoured. Float and double input
// give the same result to float precision.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkIntArray.h"

#include <cstdio>
#include <cstdlib>

namespace
{
int OutputType(vtkPolyData* input, int precision, std::vector<rbfknn_test::Point>* pts = nullptr)
{
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetOutputPointsPrecision(precision);
  auto out = rbfknn_test::Run(filter, input);
  if (pts)
  {
    *pts = rbfknn_test::GetPoints(out);
  }
  return out->GetPoints()->GetDataType();
}
} // namespace

int TestRBFKNNSmoothPrecision(int, char*[])
{
  const auto pts = rbfknn_test::NoisySphere(3000, 10.0, 0.1, 41);
  auto asDouble = rbfknn_test::MakeCloud(pts, false);
  auto asFloat = rbfknn_test::MakeCloud(pts, true);
  // Integer coordinates (a scaled copy), a type VTK allows for points.
  vtkNew<vtkPoints> intPoints;
  intPoints->SetDataType(VTK_INT);
  for (const auto& p : pts)
  {
    intPoints->InsertNextPoint(1000 * p[0], 1000 * p[1], 1000 * p[2]);
  }
  vtkNew<vtkPolyData> asInt;
  asInt->SetPoints(intPoints);

  using A = vtkAlgorithm;
  RBFKNN_CHECK(OutputType(asFloat, A::DEFAULT_PRECISION) == VTK_FLOAT);
  RBFKNN_CHECK(OutputType(asDouble, A::DEFAULT_PRECISION) == VTK_DOUBLE);
  RBFKNN_CHECK(OutputType(asInt, A::DEFAULT_PRECISION) == VTK_DOUBLE);
  RBFKNN_CHECK(OutputType(asFloat, A::DOUBLE_PRECISION) == VTK_DOUBLE);
  RBFKNN_CHECK(OutputType(asDouble, A::SINGLE_PRECISION) == VTK_FLOAT);

  std::vector<rbfknn_test::Point> fromFloat, fromDouble;
  OutputType(asFloat, A::DOUBLE_PRECISION, &fromFloat);
  OutputType(asDouble, A::DOUBLE_PRECISION, &fromDouble);
  const double diff = rbfknn_test::MaxDifference(fromFloat, fromDouble);
  std::printf("float vs double input: max difference %.3g on a radius-10 sphere\n", diff);
  RBFKNN_CHECK(diff <= 10.0 * 1e-5);
  return EXIT_SUCCESS;
}
