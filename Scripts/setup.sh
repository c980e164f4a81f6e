#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Install what RBFKNN's build and tests need on Debian 12 (skipped when all is
# present), then configure and build with Ninja into $RBFKNN_BUILD_DIR (default:
# build/ at the top of the repository). Run as root, or with sudo available.
set -euo pipefail

top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${RBFKNN_BUILD_DIR:-"$top/build"}

# ParaView 5.11 and the development packages its CMake package looks for with the
# components RBFKNN uses; Xvfb and Mesa for the rendering tests; clang and its
# sanitizer runtimes for the fuzz stage (Scripts/run-fuzz.sh).
packages=(
  cmake ninja-build g++
  paraview paraview-dev python3-paraview
  mpi-default-dev libdouble-conversion-dev liblz4-dev libglew-dev
  xvfb xauth libgl1-mesa-dri
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    sudo="sudo"
  fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build"
