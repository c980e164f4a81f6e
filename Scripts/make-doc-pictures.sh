#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Remake the documentation's pictures of the sample from the build: smooth Data/scan.vtp
# with the defaults (Tangent Plane, automatic iterations; and decimate it on a 50^3 grid),
# in the paper's Distance mode with 4 iterations, and with Statistical outliers; then
# draw Documentation/sample_slices.png (a thin slice seen from above, as the demo does)
# and Documentation/sample_modes.png (the whole sample), the default mode first after
# the input, and finally Documentation/paraview_gui.png (Scripts/paraview-gui-picture.sh).
# Each PNG goes through Scripts/png-clean.py. Needs the build (Scripts/setup.sh).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
docs="$top/Documentation"
. "$top/Scripts/env.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tool=(pvbatch "$top/Examples/rbfknn_tool.py" "$top/Data/scan.vtp")
"${tool[@]}" "$work/decimated.vtp" --smooth --decimate --grid 50 50 50 \
  --save-smoothed "$work/tangent.vtp"
"${tool[@]}" "$work/distance.vtp" --smooth --iterations 4 --mapping distance
"${tool[@]}" "$work/statistical.vtp" --smooth --outliers statistical
render=(xvfb-run -a -s "-screen 0 1024x768x24 -noreset" pvbatch "$top/Examples/render_clouds.py")
"${render[@]}" "$top/Data/scan.vtp" "$work/tangent.vtp" "$work/distance.vtp" "$work/decimated.vtp" \
  --slab y --slab-width 0.01 --zoom 1.0 --point-size 3 \
  --titles "input,Tangent Plane (default),Distance (paper),Tangent Plane + decimated" \
  --output "$docs/sample_slices.png"
"${render[@]}" "$top/Data/scan.vtp" "$work/tangent.vtp" "$work/distance.vtp" "$work/statistical.vtp" \
  --titles "input,Tangent Plane (default),Distance (paper),+ Statistical" \
  --output "$docs/sample_modes.png"
/usr/bin/python3 "$top/Scripts/png-clean.py" "$docs/sample_slices.png" "$docs/sample_modes.png"
"$top/Scripts/paraview-gui-picture.sh" "$docs/paraview_gui.png"
