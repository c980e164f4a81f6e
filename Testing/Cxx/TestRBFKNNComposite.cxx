// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// Composite input: a vtkMultiBlockDataSet of two clouds, an empty block and a null
// block gives a vtkMultiBlockDataSet in which each cloud is processed on its own,
// for both filters.
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkMultiBlockDataSet.h"

#include <cstdio>
#include <cstdlib>

namespace
{
int CheckFilter(vtkAlgorithm* filter, const char* name)
{
  auto first = rbfknn_test::MakeCloud(rbfknn_test::NoisySphere(1200, 1.0, 0.02, 111));
  auto second = rbfknn_test::MakeCloud(rbfknn_test::UniformBox(700, 5.0, 6.0, 112));
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(4);
  blocks->SetBlock(0, first);
  blocks->SetBlock(1, vtkNew<vtkPolyData>());
  blocks->SetBlock(2, second);
  blocks->SetBlock(3, nullptr);

  filter->SetInputDataObject(0, blocks);
  filter->Update();
  auto* out = vtkMultiBlockDataSet::SafeDownCast(filter->GetOutputDataObject(0));
  RBFKNN_CHECK(out != nullptr);
  RBFKNN_CHECK(out->GetNumberOfBlocks() == 4);
  auto* out0 = vtkPolyData::SafeDownCast(out->GetBlock(0));
  auto* out1 = vtkPolyData::SafeDownCast(out->GetBlock(1));
  auto* out2 = vtkPolyData::SafeDownCast(out->GetBlock(2));
  RBFKNN_CHECK(out0 && out2);
  RBFKNN_CHECK(!out1 || out1->GetNumberOfPoints() == 0);
  RBFKNN_CHECK(out->GetBlock(3) == nullptr);

  // Each block equals the filter run on that cloud alone.
  const auto got0 = rbfknn_test::GetPoints(out0);
  const auto got2 = rbfknn_test::GetPoints(out2);
  const auto alone0 = rbfknn_test::GetPoints(rbfknn_test::Run(filter, first));
  const auto alone2 = rbfknn_test::GetPoints(rbfknn_test::Run(filter, second));
  std::printf("%s: blocks of %zu and %zu points, alone %zu and %zu\n", name, got0.size(),
    got2.size(), alone0.size(), alone2.size());
  RBFKNN_CHECK(!got0.empty() && got0 == alone0);
  RBFKNN_CHECK(!got2.empty() && got2 == alone2);
  return EXIT_SUCCESS;
}
} // namespace

int TestRBFKNNComposite(int, char*[])
{
  vtkNew<vtkRBFKNNSmoothFilter> smooth;
  smooth->SetMappingModeToDistance(); // written for the paper's mapping
  smooth->SetNumberOfIterations(2);
  vtkNew<vtkGridDecimatePoints> decimate;
  decimate->SetGridResolution(10, 10, 10);
  RBFKNN_CHECK(CheckFilter(smooth, "RBF KNN Smooth") == EXIT_SUCCESS);
  RBFKNN_CHECK(CheckFilter(decimate, "Grid Decimate Points") == EXIT_SUCCESS);
  return EXIT_SUCCESS;
}
