// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The per-point diagnostics: off by default (the output arrays are those of before);
// RBFKNNDisplacement is the output position minus the input position, 0 where a
// point did not move; RBFKNNOutlier flags exactly the points judged outliers (those
// left unmoved with RemoveOutliers off), in both outlier modes; float or double like
// the points; an input array named like an output one is replaced.
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <cstdlib>
#include <string>

int TestRBFKNNSmoothDiagnostics(int, char*[])
{
  auto pts = rbfknn_test::NoisySphere(4000, 1.0, 0.02, 501);
  auto halo = rbfknn_test::UniformBox(40, -3.0, 3.0, 502);
  pts.insert(pts.end(), halo.begin(), halo.end());
  auto cloud = rbfknn_test::MakeCloud(pts);
  vtkNew<vtkFloatArray> stale; // replaced by the filter's own
  stale->SetName("RBFKNNDisplacement");
  stale->SetNumberOfValues(cloud->GetNumberOfPoints());
  stale->Fill(7.0f);
  cloud->GetPointData()->AddArray(stale);

  vtkNew<vtkRBFKNNSmoothFilter> filter;

  filter->SetMappingModeToDistance(); // written for the paper's mapping
  filter->SetNumberOfIterations(2);
  auto plain = rbfknn_test::Run(filter, cloud);
  RBFKNN_CHECK(plain->GetPointData()->GetNumberOfArrays() == 2); // the stale one and the counts
  RBFKNN_CHECK(!plain->GetPointData()->GetArray("RBFKNNOutlier"));
  RBFKNN_CHECK(!plain->GetPointData()->GetNormals());

  for (int mode : { vtkRBFKNNSmoothFilter::NEIGHBOR_COUNT, vtkRBFKNNSmoothFilter::STATISTICAL })
  {
    for (bool asFloat : { false, true })
    {
      auto input = rbfknn_test::MakeCloud(pts, asFloat);
      filter->SetOutlierMode(mode);
      filter->ComputeDisplacementOn();
      filter->ComputeOutlierFlagsOn();
      filter->RemoveOutliersOff();
      filter->SetMappingModeToTangentPlane();
      auto out = rbfknn_test::Run(filter, input);
      RBFKNN_CHECK(out->GetNumberOfPoints() == input->GetNumberOfPoints());
      vtkDataArray* displacement = out->GetPointData()->GetArray("RBFKNNDisplacement");
      auto* flags =
        vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetAbstractArray("RBFKNNOutlier"));
      RBFKNN_CHECK(displacement && flags && displacement->GetNumberOfComponents() == 3);
      RBFKNN_CHECK(displacement->GetDataType() == (asFloat ? VTK_FLOAT : VTK_DOUBLE));
      vtkIdType flagged = 0, moved = 0;
      for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
      {
        double p[3], x[3], d[3];
        out->GetPoint(i, p);
        input->GetPoint(i, x);
        displacement->GetTuple(i, d);
        const bool same = p[0] == x[0] && p[1] == x[1] && p[2] == x[2];
        for (int a = 0; a < 3; ++a)
        {
          const double expected = same ? 0.0 : p[a] - x[a];
          RBFKNN_CHECK(std::abs(d[a] - expected) <= (asFloat ? 1e-7 * std::abs(expected) : 0.0));
        }
        const unsigned char flag = flags->GetValue(i);
        RBFKNN_CHECK(flag <= 1);
        // An outlier stays where it is (STATISTICAL decides in the first pass only, and
        // its outliers, kept, take part in the later passes).
        RBFKNN_CHECK(!flag || same || mode == vtkRBFKNNSmoothFilter::STATISTICAL);
        flagged += flag;
        moved += same ? 0 : 1;
      }
      // The far points are the outliers; with RemoveOutliers on, exactly these go.
      filter->RemoveOutliersOn();
      auto removed = rbfknn_test::Run(filter, input);
      std::printf("%s outliers, %s: %lld flagged, %lld moved; RemoveOutliers drops %lld\n",
        filter->GetOutlierModeAsString(), asFloat ? "float" : "double",
        static_cast<long long>(flagged), static_cast<long long>(moved),
        static_cast<long long>(input->GetNumberOfPoints() - removed->GetNumberOfPoints()));
      RBFKNN_CHECK(flagged >= 30 && moved > 3500);
      RBFKNN_CHECK(input->GetNumberOfPoints() - removed->GetNumberOfPoints() == flagged);
      auto* kept = vtkUnsignedCharArray::SafeDownCast(
        removed->GetPointData()->GetAbstractArray("RBFKNNOutlier"));
      RBFKNN_CHECK(kept && kept->GetNumberOfValues() == removed->GetNumberOfPoints());
      for (vtkIdType i = 0; i < kept->GetNumberOfValues(); ++i)
      {
        RBFKNN_CHECK(kept->GetValue(i) == 0);
      }
    }
  }

  // With the neighbour count rule and one pass, the flag is exactly k' < OutlierThreshold.
  filter->SetOutlierModeToNeighborCount();
  filter->SetNumberOfIterations(1);
  filter->RemoveOutliersOff();
  filter->SetOutlierThreshold(12);
  auto out = rbfknn_test::Run(filter, cloud);
  auto* counts = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("RBFKNNNeighborCount"));
  auto* flags =
    vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetAbstractArray("RBFKNNOutlier"));
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    RBFKNN_CHECK(flags->GetValue(i) == (counts->GetValue(i) < 12 ? 1 : 0));
  }
  vtkDataArray* displacement = out->GetPointData()->GetArray("RBFKNNDisplacement");
  RBFKNN_CHECK(
    displacement->GetNumberOfComponents() == 3 && displacement->GetDataType() == VTK_DOUBLE);
  return EXIT_SUCCESS;
}
