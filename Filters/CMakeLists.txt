# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkGridDecimatePoints
  vtkRBFKNNLASReader
  vtkRBFKNNLASWriter
  vtkRBFKNNPointCloudAlgorithm
  vtkRBFKNNSmoothFilter)

set(sources
  rbfknnDecimateBinning.cxx
  rbfknnDecimateGrid.cxx
  rbfknnDecimateLocator.cxx
  rbfknnDecimateReduction.cxx
  rbfknnIOLAS.cxx
  rbfknnSharedDensityRadius.cxx
  rbfknnSharedDistributed.cxx
  rbfknnSharedInput.cxx
  rbfknnSharedNormalization.cxx
  rbfknnSharedOutput.cxx
  rbfknnSharedSearchCloud.cxx
  rbfknnSmoothNormalPass.cxx
  rbfknnSmoothNormals.cxx
  rbfknnSmoothOutliers.cxx
  rbfknnSmoothPass.cxx
  rbfknnSmoothRun.cxx
  rbfknnSmoothSearch.cxx
  rbfknnSmoothSlabCloud.cxx
  rbfknnSysBuffer.cxx
  rbfknnSysSpatialOrder.cxx
  rbfknnSysThreads.cxx)

set(private_headers
  rbfknnDecimateBinning.h
  rbfknnDecimateGrid.h
  rbfknnDecimateLocator.h
  rbfknnDecimateReduction.h
  rbfknnDecimateStrategy.h
  rbfknnIOLAS.h
  rbfknnSharedDensityRadius.h
  rbfknnSharedDistributed.h
  rbfknnSharedInput.h
  rbfknnSharedNeighborhood.h
  rbfknnSharedNormalization.h
  rbfknnSharedOutput.h
  rbfknnSharedSearchCloud.h
  rbfknnSmoothFeatureFit.h
  rbfknnSmoothKernel.h
  rbfknnSmoothNormalPass.h
  rbfknnSmoothNormals.h
  rbfknnSmoothOutliers.h
  rbfknnSmoothPass.h
  rbfknnSmoothRun.h
  rbfknnSmoothSearch.h
  rbfknnSmoothSlabCloud.h
  rbfknnSmoothTangentFit.h
  rbfknnSmoothTangentMask.h
  rbfknnSysBuffer.h
  rbfknnSysProgress.h
  rbfknnSysSpatialOrder.h
  rbfknnSysThreads.h)

vtk_module_add_module(RBFKNN::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
