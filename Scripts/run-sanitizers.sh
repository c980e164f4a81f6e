#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# The C++ test suite under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer, in its own build folder ($RBFKNN_SANITIZE_BUILD_DIR,
# default build-asan/). Run Scripts/setup.sh first (the packages are the same).
# LeakSanitizer checks every test that does not render; the rendering tests run with
# leak detection off (still under ASan and UBSan), because Mesa's dlopen'ed driver
# leaks at exit with frames LSan cannot name, so no suppression can target it.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${RBFKNN_SANITIZE_BUILD_DIR:-"$top/build-asan"}
cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRBFKNN_SANITIZE=ON \
  -DRBFKNN_WRAP_PYTHON=OFF -DRBFKNN_BUILD_PARAVIEW_PLUGIN=OFF
cmake --build "$build" --target RBFKNNCxxTests RBFKNNFuzzReplay RBFKNNFuzzPCDReplay \
  RBFKNNFuzzLASReplay RBFKNNFuzzTextReplay RBFKNNFuzzPLYReplay
cd "$build"
asan="abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ASAN_OPTIONS="detect_leaks=1:$asan" ctest --output-on-failure -L cxx -LE rendering "$@"
ASAN_OPTIONS="detect_leaks=0:$asan" xvfb-run -a -s "-screen 0 1024x768x24 -noreset" \
  ctest --output-on-failure -L cxx -L rendering "$@"

# ThreadSanitizer on the threading tests (the concurrency test and the thread-count and
# policy tests), in build-tsan/. VTK is not instrumented, so TSan cannot see the
# synchronisation inside it; Testing/tsan.supp names the reports that come from VTK's
# own code, and every report in this project's code fails the stage.
tsan_build=${RBFKNN_TSAN_BUILD_DIR:-"$top/build-tsan"}
cmake -S "$top" -B "$tsan_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRBFKNN_SANITIZE_THREAD=ON -DRBFKNN_WRAP_PYTHON=OFF -DRBFKNN_BUILD_PARAVIEW_PLUGIN=OFF
cmake --build "$tsan_build" --target RBFKNNCxxTests
cd "$tsan_build"
# setarch -R: GCC 12's TSan runtime cannot map its shadow memory under the address
# randomisation of newer kernels ("unexpected memory mapping").
TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$top/Testing/tsan.supp" \
  setarch "$(uname -m)" -R ctest --output-on-failure -L threading "$@"
