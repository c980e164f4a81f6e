// SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
// SPDX-License-Identifier: BSD-3-Clause
// The output does not depend on how neighbours are found: both filters give the same
// bits with VTK's kd-tree, static, octree and bucket locators (the smoothing's normals,
// curvature, displacement and outlier flags included), and the decimation's
// Binning strategy equals its Locator strategy with each locator, point data included.
#include "vtkGridDecimatePoints.h"
#include "vtkRBFKNNSmoothFilter.h"

#include "rbfknnTestHelpers.h"

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkKdTreePointLocator.h"
#include "vtkOctreePointLocator.h"
#include "vtkPointData.h"
#include "vtkPointLocator.h"
#include "vtkStaticPointLocator.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

int TestRBFKNNLocators(int, char*[])
{
  auto pts = rbfknn_test::NoisySphere(6000, 1.0, 0.02, 121);
  auto halo = rbfknn_test::UniformBox(60, -2.0, 2.0, 122);
  pts.insert(pts.end(), halo.begin(), halo.end());
  for (int d = 0; d < 30; ++d)
  {
    pts.push_back(pts[d]); // duplicates: ties broken by id
  }
  auto cloud = rbfknn_test::MakeCloud(pts);
  rbfknn_test::AddAttributeArrays(cloud);
  cloud->GetPointData()->SetActiveScalars("RGB");

  vtkSmartPointer<vtkAbstractPointLocator> locators[] = {
    vtkSmartPointer<vtkKdTreePointLocator>::New(), vtkSmartPointer<vtkStaticPointLocator>::New(),
    vtkSmartPointer<vtkOctreePointLocator>::New(), vtkSmartPointer<vtkPointLocator>::New()
  };

  // The default output, then every new array (each orientation mode).
  for (int orientation : { -1, 0, 1, 2 })
  {
    vtkNew<vtkRBFKNNSmoothFilter> smooth;
    smooth->SetMappingModeToDistance(); // written for the paper's mapping
    smooth->SetNumberOfIterations(2);
    if (orientation >= 0)
    {
      smooth->SetMappingModeToTangentPlane();
      smooth->ComputeNormalsOn();
      smooth->SetNormalOrientationMode(orientation);
      smooth->SetViewpoint(0.5, 3.0, -1.0);
      smooth->ComputeDisplacementOn();
      smooth->ComputeOutlierFlagsOn();
      smooth->RemoveOutliersOff();
    }
    const auto smoothDefault = rbfknn_test::Bits(rbfknn_test::Run(smooth, cloud));
    for (auto& locator : locators)
    {
      smooth->SetLocator(locator);
      const bool same =
        rbfknn_test::SameBits(rbfknn_test::Bits(rbfknn_test::Run(smooth, cloud)), smoothDefault);
      std::printf("smoothing with %-22s, normals %-10s: %s\n", locator->GetClassName(),
        orientation >= 0 ? smooth->GetNormalOrientationModeAsString() : "off",
        same ? "identical" : "DIFFERENT");
      RBFKNN_CHECK(same);
    }
  }

  for (int resolution : { 1, 7, 40, 200 })
  {
    for (double radius : { 0.0, 0.04 })
    {
      vtkNew<vtkGridDecimatePoints> decimate;
      decimate->SetGridResolution(resolution, resolution + 1, resolution);
      decimate->SetRadius(radius);
      decimate->SetMinimumSupport(radius > 0 ? 3 : 1);
      const auto binning =
        rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud)); // SearchStrategy Binning
      decimate->SetSearchStrategyToLocator();
      for (auto& locator : locators)
      {
        decimate->SetLocator(locator);
        const bool same =
          rbfknn_test::SameBits(rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud)), binning);
        if (!same)
        {
          std::printf("decimation %d^3, r %g, %s: DIFFERENT from the binning path\n", resolution,
            radius, locator->GetClassName());
        }
        RBFKNN_CHECK(same);
      }
      decimate->SetLocator(nullptr);
      RBFKNN_CHECK(
        rbfknn_test::SameBits(rbfknn_test::Bits(rbfknn_test::Run(decimate, cloud)), binning));
      std::printf("decimation %d^3, radius %g: binning path = 4 locators (%zu values)\n",
        resolution, radius, binning.size());
    }
  }
  return EXIT_SUCCESS;
}
