# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkGridDecimatePoints
  vtkRBFKNNPCDReader
  vtkRBFKNNPCDWriter
  vtkRBFKNNLASReader
  vtkRBFKNNLASWriter
  vtkRBFKNNTextReader
  vtkRBFKNNTextWriter
  vtkRBFKNNPLYReader
  vtkRBFKNNPLYWriter
  vtkRBFKNNPointCloudAlgorithm
  vtkRBFKNNSmoothFilter)

set(sources
  rbfknnDecimateBinning.cxx
  rbfknnDecimateGrid.cxx
  rbfknnDecimateLocator.cxx
  rbfknnDecimateReduction.cxx
  rbfknnDecimateSizing.cxx
  rbfknnIOFile.cxx
  rbfknnIOLZF.cxx
  rbfknnIOPCD.cxx
  rbfknnIOPCDHeader.cxx
  rbfknnIOLAS.cxx
  rbfknnIOText.cxx
  rbfknnIOTextLayout.cxx
  rbfknnIOPLY.cxx
  rbfknnIOPLYHeader.cxx
  rbfknnIOPLYWrite.cxx
  rbfknnSharedDensityRadius.cxx
  rbfknnSharedDistributed.cxx
  rbfknnSharedInput.cxx
  rbfknnSharedNormalization.cxx
  rbfknnSharedOutput.cxx
  rbfknnSharedSearchCloud.cxx
  rbfknnSmoothNormalPass.cxx
  rbfknnSmoothNoise.cxx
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
  rbfknnDecimateSizing.h
  rbfknnDecimateStrategy.h
  rbfknnIOFile.h
  rbfknnIOLZF.h
  rbfknnIOPCD.h
  rbfknnIOPCDHeader.h
  rbfknnIOLAS.h
  rbfknnIOText.h
  rbfknnIOTextLayout.h
  rbfknnIOPLY.h
  rbfknnIOPLYHeader.h
  rbfknnIOPLYWrite.h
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
  rbfknnSmoothNoise.h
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
# The rooms' functions have external linkage (the tests call some of them), and in a
# shared library GCC would then not inline even a call within one file, in case the
# function were interposed at run time; nothing here is meant to be.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  vtk_module_compile_options(RBFKNN::Filters PRIVATE -fno-semantic-interposition)
endif ()
