#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Set up and build, then run the whole test suite under Xvfb. Extra arguments go to
# ctest (e.g. -R Reference, or -j2).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${RBFKNN_BUILD_DIR:-"$top/build"}
"$top/Scripts/setup.sh"
cd "$build"
# -noreset: Xvfb would otherwise reset when its last client leaves, and a client
# connecting during the reset fails ("bad X server connection").
xvfb-run -a -s "-screen 0 1024x768x24 -noreset" ctest --output-on-failure "$@"
