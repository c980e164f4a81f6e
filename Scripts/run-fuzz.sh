#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# A bounded libFuzzer campaign on both filters (Testing/Fuzz/RBFKNNFuzz.cxx) and on
# the PCD reader and writer (Testing/Fuzz/RBFKNNFuzzPCD.cxx), built with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer in its own folder
# ($RBFKNN_FUZZ_BUILD_DIR, default build-fuzz/). Seconds: $RBFKNN_FUZZ_SECONDS (60),
# split evenly between the two targets. Each starts from its committed corpus; a crash
# leaves crash-* in the build folder: copy it to Testing/Fuzz/regressions/ (the
# filters') or Testing/Fuzz/regressions-pcd/ (PCD) so that the ordinary test suite
# replays it forever.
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
cmake --build "$build" --target RBFKNNFuzz RBFKNNFuzzPCD
cd "$build"
half=$(( (seconds + 1) / 2 ))
# fuzz TARGET CORPUS REGRESSIONS MAX_LEN [libFuzzer options]: one campaign of $half s.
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
    "./bin/$target" -max_total_time="$half" -max_len="$max_len" -timeout=20 \
    -rss_limit_mb=4096 -print_final_stats=1 "$@" "$corpus" "${inputs[@]}"
  echo "fuzz: $target ${half} s without a finding"
}
fuzz RBFKNNFuzz corpus regressions 2048
# The PCD reader: longer inputs (a header and a few points), PCD's words as a dictionary.
fuzz RBFKNNFuzzPCD corpus-pcd regressions-pcd 4096 -dict="$top/Testing/Fuzz/pcd.dict"
