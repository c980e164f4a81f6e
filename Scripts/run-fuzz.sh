#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Bounded libFuzzer campaigns on both filters (Testing/Fuzz/RBFKNNFuzz.cxx), the PCD
# reader and writer (RBFKNNFuzzPCD.cxx), the LAS reader and writer (RBFKNNFuzzLAS.cxx),
# the text-cloud reader and writer (RBFKNNFuzzText.cxx) and the PLY reader and writer
# (RBFKNNFuzzPLY.cxx),
# built with clang, AddressSanitizer and UndefinedBehaviorSanitizer in their own folder
# ($RBFKNN_FUZZ_BUILD_DIR, default build-fuzz/). Seconds: $RBFKNN_FUZZ_SECONDS (60), split
# evenly between the five targets. Each starts from its committed corpus (corpus/,
# corpus-pcd/, corpus-las/, corpus-text/, corpus-ply/); a crash leaves crash-* in the build folder: copy
# it to Testing/Fuzz/regressions/ (regressions-pcd/, -las/, -text/, -ply/ for the readers) so that
# the ordinary test suite replays it forever.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${RBFKNN_FUZZ_BUILD_DIR:-"$top/build-fuzz"}
seconds=${RBFKNN_FUZZ_SECONDS:-60}
# clang with its sanitizer and libFuzzer runtimes (libclang-rt-dev: clang's own
# version's runtime, on Debian 12 and 13 alike).
"$top/Scripts/install-packages.sh" clang libclang-rt-dev
cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRBFKNN_FUZZ=ON \
  -DRBFKNN_WRAP_PYTHON=OFF -DRBFKNN_BUILD_PARAVIEW_PLUGIN=OFF
cmake --build "$build" --target RBFKNNFuzz RBFKNNFuzzPCD RBFKNNFuzzLAS RBFKNNFuzzText \
  RBFKNNFuzzPLY
cd "$build"
share=$(( (seconds + 4) / 5 ))
# fuzz TARGET CORPUS REGRESSIONS MAX_LEN [libFuzzer options]: one campaign of $share s.
fuzz() {
  local target=$1 corpus=$2 regressions=$3 max_len=$4
  shift 4
  mkdir -p "$build/$corpus"
  local inputs=("$top/Testing/Fuzz/$corpus")
  if [ -d "$top/Testing/Fuzz/$regressions" ]; then
    inputs+=("$top/Testing/Fuzz/$regressions")
  fi
  # Sequential vtkSMPTools: four times the executions per second; the threaded paths
  # run under the sanitizers in Scripts/run-sanitizers.sh.
  VTK_SMP_BACKEND_IN_USE=Sequential ASAN_OPTIONS="detect_leaks=1" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "./bin/$target" -max_total_time="$share" -max_len="$max_len" -timeout=20 \
    -rss_limit_mb=4096 -print_final_stats=1 "$@" "$corpus" "${inputs[@]}"
  echo "fuzz: $target ${share} s without a finding"
}
fuzz RBFKNNFuzz corpus regressions 2048
# The readers: longer inputs (a header and a few points); PCD's words as a dictionary,
# LAS seeds are whole files of up to about 1 kB, 4 kB leaves room to grow them.
fuzz RBFKNNFuzzPCD corpus-pcd regressions-pcd 4096 -dict="$top/Testing/Fuzz/pcd.dict"
fuzz RBFKNNFuzzLAS corpus-las regressions-las 4096
# Text clouds: a header and a few lines of numbers; 4 kB leaves room for longer rows.
fuzz RBFKNNFuzzText corpus-text regressions-text 4096
# PLY: its header words as a dictionary; the seeds are files of up to about 2 kB.
fuzz RBFKNNFuzzPLY corpus-ply regressions-ply 4096 -dict="$top/Testing/Fuzz/ply.dict"
