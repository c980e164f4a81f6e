#!/usr/bin/env bash
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
#
# Make Documentation/paraview_gui.png (or the PNG given as $1) from the real ParaView
# GUI: under its own Xvfb screen, `paraview --script=Scripts/paraview_gui_picture.py`
# loads the built plugin, opens Data/scan.vtp, applies RBF KNN Smooth and Grid Decimate
# Points with their defaults and selects the smoothing filter; then the whole screen is
# grabbed at the X level (xwd), since the GUI's Python cannot reach Qt to grab its
# window, and cut to the window without its status bar, metadata stripped
# (Scripts/png-clean.py). Needs the
# build (Scripts/setup.sh), xvfb, x11-apps (xwd) and imagemagick. Not a test: it takes
# a while and depends on the GUI's layout.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# Inside Xvfb (the script runs itself there): start the GUI, wait for its script to
# say it is done, let the event loop draw, grab the screen, end the GUI.
if [ "${1:-}" = "--inside-xvfb" ]; then
  paraview --script="$top/Scripts/paraview_gui_picture.py" &
  pv=$! waited=0
  until [ -s "$RBFKNN_READY" ]; do
    if ! kill -0 "$pv" 2>/dev/null || [ "$waited" -ge 180 ]; then
      echo "paraview-gui-picture: the GUI ended or hung before drawing" >&2
      kill "$pv" 2>/dev/null || true
      exit 1
    fi
    sleep 1
    waited=$((waited + 1))
  done
  sleep 5 # the script returns before the event loop draws the panel and the view
  xwd -root -silent -out "$RBFKNN_SCREEN"
  kill "$pv"
  wait "$pv" || true
  exit 0
fi
build=${RBFKNN_BUILD_DIR:-"$top/build"}
out=$(realpath -m "${1:-"$top/Documentation/paraview_gui.png"}")
"$top/Scripts/install-packages.sh" xvfb xauth x11-apps imagemagick
plugin=$(compgen -G "$build/lib/paraview-*/plugins/RBFKNN/RBFKNN.so" | head -1 || true)
if [ -z "$plugin" ]; then
  echo "paraview-gui-picture: no plugin under $build; run Scripts/setup.sh first" >&2
  exit 1
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A settings folder of its own, so the user's ParaView settings neither change the
# picture nor get changed: the main window's size (Qt settings, read at start-up) and no
# welcome dialog (ParaView's user settings).
# The Qt settings file is named by ParaView's full version (ParaView5.11.0.ini).
pvdir=$(sed -n 's/^ParaView_DIR:PATH=//p' "$build/CMakeCache.txt")
version=$(sed -n 's/^set(PACKAGE_VERSION "\(.*\)")$/\1/p' "$pvdir/paraview-config-version.cmake")
mkdir -p "$work/config/ParaView"
printf '[MainWindow]\nSize=@Size(1280 1000)\nPosition=@Point(0 0)\n' \
  > "$work/config/ParaView/ParaView$version.ini"
printf '{ "GeneralSettings" : { "ShowWelcomeDialog" : 0 } }\n' \
  > "$work/config/ParaView/ParaView-UserSettings.json"

export RBFKNN_PLUGIN="$plugin" RBFKNN_DATA="$top/Data/scan.vtp" RBFKNN_READY="$work/ready" \
  RBFKNN_SCREEN="$work/screen.xwd" XDG_CONFIG_HOME="$work/config"
xvfb-run -a -s "-screen 0 1400x1050x24 -noreset" "$0" --inside-xvfb
echo "paraview-gui-picture: smoothed and decimated points: $(cat "$work/ready")"
# The black screen around the window goes (-trim); so does the status bar (its last
# 24 rows), which shows the machine's memory use.
convert "$RBFKNN_SCREEN" -trim +repage -gravity South -chop 0x24 -strip "PNG:$out"
/usr/bin/python3 "$top/Scripts/png-clean.py" "$out"
echo "paraview-gui-picture: wrote $out ($(stat -c %s "$out") bytes)"
