# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkGridDecimatePoints
  vtkRBFKNNPointCloudAlgorithm
  vtkRBFKNNSmoothFilter)

set(sources
  rbfknnBuffer.cxx
  rbfknnDecimateBinning.cxx
  rbfknnDecimateGrid.cxx
  rbfknnDecimateLocator.cxx
  rbfknnDensityRadius.cxx
  rbfknnDistributed.cxx
  rbfknnFrame.cxx
  rbfknnInputPoints.cxx
  rbfknnNormals.cxx
  rbfknnOutput.cxx
  rbfknnPointDataReduction.cxx
  rbfknnSMPScope.cxx
  rbfknnSearchCloud.cxx
  rbfknnSlabCloud.cxx
  rbfknnSmoothNormalPass.cxx
  rbfknnSmoothOutliers.cxx
  rbfknnSmoothPass.cxx
  rbfknnSmoothRun.cxx
  rbfknnSmoothSearch.cxx
  rbfknnSpatialOrder.cxx)

set(private_headers
  rbfknnBuffer.h
  rbfknnDecimateBinning.h
  rbfknnDecimateGrid.h
  rbfknnDecimateLocator.h
  rbfknnDecimateStrategy.h
  rbfknnDensityRadius.h
  rbfknnDistributed.h
  rbfknnFeatureFit.h
  rbfknnFrame.h
  rbfknnInputPoints.h
  rbfknnNeighborhood.h
  rbfknnNormals.h
  rbfknnOutput.h
  rbfknnPointDataReduction.h
  rbfknnProgress.h
  rbfknnSMPScope.h
  rbfknnSearchCloud.h
  rbfknnSlabCloud.h
  rbfknnSmoothNormalPass.h
  rbfknnSmoothOutliers.h
  rbfknnSmoothPass.h
  rbfknnSmoothRun.h
  rbfknnSmoothSearch.h
  rbfknnSmoothTangentFit.h
  rbfknnSpatialOrder.h
  rbfknnSpiralKernel.h
  rbfknnTangentMask.h)

vtk_module_add_module(RBFKNN::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
