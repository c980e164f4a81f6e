# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The fuzz target. RBFKNNFuzzReplay (every build) replays the committed corpus and
# the regressions (each crash ever found) in the ordinary test suite; RBFKNNFuzz
# (RBFKNN_FUZZ=ON, clang) is the libFuzzer binary that Scripts/run-fuzz.sh runs.
file(GLOB fuzz_inputs
  "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*"
  "${CMAKE_CURRENT_SOURCE_DIR}/regressions/*")
if (RBFKNN_FUZZ)
  add_executable(RBFKNNFuzz RBFKNNFuzz.cxx)
  target_link_libraries(RBFKNNFuzz PRIVATE RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel)
  target_link_options(RBFKNNFuzz PRIVATE -fsanitize=fuzzer)
else ()
  add_executable(RBFKNNFuzzReplay RBFKNNFuzz.cxx)
  target_compile_definitions(RBFKNNFuzzReplay PRIVATE RBFKNN_FUZZ_REPLAY)
  target_link_libraries(RBFKNNFuzzReplay PRIVATE
    RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel)
  add_test(NAME RBFKNN::FuzzReplay COMMAND RBFKNNFuzzReplay ${fuzz_inputs})
  set_tests_properties(RBFKNN::FuzzReplay PROPERTIES LABELS "RBFKNN;cxx;fuzz")
endif ()
