# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The C++ tests, one file each (Test<Name>.cxx holding Test<Name>(argc, argv)), in one
# driver executable made by VTK's test functions, with the module's TEST_DEPENDS.
# CTest names them RBFKNN::FiltersCxx-<Name>.
vtk_add_test_cxx(RBFKNNCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestRBFKNNSmoothReference.cxx
  TestRBFKNNSmoothProperties.cxx
  TestRBFKNNSmoothDegenerate.cxx
  TestRBFKNNSmoothOutliers.cxx
  TestRBFKNNSmoothThreads.cxx
  TestRBFKNNSmoothPrecision.cxx
  TestRBFKNNSmoothDenoise.cxx
  TestRBFKNNSmoothBadInput.cxx
  TestRBFKNNSmoothCells.cxx
  TestRBFKNNSmoothProgress.cxx
  TestRBFKNNSmoothTangentPlane.cxx
  TestRBFKNNSmoothNoise.cxx
  TestRBFKNNSmoothNormals.cxx
  TestRBFKNNSmoothDiagnostics.cxx
  TestRBFKNNSmoothFeatures.cxx
  TestRBFKNNSmoothStatisticalKept.cxx
  TestRBFKNNSmoothStreamed.cxx
  TestRBFKNNSmoothScannerPosition.cxx
  TestRBFKNNSmoothOrientation.cxx
  TestGridDecimateReference.cxx
  TestGridDecimateDegenerate.cxx
  TestGridDecimateProperties.cxx
  TestGridDecimateAttributes.cxx
  TestGridDecimateSearchStrategy.cxx
  TestGridDecimateSizing.cxx
  TestRBFKNNComposite.cxx
  TestRBFKNNLocators.cxx
  TestRBFKNNRobustness.cxx
  TestRBFKNNAdversarial.cxx
  TestRBFKNNSearchPieces.cxx
  TestRBFKNNSlabCloud.cxx
  TestRBFKNNLargeArrays.cxx
  TestRBFKNNConcurrency.cxx
  TestRBFKNNIOLZF.cxx
  TestRBFKNNPCDReadPCL.cxx
  TestRBFKNNPCDRoundTrip.cxx
  TestRBFKNNPCDBadInput.cxx
  TestRBFKNNLASReadPermutations.cxx
  TestRBFKNNLASReadPDAL.cxx
  TestRBFKNNLASPrecision.cxx
  TestRBFKNNLASRoundTrip.cxx
  TestRBFKNNLASWaveformFormats.cxx
  TestRBFKNNLASBadInput.cxx
  TestRBFKNNTextReadPDAL.cxx
  TestRBFKNNTextSpellings.cxx
  TestRBFKNNTextRoundTrip.cxx
  TestRBFKNNTextBadInput.cxx
  TestRBFKNNPLYReadOthers.cxx
  TestRBFKNNPLYRoundTrip.cxx
  TestRBFKNNPLYBadInput.cxx)
set(non_image_tests ${tests})
# The image tests: the sample from Data/ (-D), the baseline (-V), output to -T.
vtk_add_test_cxx(RBFKNNCxxTests tests
  TestRBFKNNSmoothImage.cxx
  TestGridDecimateImage.cxx)
vtk_test_cxx_executable(RBFKNNCxxTests tests RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)
# The private headers of the module (the SMP scope helper, the search structure) are
# tested directly.
target_include_directories(RBFKNNCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
# The format tests read files other programs wrote (Testing/Data/PCD, LAS, Text and PLY,
# each with its README.md) and write their own into the build tree's temporary folder.
set(rbfknn_test_temp "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${rbfknn_test_temp}")
target_compile_definitions(RBFKNNCxxTests PRIVATE
  "RBFKNN_PCD_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Data/PCD\""
  "RBFKNN_LAS_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Data/LAS\""
  "RBFKNN_TEXT_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Data/Text\""
  "RBFKNN_PLY_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Testing/Data/PLY\""
  "RBFKNN_TEST_TEMP_DIR=\"${rbfknn_test_temp}\""
  "RBFKNN_SAMPLE_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")

foreach (test IN LISTS tests)
  get_filename_component(name "${test}" NAME_WE)
  if (test IN_LIST non_image_tests)
    set_property(TEST "RBFKNN::FiltersCxx-${name}" APPEND PROPERTY LABELS cxx)
  else ()
    set_property(TEST "RBFKNN::FiltersCxx-${name}" APPEND PROPERTY LABELS cxx rendering)
    set_tests_properties("RBFKNN::FiltersCxx-${name}" PROPERTIES
      ENVIRONMENT "VTK_TESTING=1"
      RESOURCE_LOCK x_display) # one rendering test at a time on the X server
  endif ()
endforeach ()
# The threading tests, which the ThreadSanitizer build runs (Scripts/run-sanitizers.sh).
set_property(TEST "RBFKNN::FiltersCxx-TestRBFKNNConcurrency" "RBFKNN::FiltersCxx-TestRBFKNNSmoothThreads"
  APPEND PROPERTY LABELS threading)
# The automatic backend switch must honour VTK_SMP_MAX_THREADS.
add_test(NAME "RBFKNN::FiltersCxx-TestRBFKNNSmoothThreads-MaxThreads1"
  COMMAND RBFKNNCxxTests TestRBFKNNSmoothThreads)
set_tests_properties("RBFKNN::FiltersCxx-TestRBFKNNSmoothThreads-MaxThreads1" PROPERTIES
  LABELS "RBFKNN;cxx;threading" ENVIRONMENT "VTK_SMP_MAX_THREADS=1")
