# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
# C is needed: ParaView's CMake package runs a C check for HDF5.
project(RBFKNN VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(GNUInstallDirs)
include(CTest)

if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Build type" FORCE)
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# The Python package and the plugin load the module as a shared library.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)

# ParaView (Debian 12: paraview-dev 5.11 with its VTK 9.2; Debian 13: 5.13 with VTK
# 9.3) or a plain VTK >= 9.1 (Debian 13's libvtk9-dev), which builds the module, its
# Python package and the tests that need no ParaView. Only the components used here
# are requested, so that the CMake packages look for the third-party packages of
# those alone: the module's, and the tests' and benchmarks' when they are built.
set(RBFKNN_VTK_COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc IOCore ParallelCore)
if (BUILD_TESTING)
  list(APPEND RBFKNN_VTK_COMPONENTS
    CommonSystem CommonTransforms
    FiltersCore FiltersGeneral FiltersModeling FiltersPoints FiltersSources
    IOCore IOLegacy IOPLY IOXML
    ImagingCore
    InteractionStyle RenderingCore RenderingOpenGL2
    TestingCore TestingRendering)
endif ()
find_package(ParaView QUIET COMPONENTS RemotingCore RemotingServerManager)
if (ParaView_FOUND)
  message(STATUS "RBFKNN: building against ParaView ${ParaView_VERSION}")
  find_package(VTK REQUIRED COMPONENTS ${RBFKNN_VTK_COMPONENTS}
    OPTIONAL_COMPONENTS ParallelMPI Python WrappingPythonCore)
else ()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${RBFKNN_VTK_COMPONENTS}
    OPTIONAL_COMPONENTS ParallelMPI Python WrappingPythonCore)
  message(STATUS "RBFKNN: building against VTK ${VTK_VERSION}, without ParaView: "
    "the plugin and the pvpython, pvbatch and MPI tests are left out")
endif ()

option(RBFKNN_WRAP_PYTHON "Build the rbfknn Python package" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything this project builds
# (Scripts/run-sanitizers.sh: the C++ tests; VTK itself is not instrumented).
option(RBFKNN_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# ThreadSanitizer on the same (Scripts/run-sanitizers.sh: the threading tests).
option(RBFKNN_SANITIZE_THREAD "Build with -fsanitize=thread" OFF)
# libFuzzer (clang): coverage on the module, the fuzz target in Testing/Fuzz.
option(RBFKNN_FUZZ "Build the libFuzzer target (clang only)" OFF)
if (RBFKNN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
elseif (RBFKNN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
elseif (RBFKNN_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
endif ()
include(CMakeDependentOption)
cmake_dependent_option(RBFKNN_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin" ON
  "ParaView_FOUND" OFF)

if (BUILD_TESTING)
  # mpiexec for the MPI tests (Testing/Python), when MPI is there.
  find_package(MPI QUIET COMPONENTS C)
  set(rbfknn_enable_tests ON)
else ()
  set(rbfknn_enable_tests OFF)
endif ()
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES   RBFKNN::Filters
  PROVIDES_MODULES  rbfknn_modules
  ENABLE_TESTS      ${rbfknn_enable_tests})

# The module's C++ tests are in Testing/ (Testing/CMakeLists.txt), declared with
# vtk_add_test_cxx: baselines in Testing/Data/Baseline, the embedded sample (-D) in
# Data/, temporary output (-T) in <build>/Testing/Temporary.

vtk_module_build(
  MODULES           ${rbfknn_modules}
  INSTALL_EXPORT    RBFKNN
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/rbfknn"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/rbfknn"
  VERSION           "${PROJECT_VERSION}"
  SOVERSION         "${PROJECT_VERSION_MAJOR}"
  TEST_DIRECTORY_NAME        "../Testing"
  TEST_INPUT_DATA_DIRECTORY  "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Data"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Data"
  TEST_OUTPUT_DIRECTORY      "${CMAKE_BINARY_DIR}/Testing/Temporary")

if (RBFKNN_WRAP_PYTHON)
  # The Python package `rbfknn` lands next to the build tree's lib/ so that adding
  # <build>/lib/python3/dist-packages to PYTHONPATH is all a user needs.
  vtk_module_python_default_destination(RBFKNN_PYTHON_DESTINATION)
  vtk_module_wrap_python(
    MODULES             ${rbfknn_modules}
    TARGET              RBFKNN::Python
    PYTHON_PACKAGE      rbfknn
    MODULE_DESTINATION  "${RBFKNN_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/rbfknn"
    INSTALL_HEADERS     OFF
    BUILD_STATIC        OFF
    INSTALL_EXPORT      RBFKNNPython)
  # The package's __init__ re-exports the classes so that
  # `from rbfknn import vtkRBFKNNSmoothFilter` works.
  set(rbfknn_init "${CMAKE_BINARY_DIR}/${RBFKNN_PYTHON_DESTINATION}/rbfknn/__init__.py")
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Filters/rbfknn_init.py" "${rbfknn_init}" COPYONLY)
  install(FILES "${rbfknn_init}" DESTINATION "${RBFKNN_PYTHON_DESTINATION}/rbfknn" COMPONENT python)
endif ()


# The CMake package: find_package(RBFKNN) from the build tree (RBFKNN_DIR =
# <build>/lib/cmake/rbfknn) or from an installation.
set(RBFKNN_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/rbfknn")
# It finds its VTK the way this project did: through ParaView's package when built
# against ParaView, else VTK's (ParaView_DIR or VTK_DIR point elsewhere).
if (ParaView_FOUND)
  set(RBFKNN_DEPENDENCY_PACKAGE ParaView)
else ()
  set(RBFKNN_DEPENDENCY_PACKAGE VTK)
endif ()
configure_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/Filters/rbfknn-config.cmake.in"
  "${CMAKE_BINARY_DIR}/${RBFKNN_CMAKE_DESTINATION}/rbfknn-config.cmake"
  @ONLY)
include(CMakePackageConfigHelpers)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${RBFKNN_CMAKE_DESTINATION}/rbfknn-config-version.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/${RBFKNN_CMAKE_DESTINATION}/rbfknn-config.cmake"
    "${CMAKE_BINARY_DIR}/${RBFKNN_CMAKE_DESTINATION}/rbfknn-config-version.cmake"
  DESTINATION "${RBFKNN_CMAKE_DESTINATION}"
  COMPONENT   development)

if (RBFKNN_BUILD_PARAVIEW_PLUGIN)
  # Installed under ParaView's plugin folder layout: <prefix>/<libdir>/paraview-5.11/plugins/RBFKNN.
  set(RBFKNN_PLUGIN_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}")
  paraview_plugin_scan(
    PLUGIN_FILES            "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS        rbfknn_plugins
    ENABLE_BY_DEFAULT       ON
    HIDE_PLUGINS_FROM_CACHE ON)
  include("${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/PluginHelp.cmake")
  paraview_plugin_build(
    PLUGINS              ${rbfknn_plugins}
    RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${RBFKNN_PLUGIN_SUBDIRECTORY}"
    PLUGINS_FILE_NAME    "rbfknn.plugins.xml"
    DISABLE_XML_DOCUMENTATION ${rbfknn_disable_plugin_help}
    INSTALL_HEADERS      OFF)
endif ()

# The tests of every consumer (they need the Python package and the plugin, so they
# come after both) and the benchmarks; the C++ tests came with the module.
if (BUILD_TESTING AND NOT RBFKNN_FUZZ)
  if (RBFKNN_WRAP_PYTHON)
    add_subdirectory(Testing/Python)
  endif ()
  add_subdirectory(Testing/Benchmarks)
endif ()
