# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# One driver for all C++ tests (CMake's create_test_sourcelist); each test is a
# function Test<Name>(argc, argv) in Test<Name>.cxx and a CTest entry of its own.
set(rbfknn_cxx_tests
  TestRBFKNNSmoothReference
  TestRBFKNNSmoothProperties
  TestRBFKNNSmoothDegenerate
  TestRBFKNNSmoothOutliers
  TestRBFKNNSmoothThreads
  TestRBFKNNSmoothPrecision
  TestRBFKNNSmoothDenoise
  TestRBFKNNSmoothBadInput
  TestRBFKNNSmoothCells
  TestRBFKNNSmoothProgress
  TestRBFKNNSmoothTangentPlane
  TestRBFKNNSmoothNormals
  TestRBFKNNSmoothDiagnostics
  TestRBFKNNSmoothStatisticalKept
  TestGridDecimateReference
  TestGridDecimateDegenerate
  TestGridDecimateProperties
  TestGridDecimateAttributes
  TestRBFKNNComposite
  TestRBFKNNLocators
  TestRBFKNNRobustness
  TestRBFKNNAdversarial)
set(rbfknn_image_tests
  TestRBFKNNSmoothImage
  TestGridDecimateImage)

set(test_sources)
foreach (test IN LISTS rbfknn_cxx_tests rbfknn_image_tests)
  list(APPEND test_sources "${test}.cxx")
endforeach ()
create_test_sourcelist(driver_sources RBFKNNCxxTests.cxx ${test_sources})
add_executable(RBFKNNCxxTests ${driver_sources})
target_link_libraries(RBFKNNCxxTests PRIVATE
  RBFKNN::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::CommonSystem VTK::CommonTransforms
  VTK::FiltersCore VTK::FiltersPoints VTK::FiltersSources VTK::IOXML
  VTK::InteractionStyle VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::TestingCore VTK::TestingRendering)
# The private headers of the module (the SMP scope helper) are tested directly.
target_include_directories(RBFKNNCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
vtk_module_autoinit(TARGETS RBFKNNCxxTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

set(baseline_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline")
set(temp_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temp_dir}")
foreach (test IN LISTS rbfknn_cxx_tests)
  add_test(NAME "RBFKNN::${test}" COMMAND RBFKNNCxxTests ${test})
  set_tests_properties("RBFKNN::${test}" PROPERTIES LABELS "RBFKNN;cxx")
endforeach ()
# The automatic backend switch must honour VTK_SMP_MAX_THREADS.
add_test(NAME "RBFKNN::TestRBFKNNSmoothThreads-MaxThreads1"
  COMMAND RBFKNNCxxTests TestRBFKNNSmoothThreads)
set_tests_properties("RBFKNN::TestRBFKNNSmoothThreads-MaxThreads1" PROPERTIES
  LABELS "RBFKNN;cxx" ENVIRONMENT "VTK_SMP_MAX_THREADS=1")
foreach (test IN LISTS rbfknn_image_tests)
  add_test(NAME "RBFKNN::${test}" COMMAND RBFKNNCxxTests ${test}
    -D "${PROJECT_SOURCE_DIR}/Data"
    -T "${temp_dir}"
    -V "${baseline_dir}/${test}.png")
  set_tests_properties("RBFKNN::${test}" PROPERTIES
    LABELS "RBFKNN;cxx;rendering"
    ENVIRONMENT "VTK_TESTING=1"
    SKIP_RETURN_CODE 125
    RESOURCE_LOCK x_display) # one rendering test at a time on the X server
endforeach ()
