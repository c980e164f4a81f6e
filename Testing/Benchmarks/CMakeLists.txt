# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The benchmarks are never built by a plain `cmake --build` nor run by the test suite
# (EXCLUDE_FROM_ALL) unless RBFKNN_BUILD_BENCHMARKS is ON; their targets build them:
#   cmake --build build --target benchmark   (speed, RBFKNNBenchmark)
#   cmake --build build --target quality     (accuracy, RBFKNNQuality)
#   cmake --build build --target denoise     (the denoising protocol, RBFKNNDenoise)
# or build and run one directly:
#   cmake --build build --target RBFKNNBenchmark
#   build/bin/RBFKNNBenchmark [--sizes 40000,400000] [--repeats 5] [file.ply ...]
# The PLY files the targets add come from RBFKNN_BENCHMARK_FILES (none by default).
option(RBFKNN_BUILD_BENCHMARKS "Build the benchmarks with the project (else only their targets)" OFF)
mark_as_advanced(RBFKNN_BUILD_BENCHMARKS)
set(exclude EXCLUDE_FROM_ALL)
if (RBFKNN_BUILD_BENCHMARKS)
  set(exclude "")
endif ()
set(RBFKNN_BENCHMARK_FILES "" CACHE STRING "PLY files the benchmark and quality targets add")

add_executable(RBFKNNBenchmark ${exclude} RBFKNNBenchmark.cxx)
target_link_libraries(RBFKNNBenchmark PRIVATE
  RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersPoints VTK::IOPLY)

