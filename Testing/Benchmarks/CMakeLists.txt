# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The speed benchmark: built with the project, never run by the test suite. Run it
# with the `benchmark` target (cmake --build build --target benchmark), or directly:
#   build/bin/RBFKNNBenchmark [--sizes 40000,400000] [--repeats 5] [file.ply ...]
add_executable(RBFKNNBenchmark RBFKNNBenchmark.cxx)
target_link_libraries(RBFKNNBenchmark PRIVATE
  RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel VTK::FiltersPoints VTK::IOPLY)
# nanoflann (Debian's header-only libnanoflann-dev) times the k-NN floor; optional,
# and for the benchmark only.
find_path(RBFKNN_NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if (RBFKNN_NANOFLANN_INCLUDE_DIR)
  target_include_directories(RBFKNNBenchmark PRIVATE "${RBFKNN_NANOFLANN_INCLUDE_DIR}")
  target_compile_definitions(RBFKNNBenchmark PRIVATE RBFKNN_HAVE_NANOFLANN=1)
else ()
  target_compile_definitions(RBFKNNBenchmark PRIVATE RBFKNN_HAVE_NANOFLANN=0)
endif ()
# The paper's Table 1 data, when the shared scans sit beside the repository.
set(bunny "${PROJECT_SOURCE_DIR}/../shared/data/bun_zipper.ply")
if (EXISTS "${bunny}")
  set(default_files "${bunny}")
else ()
  set(default_files "")
endif ()
set(RBFKNN_BENCHMARK_FILES "${default_files}" CACHE STRING "PLY files the benchmark target adds")
add_custom_target(benchmark
  COMMAND RBFKNNBenchmark ${RBFKNN_BENCHMARK_FILES}
  USES_TERMINAL
  COMMENT "RBFKNN benchmark")

# The quality benchmark: accuracy and coverage of each mode on noisy samples of known
# surfaces (generated ones, and bun_zipper.ply when present). Run it with the
# `quality` target, or directly: build/bin/RBFKNNQuality [--points 40000] [mesh.ply ...]
add_executable(RBFKNNQuality RBFKNNQuality.cxx)
target_link_libraries(RBFKNNQuality PRIVATE
  RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersCore VTK::FiltersModeling VTK::FiltersPoints VTK::FiltersSources VTK::IOPLY)
add_custom_target(quality
  COMMAND RBFKNNQuality ${RBFKNN_BENCHMARK_FILES}
  USES_TERMINAL
  COMMENT "RBFKNN quality benchmark")
