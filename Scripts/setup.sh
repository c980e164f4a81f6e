#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Install what RBFKNN's build and tests need on Debian 12 or 13 (skipped when all is
# present), then configure and build with Ninja into $RBFKNN_BUILD_DIR (default:
# build/ at the top of the repository). Run as root, or with sudo available.
# RBFKNN_PLAIN_VTK=1: build against Debian's plain VTK (libvtk9-dev, python3-vtk9)
# instead of ParaView; the ParaView-only tests are then left out.
set -euo pipefail

top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${RBFKNN_BUILD_DIR:-"$top/build"}
release=$(. /etc/os-release && echo "${VERSION_ID:-}")

# cmake, Ninja and g++; Xvfb and Mesa for the rendering tests; then either ParaView
# (5.11 on Debian 12, 5.13 on Debian 13) with the development packages its CMake
# package looks for with the components RBFKNN uses, or plain VTK.
packages=(cmake ninja-build g++ xvfb xauth libgl1-mesa-dri)
if [ "${RBFKNN_PLAIN_VTK:-0}" = 1 ]; then
  packages+=(libvtk9-dev python3-vtk9 python3-dev python3-numpy mpi-default-dev)
else
  packages+=(paraview paraview-dev python3-paraview
    mpi-default-dev libdouble-conversion-dev liblz4-dev libglew-dev)
  if [ "$release" != 12 ]; then
    packages+=(python3-dev) # ParaView 5.13's VTK::Python wants Python's headers
  fi
fi
"$top/Scripts/install-packages.sh" "${packages[@]}"

# Debian 13's paraview-dev 5.13 is defective: its CMake package names its Python
# modules (vtkmodules/vtkCommonCore.so, paraview/modules/...) without the
# .cpython-313-x86_64-linux-gnu suffix the installed files carry, and CMake stops at
# the first missing one. This is the one place that works around it: each missing
# name becomes a symbolic link to the installed module, and it says so.
link_paraview_python_modules() {
  local config dir name real linked=0
  config=$(dpkg -L paraview-dev 2>/dev/null | grep '/paraview-config.cmake$' | head -1 || true)
  [ -n "$config" ] || return 0
  dir=$(dirname "$config")
  while read -r name; do
    name="/usr/${name#'${_IMPORT_PREFIX}/'}"
    [ -e "$name" ] && continue
    real=$(compgen -G "${name%.so}.cpython-*.so" | head -1 || true)
    [ -n "$real" ] || continue
    ${sudo:-} ln -s "$(basename "$real")" "$name"
    linked=$((linked + 1))
  done < <(grep -rhoE '\$\{_IMPORT_PREFIX\}/lib/python3/[^"]*\.so' "$dir" | sort -u)
  if [ "$linked" -gt 0 ]; then
    echo "setup: Debian's paraview-dev names $linked Python modules without their" \
      ".cpython-* suffix; linked each name to its module (see README, Supported versions)"
  fi
}
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
if [ "${RBFKNN_PLAIN_VTK:-0}" != 1 ]; then
  link_paraview_python_modules
fi

# The plugin's help pages (what a panel's "?" shows) need Qt 5's help tools,
# qttools5-dev and qhelpgenerator-qt5, and xmlpatterns where ParaView's macros use it
# (5.11's do). Only for a Qt 5 ParaView, read off its CMake package: with Qt 6
# (Debian 13's 5.13) ParaView's macros build no plugin help at all.
help_packages() {
  local client dir
  client=$(dpkg -L paraview-dev 2>/dev/null | grep '/ParaViewClient.cmake$' | head -1 || true)
  [ -n "$client" ] || return 0
  dir=$(dirname "$client")
  # 5.13 names its Qt in PARAVIEW_QT_MAJOR_VERSION; 5.11 has none and uses Qt 5.
  if grep -qs 'set(PARAVIEW_QT_MAJOR_VERSION "6")' "$dir/paraview-config.cmake"; then
    return 0
  fi
  echo qttools5-dev qhelpgenerator-qt5
  if grep -qs xmlpatterns "$client"; then
    echo qtxmlpatterns5-dev-tools
  fi
}
if [ "${RBFKNN_PLAIN_VTK:-0}" != 1 ]; then
  # shellcheck disable=SC2046 # one package name per word
  "$top/Scripts/install-packages.sh" $(help_packages) ||
    echo "setup: Qt's help tools could not be installed; the plugin is built without its help pages"
fi

cmake -S "$top" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build"
