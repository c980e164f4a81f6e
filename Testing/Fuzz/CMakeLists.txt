# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The fuzz targets: RBFKNNFuzz (both filters) and RBFKNNFuzzLAS (the LAS reader and writer).
# Each has a replay executable (every build), RBFKNNFuzzReplay and RBFKNNFuzzLASReplay, that
# replays its committed corpus and regressions (each crash ever found) in the ordinary test
# suite; with RBFKNN_FUZZ=ON (clang) each is the libFuzzer binary that Scripts/run-fuzz.sh
# runs.
file(GLOB fuzz_inputs
  "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*"
  "${CMAKE_CURRENT_SOURCE_DIR}/regressions/*")
file(GLOB fuzz_las_inputs
  "${CMAKE_CURRENT_SOURCE_DIR}/corpus-las/*"
  "${CMAKE_CURRENT_SOURCE_DIR}/regressions-las/*")

# rbfknn_add_fuzz_target(<name> <source> <inputs>...)
function (rbfknn_add_fuzz_target name source)
  if (RBFKNN_FUZZ)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else ()
    add_executable(${name}Replay ${source} RBFKNNFuzzReplay.cxx)
    target_link_libraries(${name}Replay PRIVATE
      RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel)
    string(REPLACE "RBFKNN" "" short "${name}")
    add_test(NAME RBFKNN::${short}Replay COMMAND ${name}Replay ${ARGN})
    set_tests_properties(RBFKNN::${short}Replay PROPERTIES LABELS "RBFKNN;cxx;fuzz")
  endif ()
endfunction ()

rbfknn_add_fuzz_target(RBFKNNFuzz RBFKNNFuzz.cxx ${fuzz_inputs})
rbfknn_add_fuzz_target(RBFKNNFuzzLAS RBFKNNFuzzLAS.cxx ${fuzz_las_inputs})