# The peers, each optional and for the benchmark only; a missing one is reported as
# skipped. nanoflann (Debian's header-only libnanoflann-dev) times the k-NN floor.
find_path(RBFKNN_NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if (RBFKNN_NANOFLANN_INCLUDE_DIR)
  target_include_directories(RBFKNNBenchmark PRIVATE "${RBFKNN_NANOFLANN_INCLUDE_DIR}")
  target_compile_definitions(RBFKNNBenchmark PRIVATE RBFKNN_HAVE_NANOFLANN=1)
else ()
  target_compile_definitions(RBFKNNBenchmark PRIVATE RBFKNN_HAVE_NANOFLANN=0)
endif ()
# CGAL's grid_simplify_point_set (header-only libcgal-dev).
find_path(RBFKNN_CGAL_INCLUDE_DIR CGAL/grid_simplify_point_set.h)
if (RBFKNN_CGAL_INCLUDE_DIR)
  target_include_directories(RBFKNNBenchmark SYSTEM PRIVATE "${RBFKNN_CGAL_INCLUDE_DIR}")
  target_compile_definitions(RBFKNNBenchmark PRIVATE RBFKNN_HAVE_CGAL=1)
else ()
  target_compile_definitions(RBFKNNBenchmark PRIVATE RBFKNN_HAVE_CGAL=0)
endif ()
# PCL's VoxelGrid: the runtime libraries (libpcl-filters1.13) and PCL's headers. On
# Debian libpcl-dev conflicts with python3-paraview; unpack its headers anywhere
# (apt-get download libpcl-dev && dpkg -x libpcl-dev_*.deb <dir>) and point
# RBFKNN_PCL_INCLUDE_DIR at <dir>/usr/include/pcl-1.13. PCL's headers need Eigen.
find_path(RBFKNN_PCL_INCLUDE_DIR pcl/filters/voxel_grid.h PATH_SUFFIXES pcl-1.13 pcl-1.14)
find_path(RBFKNN_EIGEN_INCLUDE_DIR Eigen/Core PATH_SUFFIXES eigen3)
find_library(RBFKNN_PCL_FILTERS_LIBRARY NAMES pcl_filters libpcl_filters.so.1.13 libpcl_filters.so.1.14)
find_library(RBFKNN_PCL_COMMON_LIBRARY NAMES pcl_common libpcl_common.so.1.13 libpcl_common.so.1.14)
if (RBFKNN_PCL_INCLUDE_DIR AND RBFKNN_EIGEN_INCLUDE_DIR AND RBFKNN_PCL_FILTERS_LIBRARY AND
    RBFKNN_PCL_COMMON_LIBRARY)
  target_include_directories(RBFKNNBenchmark SYSTEM PRIVATE
    "${RBFKNN_PCL_INCLUDE_DIR}" "${RBFKNN_EIGEN_INCLUDE_DIR}")
  target_link_libraries(RBFKNNBenchmark PRIVATE
    "${RBFKNN_PCL_FILTERS_LIBRARY}" "${RBFKNN_PCL_COMMON_LIBRARY}")
  target_compile_definitions(RBFKNNBenchmark PRIVATE RBFKNN_HAVE_PCL=1)
  message(STATUS "RBFKNN benchmark: PCL VoxelGrid from ${RBFKNN_PCL_FILTERS_LIBRARY}")
else ()
  target_compile_definitions(RBFKNNBenchmark PRIVATE RBFKNN_HAVE_PCL=0)
  message(STATUS "RBFKNN benchmark: PCL not found (set RBFKNN_PCL_INCLUDE_DIR), reported as skipped")
endif ()
add_custom_target(benchmark
  COMMAND RBFKNNBenchmark ${RBFKNN_BENCHMARK_FILES}
  USES_TERMINAL
  COMMENT "RBFKNN benchmark")

# The quality benchmark: accuracy and coverage of each mode on noisy samples of known
# surfaces (generated ones, and the PLY files given). Run it with the `quality`
# target, or directly: build/bin/RBFKNNQuality [--points 40000] [mesh.ply ...]
add_executable(RBFKNNQuality ${exclude} RBFKNNQuality.cxx)
target_link_libraries(RBFKNNQuality PRIVATE
  RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersCore VTK::FiltersModeling VTK::FiltersPoints VTK::FiltersSources VTK::IOPLY)
add_custom_target(quality
  COMMAND RBFKNNQuality ${RBFKNN_BENCHMARK_FILES}
  USES_TERMINAL
  COMMENT "RBFKNN quality benchmark")

# The denoising benchmark: the learned denoisers' protocol (Poisson-disk samples of
# meshes normalised to the unit sphere, Gaussian noise of 1-3%, Chamfer and
# point-to-mesh distances) for our filter and the peers on the same draws. Run it with
# the `denoise` target on RBFKNN_BENCHMARK_MESHES (OBJ or PLY meshes), or directly:
#   build/bin/RBFKNNDenoise [--sizes 10000,50000] [--noise 0.01,0.02,0.03] mesh.obj ...
# It needs nanoflann (its nearest-neighbour queries) and VTK's OBJ reader; CGAL's jet
# and bilateral smoothing (with Eigen) and PCL's MovingLeastSquares are optional.
set(RBFKNN_BENCHMARK_MESHES "" CACHE STRING "OBJ or PLY meshes the denoise target runs on")
find_package(VTK QUIET COMPONENTS IOGeometry)
if (RBFKNN_NANOFLANN_INCLUDE_DIR AND TARGET VTK::IOGeometry)
  add_executable(RBFKNNDenoise ${exclude} RBFKNNDenoise.cxx RBFKNNDenoiseProtocol.cxx)
  target_link_libraries(RBFKNNDenoise PRIVATE
    RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry
    VTK::IOPLY)
  target_include_directories(RBFKNNDenoise PRIVATE "${RBFKNN_NANOFLANN_INCLUDE_DIR}")
  find_path(RBFKNN_CGAL_JET_INCLUDE_DIR CGAL/jet_smooth_point_set.h)
  if (RBFKNN_CGAL_JET_INCLUDE_DIR AND RBFKNN_EIGEN_INCLUDE_DIR)
    target_include_directories(RBFKNNDenoise SYSTEM PRIVATE
      "${RBFKNN_CGAL_JET_INCLUDE_DIR}" "${RBFKNN_EIGEN_INCLUDE_DIR}")
    target_compile_definitions(RBFKNNDenoise PRIVATE RBFKNN_HAVE_CGAL=1 CGAL_EIGEN3_ENABLED)
  else ()
    target_compile_definitions(RBFKNNDenoise PRIVATE RBFKNN_HAVE_CGAL=0)
    message(STATUS "RBFKNN denoise: CGAL or Eigen not found, jet and bilateral reported as skipped")
  endif ()
  # PCL's MovingLeastSquares: libpcl-surface1.13 and its dependencies, headers as above.
  find_library(RBFKNN_PCL_SURFACE_LIBRARY NAMES pcl_surface libpcl_surface.so.1.13 libpcl_surface.so.1.14)
  find_library(RBFKNN_PCL_SEARCH_LIBRARY NAMES pcl_search libpcl_search.so.1.13 libpcl_search.so.1.14)
  if (RBFKNN_PCL_INCLUDE_DIR AND RBFKNN_EIGEN_INCLUDE_DIR AND RBFKNN_PCL_SURFACE_LIBRARY AND
      RBFKNN_PCL_SEARCH_LIBRARY AND RBFKNN_PCL_COMMON_LIBRARY)
    # A program of its own: libpcl_surface links Debian's VTK 9.1, which must not share a
    # process with ParaView's VTK.
    add_executable(RBFKNNDenoiseMLS ${exclude} RBFKNNDenoiseMLS.cxx)
    target_include_directories(RBFKNNDenoiseMLS SYSTEM PRIVATE
      "${RBFKNN_PCL_INCLUDE_DIR}" "${RBFKNN_EIGEN_INCLUDE_DIR}")
    target_link_libraries(RBFKNNDenoiseMLS PRIVATE "${RBFKNN_PCL_SURFACE_LIBRARY}"
      "${RBFKNN_PCL_SEARCH_LIBRARY}" "${RBFKNN_PCL_COMMON_LIBRARY}")
    add_dependencies(RBFKNNDenoise RBFKNNDenoiseMLS)
    target_include_directories(RBFKNNDenoise SYSTEM PRIVATE "${RBFKNN_PCL_INCLUDE_DIR}")
    target_compile_definitions(RBFKNNDenoise PRIVATE RBFKNN_HAVE_PCL=1
      RBFKNN_DENOISE_MLS="$<TARGET_FILE:RBFKNNDenoiseMLS>")
    message(STATUS "RBFKNN denoise: PCL MovingLeastSquares from ${RBFKNN_PCL_SURFACE_LIBRARY}")
  else ()
    target_compile_definitions(RBFKNNDenoise PRIVATE RBFKNN_HAVE_PCL=0)
    message(STATUS "RBFKNN denoise: PCL surface not found (set RBFKNN_PCL_INCLUDE_DIR), MLS reported as skipped")
  endif ()
  add_custom_target(denoise
    COMMAND RBFKNNDenoise ${RBFKNN_BENCHMARK_MESHES}
    USES_TERMINAL
    COMMENT "RBFKNN denoising benchmark")
else ()
  message(STATUS "RBFKNN denoise: needs nanoflann and VTK::IOGeometry, not built")
endif ()
