# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
set(classes
  vtkGridDecimatePoints
  vtkRBFKNNPointCloudAlgorithm
  vtkRBFKNNSmoothFilter)

set(sources
  rbfknnDistributed.cxx
  rbfknnNormals.cxx
  rbfknnPointCloud.cxx
  rbfknnPointDataReduction.cxx)

set(private_headers
  rbfknnDistributed.h
  rbfknnFeatureFit.h
  rbfknnNeighborhood.h
  rbfknnNormals.h
  rbfknnPointCloud.h
  rbfknnPointDataReduction.h
  rbfknnSMPScope.h
  rbfknnSpiralKernel.h
  rbfknnTangentFrame.h)

vtk_module_add_module(RBFKNN::Filters
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_HEADERS ${private_headers})
