#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# The main job: set up and build, then, with pvbatch, smooth the embedded sample
# Data/scan.vtp (4 iterations, as in the paper's figures) and decimate the result on
# a 50^3 grid (as in its Fig. 5), into results/: both clouds as VTP and a PNG of the
# three. Extra arguments go to Examples/rbfknn_tool.py (see its --help).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
results=${RBFKNN_RESULTS_DIR:-"$top/results"}
"$top/Scripts/setup.sh"
. "$top/Scripts/env.sh"
run=()
if [ -z "${DISPLAY:-}" ]; then
  run=(xvfb-run -a -s "-screen 0 1024x768x24 -noreset")
fi
pvbatch "$top/Examples/rbfknn_tool.py" "$top/Data/scan.vtp" "$results/scan_decimated.vtp" \
  --smooth --iterations 4 --decimate --grid 50 50 50 \
  --save-smoothed "$results/scan_smoothed.vtp" "$@"
"${run[@]}" pvbatch "$top/Examples/render_clouds.py" "$top/Data/scan.vtp" \
  "$results/scan_smoothed.vtp" "$results/scan_decimated.vtp" \
  --output "$results/scan_three_clouds.png"
