#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# The main job: set up and build, then, with pvbatch, smooth the embedded sample
# Data/scan.vtp with the defaults (Tangent Plane, automatic iterations) and decimate the
# result on a 50^3 grid (as in the paper's Fig. 5); smooth it again with the paper's
# Distance mapping and 4 iterations (its figures'); and draw a thin slice of the input and of the
# three clouds, seen from above, where the noise is the thickness of the outline. Into
# results/: the clouds as VTP and the PNG.
# Extra arguments go to both runs of Examples/rbfknn_tool.py (see its --help).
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
  --smooth --decimate --grid 50 50 50 \
  --save-smoothed "$results/scan_smoothed.vtp" "$@"
pvbatch "$top/Examples/rbfknn_tool.py" "$top/Data/scan.vtp" "$results/scan_smoothed_distance.vtp" \
  --smooth --iterations 4 --mapping distance "$@"
"${run[@]}" pvbatch "$top/Examples/render_clouds.py" "$top/Data/scan.vtp" \
  "$results/scan_smoothed.vtp" "$results/scan_smoothed_distance.vtp" "$results/scan_decimated.vtp" \
  --slab y --slab-width 0.01 --zoom 1.0 --point-size 3 \
  --titles "input,Tangent Plane (default),Distance (paper),Tangent Plane + decimated" \
  --output "$results/scan_slices.png"
