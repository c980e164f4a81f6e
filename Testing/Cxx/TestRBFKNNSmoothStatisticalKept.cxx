// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The STATISTICAL outlier mode with RemoveOutliers off over several iterations: the
// points the first pass flags stay where they were in every pass (input coordinates,
// bit for bit, and a zero displacement), and the flags do not depend on the number of
// iterations; the other points are smoothed.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <cstdlib>
#include <vector>

int TestRBFKNNSmoothStatisticalKept(int, char*[])
{
  auto pts = rbfknn_test::NoisySphere(4000, 1.0, 0.01, 41);
  auto far = rbfknn_test::UniformBox(40, -2.0, 2.0, 42); // mostly off the sphere
  pts.insert(pts.end(), far.begin(), far.end());
  auto cloud = rbfknn_test::MakeCloud(pts);
  vtkNew<vtkRBFKNNSmoothFilter> filter;
  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetOutlierModeToStatistical();
  filter->RemoveOutliersOff();
  filter->SetComputeOutlierFlags(true);
  filter->ComputeDisplacementOn();

  std::vector<unsigned char> firstFlags;
  for (int iterations : { 1, 3 })
  {
    filter->SetNumberOfIterations(iterations);
    auto out = rbfknn_test::Run(filter, cloud);
    RBFKNN_CHECK(out->GetNumberOfPoints() == static_cast<vtkIdType>(pts.size()));
    auto* flags =
      vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("RBFKNNOutlier"));
    vtkDataArray* displacement = out->GetPointData()->GetArray("RBFKNNDisplacement");
    RBFKNN_CHECK(flags != nullptr && displacement != nullptr);
    const auto got = rbfknn_test::GetPoints(out);
    int flagged = 0, movedFlagged = 0, moved = 0;
    std::vector<unsigned char> these(pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
    {
      these[i] = flags->GetValue(static_cast<vtkIdType>(i));
      const bool same = got[i][0] == pts[i][0] && got[i][1] == pts[i][1] && got[i][2] == pts[i][2];
      double d[3];
      displacement->GetTuple(static_cast<vtkIdType>(i), d);
      if (these[i])
      {
        ++flagged;
        movedFlagged += (!same || d[0] != 0.0 || d[1] != 0.0 || d[2] != 0.0) ? 1 : 0;
      }
      else
      {
        moved += same ? 0 : 1;
      }
    }
    std::printf("%d iteration(s): %d flagged, %d of them moved; %d others moved\n", iterations,
      flagged, movedFlagged, moved);
    RBFKNN_CHECK(flagged > 0);
    RBFKNN_CHECK(movedFlagged == 0);
    RBFKNN_CHECK(moved > static_cast<int>(pts.size()) / 2);
    if (firstFlags.empty())
    {
      firstFlags = these;
    }
    RBFKNN_CHECK(these == firstFlags); // decided once, on the input
  }
  return EXIT_SUCCESS;
}
