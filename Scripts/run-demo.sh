#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# The main job: set up and build, then smooth the embedded sample Data/scan.vtp
# (4 iterations, as in the paper's figures) and decimate the result on a 50^3 grid
# (as in its Fig. 5), into results/: both clouds as VTP and a PNG of the three.
# Extra arguments go to Examples/rbfknn_demo.py (see its --help).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$top/Scripts/setup.sh"
. "$top/Scripts/env.sh"
run=()
if [ -z "${DISPLAY:-}" ]; then
  run=(xvfb-run -a)
fi
"${run[@]}" /usr/bin/python3 "$top/Examples/rbfknn_demo.py" \
  --input "$top/Data/scan.vtp" --output-dir "${RBFKNN_RESULTS_DIR:-$top/results}" "$@"
