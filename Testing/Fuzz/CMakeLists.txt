# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
# The fuzz targets: RBFKNNFuzz (both filters, corpus/), RBFKNNFuzzPCD (the PCD reader
# and writer, corpus-pcd/), RBFKNNFuzzLAS (the LAS reader and writer, corpus-las/),
# RBFKNNFuzzText (the text-cloud reader and writer, corpus-text/) and RBFKNNFuzzPLY (the
# PLY reader and writer, corpus-ply/).
# Every build has their replays (RBFKNNFuzzReplay, RBFKNNFuzzPCDReplay,
# RBFKNNFuzzLASReplay, RBFKNNFuzzTextReplay, RBFKNNFuzzPLYReplay), which the ordinary test suite runs on the committed corpus and the
# regressions (each crash ever found); RBFKNN_FUZZ=ON (clang) builds the libFuzzer
# binaries that Scripts/run-fuzz.sh runs.
file(GLOB fuzz_inputs
  "${CMAKE_CURRENT_SOURCE_DIR}/corpus/*"
  "${CMAKE_CURRENT_SOURCE_DIR}/regressions/*")
file(GLOB fuzz_pcd_inputs
  "${CMAKE_CURRENT_SOURCE_DIR}/corpus-pcd/*"
  "${CMAKE_CURRENT_SOURCE_DIR}/regressions-pcd/*")
file(GLOB fuzz_las_inputs
  "${CMAKE_CURRENT_SOURCE_DIR}/corpus-las/*"
  "${CMAKE_CURRENT_SOURCE_DIR}/regressions-las/*")
file(GLOB fuzz_text_inputs
  "${CMAKE_CURRENT_SOURCE_DIR}/corpus-text/*"
  "${CMAKE_CURRENT_SOURCE_DIR}/regressions-text/*")
file(GLOB fuzz_ply_inputs
  "${CMAKE_CURRENT_SOURCE_DIR}/corpus-ply/*"
  "${CMAKE_CURRENT_SOURCE_DIR}/regressions-ply/*")
foreach (target IN ITEMS RBFKNNFuzz RBFKNNFuzzPCD RBFKNNFuzzLAS RBFKNNFuzzText RBFKNNFuzzPLY)
  if (RBFKNN_FUZZ)
    add_executable(${target} ${target}.cxx)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else ()
    add_executable(${target}Replay ${target}.cxx)
    target_compile_definitions(${target}Replay PRIVATE RBFKNN_FUZZ_REPLAY)
    set(target ${target}Replay)
  endif ()
  target_link_libraries(${target} PRIVATE RBFKNN::Filters VTK::CommonCore VTK::CommonDataModel)
endforeach ()
if (NOT RBFKNN_FUZZ)
  add_test(NAME RBFKNN::FuzzReplay COMMAND RBFKNNFuzzReplay ${fuzz_inputs})
  add_test(NAME RBFKNN::FuzzReplayPCD COMMAND RBFKNNFuzzPCDReplay ${fuzz_pcd_inputs})
  add_test(NAME RBFKNN::FuzzReplayLAS COMMAND RBFKNNFuzzLASReplay ${fuzz_las_inputs})
  add_test(NAME RBFKNN::FuzzReplayText COMMAND RBFKNNFuzzTextReplay ${fuzz_text_inputs})
  add_test(NAME RBFKNN::FuzzReplayPLY COMMAND RBFKNNFuzzPLYReplay ${fuzz_ply_inputs})
  set_tests_properties(RBFKNN::FuzzReplay RBFKNN::FuzzReplayPCD RBFKNN::FuzzReplayLAS
    RBFKNN::FuzzReplayText RBFKNN::FuzzReplayPLY PROPERTIES LABELS "RBFKNN;cxx;fuzz")
endif ()
