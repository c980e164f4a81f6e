#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Bounded libFuzzer campaigns, built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in their own folder ($RBFKNN_FUZZ_BUILD_DIR, default
# build-fuzz/): both filters (Testing/Fuzz/RBFKNNFuzz.cxx) for $RBFKNN_FUZZ_SECONDS (60),
# then the LAS reader and writer (Testing/Fuzz/RBFKNNFuzzLAS.cxx) for
# $RBFKNN_FUZZ_LAS_SECONDS (30). Each starts from its committed corpus (corpus/,
# corpus-las/); a crash leaves crash-* in the build folder: copy it to
# Testing/Fuzz/regressions/ (regressions-las/ for the LAS target) so the ordinary test
# suite replays it forever.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${RBFKNN_FUZZ_BUILD_DIR:-"$top/build-fuzz"}
seconds=${RBFKNN_FUZZ_SECONDS:-60}
las_seconds=${RBFKNN_FUZZ_LAS_SECONDS:-30}
# clang with its sanitizer and libFuzzer runtimes (libclang-rt-dev: clang's own
# version's runtime, on Debian 12 and 13 alike).
"$top/Scripts/install-packages.sh" clang libclang-rt-dev
cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRBFKNN_FUZZ=ON \
  -DRBFKNN_WRAP_PYTHON=OFF -DRBFKNN_BUILD_PARAVIEW_PLUGIN=OFF
cmake --build "$build" --target RBFKNNFuzz RBFKNNFuzzLAS
cd "$build"

# fuzz TARGET SECONDS MAX_LEN SEEDS [REGRESSIONS]: one campaign, its working corpus in
# the build folder (corpus/ or corpus-las/, named after the seeds).
fuzz() {
  local target=$1 time=$2 max_len=$3 seeds=$4 regressions=${5:-}
  local work="$build/$(basename "$seeds")"
  mkdir -p "$work"
  local inputs=("$seeds")
  if [ -n "$regressions" ] && [ -d "$regressions" ]; then
    inputs+=("$regressions")
  fi
  # Sequential vtkSMPTools: four times the executions per second; the threaded paths run
  # under the sanitizers in Scripts/run-sanitizers.sh.
  VTK_SMP_BACKEND_IN_USE=Sequential ASAN_OPTIONS="detect_leaks=1" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    "./bin/$target" -max_total_time="$time" -max_len="$max_len" -timeout=20 -rss_limit_mb=4096 \
    -print_final_stats=1 "$work" "${inputs[@]}"
  echo "fuzz: $target ${time} s without a finding"
}
fuzz RBFKNNFuzz "$seconds" 2048 "$top/Testing/Fuzz/corpus" "$top/Testing/Fuzz/regressions"
# The LAS seeds are whole files of up to about 1 kB; 4 kB leaves room to grow them.
fuzz RBFKNNFuzzLAS "$las_seconds" 4096 "$top/Testing/Fuzz/corpus-las" \
  "$top/Testing/Fuzz/regressions-las"
